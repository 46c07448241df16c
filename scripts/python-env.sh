#!/usr/bin/env bash
# Makes (or brings up to date) the virtual environment that builds and tests the Python package:
# scripts/python-env.sh DIR [REQUIREMENTS]. REQUIREMENTS defaults to python/requirements-test.txt.
# Does nothing when DIR was made from the same requirements file.
set -euo pipefail
dir=${1:?usage: scripts/python-env.sh DIR [REQUIREMENTS]}
requirements=${2:-"$(dirname "$0")/../python/requirements-test.txt"}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)  # absolute: pip runs from the requirements file's folder
stamp="$dir/.hernav-requirements"
if [ -f "$stamp" ] && cmp -s "$stamp" "$requirements"; then exit 0; fi
python=$(command -v python3 || true)
[ -n "$python" ] || { echo "python-env: python3 not found (install Python 3.9 or later)" >&2; exit 1; }
if [ ! -x "$dir/bin/python" ]; then
  echo "python-env: making $dir"
  "$python" -m venv "$dir" || { echo "python-env: could not make a virtual environment (Debian: apt-get install python3-venv)" >&2; exit 1; }
fi
echo "python-env: installing $(grep -c -v -E '^\s*(#|$)' "$requirements") requirements of $requirements into $dir"
(cd "$(dirname "$requirements")" && "$dir/bin/python" -m pip install -q -r "$(basename "$requirements")")
cp "$requirements" "$stamp"
