#!/usr/bin/env bash
# Configures and builds twodof in ./build (Release, Ninja, two jobs).
#   scripts/build.sh          library, command line and tests
#   scripts/build.sh --bench  also the Google Benchmark programs in bench/
#   scripts/build.sh --sanitize  the second build of the tests, ./build-asan: clang with
#       AddressSanitizer and UndefinedBehaviorSanitizer (any report aborts the test), -O1 with
#       line tables (the test sources at -O0: they compile 2-5 times faster, and the code under
#       test keeps -O1), without the benchmarks and the Cortex-M images (the sanitizers do not
#       reach the cross-compiled code); run with ctest --test-dir build-asan
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  CC=${CC:-clang-14} CXX=${CXX:-clang++-14} cmake -S . -B build-asan -G Ninja \
    -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" \
    -DTWODOF_SANITIZE=address,undefined -DTWODOF_BUILD_BENCH=OFF -DTWODOF_BUILD_TARGET_TESTS=OFF \
    -DTWODOF_TEST_COMPILE_OPTIONS=-O0 \
    >/dev/null
  cmake --build build-asan -j2
  exit 0
fi
bench=OFF
[ "${1:-}" = "--bench" ] && bench=ON
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTWODOF_BUILD_BENCH=$bench >/dev/null
cmake --build build -j2
