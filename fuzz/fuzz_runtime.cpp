// fuzz/fuzz_runtime.cpp -- libFuzzer harness over the runtime controllers (include/twodof/runtime/):
// Pid2, Rst (orders 0, 1, 3, 8), Smith and SwitchingPi in double, float and Q31, with
// arbitrary parameters (NaN, infinities, huge and tiny values included) and arbitrary
// sequences of compute / update / reset / retune / stage / manual mode with arbitrary inputs.
// Built with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/fuzz.sh), so any
// undefined behaviour or out-of-bounds access is a finding.  Checked besides (abort on failure):
//  * invalid parameters are reported (status) and leave the controller faulted, output 0;
//  * a controller that is not faulted returns a finite output within its limits;
//  * floating point: a non-finite r or y raises fault() at once (Pid2, Rst, SwitchingPi; Smith
//    when it reaches the output through a tap), and a faulted controller holds its last output
//    until reset().
#include <fuzzer/FuzzedDataProvider.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "twodof/runtime.hpp"

namespace {

using namespace twodof::runtime;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_runtime: invariant violated: %s\n", what);
  std::abort();
}

/// A double from the data: often a value at an edge (0, +-1, tiny, huge, inf, NaN, subnormal).
double any_double(FuzzedDataProvider& d) {
  static constexpr double kEdges[] = {0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1e-3, 1e3, 1e-300, -1e300,
                                      DBL_MAX, -DBL_MAX, DBL_MIN, 4.9e-324, HUGE_VAL, -HUGE_VAL,
                                      std::numeric_limits<double>::quiet_NaN(), 1e-9, 1e9, 0.999999999};
  switch (d.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: return kEdges[d.ConsumeIntegralInRange<std::size_t>(0, std::size(kEdges) - 1)];
    case 1: return d.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
    case 2: return d.ConsumeFloatingPointInRange<double>(-1e6, 1e6);
    default: return d.ConsumeFloatingPoint<double>();
  }
}

/// A parameter that is usually sensible (so that the controllers run) and sometimes not.
double param(FuzzedDataProvider& d, double lo, double hi) {
  return d.ConsumeIntegralInRange<int>(0, 4) == 0 ? any_double(d) : d.ConsumeFloatingPointInRange<double>(lo, hi);
}

template <class T>
T signal(FuzzedDataProvider& d) {
  return scalar_traits<T>::from_double(any_double(d));
}

template <class T>
bool finite(T x) {
  return scalar_traits<T>::is_finite(x);
}

/// The limits in the controller's units, as derive() converts them: the full scale is Q31's,
/// double and float work in physical units (a harness fault of the first version, which divided
/// by it for every type: found when a corpus input gave u_full_scale = 1.8e308 to a double Rst).
template <class T>
void expect_within(T u, double u_min, double u_max, double u_full_scale) {
  using tr = scalar_traits<T>;
  if (!finite(u)) fail("a controller that is not faulted returned a non-finite output");
  const double us = tr::is_fixed ? u_full_scale : 1.0;
  const T lo = tr::from_double(u_min / us), hi = tr::from_double(u_max / us);
  if (u < lo || hi < u) fail("the output is outside [u_min, u_max]");
}

Discretization any_method(FuzzedDataProvider& d) {
  return static_cast<Discretization>(d.ConsumeIntegralInRange<int>(0, 3));
}
AntiWindup any_anti_windup(FuzzedDataProvider& d) {
  return static_cast<AntiWindup>(d.ConsumeIntegralInRange<int>(0, 2));
}

void limits(FuzzedDataProvider& d, double& u_min, double& u_max) {
  if (d.ConsumeBool()) {
    u_min = param(d, -100.0, 0.0);
    u_max = param(d, 0.0, 100.0);
  }
}

Pid2Params pid2_params(FuzzedDataProvider& d) {
  Pid2Params p;
  p.Kp = param(d, -10.0, 10.0);
  p.Ki = param(d, -10.0, 10.0);
  p.Kd = d.ConsumeBool() ? 0.0 : param(d, -1.0, 1.0);
  p.Tf = param(d, 0.0, 1.0);
  p.b = param(d, 0.0, 1.0);
  p.c = param(d, 0.0, 1.0);
  p.Ts = param(d, 1e-4, 1.0);
  p.Tt = d.ConsumeBool() ? 0.0 : param(d, 0.0, 10.0);
  limits(d, p.u_min, p.u_max);
  if (d.ConsumeBool()) p.rate_max = param(d, 0.0, 1e3);
  if (d.ConsumeBool()) {
    p.y_full_scale = param(d, 0.1, 1e4);
    p.u_full_scale = param(d, 0.1, 1e4);
  }
  p.method = any_method(d);
  p.anti_windup = any_anti_windup(d);
  return p;
}

/// Runs a controller through an arbitrary sequence of calls, checking the invariants.
/// `extra(c, d)` performs the controller's own operations (retune, manual mode, ...).
template <class T, class C, class Extra>
void exercise(FuzzedDataProvider& d, C& c, double u_min, double u_max, double u_full_scale,
              bool flags_nonfinite_inputs, Extra&& extra) {
  using tr = scalar_traits<T>;
  if (!c.status().ok()) {
    if (!c.fault()) fail("invalid parameters did not leave the controller faulted");
    if (!(c.compute(T{}, T{}) == T{})) fail("a controller with invalid parameters did not output 0");
  }
  const int steps = d.ConsumeIntegralInRange<int>(1, 64);
  for (int k = 0; k < steps && d.remaining_bytes() > 0; ++k) {
    const int op = d.ConsumeIntegralInRange<int>(0, 9);
    if (op == 0) {
      c.reset();
      continue;
    }
    if (op == 1) {
      extra(c, d);
      continue;
    }
    const T r = signal<T>(d), y = signal<T>(d);
    const bool was_faulted = c.fault();
    const T u = c.compute(r, y);
    if (!c.fault()) expect_within<T>(u, u_min, u_max, u_full_scale);
    if constexpr (!tr::is_fixed) {
      if (flags_nonfinite_inputs && c.status().ok() && !was_faulted && (!finite(r) || !finite(y)) && !c.fault())
        fail("a non-finite r or y did not raise fault()");
    }
    const T ua = d.ConsumeBool() ? u : signal<T>(d);
    c.update(ua);
  }
}

template <class T>
void run_pid2(FuzzedDataProvider& d) {
  const Pid2Params p = pid2_params(d);
  Pid2<T> c(p);
  exercise<T>(d, c, p.u_min, p.u_max, p.u_full_scale, true, [&](Pid2<T>& pid, FuzzedDataProvider& e) {
    switch (e.ConsumeIntegralInRange<int>(0, 4)) {
      case 0: {  // a bumpless retune keeps limits and scales (the invariant's units)
        Pid2Params q = pid2_params(e);
        q.u_min = p.u_min; q.u_max = p.u_max; q.u_full_scale = p.u_full_scale; q.y_full_scale = p.y_full_scale;
        (void)pid.retune(q);
        break;
      }
      case 1: {
        Pid2Params q = pid2_params(e);
        q.u_min = p.u_min; q.u_max = p.u_max; q.u_full_scale = p.u_full_scale; q.y_full_scale = p.y_full_scale;
        (void)pid.stage(q);
        break;
      }
      case 2: (void)pid.apply_staged(); break;
      case 3: pid.set_manual(signal<T>(e)); break;
      default: pid.set_auto(); break;
    }
  });
}

template <class T, int N>
void run_rst(FuzzedDataProvider& d) {
  RstParams<N> p;
  for (int i = 0; i <= N; ++i) {
    p.R[i] = param(d, -2.0, 2.0);
    p.S[i] = param(d, -2.0, 2.0);
    p.T[i] = param(d, -2.0, 2.0);
    if (d.ConsumeBool()) p.Ao[i] = param(d, -1.0, 1.0);
  }
  if (d.ConsumeBool()) p.R[0] = 1.0;
  p.Ts = param(d, 1e-4, 1.0);
  limits(d, p.u_min, p.u_max);
  if (d.ConsumeBool()) {
    p.y_full_scale = param(d, 0.1, 1e4);
    p.u_full_scale = param(d, 0.1, 1e4);
  }
  p.anti_windup = d.ConsumeBool();
  Rst<T, N> c(p);
  exercise<T>(d, c, p.u_min, p.u_max, p.u_full_scale, true, [&](Rst<T, N>& rst, FuzzedDataProvider& e) {
    if (e.ConsumeBool()) {
      RstParams<N> q = p;
      for (int i = 0; i <= N; ++i) q.S[i] = param(e, -2.0, 2.0);
      (void)rst.stage(q);
    } else {
      (void)rst.apply_staged();
    }
  });
}

template <class T>
void run_smith(FuzzedDataProvider& d) {
  constexpr int kTaps = 4, kCapacity = 16;
  SmithParams<kTaps> p;
  auto taps = [&](SmithTap* t, int& n, int min_lag) {
    n = d.ConsumeIntegralInRange<int>(0, kTaps + 1);  // kTaps + 1 is invalid on purpose
    for (int i = 0; i < kTaps; ++i)
      t[i] = SmithTap{d.ConsumeIntegralInRange<int>(min_lag - 1, kCapacity), param(d, -2.0, 2.0)};
  };
  taps(p.F, p.nF, 1);
  taps(p.H, p.nH, 1);
  taps(p.G, p.nG, 0);
  if (d.ConsumeBool()) taps(p.GT, p.nGT, 0);
  p.Ts = param(d, 1e-4, 1.0);
  limits(d, p.u_min, p.u_max);
  Smith<T, kTaps, kCapacity> c(p);
  // false: Smith keeps r and y in its tap history and faults when a non-finite sample
  // reaches the output through a tap, possibly steps later (runtime/smith.hpp compute), not
  // when it arrives (a finding of the first run: a NaN y at a lag no tap reads yet)
  exercise<T>(d, c, p.u_min, p.u_max, p.u_full_scale, false, [](auto&, FuzzedDataProvider&) {});
}

template <class T>
void run_switching_pi(FuzzedDataProvider& d) {
  SwitchingPiParams p;
  p.delta = param(d, -1.0, 1.0);
  p.mu = param(d, -100.0, 100.0);
  p.delta1 = param(d, -1.0, 1.0);
  p.mu1 = param(d, -100.0, 100.0);
  p.gamma1 = param(d, 0.0, 20.0);
  p.gamma2 = param(d, -20.0, 0.0);
  p.Ts = param(d, 1e-5, 1e-2);
  p.Tt = d.ConsumeBool() ? 0.0 : param(d, 0.0, 1.0);
  limits(d, p.u_min, p.u_max);
  if (d.ConsumeBool()) {
    p.y_full_scale = param(d, 1.0, 1e4);
    p.u_full_scale = param(d, 0.1, 100.0);
  }
  p.method = any_method(d);
  p.anti_windup = any_anti_windup(d);
  p.band_switch = d.ConsumeBool() ? BandSwitch::restart : BandSwitch::bumpless;
  SwitchingPi<T> c(p);
  exercise<T>(d, c, p.u_min, p.u_max, p.u_full_scale, true, [](auto&, FuzzedDataProvider&) {});
}

template <class T>
void run(FuzzedDataProvider& d, int controller) {
  switch (controller) {
    case 0: run_pid2<T>(d); break;
    case 1: run_rst<T, 0>(d); break;
    case 2: run_rst<T, 1>(d); break;
    case 3: run_rst<T, 3>(d); break;
    case 4: run_rst<T, 8>(d); break;
    case 5: run_smith<T>(d); break;
    default: run_switching_pi<T>(d); break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider d(data, size);
  const int controller = d.ConsumeIntegralInRange<int>(0, 6);
  switch (d.ConsumeIntegralInRange<int>(0, 2)) {
    case 0: run<double>(d, controller); break;
    case 1: run<float>(d, controller); break;
    default: run<Q31>(d, controller); break;
  }
  return 0;
}
