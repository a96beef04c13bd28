#!/usr/bin/env bash
# Trimmed case sweeps through the FMU on Dask distributed (tools/rotor_sweep):
#   tools/sweep.sh CASES.csv --out DIR [--workers N] [--scheduler ADDRESS] [--revs N] [--fmu PATH] [--plots]
#   tools/sweep.sh --example DIR
# Sets up the venv, packages the default FMU when neither --fmu nor $ROTOR_AIRLOADS_FMU names one.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/tools/setup-venv.sh"
if [[ " $* " != *" --fmu "* && -z "${ROTOR_AIRLOADS_FMU:-}" ]]; then
  fmu=$(cd "$root" && cargo run --release -q -p fmu-pack)
  export ROTOR_AIRLOADS_FMU="$(realpath "$root/$(realpath --relative-to="$root" "$fmu")")"
fi
exec "$root/.venv/bin/python" -m rotor_sweep "$@"
