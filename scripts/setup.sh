#!/usr/bin/env bash
# Installs the Debian packages twodof needs to build, test and report; idempotent:
# apt-get runs only when a package is missing.  Usage: scripts/setup.sh [--bench]
#   --bench  also installs scipy and Octave's control package for bench/compare.sh
set -euo pipefail
pkgs=(g++ cmake ninja-build pkg-config make
      libeigen3-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libssl-dev
      googletest libgtest-dev libgmock-dev libbenchmark-dev libslicot-dev libcminpack-dev libnlopt-cxx-dev
      valgrind chromium libcpp-httplib-dev
      gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
      cppcheck python3)
# tests/codegen: the generated C compiled by clang too (cppcheck's MISRA addon needs python3);
# scripts/build.sh --sanitize and scripts/fuzz.sh: clang's sanitizer and libFuzzer runtimes
# (libclang-rt-14-dev is only a recommendation of clang-14, which --no-install-recommends skips)
pkgs+=(clang libclang-rt-14-dev)
if [ "${1:-}" = "--bench" ]; then pkgs+=(python3-scipy python3-numpy octave octave-control hyperfine); fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present" >&2
fi
