#!/bin/sh
# mypy over the two installed packages by their installed names (make typecheck).
# The application's folder is app/ but it installs as shading_lab, which mypy cannot map from
# an editable install, so build/typecheck/ holds one link for each package name.
set -eu
py=${1:-.venv/bin/python}
mkdir -p build/typecheck
ln -sfn ../../app build/typecheck/shading_lab
ln -sfn ../../meshio_course build/typecheck/meshio_course
MYPYPATH=build/typecheck exec "$py" -m mypy -p meshio_course -p shading_lab
