#!/usr/bin/env bash
# Creates .venv with the pinned Python packages of tests/requirements.txt (fmpy, ecospy, libcosimpy,
# numpy, matplotlib, pytest, and ziglang + cargo-zigbuild with which fmu-pack links the FMU binary
# against glibc 2.17). Idempotent: reinstalls only when the requirements changed.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
stamp=.venv/.requirements.sha
want=$(sha256sum tests/requirements.txt | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  .venv/bin/python -m pip install -q --disable-pip-version-check -r tests/requirements.txt
  echo "$want" > "$stamp"
fi
