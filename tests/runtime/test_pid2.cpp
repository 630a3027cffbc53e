// tests/runtime/test_pid2.cpp -- runtime::Pid2 (include/twodof/runtime/pid2.hpp): the runtime
// contract of ARCHITECTURE.md ("Runtime contract") clause by clause, in double, float and Q31.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "runtime/plant.hpp"
#include "twodof/control/to_rst.hpp"
#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/rst.hpp"

using namespace twodof::runtime;
using twodof::runtime::test::TwoLags;
using twodof::runtime::test::overshoot_percent;

namespace {

// The test loop: 1/((s+1)(0.2 s+1)) (1/((5 s+1)(s+1)) for the windup test), a PID that
// saturates a +-1.5 actuator on reference steps (the steady state of a unit step needs u = 1).
Pid2Params loop_params() {
  Pid2Params p;
  p.Kp = 3.0; p.Ki = 1.0; p.Kd = 0.2; p.Tf = 0.02; p.b = 1.0; p.c = 0.0;
  p.Ts = 0.001; p.u_min = -1.5; p.u_max = 1.5;
  return p;
}

struct StepResult { double overshoot, saturated_time, final_error; };

// A reference step of amplitude A at t = 0; the plant input is the controller's output.
StepResult run_step(const Pid2Params& p, double A, double horizon) {
  Pid2<double> C(p);
  TwoLags G(1.0, 5.0, 1.0, p.Ts);
  const int n = static_cast<int>(horizon / p.Ts);
  std::vector<double> y(n);
  double sat = 0.0;
  for (int k = 0; k < n; ++k) {
    y[k] = G.y();
    const double u = C.compute(A, y[k]);
    if (std::fabs(u) >= p.u_max) sat += p.Ts;
    G.step(u);
    C.update(u);
  }
  return {overshoot_percent(y.data(), n, A), sat, std::fabs(y[n - 1] - A)};
}

// The coefficients of p in double (what a controller configured with p holds).
Pid2Coeffs<double> coeffs_of(const Pid2Params& p) {
  Pid2Coeffs<double> k;
  EXPECT_TRUE(derive<double>(p, k).ok());
  return k;
}

// Runs C in closed loop with the reference held at r for n samples; returns the last y given
// to compute() (the "last inputs" of the bumpless rules).
double run_closed_loop(Pid2<double>& C, TwoLags& G, double r, int n) {
  double y = 0.0;
  for (int k = 0; k < n; ++k) { y = G.y(); const double u = C.compute(r, y); G.step(u); C.update(u); }
  return y;
}

}  // namespace

TEST(RuntimePid2, ValidationNamesTheParameter) {
  Pid2Params p = loop_params();
  p.Ts = -1.0;
  Pid2<double> C(p);
  EXPECT_FALSE(C.status().ok());
  EXPECT_STREQ(C.status().field, "Ts");
  EXPECT_TRUE(C.fault());              // an invalid controller never runs
  EXPECT_EQ(C.compute(1.0, 0.0), 0.0);
  p = loop_params(); p.Tf = 0.0;      // tustin with Kd != 0 needs a filter
  EXPECT_STREQ(Pid2<double>(p).status().field, "Tf");
  p = loop_params(); p.method = Discretization::forward; p.Tf = 0.0004;  // Tf < Ts/2
  EXPECT_STREQ(Pid2<double>(p).status().field, "Tf");
  p = loop_params(); p.Tt = 0.0004;   // tracking faster than half a sample
  EXPECT_STREQ(Pid2<double>(p).status().field, "Tt");
  p = loop_params(); p.u_min = 2.0;
  EXPECT_STREQ(Pid2<double>(p).status().field, "u_max");
  p = loop_params(); p.rate_max = 0.0;
  EXPECT_STREQ(Pid2<double>(p).status().field, "rate_max");
  p = loop_params(); p.Kp = std::numeric_limits<double>::quiet_NaN();
  EXPECT_STREQ(Pid2<double>(p).status().field, "Kp");
  p = loop_params(); p.Kp = 1e12;     // Kp beyond Q31Gain's 2^30
  EXPECT_FALSE(Pid2<Q31>(p).status().ok());
  p = loop_params(); p.method = Discretization::backward; p.Tf = 0.0;  // ideal D is causal here
  EXPECT_TRUE(Pid2<double>(p).status().ok());
}

// Issue 3 item 7: a step that saturates the actuator for seconds recovers with
// back-calculation where the unprotected controller overshoots.  Measured, not an oracle.
TEST(RuntimePid2, BackCalculationPreventsWindupOvershoot) {
  Pid2Params p = loop_params();
  p.anti_windup = AntiWindup::none;
  const StepResult none = run_step(p, 1.0, 40.0);
  p.anti_windup = AntiWindup::back_calculation;
  const StepResult back = run_step(p, 1.0, 40.0);
  p.anti_windup = AntiWindup::clamping;
  const StepResult clamp = run_step(p, 1.0, 40.0);
  std::printf("saturated %.2f s; overshoot: none %.2f %%, back-calculation %.2f %%, clamping %.2f %%\n",
              none.saturated_time, none.overshoot, back.overshoot, clamp.overshoot);
  EXPECT_GT(back.saturated_time, 2.0);  // the actuator is saturated for seconds
  EXPECT_GT(none.overshoot, 20.0);
  EXPECT_LT(back.overshoot, 0.25 * none.overshoot);
  EXPECT_LT(clamp.overshoot, 0.25 * none.overshoot);
  EXPECT_LT(back.final_error, 1e-3);
  EXPECT_LT(clamp.final_error, 1e-3);
}

// The tracking input is the APPLIED value: an external limiter the controller does not know
// about (here +-1.2 after the controller's own +-1.5) is still handled.
TEST(RuntimePid2, TracksTheAppliedValueOfAnExternalLimiter) {
  Pid2Params p = loop_params();
  p.u_min = -10.0; p.u_max = 10.0;  // the controller's own limits never bind
  double os[2];
  for (int fed = 0; fed < 2; ++fed) {
    Pid2<double> C(p);
    TwoLags G(1.0, 5.0, 1.0, p.Ts);
    std::vector<double> y(40000);
    for (int k = 0; k < 40000; ++k) {
      y[k] = G.y();
      const double u = C.compute(1.0, y[k]);
      const double ua = std::fmin(1.5, std::fmax(-1.5, u));  // the drive's current limit
      G.step(ua);
      C.update(fed ? ua : u);
    }
    os[fed] = overshoot_percent(y.data(), 40000, 1.0);
  }
  EXPECT_GT(os[0], 20.0);
  EXPECT_LT(os[1], 0.25 * os[0]) << "fed u: " << os[0] << " %, fed u_applied: " << os[1] << " %";
}

TEST(RuntimePid2, OutputAndRateLimits) {
  Pid2Params p = loop_params();
  p.rate_max = 50.0;  // units/s: at most 0.05 per 1 ms sample
  Pid2<double> C(p);
  TwoLags G(1.0, 1.0, 0.2, p.Ts);
  double last = C.last_output();
  for (int k = 0; k < 3000; ++k) {
    const double r = (k / 500) % 2 ? -1.4 : 1.4;
    const double u = C.compute(r, G.y());
    ASSERT_LE(std::fabs(u - last), 0.05 + 1e-15);
    ASSERT_LE(std::fabs(u), 1.5);
    G.step(u);
    C.update(u);
    last = u;
  }
}

// Issue 3 item 7: manual-to-auto transfer and a gain change produce no output jump.
TEST(RuntimePid2, ManualToAutoIsBumpless) {
  Pid2Params p = loop_params();
  Pid2<double> C(p);
  TwoLags G(1.0, 1.0, 0.2, p.Ts);
  C.set_manual(0.6);
  for (int k = 0; k < 5000; ++k) {  // open loop at u = 0.6 while the operator holds it
    const double u = C.compute(1.0, G.y());
    ASSERT_EQ(u, 0.6);
    G.step(u);
    C.update(u);
  }
  C.set_auto();
  const double u_auto = C.compute(1.0, G.y());
  // one sample of plant motion is all that may change u: |du| << Kp |r - y| = 0.8
  EXPECT_NEAR(u_auto, 0.6, 1e-3);
  // and without manual tracking the jump would have been the full P + I mismatch
  Pid2<double> D(p);
  D.reset();
  EXPECT_GT(std::fabs(D.compute(1.0, G.y()) - 0.6), 0.1);
}

TEST(RuntimePid2, GainChangeIsBumpless) {
  Pid2Params p = loop_params();
  Pid2<double> C(p);
  TwoLags G(1.0, 1.0, 0.2, p.Ts);
  const double y = run_closed_loop(C, G, 1.0, 600);
  Pid2<double> ref = C;  // the old law, for the comparison
  Pid2Params q = p;
  q.Kp = 5.0; q.Ki = 1.0; q.b = 0.3; q.c = 1.0; q.Kd = 0.5;
  const Pid2Params q0 = q;
  ASSERT_TRUE(C.retune(q).ok());
  // at the last inputs the new law reproduces the old output exactly (up to rounding)
  EXPECT_NEAR(C.compute(1.0, y), ref.compute(1.0, y), 1e-12);
  // an invalid set is refused and changes nothing
  q.Ts = 0.0;
  EXPECT_STREQ(C.retune(q).field, "Ts");
  EXPECT_EQ(C.coeffs().c1, coeffs_of(q0).c1);
}

TEST(RuntimePid2, ShadowSetSwapsAtomicallyAndBumplessly) {
  Pid2Params p = loop_params();
  Pid2<double> C(p);
  TwoLags G(1.0, 1.0, 0.2, p.Ts);
  const double y = run_closed_loop(C, G, 0.5, 300);
  Pid2Params q = p;
  q.Kp = 4.0;
  ASSERT_TRUE(C.stage(q).ok());
  EXPECT_STREQ(C.stage(q).field, "stage");  // the first set is still pending
  EXPECT_EQ(C.coeffs().c1, coeffs_of(p).c1);  // nothing changes before the swap
  Pid2<double> ref = C;
  EXPECT_TRUE(C.apply_staged());
  EXPECT_FALSE(C.apply_staged());
  EXPECT_EQ(C.coeffs().c1, coeffs_of(q).c1);
  EXPECT_NEAR(C.compute(0.5, y), ref.compute(0.5, y), 1e-12);  // at the last inputs
  q.Tt = -1.0;
  EXPECT_STREQ(C.stage(q).field, "Tt");  // invalid sets are refused at staging
}

// Issue 3 item 7: a NaN measurement holds the output and raises the fault flag; reset recovers.
TEST(RuntimePid2, NanMeasurementHoldsOutputUntilReset) {
  Pid2<double> C(loop_params());
  TwoLags G(1.0, 1.0, 0.2, 0.001);
  double u = 0.0;
  for (int k = 0; k < 100; ++k) { u = C.compute(1.0, G.y()); G.step(u); C.update(u); }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(C.compute(1.0, nan), u);
  EXPECT_TRUE(C.fault());
  C.update(u);
  EXPECT_EQ(C.compute(1.0, 0.3), u);  // held until reset, even with good data
  EXPECT_TRUE(C.fault());
  C.reset();
  EXPECT_FALSE(C.fault());
  EXPECT_EQ(C.compute(0.0, 0.0), 0.0);  // fresh states: r = y = 0 gives u = 0
  C.update(0.0);
  C.update(std::numeric_limits<double>::infinity());  // a non-finite applied value too
  EXPECT_TRUE(C.fault());
  C.reset();
  EXPECT_EQ(C.compute(std::numeric_limits<double>::infinity(), 0.0), C.last_output());
  EXPECT_TRUE(C.fault());
}

// Issue 3 item 7: a million random finite inputs, extremes included, never give NaN/Inf or an
// output beyond the limits (on a fault the test resets, as a supervisor would).
TEST(RuntimePid2, MillionRandomInputsStayFiniteAndLimited) {
  Pid2Params p = loop_params();
  p.rate_max = 1e3;
  Pid2<double> C(p);
  std::mt19937_64 rng(7);
  const double extremes[] = {1e300, -1e300, 1e-300, 0.0, std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()};
  std::uniform_real_distribution<double> uni(-10.0, 10.0);
  int faults = 0;
  for (int k = 0; k < 1000000; ++k) {
    const auto pick = [&]() { return (rng() & 15) == 0 ? extremes[rng() % 7] : uni(rng); };
    const double r = pick(), y = pick();
    const double u = C.compute(r, y);
    ASSERT_TRUE(std::isfinite(u));
    ASSERT_GE(u, p.u_min);
    ASSERT_LE(u, p.u_max);
    C.update((rng() & 7) == 0 ? pick() : u);
    if (C.fault()) { ++faults; C.reset(); }
  }
  std::printf("faults (overflow to Inf detected and held): %d of 1e6\n", faults);
}

TEST(RuntimePid2, RandomInputsFloatAndQ31) {
  Pid2Params p = loop_params();
  // Q31: u_full_scale 32 >= the headroom rule's (Kp + Ki Ts/2 + bd) y_full_scale = 12.76 x 2
  // (docs/runtime.md, Q31 rule 4)
  p.y_full_scale = 2.0; p.u_full_scale = 32.0;
  Pid2<float> F(p);
  Pid2<Q31> Q(p);
  ASSERT_TRUE(Q.status().ok()) << Q.status().field;
  std::mt19937 rng(3);
  const Q31 qmin = Q31::from_double(p.u_min / p.u_full_scale), qmax = Q31::from_double(p.u_max / p.u_full_scale);
  for (int k = 0; k < 200000; ++k) {
    const float r = (rng() & 15) == 0 ? 1e38f : static_cast<float>(static_cast<int>(rng() % 2001) - 1000) / 100.0f;
    const float uf = F.compute(r, -r);
    ASSERT_TRUE(std::isfinite(uf));
    ASSERT_LE(std::fabs(uf), 1.5f);  // float works in physical units: the full scales are Q31's
    F.update(uf);
    if (F.fault()) F.reset();
    const Q31 uq = Q.compute(Q31::from_raw(static_cast<std::int32_t>(rng())), Q31::from_raw(static_cast<std::int32_t>(rng())));
    ASSERT_GE(uq, qmin);
    ASSERT_LE(uq, qmax);
    Q.update(uq);
    ASSERT_FALSE(Q.fault());  // saturating arithmetic cannot overflow
  }
}

// The runtime's linear law equals the control layer's to_rst() for the same method
// (include/twodof/control/to_rst.hpp): same controller, two realizations, 1e-12.
TEST(RuntimePid2, LinearLawEqualsToRstForEveryMethod) {
  const Discretization rm[] = {Discretization::forward, Discretization::backward,
                               Discretization::tustin, Discretization::zoh};
  const twodof::Method cm[] = {twodof::Method::forward, twodof::Method::backward,
                               twodof::Method::tustin, twodof::Method::zoh};
  for (int m = 0; m < 4; ++m) {
    Pid2Params p;
    p.Kp = 1.7; p.Ki = 3.1; p.Kd = 0.21; p.Tf = 0.05; p.b = 0.6; p.c = 0.3; p.Ts = 0.01;
    p.method = rm[m];
    p.anti_windup = AntiWindup::none;
    Pid2<double> C(p);
    ASSERT_TRUE(C.status().ok());
    C.reset(0.0, 0.0, 0.0);  // at rest at r = y = 0: the RST's zero history
    const twodof::Rst K = twodof::to_rst(twodof::pid2(p.Kp, p.Ki, p.Kd, p.Tf, p.b, p.c), p.Ts, cm[m]);
    RstParams<2> rp;
    rp.Ts = p.Ts;
    rp.anti_windup = false;
    const int nR = K.R.degree();
    ASSERT_LE(nR, 2);
    for (int i = 0; i <= 2; ++i) {  // descending powers, padded to degree 2
      rp.R[i] = K.R.coeff(2 - i);
      rp.S[i] = K.S.coeff(2 - i);
      rp.T[i] = K.T.coeff(2 - i);
    }
    if (nR < 2) {  // R of lower degree: multiply all by z^(2 - nR) (shift up)
      for (int i = 0; i <= 2; ++i) {
        const int j = i + (2 - nR);
        rp.R[i] = j <= 2 ? K.R.coeff(2 - j) : 0.0;
        rp.S[i] = j <= 2 ? K.S.coeff(2 - j) : 0.0;
        rp.T[i] = j <= 2 ? K.T.coeff(2 - j) : 0.0;
      }
    }
    Rst<double, 2> D(rp);
    ASSERT_TRUE(D.status().ok()) << D.status().field;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double r = uni(rng), y = uni(rng);
      const double u1 = C.compute(r, y), u2 = D.compute(r, y);
      worst = std::fmax(worst, std::fabs(u1 - u2));
      C.update(u1);
      D.update(u2);
    }
    EXPECT_LT(worst, 1e-12) << "method " << m;
  }
}

// Float and Q31 against double on a realistic loop (step, then a load step at t = 3 s), all
// three closed around their own copy of the plant.  The bounds are the measured deviations
// (printed) with a margin of about 3x: float ~ 24-bit mantissa, Q31 ~ 2^-31 full scale.
TEST(RuntimePid2, FloatAndQ31DeviationFromDouble) {
  Pid2Params p = loop_params();
  p.u_min = -3.0; p.u_max = 3.0;
  // Q31 scaling rule (docs/runtime.md): u_full_scale bounds every term of v, here the filter's
  // (Kp + bd) y ~ 13 y, so y_full_scale = 2 needs u_full_scale >= 26
  p.y_full_scale = 2.0; p.u_full_scale = 32.0;
  Pid2<double> Cd(p);
  Pid2<float> Cf(p);
  Pid2<Q31> Cq(p);
  TwoLags Gd(1.0, 1.0, 0.2, p.Ts), Gf = Gd, Gq = Gd;
  double dev_f = 0.0, dev_q = 0.0, dev_fy = 0.0, dev_qy = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const double r = 1.0, d = k >= 3000 ? -0.5 : 0.0;
    // double and float in physical units; Q31 in units of the full scales
    const double ud = Cd.compute(r, Gd.y());
    const double uf = static_cast<double>(Cf.compute(static_cast<float>(r), static_cast<float>(Gf.y())));
    const double uq = Cq.compute(Q31::from_double(r / 2.0), Q31::from_double(Gq.y() / 2.0)).to_double() * 32.0;
    dev_f = std::fmax(dev_f, std::fabs(uf - ud));
    dev_q = std::fmax(dev_q, std::fabs(uq - ud));
    dev_fy = std::fmax(dev_fy, std::fabs(Gf.y() - Gd.y()));
    dev_qy = std::fmax(dev_qy, std::fabs(Gq.y() - Gd.y()));
    Gd.step(ud + d); Gf.step(uf + d); Gq.step(uq + d);
    Cd.update(ud);
    Cf.update(static_cast<float>(uf));
    Cq.update(Q31::from_double(uq / 32.0));
  }
  std::printf("max |u - u_double|: float %.3g, Q31 %.3g; max |y - y_double|: float %.3g, Q31 %.3g\n",
              dev_f, dev_q, dev_fy, dev_qy);
  EXPECT_LT(dev_f, 2e-5);   // measured 6.8e-6
  EXPECT_LT(dev_q, 1e-6);   // measured 3.6e-7
  EXPECT_LT(dev_fy, 2e-6);  // measured 6.7e-7
  EXPECT_LT(dev_qy, 2e-7);  // measured 6.0e-8
}

// ---- issue 14: start-up, limits at run time, the mode, host coefficients, subnormals ------

// The start-up kick: with r = y = 50, c = 0, Kd = 0.05, Tf = 0.01, Ts = 1 ms and limits +-10
// the first output was -10 (the filter memory assumed a previous measurement of 0: a step of
// -50 through Kd/Tf), where the demand is 0.  reset() now takes the first y as the previous one.
TEST(RuntimePid2, FirstSampleAfterResetHasNoDerivativeKick) {
  Pid2Params p;
  p.Kp = 1.0; p.Ki = 1.0; p.Kd = 0.05; p.Tf = 0.01; p.b = 1.0; p.c = 0.0;
  p.Ts = 1e-3; p.u_min = -10.0; p.u_max = 10.0;
  Pid2<double> C(p);
  for (int k = 0; k < 50; ++k) {
    const double u = C.compute(50.0, 50.0);
    ASSERT_NEAR(u, 0.0, 1e-12) << "sample " << k;  // the demand at r = y is 0
    C.update(u);
  }
  Pid2<float> F(p);
  EXPECT_NEAR(F.compute(50.0f, 50.0f), 0.0f, 1e-4f);  // float rounding of the terms ~ 290 y
  // Q31: u_full_scale bounds every term, (Kp + bd) y ~ 5.8 x 100 (docs/runtime.md rule 4)
  p.y_full_scale = 100.0; p.u_full_scale = 1024.0;
  Pid2<Q31> Q(p);
  EXPECT_NEAR(Q.compute(Q31::from_double(0.5), Q31::from_double(0.5)).to_double(), 0.0, 1e-8);
  // the reference is still a step from rest: r = 1, y = 0 gives the full P kick Kp b r
  Pid2<double> D(p);
  EXPECT_NEAR(D.compute(1.0, 0.0), 1.0 + 0.5e-3, 1e-12);  // Kp b r + Ki Ts/2 r (tustin)
}

// reset(u0, r0, y0): the loop at rest at (r0, y0) with output u0 stays there, in every type.
TEST(RuntimePid2, InitialisedResetStartsAtRest) {
  Pid2Params p = loop_params();
  p.c = 0.5; p.b = 0.7; p.u_min = -5.0; p.u_max = 5.0;
  Pid2<double> C(p);
  C.reset(1.2, 3.0, 2.5);
  for (int k = 0; k < 100; ++k) {
    const double u = C.compute(3.0, 2.5);
    ASSERT_NEAR(u, 1.2 + k * p.Ki * p.Ts * 0.5, 1e-12) << k;  // only the integral moves (e = 0.5)
    C.update(u);
  }
  Pid2<double> D(p);
  D.reset(1.2, 2.5, 2.5);  // e = 0: nothing moves at all
  for (int k = 0; k < 100; ++k) { ASSERT_NEAR(D.compute(2.5, 2.5), 1.2, 1e-12); D.update(1.2); }
  Pid2<float> F(p);
  F.reset(1.2f, 2.5f, 2.5f);
  EXPECT_NEAR(F.compute(2.5f, 2.5f), 1.2f, 1e-5f);
  // u_full_scale 64 >= the headroom rule's (|wr| + |wy|) y_full_scale = 14.63 x 4 (bd (c r - y))
  p.y_full_scale = 4.0; p.u_full_scale = 64.0;
  Pid2<Q31> Q(p);
  ASSERT_TRUE(Q.status().ok()) << Q.status().field;
  Q.reset(Q31::from_double(1.2 / 64), Q31::from_double(2.5 / 4), Q31::from_double(2.5 / 4));
  EXPECT_NEAR(Q.compute(Q31::from_double(2.5 / 4), Q31::from_double(2.5 / 4)).to_double() * 64, 1.2, 1e-7);
}

// reset() used to leave manual mode silently; the mode is explicit and survives reset(),
// configure() and retune(); only set_auto() ends it.
TEST(RuntimePid2, ResetKeepsTheMode) {
  Pid2<double> C(loop_params());
  EXPECT_EQ(C.mode(), Mode::automatic);
  C.set_manual(0.6);
  C.reset();
  EXPECT_EQ(C.mode(), Mode::manual);
  EXPECT_EQ(C.compute(1.0, 0.0), 0.6);
  C.update(0.6);
  C.reset(0.0, 1.0, 0.0);
  EXPECT_EQ(C.compute(1.0, 0.0), 0.6);
  ASSERT_TRUE(C.configure(loop_params()).ok());
  EXPECT_EQ(C.mode(), Mode::manual);
  ASSERT_TRUE(C.retune(loop_params()).ok());
  EXPECT_EQ(C.compute(1.0, 0.0), 0.6);
  C.set_auto();
  EXPECT_EQ(C.mode(), Mode::automatic);
}

// set_limits(): the loop of the windup test saturated at +1.5 for seconds; widening the
// limits to +-3 continues from the last output.  Setting the same limits through a full
// retune (what a user had to do before) jumps to where the wound-up v points.
TEST(RuntimePid2, SetLimitsIsBumpless) {
  Pid2Params p = loop_params();
  p.Tt = 2.0;  // slow tracking: v runs far beyond the limit while saturated
  Pid2<double> C(p);
  TwoLags G(1.0, 5.0, 1.0, p.Ts);
  double y = 0.0, u = 0.0;
  for (int k = 0; k < 1500; ++k) { y = G.y(); u = C.compute(1.0, y); G.step(u); C.update(u); }
  ASSERT_EQ(u, 1.5);  // saturated
  Pid2<double> R = C;
  Pid2Params q = p;
  q.u_min = -3.0; q.u_max = 3.0;
  ASSERT_TRUE(R.retune(q).ok());
  const double jump_retune = R.compute(1.0, G.y()) - u;
  ASSERT_TRUE(C.set_limits(-3.0, 3.0).ok());
  const double jump = C.compute(1.0, G.y()) - u;
  std::printf("output step after widening the limits: set_limits %.3g, retune %.3g\n", jump, jump_retune);
  EXPECT_GT(jump_retune, 0.5);
  EXPECT_LT(std::fabs(jump), 0.01);
  EXPECT_STREQ(C.set_limits(1.0, 1.0).field, "u_max");  // refused, nothing changes
  EXPECT_EQ(C.coeffs().u_max, 3.0);
  // narrower limits: the output goes to the new limit at once, without windup afterwards
  ASSERT_TRUE(C.set_limits(-1.0, 1.0).ok());
  EXPECT_EQ(C.last_output(), 1.0);
  C.update(C.last_output());
  EXPECT_LE(C.compute(1.0, G.y()), 1.0);
}

// Host-computed coefficients: a controller built from Pid2Coeffs<T> (derive<T>() on the
// host, or the generated C's constants) runs exactly as one configured from the parameters,
// in every type and every path (start, retune, shadow set, limits, manual).
template <class T>
void expect_same_from_coeffs(const Pid2Params& p, double scale) {
  Pid2Coeffs<T> k;
  ASSERT_TRUE(derive<T>(p, k).ok());
  Pid2<T> A(p), B(k);
  ASSERT_TRUE(B.status().ok());
  Pid2Params q = p;
  q.Kp *= 1.3; q.Kd *= 0.5;
  Pid2Coeffs<T> kq;
  ASSERT_TRUE(derive<T>(q, kq).ok());
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> uni(-0.4, 0.4);
  for (int n = 0; n < 3000; ++n) {
    const T r = scalar_traits<T>::from_double(uni(rng) / scale), y = scalar_traits<T>::from_double(uni(rng) / scale);
    const T ua = A.compute(r, y), ub = B.compute(r, y);
    ASSERT_TRUE(ua == ub) << n;
    A.update(ua); B.update(ub);
    if (n == 1000) { ASSERT_TRUE(A.retune(q).ok()); ASSERT_TRUE(B.retune(kq).ok()); }
    if (n == 1500) { ASSERT_TRUE(A.stage(p).ok()); ASSERT_TRUE(B.stage(k).ok()); A.apply_staged(); B.apply_staged(); }
    if (n == 2000) { A.set_manual(ua); B.set_manual(ub); }
    if (n == 2200) { A.set_auto(); B.set_auto(); }
    if (n == 2500) { A.reset(); B.reset(); }
  }
}

TEST(RuntimePid2, ConstructsFromHostCoefficients) {
  Pid2Params p = loop_params();
  p.rate_max = 200.0;
  expect_same_from_coeffs<double>(p, 1.0);
  expect_same_from_coeffs<float>(p, 1.0);
  p.y_full_scale = 2.0; p.u_full_scale = 32.0;
  expect_same_from_coeffs<Q31>(p, 2.0);
  // invalid coefficients are refused with the field, and the controller is faulted
  Pid2Coeffs<float> k;
  ASSERT_TRUE(derive<float>(loop_params(), k).ok());
  Pid2Coeffs<float> bad = k;
  bad.u_min = 2.0f;
  EXPECT_STREQ(Pid2<float>(bad).status().field, "u_max");
  bad = k;
  bad.c0 = std::numeric_limits<float>::quiet_NaN();
  Pid2<float> F(bad);
  EXPECT_STREQ(F.status().field, "coeffs");
  EXPECT_TRUE(F.fault());
  Pid2Coeffs<Q31> kq;
  ASSERT_TRUE(derive<Q31>(p, kq).ok());  // p's full scales keep the headroom rule
  kq.bi.shift = 40;
  EXPECT_STREQ(Pid2<Q31>(kq).status().field, "coeffs");
}

// Derived-gain errors name the field the user set: Kp = 1, Ki = 1e12 used to fail with
// "Tt: must exceed Ts/2" though Tt was never set (the automatic Tt = Ti = 1e-12 s).
TEST(RuntimePid2, DerivedGainErrorsNameTheFieldTheUserSet) {
  Pid2Params p = loop_params();
  p.Kp = 1.0; p.Ki = 1e12; p.Kd = 0.0;
  EXPECT_STREQ(Pid2<double>(p).status().field, "Ki");
  p.Tt = 1e-5;  // an explicit Tt below Ts/2 is Tt's fault
  EXPECT_STREQ(Pid2<double>(p).status().field, "Tt");
  // Q31's range: the gain out of range names the parameter whose term dominates it.  The limits
  // are inside the full scale (loop_params' +-1.5 beyond u_full_scale 1 is refused first, as
  // "u_max"), and a gain out of range is named before the headroom rule, which such a gain
  // breaks too: the status names the parameter, not u_full_scale.
  const auto q31_loop = [] { Pid2Params q = loop_params(); q.u_min = -1.0; q.u_max = 1.0; return q; };
  p = q31_loop();
  p.Kp = 3e9;
  EXPECT_STREQ(Pid2<Q31>(p).status().field, "Kp");
  p = q31_loop();
  p.Kd = 3e7;  // bd = 2 Kd/(2 Tf + Ts) ~ 1.5e9
  EXPECT_STREQ(Pid2<Q31>(p).status().field, "Kd");
  p = q31_loop();
  p.anti_windup = AntiWindup::none;
  p.Ki = 3e12;  // Ki Ts = 3e9 (the feedthrough Ki Ts/2 dominates c0 and c1 too)
  EXPECT_STREQ(Pid2<Q31>(p).status().field, "Ki");
  p = q31_loop();
  p.u_max = 1.5;
  EXPECT_STREQ(Pid2<Q31>(p).status().field, "u_max");
  p = q31_loop();  // in range, but (Kp + Ki Ts/2 + bd) = 12.76 > u_full_scale / y_full_scale = 1
  EXPECT_STREQ(Pid2<Q31>(p).status().field, "u_full_scale");
}

// Subnormals: a PD whose filter memory decays after a reference pulse; float used to end at
// u = -3.5e-44 (the memory stuck in the subnormal range: 0.96 x the smallest subnormal rounds
// back to it) and each sample on it was slow.  The memory is flushed: u reaches exactly 0 and
// no output is ever subnormal, so a flush-to-zero target computes the same values.
TEST(RuntimePid2, FilterMemoryNeverHoldsSubnormals) {
  Pid2Params p;
  p.Kp = 0.0; p.Ki = 0.0; p.Kd = 0.05; p.Tf = 0.01; p.c = 1.0; p.Ts = 1e-3;
  Pid2<float> F(p);
  Pid2<double> D(p);
  int subnormal_f = 0, subnormal_d = 0;
  float uf = 0.0f;
  double ud = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double r = k < 10 ? -1.0 : 0.0;
    uf = F.compute(static_cast<float>(r), 0.0f); F.update(uf);
    ud = D.compute(r, 0.0); D.update(ud);
    subnormal_f += std::fpclassify(uf) == FP_SUBNORMAL;
    subnormal_d += std::fpclassify(ud) == FP_SUBNORMAL;
  }
  EXPECT_EQ(subnormal_f, 0);
  EXPECT_EQ(subnormal_d, 0);
  EXPECT_EQ(uf, 0.0f);
  EXPECT_EQ(ud, 0.0);
}
