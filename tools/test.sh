#!/usr/bin/env bash
# Runs every test: packages the FMUs (FMI 2.0 and FMI 3.0), then the Rust tests (unit, integration through the fmi
# importer) and the pytest suite (fmpy, ecos). Installs what it needs on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/system-deps.sh
tools/setup-venv.sh
fmu=$(cargo run --release -q -p fmu-pack)
export ROTOR_AIRLOADS_FMU="$PWD/$(realpath --relative-to="$PWD" "$fmu")"
fmu3=$(cargo run --release -q -p fmu-pack -- --fmi-version 3)
export ROTOR_AIRLOADS_FMU3="$PWD/$(realpath --relative-to="$PWD" "$fmu3")"
cargo test --workspace --release
.venv/bin/python -m pytest -q tests/python
