#!/usr/bin/env bash
# Runs every test: packages the FMU, then the Rust tests (unit, integration through the fmi
# importer), the pytest suite (fmpy, ecos, libcosim) and the API documentation with warnings as
# errors. Installs what it needs on a fresh machine.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/system-deps.sh
tools/setup-venv.sh
fmu=$(cargo run --release -q -p fmu-pack)
export ROTOR_AIRLOADS_FMU="$PWD/$(realpath --relative-to="$PWD" "$fmu")"
cargo test --workspace --release
.venv/bin/python -m pytest -q tests/python
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps
