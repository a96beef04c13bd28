#!/usr/bin/env bash
# Re-runs every stall-parameter identification of docs/model.md §4 and the prediction check.
# Writes resources/naca0012_stall.json (the shipped NACA 0012 defaults) and docs/fits/*.json.
set -euo pipefail
cd "$(dirname "$0")/.."
D=data
cargo build --release --bin identify
ID=target/release/identify
# NACA 0012, McAlister frame 10022 (CL and CM), the shipped table at M 0.301.
$ID --airfoil resources/naca0012.csv --loop $D/mcalister-10022/frame10022_cl.csv --loop $D/mcalister-10022/frame10022_cm.csv \
    --column CL --column CM --alpha-mean-deg 12 --alpha-amp-deg 9.9 --k 0.098 --mach 0.301 \
    --iters 600 --restarts 4 --cycles 5 --steps-per-cycle 720 --out resources/naca0012_stall.json
# Glasgow 05014061 with its static polar: primary constants first, then with the secondary pulse.
$ID --airfoil $D/glasgow-0501/static_polar.csv --loop $D/glasgow-0501/05014061_measured.csv --column CL --column CM \
    --alpha-mean-deg 20.035 --alpha-amp-deg 9.665 --k 0.077 --mach 0.119 --out docs/fits/glasgow_05014061_primary.json
python3 - <<'PY'
import json
d = json.load(open("docs/fits/glasgow_05014061_primary.json"))
d.pop("provenance")
d.update(pulse_height=-0.6, pulse_delay=4.0, pulse_length=6.0, pulse_omega=0.5, q_crit=0.004)
json.dump(d, open("target/glasgow_0501_start.json", "w"), indent=1)
PY
$ID --airfoil $D/glasgow-0501/static_polar.csv --loop $D/glasgow-0501/05014061_measured.csv --column CL --column CM \
    --alpha-mean-deg 20.035 --alpha-amp-deg 9.665 --k 0.077 --mach 0.119 --start target/glasgow_0501_start.json \
    --fit r0,r2,a0,a2,e2,e_m2,pulse_height,pulse_omega,pulse_length,pulse_delay,kappa_ms,q_crit --iters 800 --restarts 3 \
    --out docs/fits/glasgow_05014061.json
# Glasgow NACA 23012A: fit cn on 02010351 (deep stall), predict 02010151 (light stall).
python3 tools/data/make_naca23012_table.py $D/glasgow-naca23012/02000101_cn.csv > tools/data/naca23012_glasgow_ramp.csv
$ID --airfoil tools/data/naca23012_glasgow_ramp.csv --loop $D/glasgow-naca23012/02010351_cn.csv --column CN \
    --alpha-mean-deg 10.26 --alpha-amp-deg 10.17 --k 0.174 --mach 0.117 --iters 600 --restarts 3 --out docs/fits/glasgow_23012_02010351.json
$ID --airfoil tools/data/naca23012_glasgow_ramp.csv --loop $D/glasgow-naca23012/02010151_cn.csv --column CN \
    --alpha-mean-deg 10.37 --alpha-amp-deg 5.96 --k 0.125 --mach 0.116 --start docs/fits/glasgow_23012_02010351.json --evaluate-only

python3 tools/data/make_rotor_stall.py   # the FMU default: McAlister primary + Glasgow pulse
