#!/usr/bin/env bash
# Re-runs every stall-parameter identification of docs/model.md §4: the shipped NACA 0012 set
# (one set for the ten McAlister frames of data/mcalister-1982-frames/naca0012_frames.json)
# refitted with its leave-one-out cross-validation, the single-loop fits of every loop (the
# default single-loop fits from the shipped set, the whole-model fits, and the NACA 23012A pair
# regularised toward the shipped set), the prediction checks, the multi-loop fits and the loop
# figures (one per loop, model against measurement). Writes
# docs/fits/naca0012_stall_refit.json (compared with the shipped set, which it does not overwrite),
# docs/fits/naca0012_cross_validation_refit.md, docs/fits/*.json, docs/fits/predictions.txt,
# docs/figures/*.png. The ten-frame fit and its cross-validation take the most time (11 fits of
# ten loops; 3 cycles of 240 steps per evaluation, loops in parallel); the wall time and the
# machine's load of each fit are logged in docs/fits/fit_all.log. Usage: tools/fit_all.sh
# (from anywhere).
set -euo pipefail
cd "$(dirname "$0")/.."
D=data
cargo build --release --bin identify --bin section
ID="nice -n 19 target/release/identify"
LOG=docs/fits/fit_all.log
: > $LOG
fit() {
  echo "== $*" >> $LOG
  echo "load before: $(cat /proc/loadavg)" >> $LOG
  local t0=$SECONDS
  $ID "$@" 2>>$LOG | tee -a $LOG
  echo "wall $((SECONDS - t0)) s; load after: $(cat /proc/loadavg)" >> $LOG
}

# The shipped NACA 0012 set, refitted on the ten frames at once with leave-one-out
# cross-validation (every frame predicted by the set fitted on the other nine). Nine free
# constants (docs/model.md §4): the attached-flow filter rate and damping (r0, a0), the lift and
# moment forcing (e2, e_m2), the vortex strength, delay and centre-of-pressure travel and the
# two Mach hooks; the rest (r2, a2, lev_length, lev_omega, the pulse) keep the values of the
# start file (the earlier McAlister 10022 set), where ten loops at one amplitude cannot tell
# them from the fitted ones. The refit goes to docs/fits/naca0012_stall_refit.json (and its
# cross-validation table beside it), never over the shipped resources/naca0012_stall.json: the
# 100-iteration simplex ends at a point of a flat valley (cost 0.0962–0.0967) that depends on
# the last bits of the evaluation, so a refit after any change of the model's rounding lands
# elsewhere in the valley; the comparison below prints how far (per frame, both columns).
FRAMES=$D/mcalister-1982-frames/naca0012_frames.json
NAMES=r0,a0,e2,e_m2,lev_gain,lev_delay,lev_cp,k_mach_stall,k_mach_delay
fit --cases $FRAMES --start tools/data/start_naca0012_frames.json --fit $NAMES \
    --iters 100 --restarts 0 --tolerance 1e-5 --cycles 3 --steps-per-cycle 240 \
    --cross-validate --cv-out docs/fits/naca0012_cross_validation_refit.md --out docs/fits/naca0012_stall_refit.json
python3 - <<'PY' | tee -a $LOG
import json
a = json.load(open("resources/naca0012_stall.json"))
b = json.load(open("docs/fits/naca0012_stall_refit.json"))
print("shipped set against the refit: cost %.5f / %.5f" % (a["provenance"]["cost"], b["provenance"]["cost"]))
for ca, cb in zip(a["provenance"]["cases"], b["provenance"]["cases"]):
    e = lambda c: " ".join("%s %.4f" % (x["column"], x["combined"]) for x in c["errors"])
    print("  %-6s shipped %s | refit %s" % (ca["label"], e(ca), e(cb)))
bits = [k for k in a if k != "provenance" and a[k] != b.get(k)]
print("  constants that differ:", ", ".join(bits) or "none (bitwise)")
PY
# NACA 0012, McAlister frame 10022 alone (contract flags), for the predictions below.
MC="--airfoil resources/naca0012.csv --loop $D/mcalister-10022/frame10022_cl.csv --loop $D/mcalister-10022/frame10022_cm.csv --column CL --column CM --alpha-mean-deg 12 --alpha-amp-deg 9.9 --k 0.098 --mach 0.301"
# Glasgow 05014061 ('Unit NACA' symmetric section) with its static polar.
GL="--airfoil $D/glasgow-0501/static_polar.csv --loop $D/glasgow-0501/05014061_measured.csv --column CL --column CM --alpha-mean-deg 20.035 --alpha-amp-deg 9.665 --k 0.077 --mach 0.119"
fit $GL --whole-model --out docs/fits/glasgow_05014061.json
# OSU S809 C10l100AM20 and LS(1)-0417 C10m100AM14 (Re 1.0e6 polars).
S809="--airfoil $D/osu-s809/S809_AD15_static.csv --loop $D/osu-s809/C10l100AM20_s809_measured.csv --column CL --column CM --alpha-mean-deg 18.812 --alpha-amp-deg 10.686 --k 0.0254 --mach 0.101"
fit $S809 --whole-model --out docs/fits/osu_s809_C10l100AM20.json
LS="--airfoil $D/osu-ls417/L417_C100_AD15_static.csv --loop $D/osu-ls417/C10m100AM14_l417_measured.csv --column CL --column CM --alpha-mean-deg 14.1777 --alpha-amp-deg 10.8836 --k 0.0527 --mach 0.0958"
fit $LS --whole-model --out docs/fits/osu_ls417_C10m100AM14.json
# Glasgow NACA 23012A: fit CN and CM on 02010351 (deep stall, k 0.174), predict 02010151
# (light stall, k 0.125) and the other way round.
python3 tools/data/make_naca23012_table.py $D/glasgow-naca23012/02000101_cn.csv > tools/data/naca23012_glasgow_ramp.csv
T=tools/data/naca23012_glasgow_ramp.csv
G351="--airfoil $T --loop $D/glasgow-naca23012/02010351_cn.csv --loop $D/glasgow-naca23012/02010351_cm.csv --column CN --column CM --alpha-mean-deg 10.26 --alpha-amp-deg 10.17 --k 0.174 --mach 0.117"
G151="--airfoil $T --loop $D/glasgow-naca23012/02010151_cn.csv --loop $D/glasgow-naca23012/02010151_cm.csv --column CN --column CM --alpha-mean-deg 10.37 --alpha-amp-deg 5.96 --k 0.125 --mach 0.116"
# The NACA 23012A pair predicted crosswise (identify --evaluate-only) by the fits stored as
# docs/fits/glasgow_23012_<loop>$1.json; $2 names those fits in the headers.
predict_pair() {
  echo "## NACA 23012A 02010151 with the 02010351 $2"
  $ID $G151 --start docs/fits/glasgow_23012_02010351$1.json --evaluate-only
  echo "## NACA 23012A 02010351 with the 02010151 $2"
  $ID $G351 --start docs/fits/glasgow_23012_02010151$1.json --evaluate-only
}
fit $G351 --whole-model --out docs/fits/glasgow_23012_02010351.json
fit $G151 --whole-model --out docs/fits/glasgow_23012_02010151.json
{
  echo "# Predictions (identify --evaluate-only with parameters fitted on another loop); tools/fit_all.sh"
  predict_pair "" "fit"
  echo "## Glasgow 05014061 with the shipped NACA 0012 set (NACA 0012 constants on the Glasgow table)"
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
  predict_pair _primary_vortex "primary + vortex fit (no pulse)"
} >> docs/fits/predictions.txt
# Single-loop fits regularised toward the shipped NACA 0012 set (--prior, weight 0.1), and
# their predictions of the sibling loops (docs/model.md §4: on the NACA 23012A pair they predict
# worse than the unregularised fits, so the prior is not the default).
P0012="--prior resources/naca0012_stall.json"
fit $G351 $P0012 --out docs/fits/glasgow_23012_02010351_toward_default.json
fit $G151 $P0012 --out docs/fits/glasgow_23012_02010151_toward_default.json
{
  predict_pair _toward_default "fit toward the default set"
} >> docs/fits/predictions.txt
# The default single-loop fits (the contract command without --fit: r0, e2 and lev_gain fitted,
# a0 at the shipped set's damping ratio, every other constant from the shipped set carried to
# the loop's table, and at M <= 0.2 the stall onset k_mach_stall where it lowers the cost by
# 5 %; docs/model.md §4) on every single loop, and the NACA 23012A predictions.
fit $MC --out docs/fits/mcalister_10022_single_loop.json
fit $GL --out docs/fits/glasgow_05014061_single_loop.json
fit $S809 --out docs/fits/osu_s809_C10l100AM20_single_loop.json
fit $LS --out docs/fits/osu_ls417_C10m100AM14_single_loop.json
fit $G351 --out docs/fits/glasgow_23012_02010351_single_loop.json
fit $G151 --out docs/fits/glasgow_23012_02010151_single_loop.json
{
  predict_pair _single_loop "default single-loop fit"
  echo "## NACA 23012A 02010151 with the shipped set as it is (nothing fitted)"
  $ID $G151 --start resources/naca0012_stall.json --evaluate-only
  echo "## NACA 23012A 02010351 with the shipped set as it is (nothing fitted)"
  $ID $G351 --start resources/naca0012_stall.json --evaluate-only
} >> docs/fits/predictions.txt
# Figures (measured vs model, every loop).
tools/setup-venv.sh
.venv/bin/python tools/plot_loops.py
