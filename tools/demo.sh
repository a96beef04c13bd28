#!/usr/bin/env bash
# The main job: packages the FMU and runs the embedded default case (forward flight at
# mu ~ 0.3 over a few revolutions) through it with fmpy. Writes out/default_case.csv and
# out/default_case.png.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-venv.sh
fmu=$(cargo run --release -q -p fmu-pack)
.venv/bin/python tools/run_default_case.py --fmu "$fmu" --out out "$@"
