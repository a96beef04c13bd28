#!/usr/bin/env bash
# Runs the three AFL++ targets for a bounded time each (default 180 s), one after the other, or
# all at once with PARALLEL=1: fuzz/run.sh [SECONDS]
# Needs cargo-afl (`cargo install cargo-afl`, then `cargo afl config --build` once). Works from a
# clean clone and changes no tracked file: the build is --locked (Cargo.lock is current), the
# seeds of the current state format are generated into out/seeds, and findings go to
# out/<target>/default/crashes (out/ and the logs are ignored by git).
set -euo pipefail
cd "$(dirname "$0")"
secs=${1:-180}
cargo afl build --release --locked
rm -rf out/seeds
target/release/make_seeds out/seeds
mkdir -p out/seeds/table && cp in/table/* out/seeds/table/
# AFL_AUTORESUME: a second run continues from the earlier corpus in out/ instead of refusing;
# AFL_NO_AFFINITY: on a shared machine the fuzzers are not pinned to (and do not claim) cores.
export AFL_SKIP_CPUFREQ=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_NO_UI=1 AFL_AUTORESUME=1 AFL_NO_AFFINITY=1
mkdir -p out
run() {
  # -t: a case may take up to 5 s (a restore builds the model; a step is capped at 1e5
  # internal steps); a hang beyond is reported.
  cargo afl fuzz -i out/seeds/$1 -o out/$1 -V "$secs" -t 5000 target/release/fuzz_$1 > out_$1.log 2>&1 || true
  echo "fuzz_$1: $(grep -E 'execs_done|saved_crashes|saved_hangs|corpus_count|bitmap_cvg|edges_found' out/$1/default/fuzzer_stats | tr -s ' ' | tr '\n' ' ')"
}
if [ "${PARALLEL:-0}" = 1 ]; then
  for t in table state calls; do run $t & done
  wait
else
  for t in table state calls; do run $t; done
fi
