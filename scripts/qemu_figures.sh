#!/usr/bin/env bash
# scripts/qemu_figures.sh -- the Cortex-M figures of docs/benchmarks.md ("On Cortex-M"), from a
# build tree whose tests/target images are built (scripts/build.sh does it):
#   1. code and data per controller: arm-none-eabi-size of the generated C's object (coefficients
#      are `static const`, so .rodata counts in text), and for the runtime one translation unit
#      per controller holding only its compute() and update() (what a sampling interrupt links);
#      RAM: sizeof the runtime object / the generated state struct (read from a global array of
#      that size with nm -S).
#   2. stack: -fstack-usage of compute and update (the largest of the functions they run).
#   3. instructions per sample: bench_<core>.elf run in QEMU with -singlestep -d exec,nochain
#      (one trace line per executed instruction, named by its function): the instructions of
#      each compute() and update() call over the 1200 recorded samples, mean and maximum.
#      Debian's QEMU 7.2 has no TCG plugins (the insn plugin would count the same); -icount
#      with SysTick would give counts only in units of the 25 MHz tick (40 instructions).
# Usage: scripts/qemu_figures.sh [BUILD_DIR]     (prints Markdown tables)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tgt=$build/tests/target
gen=$tgt/gen
[ -f "$tgt/bench_m4f.elf" ] && [ -f "$tgt/bench_m0.elf" ] || { echo "qemu_figures: build $tgt first" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
m4f="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
m0="-mcpu=cortex-m0 -mthumb -mfloat-abi=soft"
common="-O2 -ffp-contract=off -ffunction-sections -fdata-sections -fstack-usage"

# sizes: text data, and the largest stack frame of the compute/update functions of an object
text_data() { arm-none-eabi-size "$1" | awk 'NR == 2 { print $1, $2 }'; }
stack_of() { awk -F'\t' '$1 ~ /(compute|update|advance|general|step_)/ { if ($2 + 0 > m) m = $2 + 0 } END { print m + 0 }' "$1"; }
array_size() { printf '%d' "0x$(arm-none-eabi-nm -S "$1" | awk -v s="$2" '$4 == s { print $2 }')"; }

declare -A klass=([pid2]="Pid2<T>" [rst]="Rst<T, target_cases::kRstOrder>" [swpi]="SwitchingPi<T>"
                  [smith]="Smith<T, target_cases::kSmithTaps, target_cases::kSmithCapacity>"
                  [smith1]="Smith<T, target_cases::kSmithTaps, target_cases::kSmith1Capacity>")
echo "| controller | type, core | generated C: text / data / RAM (bytes) | stack (bytes) | runtime: text / data / RAM (bytes) | stack (bytes) |"
echo "|---|---|---|---|---|---|"
for core in m4f m0; do
  flags=${!core}
  types="q31"; [ "$core" = m4f ] && types="f32 q31"
  for ty in $types; do
    T=float; CT=float; [ "$ty" = q31 ] && { T=twodof::runtime::Q31; CT=int32_t; }
    for ctl in pid2 rst swpi smith smith1; do
      d=$work/$core-$ctl-$ty; mkdir -p "$d"
      # generated C: the object as built, plus the state's size
      printf '#include <stdint.h>\n#include "%s_%s.h"\nchar c_state_bytes[sizeof(%s_%s_state)];\n' "$ctl" "$ty" "$ctl" "$ty" > "$d/cs.c"
      arm-none-eabi-gcc $flags -std=c99 -I"$gen" -c "$d/cs.c" -o "$d/cs.o"
      (cd "$d" && arm-none-eabi-gcc $flags $common -std=c99 -c "$OLDPWD/$gen/${ctl}_$ty.c" -o c.o)
      read -r ct cd < <(text_data "$d/c.o")
      cram=$(array_size "$d/cs.o" c_state_bytes)
      cstack=$(stack_of "$d/c.su")
      # runtime: compute and update only
      cat > "$d/rt.cpp" <<EOF
#include "target_cases.hpp"
using T = $T;
using C = twodof::runtime::${klass[$ctl]};
extern "C" T step_compute(C& c, T r, T y) { return c.compute(r, y); }
extern "C" void step_update(C& c, T u) { c.update(u); }
char rt_state_bytes[sizeof(C)];
EOF
      (cd "$d" && arm-none-eabi-g++ $flags $common -std=c++17 -fno-exceptions -fno-rtti \
         -I"$OLDPWD/include" -I"$OLDPWD/$gen" -c rt.cpp -o rt.o)
      read -r rt rd < <(text_data "$d/rt.o")
      rram=$(array_size "$d/rt.o" rt_state_bytes)
      rstack=$(stack_of "$d/rt.su")
      echo "| $ctl | $ty, $core | $ct / $cd / $cram | $cstack | $((rt)) / $rd / $rram | $rstack |"
    done
  done
done

# The counting checked against the disassembly: bench_cmsis_pid_f32 is straight-line code, so
# every call executes each of its instructions once (objdump's count, literal pools aside).
static_count=$(arm-none-eabi-objdump -d --no-show-raw-insn "$tgt/bench_m4f.elf" |
  awk '/<bench_cmsis_pid_f32>:/ { f = 1; next } f && /^$/ { f = 0 } f && $2 !~ /^\.word/ { n++ } END { print n }')

echo
echo "| function | core | instructions per call: mean | max | calls |"
echo "|---|---|---|---|---|"
for core in m4f m0; do
  machine=mps2-an386; [ "$core" = m0 ] && machine=microbit
  timeout 600 qemu-system-arm -machine $machine -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel "$tgt/bench_$core.elf" \
    -singlestep -d exec,nochain -D /dev/stdout 2>/dev/null |
  awk -v core=$core '
    /^Trace/ {
      sym = $NF
      if (sym == "bench_run") { if (cur != "") { n[cur]++; s[cur] += len; if (len > mx[cur]) mx[cur] = len }
                                cur = ""; driver = 1; next }
      if (!driver) next
      if (cur == "") { cur = sym; len = 0 }
      len++
    }
    END { for (f in n) if (f ~ /^bench_/) printf "| %s | %s | %.1f | %d | %d |\n", substr(f, 7), core, s[f] / n[f], mx[f], n[f] }' |
  sort | tee -a "$work/counts"
done
traced=$(awk '$2 == "cmsis_pid_f32" { print $8 }' "$work/counts")
echo
if [ "$traced" = "$static_count" ]; then
  echo "Counting checked: bench_cmsis_pid_f32 has $static_count instructions in its disassembly and $traced were counted per call."
else
  echo "qemu_figures: the trace counts $traced instructions per call of bench_cmsis_pid_f32, its disassembly has $static_count" >&2
  exit 1
fi
