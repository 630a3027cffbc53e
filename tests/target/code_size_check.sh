#!/bin/sh
# tests/target/code_size_check.sh -- what a sampling loop links of each generated controller on
# Cortex-M (ctest target_generated_code_size): the generated C compiled as the images are
# (-O2 -ffp-contract=off -ffunction-sections), linked with --gc-sections into a program that
# calls only NAME_init, NAME_compute and NAME_update.  Fails when
#   * any function outside the controller's own (NAME_*) is linked, other than the C library's
#     memcpy/memset (a struct copy) and libgcc's __aeabi_lmul = __muldi3 (the M0's 64-bit multiply): so no
#     __aeabi_d* / __aeabi_f* soft floating point, no division helper, no libm (fabs, isfinite),
#     no printf, no heap;
#   * the controller's own code (the sizes of its NAME_* functions and constants) exceeds the
#     bound of BOUNDS ("core controller type bytes" lines).
# The emitter rewrite of session 3 had moved every Q31 gain's shift to run time: the generated
# Q31 Pid2 went from 118 to 338 instructions per sample on the M4F and its code from 668 to
# 5304 B; the bounds keep that from coming back silently (docs/benchmarks.md).
# Usage: code_size_check.sh GEN_DIR BOUNDS     (prints a table; arm-none-eabi-gcc, newlib-nano)
set -eu
gen=$1
bounds=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
m4f="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
m0="-mcpu=cortex-m0 -mthumb -mfloat-abi=soft"
common="-O2 -ffp-contract=off -ffunction-sections -fdata-sections -std=c99"
status=0
checked=0
printf '%-5s %-6s %-4s %6s %6s  %s\n' core ctl type bytes bound "other functions linked"
while read -r core ctl ty bound; do
  case $core in ''|'#'*) continue ;; esac
  eval "arch=\$$core"
  C=float; [ "$ty" = q31 ] && C=int32_t
  n=${ctl}_$ty
  d=$tmp/$core-$n
  mkdir -p "$d"
  cat > "$d/loop.c" <<EOF
#include <stdint.h>
#include "$n.h"
volatile $C r_in, y_in, u_out;
static ${n}_state s;
void entry(void);
void entry(void) {
  ${n}_init(&s);
  for (;;) {
    const $C u = ${n}_compute(&s, r_in, y_in);
    u_out = u;
    ${n}_update(&s, u);
  }
}
EOF
  # shellcheck disable=SC2086  # flag lists
  arm-none-eabi-gcc $arch $common -I"$gen" -c "$gen/$n.c" -o "$d/c.o"
  # shellcheck disable=SC2086
  arm-none-eabi-gcc $arch $common -I"$gen" -c "$d/loop.c" -o "$d/loop.o"
  # shellcheck disable=SC2086
  arm-none-eabi-gcc $arch -nostartfiles --specs=nano.specs -Wl,--gc-sections -Wl,-e,entry \
    "$d/c.o" "$d/loop.o" -o "$d/loop.elf"
  # the controller's functions and constants (text and read-only data), and every other function
  bytes=$(arm-none-eabi-nm -S -t d "$d/loop.elf" |
    awk -v p="${n}_" '$3 ~ /^[tTrR]$/ && index($4, p) == 1 { s += $2 + 0 } END { print s + 0 }')
  others=$(arm-none-eabi-nm -S "$d/loop.elf" |
    awk -v p="${n}_" 'NF == 4 && $3 ~ /^[tTwW]$/ && index($4, p) != 1 && $4 != "entry" { print $4 }' |
    grep -v -E '^(memcpy|memset|__aeabi_lmul|__muldi3|__aeabi_mem(cpy|set|move)[0-9]*|__aeabi_memclr[0-9]*)$' |
    tr '\n' ' ' || true)
  printf '%-5s %-6s %-4s %6d %6d  %s\n' "$core" "$ctl" "$ty" "$bytes" "$bound" "${others:-none}"
  checked=$((checked + 1))
  if [ "$bytes" -gt "$bound" ]; then
    echo "code_size_check: $n on $core: $bytes bytes exceed the bound $bound" >&2
    status=1
  fi
  if [ -n "$others" ]; then
    echo "code_size_check: $n on $core links $others" >&2
    status=1
  fi
done < "$bounds"
[ "$checked" -gt 0 ] || { echo "code_size_check: no bounds in $bounds" >&2; exit 1; }
exit $status
