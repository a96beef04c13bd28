#!/usr/bin/env bash
# The main job: packages the FMU and runs the embedded default case (forward flight at
# mu ~ 0.3 over a few revolutions) through it with fmpy. Writes out/default_case.csv and
# out/default_case.png; then trims the example UH-60A-like blade file at mu 0.3
# (tools/data/uh60a_like_mu030.csv) and writes out/uh60a/results.csv and out/uh60a/disk_CL.png.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-venv.sh
fmu=$(cargo run --release -q -p fmu-pack)
.venv/bin/python tools/run_default_case.py --fmu "$fmu" --out out "$@"
.venv/bin/python -m rotor_sweep tools/data/uh60a_like_mu030.csv --out out/uh60a --plots --fmu "$fmu"
