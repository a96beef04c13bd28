#!/usr/bin/env bash
# Creates .venv with the pinned Python packages of tests/requirements.txt (fmpy, ecospy, libcosimpy,
# numpy, matplotlib, pytest, dask/distributed..., and ziglang + cargo-zigbuild with which fmu-pack
# links the FMU binary against glibc 2.17) and the sweep package tools/rotor_sweep (editable).
# Idempotent: reinstalls only when the requirements or the package's pyproject.toml changed.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
stamp=.venv/.requirements.sha
want=$(cat tests/requirements.txt tools/rotor_sweep/pyproject.toml | sha256sum | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  .venv/bin/python -m pip install -q --disable-pip-version-check -r tests/requirements.txt
  # --no-deps: its dependencies are the pins above; --no-build-isolation: builds with the
  # venv's own setuptools (no download)
  .venv/bin/python -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation \
    -e tools/rotor_sweep
  echo "$want" > "$stamp"
fi
