// tests/target/bench_main.cpp -- the firmware that scripts/qemu_figures.sh counts instructions
// in (docs/benchmarks.md, "On Cortex-M"): every controller of tests/target, as the runtime and as
// the generated C, runs the recorded samples (vectors.hpp: the realistic paths, limits binding
// part of the time), each compute() and update() in a function of its own (noinline) called
// from bench_run().  QEMU's exec trace with -singlestep names the function of every executed
// instruction; the script counts the instructions between leaving bench_run() and coming back,
// one run per call (callees such as libgcc's __aeabi_lmul on the M0 included).
// Beside them, bench_cmsis_pid_f32 is the PID of CMSIS-DSP's arm_pid_f32 as its documentation
// states it (y[n] = y[n-1] + A0 x[n] + A1 x[n-1] + A2 x[n-2]; 3 products, 3 sums, no limits, no
// anti-windup), written here from that equation, as the baseline of the same compiler on the
// same core.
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

#define TWODOF_BENCH extern "C" __attribute__((noinline, used))

namespace {
[[maybe_unused]] float f(std::uint32_t b) { float x; std::memcpy(&x, &b, 4); return x; }
Q31 q(std::uint32_t b) { return Q31::from_raw(static_cast<std::int32_t>(b)); }
std::int32_t qc(std::uint32_t b) { return static_cast<std::int32_t>(b); }
[[maybe_unused]] float out(float x) { return x; }
std::int32_t out(Q31 x) { return x.raw; }
template <class T> using RstN = Rst<T, target_cases::kRstOrder>;
template <class T> using SmithN = Smith<T, target_cases::kSmithTaps, target_cases::kSmithCapacity>;
template <class T> using Smith1N = Smith<T, target_cases::kSmithTaps, target_cases::kSmith1Capacity>;
}  // namespace

// One controller: the runtime object, the generated C state, and four counted functions.
#define TWODOF_BENCH_CTL(CTL, TY, T, CLASS, PARAMS, VAL, CVAL, CT)                                   \
  namespace {                                                                                       \
  CLASS<T> rt_##CTL##_##TY(target_cases::PARAMS());                                                 \
  CTL##_##TY##_state c_##CTL##_##TY;                                                                \
  volatile CT sink_##CTL##_##TY;                                                                    \
  }                                                                                                 \
  TWODOF_BENCH void bench_##CTL##_##TY##_rt_compute(const Sample* s) {                              \
    sink_##CTL##_##TY = out(rt_##CTL##_##TY.compute(VAL(s->r), VAL(s->y)));                         \
  }                                                                                                 \
  TWODOF_BENCH void bench_##CTL##_##TY##_rt_update(const Sample* s) { rt_##CTL##_##TY.update(VAL(s->ua)); } \
  TWODOF_BENCH void bench_##CTL##_##TY##_c_compute(const Sample* s) {                               \
    sink_##CTL##_##TY = CTL##_##TY##_compute(&c_##CTL##_##TY, CVAL(s->r), CVAL(s->y));              \
  }                                                                                                 \
  TWODOF_BENCH void bench_##CTL##_##TY##_c_update(const Sample* s) {                                \
    CTL##_##TY##_update(&c_##CTL##_##TY, CVAL(s->ua));                                              \
  }

#define TWODOF_BENCH_TYPE(TY, T, VAL, CVAL, CT)                            \
  TWODOF_BENCH_CTL(pid2, TY, T, Pid2, pid2, VAL, CVAL, CT)                 \
  TWODOF_BENCH_CTL(rst, TY, T, RstN, rst, VAL, CVAL, CT)                   \
  TWODOF_BENCH_CTL(swpi, TY, T, SwitchingPi, switching_pi, VAL, CVAL, CT)  \
  TWODOF_BENCH_CTL(smith, TY, T, SmithN, smith, VAL, CVAL, CT)                   \
  TWODOF_BENCH_CTL(smith1, TY, T, Smith1N, smith1, VAL, CVAL, CT)

#if TWODOF_TARGET_FLOAT
TWODOF_BENCH_TYPE(f32, float, f, f, float)
#endif
TWODOF_BENCH_TYPE(q31, Q31, q, qc, std::int32_t)

#if TWODOF_TARGET_FLOAT
namespace {
// CMSIS-DSP's documented PID state: gains A0..A2, x[n-1], x[n-2], y[n-1]
struct CmsisPid { float A0, A1, A2, x1, x2, y1; };
CmsisPid cmsis{3.3f, -3.4f, 0.2f, 0.0f, 0.0f, 0.0f};
volatile float sink_cmsis;
}  // namespace
TWODOF_BENCH void bench_cmsis_pid_f32(const Sample* s) {
  const float x = f(s->r) - f(s->y);
  const float y = cmsis.y1 + cmsis.A0 * x + cmsis.A1 * cmsis.x1 + cmsis.A2 * cmsis.x2;
  cmsis.x2 = cmsis.x1;
  cmsis.x1 = x;
  cmsis.y1 = y;
  sink_cmsis = y;
}
#endif

namespace {
struct Bench {
  void (*fn[2])(const Sample*);
  const Sample* v;
  std::size_t n;
};
#define TWODOF_BENCH_ROW(CTL, TY, IMPL) \
  {{bench_##CTL##_##TY##_##IMPL##_compute, bench_##CTL##_##TY##_##IMPL##_update}, target_vectors::CTL##_##TY, 1200}
#define TWODOF_BENCH_ROWS(TY)                                                       \
  TWODOF_BENCH_ROW(pid2, TY, rt), TWODOF_BENCH_ROW(pid2, TY, c),                    \
  TWODOF_BENCH_ROW(rst, TY, rt), TWODOF_BENCH_ROW(rst, TY, c),                      \
  TWODOF_BENCH_ROW(swpi, TY, rt), TWODOF_BENCH_ROW(swpi, TY, c),                    \
  TWODOF_BENCH_ROW(smith, TY, rt), TWODOF_BENCH_ROW(smith, TY, c),                  \
  TWODOF_BENCH_ROW(smith1, TY, rt), TWODOF_BENCH_ROW(smith1, TY, c)
const Bench benches[] = {
#if TWODOF_TARGET_FLOAT
    TWODOF_BENCH_ROWS(f32),
    {{bench_cmsis_pid_f32, nullptr}, target_vectors::pid2_f32, 1200},
#endif
    TWODOF_BENCH_ROWS(q31),
};
}  // namespace

// The counted loop: every call leaves this function and comes back (the script's runs).
TWODOF_BENCH void bench_run() {
  for (const Bench& b : benches)
    for (std::size_t k = 0; k < b.n; ++k)
      for (auto* fn : b.fn)
        if (fn) fn(&b.v[k]);
}

int main() {
  pid2_q31_init(&c_pid2_q31); rst_q31_init(&c_rst_q31); swpi_q31_init(&c_swpi_q31); smith_q31_init(&c_smith_q31);
  smith1_q31_init(&c_smith1_q31);
#if TWODOF_TARGET_FLOAT
  pid2_f32_init(&c_pid2_f32); rst_f32_init(&c_rst_f32); swpi_f32_init(&c_swpi_f32); smith_f32_init(&c_smith_f32);
  smith1_f32_init(&c_smith1_f32);
#endif
  bench_run();
  semihost_write0("bench: done\n");
  return 0;
}
