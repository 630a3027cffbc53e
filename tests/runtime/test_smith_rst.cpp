// tests/runtime/test_smith_rst.cpp -- runtime::SmithRst (include/twodof/runtime/smith_rst.hpp),
// the 2DOF Smith predictor in its own structure: the model D1 = B/A driven by the applied u, a
// ring of its output, y_c = y + ym_k - ym_{k-d}, runtime::Rst on (r, y_c).  On the hand case of
// tests/runtime/test_smith_2dof.cpp: against the tap form (runtime::Smith with r taps) and the
// equivalent RST (runtime::Rst), against the structure written out as plain recurrences (also
// saturated), reset, retune, the shadow set, limits, faults, refusals, float and Q31.  The
// worked case of 001 (examples/001_smith_rst.toml) and a second plant are in
// tests/design/test_smith_design.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "twodof/control/smith.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/smith_rst.hpp"

using namespace twodof::runtime;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The hand case of tests/design/test_smith_design.cpp (ReferenceTapsByHand): plant 0.5/(z - 0.5),
// d = 2, R = z - 1, S = 2 z - 1, T = 1.5 z - 0.5 (normalised).  The loop from r is
// z^-2 (0.75 z - 0.25)/(z (z - 0.5)); D1(1) = 1.
twodof::SmithPredictor hand_predictor() {
  return twodof::smith_predictor({1.0, -0.5}, {0.5}, {2.0, -2.0}, {4.0, -2.0}, 2, 0.1, {3.0, -1.0});
}
using HandParams = SmithRstParams<1, 1>;
HandParams hand_params(double lim = HUGE_VAL) {
  HandParams p = twodof::smith_rst_params<1, 1>(hand_predictor());
  p.u_min = -lim; p.u_max = lim;
  return p;
}
template <class T>
using HandSmithRst = SmithRst<T, 1, 1, 4>;

// The hand plant with its dead time: y_{k+1} = 0.5 y_k + 0.5 (u_{k-2} + load).
struct HandPlant {
  double y = 0.0;
  double line[3] = {0.0, 0.0, 0.0};
  double out() const { return y; }
  void step(double u, double load = 0.0) {
    line[2] = line[1]; line[1] = line[0]; line[0] = u;
    y = 0.5 * y + 0.5 * (line[2] + load);
  }
  void rest(double y0) { y = y0; line[0] = line[1] = line[2] = y0; }  // D1(1) = 1: u = y at rest
};

// The structure written out as plain recurrences (the oracle): ym_{k+1} = 0.5 ym_k + 0.5 u_a,k,
// y_c = y + ym_k - ym_{k-2}, and the law in the observer form with Ao = z (runtime::Rst's
// default z^N): v_k = t0 r_k + t1 r_{k-1} - s0 yc_k - s1 yc_{k-1} - r1 u_a,k-1, u = sat(v).
struct StructureByHand {
  double lo, hi;
  std::vector<double> ym{0.0}, yc, r, ua;
  double compute(double rk, double y) {
    const std::size_t k = yc.size();
    const double ymd = k >= 2 ? ym[k - 2] : 0.0;
    yc.push_back(y + (ym[k] - ymd));
    r.push_back(rk);
    double v = 1.5 * rk - 2.0 * yc[k];
    if (k >= 1) v += -0.5 * r[k - 1] + 1.0 * yc[k - 1] + 1.0 * ua[k - 1];
    return std::clamp(v, lo, hi);
  }
  void update(double u) {
    ua.push_back(u);
    ym.push_back(0.5 * ym.back() + 0.5 * u);
  }
};

// The loop: r steps 0.8 -> -0.4 at 150, load 0.2 from 80 to 220, 300 samples; returns u.
template <class Ctl>
std::vector<double> hand_loop(Ctl& C, int n = 300) {
  HandPlant a;
  std::vector<double> u;
  for (int k = 0; k < n; ++k) {
    const double r = k < 150 ? 0.8 : -0.4, load = k >= 80 && k < 220 ? 0.2 : 0.0;
    const double uk = C.compute(r, a.out());
    C.update(uk);
    u.push_back(uk);
    a.step(uk, load);
  }
  return u;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::fabs(a[k] - b[k]));
  return m;
}
// n samples of the loop at the constant reference r; the last output.
template <class Ctl>
double run_at(Ctl& C, HandPlant& a, double r, int n) {
  double u = 0.0;
  for (int k = 0; k < n; ++k) {
    u = C.compute(r, a.out());
    C.update(u);
    a.step(u);
  }
  return u;
}
double peak(const std::vector<double>& a) {
  double m = 0.0;
  for (double v : a) m = std::max(m, std::fabs(v));
  return m;
}

}  // namespace

// Unsaturated, the structure is the tap form's law (control/smith.hpp: multiply by A) and the
// equivalent RST's: the same u over a step, a load step and a step down, to 1e-12 of the peak.
TEST(RuntimeSmithRst, UnsaturatedEqualsTheTapFormAndTheEquivalentRst) {
  const twodof::SmithPredictor P = hand_predictor();
  HandSmithRst<double> C(hand_params());
  ASSERT_TRUE(C.status().ok()) << C.status().field;
  Smith<double, 8, 8> tap(twodof::runtime_params<8>(P));
  const twodof::Rst K = P.equivalent_rst();
  RstParams<4> q;
  for (int i = 0; i <= 4; ++i) { q.R[i] = K.R.coeff(4 - i); q.S[i] = K.S.coeff(4 - i); q.T[i] = K.T.coeff(4 - i); }
  q.Ts = P.Ts;
  Rst<double, 4> eq(q);
  StructureByHand hand{-HUGE_VAL, HUGE_VAL};
  const std::vector<double> u = hand_loop(C), ut = hand_loop(tap), ue = hand_loop(eq), uh = hand_loop(hand);
  const double pk = peak(u);
  EXPECT_NEAR(u[0], 1.2, 1e-15);  // u(0) = t0 r = 1.5 x 0.8
  EXPECT_LT(max_diff(u, ut), 1e-12 * pk);
  EXPECT_LT(max_diff(u, ue), 1e-12 * pk);
  EXPECT_LT(max_diff(u, uh), 1e-12 * pk);
  EXPECT_FALSE(C.fault());
}

// Saturated (limits +-0.9; u(0) = t0 r = 1.2 would exceed them): the structure by hand, sample
// for sample; the loop settles through the load and the step down without overshoot; without the
// law's anti-windup (R v = T r - S y_c on the unsaturated v, the integrator winds up) the step
// overshoots by 4.4 % of the reference (measured 0.0437).
TEST(RuntimeSmithRst, SaturatedRunsTheStructureAndSettles) {
  HandSmithRst<double> C(hand_params(0.9));
  HandParams off = hand_params(0.9);
  off.anti_windup = false;
  HandSmithRst<double> W(off);
  ASSERT_TRUE(C.status().ok() && W.status().ok());
  StructureByHand hand{-0.9, 0.9};
  HandPlant a, b;
  double du = 0.0, umax = 0.0, over_aw = 0.0, over_off = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double r = k < 150 ? 0.8 : -0.4, load = k >= 80 && k < 220 ? 0.2 : 0.0;
    const double u = C.compute(r, a.out()), uh = hand.compute(r, a.out()), uw = W.compute(r, b.out());
    C.update(u); hand.update(uh); W.update(uw);
    du = std::max(du, std::fabs(u - uh));
    umax = std::max(umax, std::fabs(u));
    if (k < 80) { over_aw = std::max(over_aw, a.out() - 0.8); over_off = std::max(over_off, b.out() - 0.8); }
    a.step(u, load); b.step(uw, load);
    if (k == 149 || k == 299) EXPECT_NEAR(a.out(), r, 1e-9) << k;
  }
  std::printf("SmithRst hand case saturated at +-0.9: overshoot with the law's anti-windup %.3g, without %.3g\n",
              over_aw, over_off);
  EXPECT_LT(du, 1e-12);
  EXPECT_EQ(umax, 0.9);
  EXPECT_LT(over_aw, 1e-12);
  EXPECT_GT(over_off, 0.03);
}

// Float and Q31 against double on the hand loop, each closed around its own plant (as
// RuntimeSmith2Dof.FixedPointAndFloatDeviationFromDouble: limits +-1.6, Q31 y_full_scale 2;
// u_full_scale 4, which both headroom rules allow: the law's s0 y = 2 x 2 and the model's
// b u = 0.5 x 4 = 2 = y_full_scale): largest |u - u_double| relative to the peak |u|.
TEST(RuntimeSmithRst, FloatAndQ31DeviationFromDouble) {
  HandParams p = hand_params(1.6), pq = p;
  pq.y_full_scale = 2.0; pq.u_full_scale = 4.0;
  HandSmithRst<double> D(p);
  HandSmithRst<float> F(p);
  HandSmithRst<Q31> Q(pq);
  ASSERT_TRUE(D.status().ok() && F.status().ok() && Q.status().ok()) << Q.status().field;
  HandPlant pd, pf, pqq;
  double dev_f = 0.0, dev_q = 0.0, pk = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double r = k < 1500 ? 0.8 : -0.4, load = k >= 800 && k < 2200 ? 0.2 : 0.0;
    const double ud = D.compute(r, pd.out());
    const double uf = F.compute(static_cast<float>(r), static_cast<float>(pf.out()));
    const double uq = Q.compute(Q31::from_double(r / 2.0), Q31::from_double(pqq.out() / 2.0)).to_double() * 4.0;
    D.update(ud); F.update(static_cast<float>(uf)); Q.update(Q31::from_double(uq / 4.0));
    dev_f = std::max(dev_f, std::fabs(uf - ud));
    dev_q = std::max(dev_q, std::fabs(uq - ud));
    pk = std::max(pk, std::fabs(ud));
    pd.step(ud, load); pf.step(uf, load); pqq.step(uq, load);
  }
  std::printf("SmithRst hand case max |u - u_double| / peak |u|: float %.2g, Q31 %.2g\n", dev_f / pk, dev_q / pk);
  EXPECT_FALSE(F.fault() || Q.fault());
  EXPECT_LT(dev_f / pk, 1e-6);
  EXPECT_LT(dev_q / pk, 1e-7);
  EXPECT_NEAR(pqq.out(), -0.4, 1e-6);
}

// reset(u0, r0, y0) at the rest of the loop at r0 = y0 = 0.6 (u0 = 0.6, D1(1) = 1): the first
// output is u0 and the loop stays there, in every scalar; reset() starts from zero again.
TEST(RuntimeSmithRst, ResetToStartsALoopAtRest) {
  HandParams pq = hand_params(1.6);
  pq.y_full_scale = 2.0; pq.u_full_scale = 4.0;
  HandSmithRst<double> D(hand_params(1.6));
  HandSmithRst<float> F(hand_params(1.6));
  HandSmithRst<Q31> Q(pq);
  D.reset(0.6, 0.6, 0.6);
  F.reset(0.6f, 0.6f, 0.6f);
  const Q31 r0 = Q31::from_double(0.3), u0 = Q31::from_double(0.6 / 4.0);
  Q.reset(u0, r0, r0);
  HandPlant pd, pf, pq_;
  pd.rest(0.6); pf.rest(0.6); pq_.rest(0.6);
  for (int k = 0; k < 40; ++k) {
    const double ud = D.compute(0.6, pd.out());
    const float uf = F.compute(0.6f, static_cast<float>(pf.out()));
    const Q31 uq = Q.compute(r0, Q31::from_double(pq_.out() / 2.0));
    EXPECT_NEAR(ud, 0.6, 1e-15) << k;
    EXPECT_NEAR(uf, 0.6f, 2e-7f) << k;
    EXPECT_LE(std::abs(uq.raw - u0.raw), 2) << k;
    D.update(ud); F.update(uf); Q.update(uq);
    pd.step(ud); pf.step(uf); pq_.step(uq.to_double() * 4.0);
  }
  D.reset();
  EXPECT_EQ(D.last_output(), 0.0);
  EXPECT_EQ(D.compute(0.0, 0.0), 0.0);
  // a u0 beyond the limits: the model and the ring hold the applied (clamped) value
  HandSmithRst<double> L(hand_params(0.5));
  L.reset(0.9, 0.5, 0.5);
  EXPECT_NEAR(L.model_output(), 0.5, 1e-15);
}

// retune() and the shadow set at rest: a new law (other S, T, same R) continues from the old
// output; a new model (other B) restarts at the rest of the applied u, so y_c = y and the output
// is kept too; then the loop follows the new law.  Refusals change nothing.
TEST(RuntimeSmithRst, RetuneAtRestIsBumpless) {
  for (const bool staged : {false, true}) {
    HandSmithRst<double> C(hand_params(1.6));
    HandPlant a;
    double u = run_at(C, a, 0.8, 120);
    HandParams q = hand_params(1.6);
    q.S[0] = 1.5; q.S[1] = -0.7; q.T[0] = 1.0; q.T[1] = -0.2;  // S(1) = T(1) = 0.8
    q.B[1] = 0.6;                                              // model 0.6/(z - 0.5)
    if (staged) {
      ASSERT_TRUE(C.stage(q).ok());
      EXPECT_STREQ(C.stage(q).field, "stage");  // one pending set at a time
      EXPECT_TRUE(C.apply_staged());
      EXPECT_FALSE(C.apply_staged());
    } else {
      ASSERT_TRUE(C.retune(q).ok());
    }
    const double u1 = C.compute(0.8, a.out());
    EXPECT_NEAR(u1, u, 1e-12) << staged;
    HandParams bad = q;
    bad.B[0] = 1.0;
    EXPECT_STREQ(C.retune(bad).field, "B");
    bad = q;
    bad.form = RstForm::delta;  // the law runs the coefficient form in double
    EXPECT_STREQ(C.retune(bad).field, "form");
    C.update(u1);
    a.step(u1);
    run_at(C, a, 0.8, 200);
    EXPECT_NEAR(a.out(), 0.8, 1e-9);  // the retuned loop still settles (its model 0.6 / (z - 0.5) is wrong by 20 %)
  }
}

// set_limits() clamps the next output at once; invalid limits are refused.
TEST(RuntimeSmithRst, SetLimits) {
  HandSmithRst<double> C(hand_params());
  EXPECT_NEAR(C.compute(1.0, 0.0), 1.5, 1e-15);
  C.update(1.5);
  ASSERT_TRUE(C.set_limits(-0.25, 0.25).ok());
  EXPECT_EQ(C.compute(1.0, 0.0), 0.25);
  EXPECT_STREQ(C.set_limits(1.0, 1.0).field, "u_max");
}

// A NaN in r, y or the applied u faults; the output is held until reset().
TEST(RuntimeSmithRst, NanGuards) {
  for (int which = 0; which < 3; ++which) {
    HandSmithRst<double> C(hand_params(0.9));
    HandPlant a;
    double held = run_at(C, a, 1.0, 30);
    if (which == 2) {
      held = C.compute(1.0, a.out());
      C.update(kNaN);
    } else {
      EXPECT_EQ(C.compute(which == 0 ? kNaN : 1.0, which == 1 ? kNaN : a.out()), held);
    }
    EXPECT_TRUE(C.fault()) << which;
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(C.compute(1.0, 0.0), held) << which;
      C.update(0.0);
    }
    C.reset();
    EXPECT_FALSE(C.fault());
    EXPECT_EQ(C.compute(1.0, 0.0), 0.9);
  }
}

// Every refusal names the field, and a refused controller stays faulted with output 0.
TEST(RuntimeSmithRst, ValidationNamesTheField) {
  const HandParams good = hand_params(0.9);
  ASSERT_TRUE(HandSmithRst<double>(good).status().ok());
  const auto field = [](const HandParams& p) { return std::string(HandSmithRst<Q31>(p).status().field ? HandSmithRst<Q31>(p).status().field : "ok"); };
  HandParams p = good;
  p.u_full_scale = 2.0;  // inside the rule: s0 = 2 times y_full_scale 1 is 1 in u units of 2
  EXPECT_EQ(field(p), "ok");
  p.B[0] = 0.1;
  EXPECT_EQ(field(p), "B");
  p = good; p.u_full_scale = 2.0;
  p.A[0] = 0.0;
  EXPECT_EQ(field(p), "A");
  p = good; p.u_full_scale = 2.0;
  p.d = 4;  // the ring holds 4
  EXPECT_EQ(field(p), "d");
  p.d = -1;
  EXPECT_EQ(field(p), "d");
  p = good; p.u_full_scale = 2.0;
  p.Ts = 0.0;
  EXPECT_EQ(field(p), "Ts");
  p = good; p.u_full_scale = 2.0;
  p.R[0] = 0.0;
  EXPECT_EQ(field(p), "R");
  p = good; p.u_full_scale = 2.0;
  p.A[1] = kNaN;
  EXPECT_EQ(field(p), "A");
  p = good;  // u_full_scale 1: s0 y = 2 y_full_scale breaks the law's headroom rule
  EXPECT_EQ(field(p), "u_full_scale");
  p.u_full_scale = 0.5;  // and u_max = 0.9 is beyond it
  EXPECT_EQ(field(p), "u_max");
  p = good; p.u_full_scale = 2.0;
  p.B[1] = 0.6;  // the model: 0.6 u with u up to 2 is 1.2 y_full_scale
  EXPECT_EQ(field(p), "y_full_scale");
  p = good; p.u_full_scale = 2.0;
  p.y_full_scale = 0.0;
  EXPECT_EQ(field(p), "y_full_scale");
  p = good;
  p.d = 4;
  HandSmithRst<double> bad(p);
  EXPECT_TRUE(bad.fault());
  EXPECT_EQ(bad.compute(1.0, 0.0), 0.0);
  bad.reset(0.5, 0.5, 0.5);
  EXPECT_TRUE(bad.fault());
  EXPECT_STREQ(bad.retune(good).field, "configure");
  // from host-computed coefficients (a target without double): the same outputs
  HandSmithRst<float> host(hand_params(0.9));
  HandSmithRst<float> target(host.coeffs());
  ASSERT_TRUE(target.status().ok());
  for (int k = 0; k < 20; ++k) {
    const float a = host.compute(1.0f, 0.1f * static_cast<float>(k)), b = target.compute(1.0f, 0.1f * static_cast<float>(k));
    ASSERT_EQ(a, b) << k;
    host.update(a); target.update(b);
  }
}
