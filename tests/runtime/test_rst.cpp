// tests/runtime/test_rst.cpp -- runtime::Rst (include/twodof/runtime/rst.hpp): the direct law
// R u = T r - S y, the observer-polynomial anti-windup of Astrom & Wittenmark, the guards.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "runtime/plant.hpp"
#include "twodof/control/to_rst.hpp"
#include "twodof/runtime/rst.hpp"

using namespace twodof::runtime;
using twodof::runtime::test::TwoLags;
using twodof::runtime::test::overshoot_percent;

namespace {

// The PID of test_pid2.cpp sampled by tustin (to_rst), as RstParams<2>.
RstParams<2> loop_rst(double u_lim) {
  const twodof::Rst K = twodof::to_rst(twodof::pid2(3.0, 1.0, 0.2, 0.02, 1.0, 0.0), 0.001,
                                       twodof::Method::tustin);
  RstParams<2> p;
  for (int i = 0; i <= 2; ++i) { p.R[i] = K.R.coeff(2 - i); p.S[i] = K.S.coeff(2 - i); p.T[i] = K.T.coeff(2 - i); }
  p.Ts = 0.001;
  p.u_min = -u_lim; p.u_max = u_lim;
  return p;
}

double step_overshoot(const RstParams<2>& p, double A, int n) {
  Rst<double, 2> C(p);
  TwoLags G(1.0, 5.0, 1.0, p.Ts);  // the windup loop of test_pid2.cpp
  std::vector<double> y(n);
  for (int k = 0; k < n; ++k) {
    y[k] = G.y();
    const double u = C.compute(A, y[k]);
    G.step(u);
    C.update(u);
  }
  return overshoot_percent(y.data(), n, A);
}

}  // namespace

// The transposed realization equals the textbook difference equation
// u_k = (sum t_i r_{k-i} - sum s_i y_{k-i} - sum_{i>=1} r_i u_{k-i}) / r_0 (001 part 1).
TEST(RuntimeRst, EqualsTheDifferenceEquation) {
  RstParams<3> p;
  const double R[] = {2.0, -2.6, 1.12, -0.144}, S[] = {1.5, -2.0, 0.9, -0.1}, T[] = {0.0, 0.4, -0.2, 0.1};
  for (int i = 0; i < 4; ++i) { p.R[i] = R[i]; p.S[i] = S[i]; p.T[i] = T[i]; }
  p.Ts = 0.1;
  p.anti_windup = true;  // no limits: the observer form must reduce to the linear law
  Rst<double, 3> C(p);
  ASSERT_TRUE(C.status().ok());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<double> r(500), y(500), u(500);
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    r[k] = uni(rng); y[k] = uni(rng);
    double acc = 0.0;
    for (int i = 0; i <= 3 && i <= k; ++i) acc += T[i] * r[k - i] - S[i] * y[k - i];
    for (int i = 1; i <= 3 && i <= k; ++i) acc -= R[i] * u[k - i];
    u[k] = acc / R[0];
    const double uc = C.compute(r[k], y[k]);
    worst = std::fmax(worst, std::fabs(uc - u[k]));
    C.update(uc);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(RuntimeRst, ValidationNamesTheParameter) {
  RstParams<2> p = loop_rst(1.5);
  p.R[0] = 0.0;
  EXPECT_STREQ((Rst<double, 2>(p).status().field), "R");
  EXPECT_TRUE((Rst<double, 2>(p).fault()));
  p = loop_rst(1.5); p.Ao[0] = 2.0;
  EXPECT_STREQ((Rst<double, 2>(p).status().field), "Ao");
  p = loop_rst(1.5); p.Ts = 0.0;
  EXPECT_STREQ((Rst<double, 2>(p).status().field), "Ts");
  p = loop_rst(1.5); p.S[1] = std::numeric_limits<double>::infinity();
  EXPECT_STREQ((Rst<double, 2>(p).status().field), "S");
  p = loop_rst(1.5); p.u_max = -2.0;
  EXPECT_STREQ((Rst<double, 2>(p).status().field), "u_max");
}

// Astrom & Wittenmark's observer-form anti-windup: with the actuator saturated for seconds,
// the plain RST law winds up and overshoots; Ao = z^2 (default) and Ao = (z - 0.9)^2 recover.
TEST(RuntimeRst, ObserverFormAntiWindup) {
  RstParams<2> p = loop_rst(1.5);
  p.anti_windup = false;
  const double none = step_overshoot(p, 1.0, 40000);
  p.anti_windup = true;
  const double dead_beat = step_overshoot(p, 1.0, 40000);
  p.Ao[0] = 1.0; p.Ao[1] = -1.8; p.Ao[2] = 0.81;
  const double slow = step_overshoot(p, 1.0, 40000);
  std::printf("RST overshoot: no anti-windup %.2f %%, Ao = z^2 %.2f %%, Ao = (z-0.9)^2 %.2f %%\n",
              none, dead_beat, slow);
  EXPECT_GT(none, 20.0);
  EXPECT_LT(dead_beat, 0.25 * none);
  EXPECT_LT(slow, 0.25 * none);
}

TEST(RuntimeRst, NanHoldsUntilReset) {
  Rst<double, 2> C(loop_rst(1.5));
  double u = 0.0;
  for (int k = 0; k < 10; ++k) { u = C.compute(1.0, 0.1 * k); C.update(u); }
  EXPECT_EQ(C.compute(std::numeric_limits<double>::quiet_NaN(), 0.0), u);
  EXPECT_TRUE(C.fault());
  EXPECT_EQ(C.compute(1.0, 0.0), u);
  C.reset();
  EXPECT_FALSE(C.fault());
  C.update(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(C.fault());
}

// The normal call sequence compute -> update -> compute after a fault: the output stays held
// and the fault stays raised for as long as the controller keeps being called (update() must
// not rebuild a finite state from the stored inputs).
TEST(RuntimeRst, FaultHoldsThroughUpdates) {
  Rst<double, 2> C(loop_rst(1.5));
  double u = 0.0;
  for (int k = 0; k < 10; ++k) { u = C.compute(1.0, 0.1 * k); C.update(u); }
  const double held = C.compute(1.0, std::numeric_limits<double>::infinity());
  EXPECT_EQ(held, u);
  for (int k = 0; k < 20; ++k) {
    C.update(held);
    EXPECT_EQ(C.compute(1.0, 0.2), held) << k;
    EXPECT_TRUE(C.fault()) << k;
  }
  C.reset();
  EXPECT_FALSE(C.fault());
  EXPECT_TRUE(std::isfinite(C.compute(1.0, 0.2)));
}

TEST(RuntimeRst, RandomInputsStayFiniteAndLimited) {
  Rst<double, 2> C(loop_rst(1.5));
  RstParams<2> pq = loop_rst(1.5);
  // Q31 headroom rule (docs/runtime.md rule 4): the products of r, y with T, S (delta form)
  // reach 51 y_full_scale
  pq.y_full_scale = 4.0; pq.u_full_scale = 256.0;
  Rst<Q31, 2> Q(pq);
  ASSERT_TRUE(Q.status().ok()) << Q.status().field;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> uni(-100.0, 100.0);
  const Q31 qmax = Q31::from_double(1.5 / pq.u_full_scale);
  for (int k = 0; k < 300000; ++k) {
    const double r = (rng() & 31) == 0 ? 1e300 : uni(rng), y = (rng() & 31) == 1 ? -1e300 : uni(rng);
    const double u = C.compute(r, y);
    ASSERT_TRUE(std::isfinite(u));
    ASSERT_LE(std::fabs(u), 1.5);
    C.update(u);
    if (C.fault()) C.reset();
    const Q31 uq = Q.compute(Q31::from_raw(static_cast<std::int32_t>(rng())), Q31::from_raw(static_cast<std::int32_t>(rng())));
    ASSERT_LE(uq, qmax);
    ASSERT_GE(uq, -qmax);
    Q.update(uq);
  }
}

// Float and Q31 against double on the saturating loop (measured; bounds about 3x above).
TEST(RuntimeRst, FloatAndQ31DeviationFromDouble) {
  RstParams<2> p = loop_rst(3.0);
  // Q31 scaling rule (docs/runtime.md): the partial sums p_j (~ s_j y, |s_j| up to ~20) must fit
  p.y_full_scale = 2.0; p.u_full_scale = 64.0;
  Rst<double, 2> Cd(p);
  Rst<float, 2> Cf(p);
  Rst<Q31, 2> Cq(p);
  TwoLags Gd(1.0, 1.0, 0.2, p.Ts), Gf = Gd, Gq = Gd;
  double dev_f = 0.0, dev_q = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const double d = k >= 3000 ? -0.5 : 0.0;
    // double and float in physical units, Q31 in units of the full scales
    const double ud = Cd.compute(1.0, Gd.y());
    const double uf = static_cast<double>(Cf.compute(1.0f, static_cast<float>(Gf.y())));
    const double uq = Cq.compute(Q31::from_double(0.5), Q31::from_double(Gq.y() / 2.0)).to_double() * 64.0;
    dev_f = std::fmax(dev_f, std::fabs(uf - ud));
    dev_q = std::fmax(dev_q, std::fabs(uq - ud));
    Gd.step(ud + d); Gf.step(uf + d); Gq.step(uq + d);
    Cd.update(ud);
    Cf.update(static_cast<float>(uf));
    Cq.update(Q31::from_double(uq / 64.0));
  }
  std::printf("RST max |u - u_double|: float %.3g, Q31 %.3g\n", dev_f, dev_q);
  // the coefficient form's poles at 1 and near 1 amplified rounding (float 6.3e-3, Q31 1.3e-4);
  // both now run in the delta form (RstForm::automatic, runtime/rst.hpp)
  EXPECT_EQ(Cf.coeffs().form, RstForm::delta);
  EXPECT_EQ(Cq.coeffs().form, RstForm::delta);
  EXPECT_LT(dev_f, 2e-5);  // measured 6.4e-6
  EXPECT_LT(dev_q, 2e-5);  // measured 5.9e-6
}
