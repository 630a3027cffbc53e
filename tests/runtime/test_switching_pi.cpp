// tests/runtime/test_switching_pi.cpp -- runtime::SwitchingPi
// (include/twodof/runtime/switching_pi.hpp): eq 13-14 of 004_e21bc31723e2cafe.txt and the
// two documented rules at band switches (BandSwitch::restart, BandSwitch::bumpless).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "common/speed_loop_sim.hpp"
#include "twodof/runtime/switching_pi.hpp"

using namespace twodof::runtime;

namespace {

SwitchingPiParams params() {
  SwitchingPiParams p;
  p.delta = 0.8; p.mu = 20.0; p.delta1 = 0.3; p.mu1 = 5.0;
  p.gamma1 = 10.0; p.gamma2 = -10.0;  // +-10 rpm (README digest of 004)
  p.Ts = 1e-4;
  p.anti_windup = AntiWindup::none;
  p.method = Discretization::forward;  // the integrals of eq 13 below by forward Euler
  return p;
}

}  // namespace

// eq 14: gamma = 1 if e > gamma1, 0 if gamma2 < e <= gamma1, -1 if e <= gamma2.
TEST(RuntimeSwitchingPi, BandsOfEquation14) {
  SwitchingPi<double> C(params());
  const double e[] = {10.5, 10.0, 0.0, -9.99, -10.0, -50.0};
  const int g[] = {1, 0, 0, 0, -1, -1};
  for (int i = 0; i < 6; ++i) {
    C.compute(1000.0 + e[i], 1000.0);
    EXPECT_EQ(C.gamma(), g[i]) << e[i];
  }
}

// Inside one band the law is eq 13 with that band's gamma: u = G1 e + gamma G2 y, the
// integrals by forward Euler (mu Ts sum e, mu1 Ts sum gamma y).
TEST(RuntimeSwitchingPi, InsideABandItIsEquation13) {
  const SwitchingPiParams p = params();
  SwitchingPi<double> C(p);
  double I1 = 0.0, I2 = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double y = 100.0 + 0.5 * k, r = 1000.0;  // e > gamma1 throughout: gamma = 1
    const double e = r - y;
    const double u = C.compute(r, y);
    ASSERT_EQ(C.gamma(), 1);
    ASSERT_NEAR(u, p.delta * e + I1 + p.delta1 * y + I2, 1e-9);
    C.update(u);
    I1 += p.mu * p.Ts * e;
    I2 += p.mu1 * p.Ts * y;
  }
}

// The rules at band switches: u is continuous under BandSwitch::bumpless, where eq 13 read
// literally (BandSwitch::restart) jumps by delta1 y.
TEST(RuntimeSwitchingPi, BandSwitchesAreBumpless) {
  double worst[2] = {0.0, 0.0}, smooth = 0.0;  // largest |du| at switches; elsewhere
  for (int b = 0; b < 2; ++b) {
    SwitchingPiParams p = params();
    p.band_switch = b == 1 ? BandSwitch::bumpless : BandSwitch::restart;
    SwitchingPi<double> C(p);
    double last = C.compute(1000.0, 900.0);
    C.update(last);
    int switches = 0, g = C.gamma();
    for (int k = 1; k < 4000; ++k) {  // y sweeps through the bands and back
      const double y = 1000.0 + 100.0 * std::sin(0.002 * k + 4.0);
      const double u = C.compute(1000.0, y);
      if (C.gamma() != g) { ++switches; worst[b] = std::fmax(worst[b], std::fabs(u - last)); }
      else smooth = std::fmax(smooth, std::fabs(u - last));
      g = C.gamma();
      C.update(u);
      last = u;
    }
    ASSERT_GE(switches, 4);
  }
  // literal eq 13: the jump is delta1 y ~ 0.3 x 1000; bumpless: one sample of motion only
  std::printf("largest |du|: at switches literal %.3g, bumpless %.3g; between switches %.3g\n",
              worst[0], worst[1], smooth);
  EXPECT_GT(worst[0], 100.0);
  EXPECT_LT(worst[1], 2.0 * smooth);
}

TEST(RuntimeSwitchingPi, BumplessG2IntegralHoldsInTheInnerBand) {
  SwitchingPiParams p = params();
  p.band_switch = BandSwitch::bumpless;
  p.delta = 0.0; p.mu = 0.0;  // G1 off: u is the G2 part alone
  SwitchingPi<double> C(p);
  for (int k = 0; k < 50; ++k) C.update(C.compute(1100.0, 1000.0));  // gamma = 1: integrates
  const double u0 = C.compute(1000.0, 1000.0);  // into the inner band
  C.update(u0);
  for (int k = 0; k < 1000; ++k) {
    const double u = C.compute(1000.0 + 5.0 * std::sin(0.01 * k), 1000.0);
    ASSERT_EQ(C.gamma(), 0);
    ASSERT_NEAR(u, u0, 1e-9);
    C.update(u);
  }
}

// BandSwitch::restart: G2's integral restarts at zero at every band change, so in the middle
// band u is exactly the PI G1 (nothing of G2 is left over), and on re-entering an outer band
// G2's term is delta1 gamma y + (a fresh integral).
TEST(RuntimeSwitchingPi, RestartLeavesThePiG1InTheMiddleBand) {
  const SwitchingPiParams p = params();
  SwitchingPi<double> C(p);
  double I1 = 0.0;
  auto step = [&](double r, double y) {
    const double u = C.compute(r, y);
    C.update(u);
    I1 += p.mu * p.Ts * (r - y);
    return u;
  };
  for (int k = 0; k < 50; ++k) step(1100.0, 1000.0);  // upper band: G2 integrates y
  ASSERT_EQ(C.gamma(), 1);
  for (int k = 0; k < 100; ++k) {  // middle band: exactly G1 (forward Euler)
    const double r = 1000.0, y = 1000.0 + 5.0 * std::sin(0.3 * k);
    const double I1_before = I1;
    const double u = step(r, y);
    ASSERT_EQ(C.gamma(), 0);
    ASSERT_NEAR(u, p.delta * (r - y) + I1_before, 1e-9);
  }
  const double I1_before = I1;
  const double u = step(1000.0, 1020.0);  // lower band: G2's integral starts at zero
  ASSERT_EQ(C.gamma(), -1);
  EXPECT_NEAR(u, p.delta * -20.0 + I1_before - p.delta1 * 1020.0, 1e-9);
}

// Both rules on the linear speed loop of 004 eq 8 (K2 = 1.0e4 rpm/(A s), T2 = 4e-4 s), with a
// current limit of 8 A: reference steps 0 -> 2000 -> 1000 rpm and a 3 A load step cross all
// bands.  Under the restart rule the outer bands are bang-bang at the limit and the middle band
// is the PI: after each event the error is back inside about one band width within 20 ms and
// then converges (G1's integral picks the load up at the band edge, measured 0.01 rpm at
// 0.4 s).  With back-calculation the kick would be cancelled by G1's integral, so G1 is clamped
// while a kick is on (see the header).  The bumpless loop keeps crossing the bands.
TEST(RuntimeSwitchingPi, RestartRuleOnTheSpeedLoop) {
  for (BandSwitch rule : {BandSwitch::restart, BandSwitch::bumpless}) {
    SwitchingPiParams p;
    p.delta = 0.0166; p.mu = 4.62; p.delta1 = 0.0081; p.mu1 = 2.82;  // pmsm-cascade's order
    p.gamma1 = 10.0; p.gamma2 = -10.0; p.Ts = 1e-4;
    p.u_min = -8.0; p.u_max = 8.0;
    p.band_switch = rule;
    SwitchingPi<double> C(p);
    int bands_seen = 0;
    const auto tr = twodof::testing::simulate_speed_loop(
        1.0e4, 4e-4, p.Ts, 4000, [](double t) { return t < 0.1 ? 2000.0 : 1000.0; },
        [](double t) { return t >= 0.2 ? 3.0 : 0.0; },
        [&](double r, double n) {
          const double u = C.compute(r, n);
          bands_seen |= 1 << (C.gamma() + 1);
          C.update(u);
          return u;
        });
    EXPECT_EQ(bands_seen, 7);  // all three bands
    double worst_tail = 0.0, final_error = 0.0;
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
      const double t = tr.t[k], e = std::fabs(tr.r[k] - tr.y[k]);
      if ((t > 0.03 && t < 0.1) || (t > 0.13 && t < 0.2) || t > 0.23) worst_tail = std::fmax(worst_tail, e);
      if (t > 0.39) final_error = std::fmax(final_error, e);
      ASSERT_LE(std::fabs(tr.u[k]), 8.0);
    }
    std::printf("%s: worst |e| from 30 ms after each event %.3g rpm, at 0.39-0.4 s %.3g rpm\n",
                rule == BandSwitch::restart ? "restart" : "bumpless", worst_tail, final_error);
    if (rule == BandSwitch::restart) {
      EXPECT_LT(worst_tail, p.gamma1 + 3.0);  // measured 12.1 rpm
      EXPECT_LT(final_error, 0.1);
    } else {
      EXPECT_GT(worst_tail, 50.0);  // the bumpless loop still crosses the bands
    }
  }
}

TEST(RuntimeSwitchingPi, ValidationLimitsAndGuards) {
  SwitchingPiParams p = params();
  p.gamma1 = 0.0;
  EXPECT_STREQ(SwitchingPi<double>(p).status().field, "gamma1");
  p = params(); p.gamma2 = 1.0;
  EXPECT_STREQ(SwitchingPi<double>(p).status().field, "gamma2");
  p = params(); p.Ts = 0.0;
  EXPECT_STREQ(SwitchingPi<double>(p).status().field, "Ts");
  p = params(); p.band_switch = static_cast<BandSwitch>(7);
  EXPECT_STREQ(SwitchingPi<double>(p).status().field, "band_switch");
  p = params(); p.u_min = -5.0; p.u_max = 5.0; p.anti_windup = AntiWindup::back_calculation;
  SwitchingPi<double> C(p);
  double u = 0.0;
  for (int k = 0; k < 1000; ++k) { u = C.compute(2000.0, 0.0); ASSERT_LE(std::fabs(u), 5.0); C.update(u); }
  EXPECT_EQ(C.compute(2000.0, std::numeric_limits<double>::infinity()), u);
  EXPECT_TRUE(C.fault());
  C.reset();
  EXPECT_FALSE(C.fault());
  // Q31 headroom rule (docs/runtime.md rule 4): G1's direct term delta e reaches 0.8 x 4000 A
  p.y_full_scale = 4000.0; p.u_full_scale = 4096.0;
  SwitchingPi<Q31> Q(p);
  ASSERT_TRUE(Q.status().ok()) << Q.status().field;
  const Q31 uq = Q.compute(Q31::from_double(0.5), Q31{});
  EXPECT_NEAR(uq.to_double(), 5.0 / 4096.0, 1e-9);  // saturated at u_max / u_full_scale
}

// Issue 14: limits at run time without a full parameter set.  Narrowed from +-5 to +-2 while
// the output sits at +5 (saturated towards 2000 rpm), the next output is at the new limit; a
// reversed pair is refused and changes nothing.
TEST(RuntimeSwitchingPi, SetLimitsAtRunTime) {
  SwitchingPiParams p = params();
  p.u_min = -5.0; p.u_max = 5.0; p.anti_windup = AntiWindup::back_calculation;
  SwitchingPi<double> C(p);
  double u = 0.0;
  for (int k = 0; k < 100; ++k) { u = C.compute(2000.0, 0.0); C.update(u); }
  ASSERT_EQ(u, 5.0);
  ASSERT_TRUE(C.set_limits(-2.0, 2.0).ok());
  EXPECT_STREQ(C.set_limits(1.0, 1.0).field, "u_max");
  for (int k = 0; k < 100; ++k) { u = C.compute(2000.0, 0.0); EXPECT_EQ(u, 2.0); C.update(u); }
  // towards rest the law takes over again within the new limits
  for (int k = 0; k < 100; ++k) { u = C.compute(0.0, 0.0); EXPECT_LE(std::fabs(u), 2.0); C.update(u); }
}

// Issue 14: retune and the shadow set are bumpless, as Pid2's.  After 300 samples at e = 3 rpm
// (the middle band, G1's integral grown) a retune to other gains gives, at the same inputs, the
// output the old law gives (a copy kept untuned) -- the new direct gains alone would jump it by
// (delta' - delta) e; an invalid set is refused and changes nothing.
TEST(RuntimeSwitchingPi, RetuneIsBumpless) {
  const SwitchingPiParams p = params();
  SwitchingPi<double> C(p);
  for (int k = 0; k < 300; ++k) C.update(C.compute(1003.0, 1000.0));
  SwitchingPi<double> old = C, D = C;
  SwitchingPiParams q = p;
  q.delta = 1.6; q.mu = 35.0; q.delta1 = 0.5; q.mu1 = 8.0;
  ASSERT_TRUE(C.retune(q).ok());
  ASSERT_TRUE(D.stage(q).ok());
  EXPECT_STREQ(D.stage(q).field, "stage");
  EXPECT_TRUE(D.apply_staged());
  const double jump = std::fabs((C.coeffs().k1 - old.coeffs().k1) * 3.0);
  const double u_old = old.compute(1003.0, 1000.0), u_new = C.compute(1003.0, 1000.0);
  std::printf("retune at e = 3: output %.6g -> %.6g (the new direct gain alone: a jump of %.3g)\n", u_old, u_new, jump);
  EXPECT_GT(jump, 1.0);
  EXPECT_NEAR(u_new, u_old, 1e-12 * std::fabs(u_old));
  EXPECT_EQ(D.compute(1003.0, 1000.0), u_new);
  SwitchingPiParams bad = q;
  bad.gamma1 = -1.0;
  EXPECT_STREQ(C.retune(bad).field, "gamma1");
  SwitchingPiCoeffs<double> kb = C.coeffs();
  kb.u_min = kb.u_max;
  EXPECT_STREQ(C.retune(kb).field, "u_max");
  EXPECT_EQ(C.compute(1003.0, 1000.0), D.compute(1003.0, 1000.0));
}

// Issue 14: the initialised reset.  reset(u0, r0, y0) makes compute(r0, y0) return u0, in the
// middle band and in both outer ones (where G2's term delta1 gamma y is some 300 A), for both
// band-switch rules, in double (and Q31 in the middle band); the first sample makes no band-switch shift.
TEST(RuntimeSwitchingPi, ResetToStartsAtRest) {
  for (BandSwitch b : {BandSwitch::restart, BandSwitch::bumpless}) {
    SwitchingPiParams p = params();
    p.band_switch = b;
    SwitchingPi<double> C(p);
    for (double e0 : {3.0, 50.0, -50.0}) {
      C.reset(0.7, 1000.0 + e0, 1000.0);
      EXPECT_EQ(C.last_output(), 0.7);
      EXPECT_NEAR(C.compute(1000.0 + e0, 1000.0), 0.7, 1e-12) << e0;
    }
    // Q31 headroom rule (docs/runtime.md rule 4): G1's direct term delta e reaches 0.8 x 4000 A
    p.u_min = -4.0; p.u_max = 4.0; p.y_full_scale = 4000.0; p.u_full_scale = 4096.0;
    SwitchingPi<Q31> Q(p);
    ASSERT_TRUE(Q.status().ok());
    for (double e0 : {3.0, -3.0}) {  // (an outer band's G2 term, 300 A, is beyond any Q31 full scale of u)
      Q.reset(Q31::from_double(0.7 / 4096.0), Q31::from_double((1000.0 + e0) / 4000.0), Q31::from_double(0.25));
      EXPECT_NEAR(Q.compute(Q31::from_double((1000.0 + e0) / 4000.0), Q31::from_double(0.25)).to_double() * 4096.0, 0.7,
                  1e-5) << e0;
    }
    C.reset(5.0, 1000.0, 1000.0);  // beyond no limit: u0 itself
    EXPECT_EQ(C.last_output(), 5.0);
  }
}
