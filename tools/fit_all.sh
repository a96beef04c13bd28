#!/usr/bin/env bash
# Re-runs every stall-parameter identification of docs/model.md §4 with the contract command
# (default fit: the whole model, staged inside the bounds, no start file), the prediction
# checks, the rotor candidate, and the loop figures. Writes resources/naca0012_stall.json (the
# shipped NACA 0012 defaults), docs/fits/*.json, docs/fits/predictions.txt, docs/figures/*.png.
# Also the multi-loop fits and the primary + vortex cross-predictions. About 6–10 minutes on 2 cores. Usage: tools/fit_all.sh (from anywhere).
set -euo pipefail
cd "$(dirname "$0")/.."
D=data
cargo build --release --bin identify --bin section
ID="nice -n 5 target/release/identify"
LOG=docs/fits/fit_all.log
: > $LOG
fit() { echo "== $*" >> $LOG; $ID "$@" 2>>$LOG | tee -a $LOG; }

# NACA 0012, McAlister frame 10022 (CL and CM), the shipped table at M 0.301.
MC="--airfoil resources/naca0012.csv --loop $D/mcalister-10022/frame10022_cl.csv --loop $D/mcalister-10022/frame10022_cm.csv --column CL --column CM --alpha-mean-deg 12 --alpha-amp-deg 9.9 --k 0.098 --mach 0.301"
fit $MC --out resources/naca0012_stall.json
# Glasgow 05014061 ('Unit NACA' symmetric section) with its static polar.
GL="--airfoil $D/glasgow-0501/static_polar.csv --loop $D/glasgow-0501/05014061_measured.csv --column CL --column CM --alpha-mean-deg 20.035 --alpha-amp-deg 9.665 --k 0.077 --mach 0.119"
fit $GL --out docs/fits/glasgow_05014061.json
# OSU S809 C10l100AM20 and LS(1)-0417 C10m100AM14 (Re 1.0e6 polars).
S809="--airfoil $D/osu-s809/S809_AD15_static.csv --loop $D/osu-s809/C10l100AM20_s809_measured.csv --column CL --column CM --alpha-mean-deg 18.812 --alpha-amp-deg 10.686 --k 0.0254 --mach 0.101"
fit $S809 --out docs/fits/osu_s809_C10l100AM20.json
LS="--airfoil $D/osu-ls417/L417_C100_AD15_static.csv --loop $D/osu-ls417/C10m100AM14_l417_measured.csv --column CL --column CM --alpha-mean-deg 14.1777 --alpha-amp-deg 10.8836 --k 0.0527 --mach 0.0958"
fit $LS --out docs/fits/osu_ls417_C10m100AM14.json
# Glasgow NACA 23012A: fit CN and CM on 02010351 (deep stall, k 0.174), predict 02010151
# (light stall, k 0.125) and the other way round.
python3 tools/data/make_naca23012_table.py $D/glasgow-naca23012/02000101_cn.csv > tools/data/naca23012_glasgow_ramp.csv
T=tools/data/naca23012_glasgow_ramp.csv
G351="--airfoil $T --loop $D/glasgow-naca23012/02010351_cn.csv --loop $D/glasgow-naca23012/02010351_cm.csv --column CN --column CM --alpha-mean-deg 10.26 --alpha-amp-deg 10.17 --k 0.174 --mach 0.117"
G151="--airfoil $T --loop $D/glasgow-naca23012/02010151_cn.csv --loop $D/glasgow-naca23012/02010151_cm.csv --column CN --column CM --alpha-mean-deg 10.37 --alpha-amp-deg 5.96 --k 0.125 --mach 0.116"
fit $G351 --out docs/fits/glasgow_23012_02010351.json
fit $G151 --out docs/fits/glasgow_23012_02010151.json
{
  echo "# Predictions (identify --evaluate-only with parameters fitted on another loop); tools/fit_all.sh"
  echo "## NACA 23012A 02010151 with the 02010351 fit"
  $ID $G151 --start docs/fits/glasgow_23012_02010351.json --evaluate-only
  echo "## NACA 23012A 02010351 with the 02010151 fit"
  $ID $G351 --start docs/fits/glasgow_23012_02010151.json --evaluate-only
  echo "## Glasgow 05014061 with the McAlister 10022 fit (NACA 0012 constants on the Glasgow table)"
  $ID $GL --start resources/naca0012_stall.json --evaluate-only
  echo "## McAlister 10022 with the Glasgow 05014061 fit (on the NACA 0012 table)"
  $ID $MC --start docs/fits/glasgow_05014061.json --evaluate-only
} > docs/fits/predictions.txt
cat docs/fits/predictions.txt
# Multi-loop fits (identify --cases: cost = mean of the per-loop costs, every loop's errors
# printed): both NACA 23012A loops at once, and McAlister 10022 + Glasgow 05014061 (two
# symmetric NACA sections, each on its own table).
fit $G351 --cases docs/fits/cases/naca23012_02010151.json --out docs/fits/multi_naca23012.json
fit $MC --cases docs/fits/cases/glasgow_05014061.json --out docs/fits/multi_mcalister_glasgow.json
# Fewer free parameters: primary + vortex only (11 constants, no secondary pulse), fitted on one
# 23012A loop, predicting the other.
PV="--start tools/data/start_primary_vortex.json --fit r0,r2,a0,a2,e2,e_m2,lev_gain,lev_delay,lev_length,lev_omega,lev_cp --iters 500 --restarts 1"
fit $G351 $PV --out docs/fits/glasgow_23012_02010351_primary_vortex.json
fit $G151 $PV --out docs/fits/glasgow_23012_02010151_primary_vortex.json
{
  echo "## NACA 23012A 02010151 with the 02010351 primary + vortex fit (no pulse)"
  $ID $G151 --start docs/fits/glasgow_23012_02010351_primary_vortex.json --evaluate-only
  echo "## NACA 23012A 02010351 with the 02010151 primary + vortex fit (no pulse)"
  $ID $G351 --start docs/fits/glasgow_23012_02010151_primary_vortex.json --evaluate-only
} >> docs/fits/predictions.txt
# Rotor candidate: the rotor's stall path drives the primary filters and the secondary pulse,
# not (yet) the leading-edge vortex, so its candidate is the McAlister fit without the vortex,
# started from the present rotor default. Not installed: see docs/model.md §4.
fit $MC --start resources/naca0012_rotor_stall.json \
    --fit r0,r2,a0,a2,e2,e_m2,pulse_height,pulse_delay,pulse_length,pulse_omega,kappa_ms,q_crit \
    --iters 400 --restarts 1 --out docs/fits/naca0012_rotor_stall_candidate.json
# Figures (measured vs model, every loop).
tools/setup-venv.sh
.venv/bin/python tools/plot_loops.py
