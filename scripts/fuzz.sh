#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan) into build-fuzz and runs each
# on its seed corpus: `scripts/fuzz.sh SECONDS` runs each that long (CI: 30), `scripts/fuzz.sh
# --runs N` that many inputs (docs/reliability.md: 1,000,000); target names after that (config,
# scene, checkpoint, frames) run only those. New inputs go to
# build-fuzz/corpus-work/, so the committed corpus stays as it is; a finding (crash, sanitizer
# report, an exception that is not hernav::Error, an input slower than 10 s) leaves its input in
# build-fuzz/findings/<target>/ and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(config scene checkpoint frames)
if [ "${1:-}" = "--runs" ]; then
  limit=(-runs="${2:?--runs needs a count}"); shift 2
else
  limit=(-max_total_time="${1:-30}"); shift $(( $# > 0 ))
fi
if [ $# -gt 0 ]; then
  for t in "$@"; do
    [[ " ${targets[*]} " == *" $t "* ]] || { echo "fuzz.sh: no target '$t' (config, scene, checkpoint, frames)" >&2; exit 2; }
  done
  targets=("$@")
fi
# libFuzzer's runtime is in libclang-rt-14-dev, which clang only recommends.
scripts/install-deps.sh clang libclang-rt-14-dev libomp-dev
cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DHERNAV_FUZZ=ON -DHERNAV_TESTS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
for t in "${targets[@]}"; do
  work=build-fuzz/corpus-work/$t findings=build-fuzz/findings/$t log=build-fuzz/fuzz_$t.log
  mkdir -p "$work" "$findings"
  if build-fuzz/tests/fuzz/fuzz_"$t" "$work" tests/fuzz/corpus/"$t" "${limit[@]}" -timeout=10 \
       -artifact_prefix="$findings/" -print_final_stats=1 > "$log" 2>&1; then
    echo "fuzz: $t: $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') inputs," \
         "$(grep -E '^stat::peak_rss_mb' "$log" | awk '{print $2}') MB peak, no finding"
  else
    echo "fuzz: $t: FINDING (input in $findings/, log $log):"
    grep -m 20 -E "ERROR|SUMMARY|fuzz:|Test unit written" "$log" || true
    failed=1
  fi
done
exit $failed
