#!/bin/sh
# Make VENV a working virtual environment of PYTHON with the project installed (make venv).
#
#   tools/venv.sh VENV PYTHON [--no-install]
#
# A VENV that does not run, was made by another Python version, or has no pip is removed and
# made again.  When PYTHON cannot make one because ensurepip is missing (Debian's python3
# without python3-venv), the venv package is installed like the other system packages, or
# the script says which one to install.  Then `pip install -e '.[test]'` runs when the venv
# is new or pyproject.toml changed since the last install (--no-install skips it), and the
# project's modules are byte-compiled (what is stale), as pip does for an installed package: a
# checkout run with PYTHONDONTWRITEBYTECODE set would compile them all at every start.
set -u
venv=$1
py=$2
install=${3:-}
here=$(dirname "$0")

if ! command -v "$py" >/dev/null 2>&1; then
    echo "venv: $py not found: install Python 3.10 or newer (sudo apt-get install python3)" >&2
    exit 1
fi
want=$("$py" -c 'import sys; print("%d.%d" % sys.version_info[:2])')
reason=""
if [ -e "$venv" ] || [ -L "$venv/bin/python" ]; then
    if ! have=$("$venv/bin/python" -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null); then
        reason="its python does not run"
    elif [ "$have" != "$want" ]; then
        reason="it was made by Python $have, not $want"
    elif ! "$venv/bin/python" -m pip --version >/dev/null 2>&1; then
        reason="it has no pip"
    fi
    if [ -n "$reason" ]; then
        echo "venv: $venv is broken ($reason): making it again"
        rm -rf "$venv"
    fi
fi
if [ ! -x "$venv/bin/python" ]; then
    if ! "$py" -c 'import ensurepip' 2>/dev/null; then
        pkg="python$want-venv"
        echo "venv: $py has no ensurepip, which python -m venv needs (Debian package $pkg)"
        sh "$here/sysdeps.sh" "$pkg" || exit 1
    fi
    "$py" -m venv "$venv" || { echo "venv: $py -m venv $venv failed" >&2; exit 1; }
    rm -f "$venv/.installed"
fi
[ "$install" = "--no-install" ] && exit 0
if [ ! -f "$venv/.installed" ] || [ pyproject.toml -nt "$venv/.installed" ]; then
    "$venv/bin/python" -m pip install -q --upgrade pip &&
    "$venv/bin/python" -m pip install -q -e '.[test]' &&
    touch "$venv/.installed" || { echo "venv: installing the project into $venv failed" >&2; exit 1; }
fi
"$venv/bin/python" -m compileall -q app meshio_course resources >/dev/null ||
    echo "venv: byte-compiling the project failed: it still runs, compiling at every start" >&2
