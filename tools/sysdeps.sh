#!/bin/sh
# Install the Debian packages named on the command line that are missing (make sysdeps).
# As root it runs apt-get; otherwise sudo when it needs no password; otherwise, or with
# SHADING_LAB_NO_APT=1 in the environment, it says which packages are missing and how to
# install them, and exits 1.
set -u
missing=""
if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "sysdeps: no dpkg here (not Debian or Ubuntu): make sure these are installed: $*" >&2
    exit 0
fi
for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "${SHADING_LAB_NO_APT:-}" = 1 ]; then
    as="none"
elif [ "$(id -u)" = 0 ]; then
    as=""
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    as="sudo"
else
    as="none"
fi
if [ "$as" = none ]; then
    echo "sysdeps: missing system packages:$missing" >&2
    echo "sysdeps: install them as root (sudo apt-get install$missing), then run make again" >&2
    exit 1
fi
echo "installing system packages:$missing"
$as apt-get update -qq && DEBIAN_FRONTEND=noninteractive $as apt-get install -y -qq $missing >/dev/null
status=$?
if [ $status -ne 0 ]; then
    echo "sysdeps: apt-get could not install:$missing (exit $status)" >&2
    exit 1
fi
