#!/usr/bin/env bash
# Fresh machine -> set up, build, run every test through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build -j2 --output-on-failure --timeout 600
# the same tests again under AddressSanitizer and UndefinedBehaviorSanitizer (a second build)
bash scripts/build.sh --sanitize
# LeakSanitizer needs to stop the process's threads at exit (ptrace), which some containers
# forbid: it is then switched off, and said so, rather than failing every test
if ! ./build-asan/test_lti --gtest_list_tests >/dev/null 2>build-asan/lsan-probe.log &&
   grep -q "LeakSanitizer has encountered a fatal error" build-asan/lsan-probe.log; then
  echo "test.sh: LeakSanitizer cannot run here; the sanitized tests run without leak detection" >&2
  export ASAN_OPTIONS=detect_leaks=0
fi
ctest --test-dir build-asan -j2 --output-on-failure --timeout 900
