// tests/runtime/test_fuzz_findings.cpp -- regression tests for what fuzz/fuzz_runtime.cpp
// found (scripts/fuzz.sh; docs/architecture.md, "Sanitizers and fuzzing").
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <utility>

#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/switching_pi.hpp"

using namespace twodof::runtime;

// Found 2026-12-17: Pid2<float> without output limits, set_manual(-inf): compute() returned
// -inf with fault() false, so a non-finite command would reach the actuator.
TEST(RuntimeFuzzFindings, ANonFiniteManualOutputFaults) {
  for (const double bad : {-HUGE_VAL, HUGE_VAL, std::nan("")}) {
    Pid2Params p;
    p.Kp = 1.0, p.Ki = 0.5, p.Ts = 0.01;  // u_min, u_max unbounded (the defaults)
    Pid2<float> c(p);
    ASSERT_TRUE(c.status().ok());
    c.set_manual(static_cast<float>(bad));
    const float u = c.compute(0.0f, 0.0f);
    EXPECT_TRUE(c.fault()) << bad;
    EXPECT_TRUE(std::isfinite(u)) << bad;
    c.reset();  // a fault clears on reset(), as for a non-finite r or y
    c.set_manual(0.25f);
    EXPECT_FALSE(c.fault());
    EXPECT_FLOAT_EQ(c.compute(0.0f, 0.0f), 0.25f);
  }
}

// Found 2026-12-17: Pid2<float> with u_min = 2.9e306, u_max = 1.8e308 (finite in double, +inf
// in float) was accepted and returned +inf with fault() false.
TEST(RuntimeFuzzFindings, LimitsBeyondTheFloatRangeAreRefused) {
  Pid2Params p;
  p.Kp = 1.0, p.Ki = 0.5, p.Ts = 0.01;
  p.u_min = 2.9e306, p.u_max = 1.8e308;
  Pid2<float> c(p);
  EXPECT_FALSE(c.status().ok());
  EXPECT_TRUE(c.fault());
  EXPECT_EQ(c.compute(0.0f, 0.0f), 0.0f);
  Pid2<double> d(p);  // in range for double
  EXPECT_TRUE(d.status().ok());
  p.u_min = -1e39, p.u_max = HUGE_VAL;  // one finite limit beyond float
  EXPECT_FALSE(Pid2<float>(p).status().ok());
  p.u_min = -HUGE_VAL;  // unbounded stays allowed
  EXPECT_TRUE(Pid2<float>(p).status().ok());
}

// Found 2026-12-17 (the run after the delta-form RST landed): Rst<float, 0> with u_min =
// 1.79768e308 and u_max = 1.79769e308 (finite in double, both +inf in float) was accepted
// and returned +inf with fault() false -- the delta form's derive() had lost the test that the
// converted limits still leave a range, and Smith and SwitchingPi never had the test of
// Pid2's finding above.  Now one rule (runtime/fixed_point.hpp scalar_limits) serves all four.
template <class Params>
void expect_float_limits_refused(Params p, const char* controller) {
  using Limits = std::pair<double, double>;
  for (const auto& [lo, hi] : {Limits{1.7976802767590295e308, 1.7976931344437601e308},  // the finding
                               Limits{2.9e306, 1.7e308}, Limits{-1e39, HUGE_VAL}}) {
    p.u_min = lo, p.u_max = hi;
    if constexpr (std::is_same_v<Params, SwitchingPiParams>) {
      SwitchingPi<float> f(p);
      SwitchingPi<double> d(p);
      EXPECT_FALSE(f.status().ok()) << controller << " " << lo;
      EXPECT_TRUE(f.fault()) << controller;
      EXPECT_EQ(f.compute(10.0f, 0.0f), 0.0f) << controller;
      EXPECT_TRUE(d.status().ok()) << controller << " " << lo;
    } else if constexpr (std::is_same_v<Params, SmithParams<4>>) {
      Smith<float, 4, 16> f(p);
      Smith<double, 4, 16> d(p);
      EXPECT_FALSE(f.status().ok()) << controller << " " << lo;
      EXPECT_EQ(f.compute(10.0f, 0.0f), 0.0f) << controller;
      EXPECT_TRUE(d.status().ok()) << controller << " " << lo;
    } else {
      Rst<float, 0> f(p);
      Rst<double, 0> d(p);
      EXPECT_FALSE(f.status().ok()) << controller << " " << lo;
      EXPECT_TRUE(f.fault()) << controller;
      EXPECT_EQ(f.compute(10.0f, 0.0f), 0.0f) << controller;
      EXPECT_TRUE(d.status().ok()) << controller << " " << lo;
    }
  }
}

TEST(RuntimeFuzzFindings, LimitsThatRoundToOneValueAreRefusedByEveryController) {
  RstParams<0> rst;  // the finding: R = 1, S = T = 0, Ts = 0.349
  rst.R[0] = 1.0, rst.Ts = 0.34909463806152341;
  expect_float_limits_refused(rst, "Rst");
  rst.form = RstForm::delta;  // both realizations
  expect_float_limits_refused(rst, "Rst delta");
  SmithParams<4> smith;
  smith.G[0] = {0, 1.0}, smith.nG = 1, smith.Ts = 1.0;
  expect_float_limits_refused(smith, "Smith");
  SwitchingPiParams sw;
  sw.delta = 0.8, sw.mu = 20.0, sw.delta1 = 0.3, sw.mu1 = 5.0, sw.gamma1 = 10.0, sw.gamma2 = -10.0, sw.Ts = 1e-4;
  expect_float_limits_refused(sw, "SwitchingPi");
  // what stays allowed: unbounded, and limits inside float's range
  rst.u_min = -HUGE_VAL, rst.u_max = HUGE_VAL;
  EXPECT_TRUE((Rst<float, 0>(rst).status().ok()));
  rst.u_min = -3e38, rst.u_max = 3e38;
  EXPECT_TRUE((Rst<float, 0>(rst).status().ok()));
}
