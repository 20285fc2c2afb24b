#!/usr/bin/env bash
# Set up dragon_mj from a fresh clone: the system libraries that off-screen
# rendering needs (scripts/install-system-deps.sh), a virtual environment in
# .venv, and the package with its test extras installed into it (editable).
#
#   ./scripts/setup.sh            then   .venv/bin/python -m dragon_mj.run
#
# PYTHON picks the interpreter (default python3, 3.11 or newer).
set -euo pipefail
cd "$(dirname "$0")/.."

PYTHON="${PYTHON:-python3}"
"$PYTHON" -c 'import sys; sys.exit(sys.version_info < (3, 11))' || {
  echo "setup: dragon_mj needs Python 3.11 or newer ($PYTHON is $("$PYTHON" --version 2>&1))" >&2
  exit 1
}

bash scripts/install-system-deps.sh
[ -x .venv/bin/python ] || "$PYTHON" -m venv .venv
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet -e '.[test]'
echo "setup: ready; run .venv/bin/python -m dragon_mj.run"
