#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in ./build-fuzz, and runs each for SECONDS (default 60):
#   scripts/fuzz.sh [seconds] [spec|runtime|both]
# fuzz_spec: SPEC text through design, analyze, simulate and codegen in memory; its seeds are
# examples/*.toml and fuzz/seeds/spec/ (the bad-input cases of the tests).  fuzz_runtime: the
# runtime controllers with arbitrary parameters and inputs.  What a run learns is kept in
# build-fuzz/corpus/<harness>/ for the next run; a finding (crash, sanitizer report, leak,
# timeout) stops the run with its input in build-fuzz/findings/ and exit status 1: reproduce it
# with build-fuzz/fuzz/fuzz_<harness> FILE, then make it a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-60}
which=${2:-both}
# Debug at -O1 with line tables: assertions on (Eigen's index checks are findings too), quick
# enough to compile with two sanitizers and to run
CC=${CC:-clang-14} CXX=${CXX:-clang++-14} cmake -S . -B build-fuzz -G Ninja \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" \
  -DTWODOF_BUILD_TESTS=OFF -DTWODOF_BUILD_BENCH=OFF \
  -DTWODOF_BUILD_FUZZ=ON -DTWODOF_SANITIZE=address,undefined >/dev/null
cmake --build build-fuzz -j2 --target fuzz_spec fuzz_runtime
mkdir -p build-fuzz/corpus/spec build-fuzz/corpus/runtime build-fuzz/findings build-fuzz/seeds/spec
cp examples/*.toml fuzz/seeds/spec/*.toml build-fuzz/seeds/spec/
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
run() {  # harness, extra flags, seed folders...
  local harness=$1 flags=$2
  shift 2
  echo "fuzz.sh: $harness for ${seconds} s"
  # from examples/, so that the example SPECs' relative data files ([plant] identify) are found;
  # -timeout=300: an example's whole pipeline (design, analyze twice with the gang-of-six peaks,
  # a 4000-sample simulation) takes up to 45 s CPU under the sanitizers and the coverage
  # instrumentation (002's type-2 plant: 0.3 s in the Release build), and 76 s wall on a loaded
  # 2-core machine: slow, not a hang
  (cd examples && "$root/build-fuzz/fuzz/fuzz_$harness" -max_total_time="$seconds" -timeout=300 \
     -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$root/build-fuzz/findings/$harness-" \
     $flags "$root/build-fuzz/corpus/$harness" "$@")
}
status=0
if [ "$which" = spec ] || [ "$which" = both ]; then
  run spec "-max_len=4096 -dict=$root/fuzz/spec.dict" "$root/build-fuzz/seeds/spec" || status=1
fi
if [ "$which" = runtime ] || [ "$which" = both ]; then
  run runtime "-max_len=2048" "$root/fuzz/seeds/runtime" || status=1
fi
exit $status
