// tests/target/target_main.cpp -- the firmware of the on-target check (issue 15 sec. 1), built
// with arm-none-eabi-g++ for a Cortex-M4F (float and Q31: TWODOF_TARGET_FLOAT) or a Cortex-M0
// (Q31 only) and run in QEMU with semihosting.  For every controller recorded on the host by
// record_vectors.cpp it replays the recorded inputs (r, y, u_applied) through
//   * the header-only runtime (include/twodof/runtime/, C++17, the same templates as the host),
//   * the generated C99 (<ctl>_<type>.c, compiled by arm-none-eabi-gcc -std=c99),
// and compares each output with the host's, as bits: float bit for bit, Q31 exactly.  It
// prints one line per controller and implementation and exits 0 only when nothing differs.
#include <cstdint>
#include <cstring>

#include "semihost.h"
#include "target_cases.hpp"
#include "vectors.hpp"

extern "C" {
#if TWODOF_TARGET_FLOAT
#include "pid2_f32.h"
#include "rst_f32.h"
#include "smith_f32.h"
#include "smith1_f32.h"
#include "swpi_f32.h"
#endif
#include "pid2_q31.h"
#include "rst_q31.h"
#include "smith_q31.h"
#include "smith1_q31.h"
#include "swpi_q31.h"
}

using namespace twodof::runtime;
using target_vectors::Sample;

namespace {

// ---- the two representations: float as IEEE bits, Q31 as its raw value ------------------
template <class T> struct Repr;
template <> struct Repr<float> {
  using c_type = float;
  static float value(std::uint32_t b) { float f; std::memcpy(&f, &b, 4); return f; }
  static std::uint32_t bits(float f) { std::uint32_t b; std::memcpy(&b, &f, 4); return b; }
  static float c_value(std::uint32_t b) { return value(b); }
  static std::uint32_t c_bits(float f) { return bits(f); }
};
template <> struct Repr<Q31> {
  using c_type = std::int32_t;
  static Q31 value(std::uint32_t b) { return Q31::from_raw(static_cast<std::int32_t>(b)); }
  static std::uint32_t bits(Q31 q) { return static_cast<std::uint32_t>(q.raw); }
  static std::int32_t c_value(std::uint32_t b) { return static_cast<std::int32_t>(b); }
  static std::uint32_t c_bits(std::int32_t q) { return static_cast<std::uint32_t>(q); }
};

// ---- output -------------------------------------------------------------------------------
void put(const char* s) { semihost_write0(s); }
void put_uint(unsigned long v) {
  char b[16];
  int i = 15;
  b[i] = '\0';
  do { b[--i] = static_cast<char>('0' + v % 10u); v /= 10u; } while (v != 0u && i > 0);
  put(b + i);
}
void put_hex(std::uint32_t v) {
  char b[11] = {'0', 'x'};
  for (int i = 0; i < 8; ++i) b[2 + i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 0xFu];
  b[10] = '\0';
  put(b);
}

struct Tally {
  int failures = 0;
  void report(const char* ctl, const char* type, const char* impl, int n, int differ, int first,
              std::uint32_t got, std::uint32_t want, bool fault) {
    put(ctl); put(&"     "[std::strlen(ctl) < 5 ? std::strlen(ctl) : 5]); put(" "); put(type); put(" "); put(impl); put(": "); put_uint(static_cast<unsigned long>(n));
    put(" samples, "); put_uint(static_cast<unsigned long>(differ)); put(" differ from the host");
    if (differ > 0) {
      put(" (first at sample "); put_uint(static_cast<unsigned long>(first)); put(": ");
      put_hex(got); put(" against "); put_hex(want); put(")");
    }
    if (fault) put(", FAULT raised");
    put("\n");
    if (differ > 0 || fault) ++failures;
  }
};

// One implementation on the recorded samples: step(sample) runs compute and update and returns
// the output's bits; fault() is read at the end.
template <std::size_t N, class Step, class Fault>
void replay(Tally& t, const char* ctl, const char* type, const char* impl, const Sample (&v)[N], Step step,
            Fault fault) {
  int differ = 0, first = -1;
  std::uint32_t got = 0, want = 0;
  for (std::size_t k = 0; k < N; ++k) {
    const std::uint32_t u = step(v[k]);
    if (u != v[k].u && differ++ == 0) { first = static_cast<int>(k); got = u; want = v[k].u; }
  }
  t.report(ctl, type, impl, static_cast<int>(N), differ, first, got, want, fault());
}

// The runtime controller C on the recorded samples.
template <class T, class Ctl, std::size_t N>
void replay_runtime(Tally& t, const char* ctl, const char* type, Ctl& C, const Sample (&v)[N]) {
  replay(t, ctl, type, "runtime    ", v, [&C](const Sample& s) {
    const T u = C.compute(Repr<T>::value(s.r), Repr<T>::value(s.y));
    C.update(Repr<T>::value(s.ua));
    return Repr<T>::bits(u);
  }, [&C] { return C.fault(); });
}

// The generated C (state S, functions init/compute/update/fault) on the recorded samples.
template <class T, class S, class CT, std::size_t N>
void replay_c(Tally& t, const char* ctl, const char* type, void (*init)(S*), CT (*compute)(S*, CT, CT),
              void (*update)(S*, CT), int (*fault)(const S*), const Sample (&v)[N]) {
  S s;
  init(&s);
  replay(t, ctl, type, "generated C", v, [&](const Sample& x) {
    const CT u = compute(&s, Repr<T>::c_value(x.r), Repr<T>::c_value(x.y));
    update(&s, Repr<T>::c_value(x.ua));
    return Repr<T>::c_bits(u);
  }, [&] { return fault(&s) != 0; });
}

template <class T> using RstN = Rst<T, target_cases::kRstOrder>;
template <class T> using SmithN = Smith<T, target_cases::kSmithTaps, target_cases::kSmithCapacity>;
template <class T> using Smith1N = Smith<T, target_cases::kSmithTaps, target_cases::kSmith1Capacity>;

// One controller in type T (C type TY): the runtime, then the generated C.
#define TWODOF_REPLAY_ONE(T, TY, CTL, CLASS, PARAMS)                                               \
  {                                                                                              \
    static CLASS<T> C(target_cases::PARAMS());                                                   \
    replay_runtime<T>(t, #CTL, #TY, C, target_vectors::CTL##_##TY);                              \
    replay_c<T>(t, #CTL, #TY, CTL##_##TY##_init, CTL##_##TY##_compute, CTL##_##TY##_update,      \
                CTL##_##TY##_fault, target_vectors::CTL##_##TY);                                 \
  }
#define TWODOF_REPLAY(T, TY)                                         \
  do {                                                               \
    TWODOF_REPLAY_ONE(T, TY, pid2, Pid2, pid2)                       \
    TWODOF_REPLAY_ONE(T, TY, rst, RstN, rst)                         \
    TWODOF_REPLAY_ONE(T, TY, swpi, SwitchingPi, switching_pi)        \
    TWODOF_REPLAY_ONE(T, TY, smith, SmithN, smith)                   \
    TWODOF_REPLAY_ONE(T, TY, smith1, Smith1N, smith1)                \
  } while (0)

}  // namespace

int main() {
  Tally t;
#if TWODOF_TARGET_FLOAT
  TWODOF_REPLAY(float, f32);
#endif
  TWODOF_REPLAY(Q31, q31);
  put(t.failures == 0 ? "target: PASS\n" : "target: FAIL\n");
  return t.failures == 0 ? 0 : 1;
}
