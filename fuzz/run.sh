#!/usr/bin/env bash
# Runs the three AFL++ targets for a bounded time each (default 180 s): fuzz/run.sh [SECONDS]
# Needs cargo-afl (cargo install cargo-afl). Findings go to fuzz/out/<target>/default/crashes.
set -euo pipefail
cd "$(dirname "$0")"
secs=${1:-180}
cargo afl build --release
export AFL_SKIP_CPUFREQ=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_NO_UI=1
mkdir -p out
for t in table state calls; do
  cargo afl fuzz -i in/$t -o out/$t -V "$secs" target/release/fuzz_$t > out_$t.log 2>&1 || true
  echo "fuzz_$t: $(grep -E 'execs_done|saved_crashes|saved_hangs|corpus_count' out/$t/default/fuzzer_stats | tr -s ' ' | tr '\n' ' ')"
done
