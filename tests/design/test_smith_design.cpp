// tests/design/test_smith_design.cpp -- Smith predictor design (twodof/design/smith_design.hpp,
// 001_7230bee9adfb29eb.txt part 3).  The paper's F/H/G table is in tests/papers/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "twodof/analysis/stepinfo.hpp"
#include "twodof/analysis/time_response.hpp"
#include "twodof/control/closed_loop.hpp"
#include "twodof/design/smith_design.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/smith_rst.hpp"
#include "paper001_cases.hpp"

using namespace twodof;

namespace {

TransferFunction delayed_plant(double delay) { return paper001::paper_plant(1.0, delay); }
BilinearSpec paper_spec() { return paper001::paper_bilinear_spec(); }

}  // namespace

// The predictor's principle (001 part 3, W3 = W2/(1 + W2 (1 - e^{-s Th}) W1)): the loop with
// Dcs and the delayed plant D1 z^-d responds as the delay-free loop with Dc, d samples later.
TEST(SmithDesign, LoopIsTheDelayFreeLoopDelayed) {
  const SmithDesign s = smith_design(delayed_plant(6.0), paper_spec());
  const int d = s.d;
  ASSERT_EQ(d, 10);
  const TransferFunction D1 = s.plant_z;
  const TransferFunction Dd(D1.num(), D1.den() * Polynomial::monomial(d), D1.Ts());
  const TransferFunction Dcs = s.predictor.Dcs();
  const GangOfSix with_delay = closed_loop(Dcs, Dcs, Dd);
  const Rst& inner = s.bilinear->controller;
  const GangOfSix free = closed_loop(inner, D1);
  const TimeResponse y = step(with_delay.Gyr, 60.0), y0 = step(free.Gyr, 60.0);
  ASSERT_EQ(y.y.size(), y0.y.size());
  for (size_t k = 0; k < y.y.size(); ++k) {
    const double want = k >= static_cast<size_t>(d) ? y0.y[k - d] : 0.0;
    EXPECT_NEAR(y.y[k], want, 1e-8) << k;
  }
}

TEST(SmithDesign, DelayMustBeWholeSamples) {
  try {
    smith_design(delayed_plant(6.1), paper_spec());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("delay:", 0), 0u) << m;
    EXPECT_NE(m.find("whole number of samples"), std::string::npos) << m;
  }
}

TEST(SmithDesign, DiscretePlantNeedsTheCoreOverload) {
  EXPECT_THROW(smith_design(tf({1.0}, {1.0, -0.5}, 0.6), paper_spec()), std::invalid_argument);
}

// RST inner design: the predictor is 2DOF, it keeps the design's T (no warning about it).
TEST(SmithDesign, RstInnerController) {
  const RstSpec r = paper001::paper_rst_spec(0.6);
  const SmithDesign s = smith_design(delayed_plant(6.0), r);
  ASSERT_TRUE(s.rst.has_value());
  EXPECT_EQ(s.d, 10);
  EXPECT_EQ(s.predictor.S, s.rst->controller.S);
  ASSERT_TRUE(s.predictor.two_dof());
  EXPECT_EQ(s.predictor.T, s.rst->controller.T);
  for (const auto& w : s.warnings) EXPECT_EQ(w.find("T(z)"), std::string::npos) << w;
  // Same closed-loop poles as the delay-free design (the predictor removes the delay from the
  // characteristic equation): A R + B S is a factor of the delayed loop's polynomial.
  const Polynomial inner = characteristic_polynomial(s.rst->controller, s.plant_z);
  const TransferFunction Dd(s.plant_z.num(), s.plant_z.den() * Polynomial::monomial(10), 0.6);
  const Polynomial outer = characteristic_polynomial(s.predictor.Dcs(), Dd);
  const auto [q, rem] = divmod(outer, inner);
  double m = 0.0;
  for (double c : rem.coeffs()) m = std::max(m, std::abs(c));
  EXPECT_LT(m, 1e-8 * std::abs(outer.leading()));
}

// ---- The 2DOF Smith predictor on a worked case: the part-1 RST design (T = 0.2 s) of 001 for
// W(s) e^{-0.4 s}, d = 2 ------------------------------------------------------------------

namespace {

struct TwoDofCase {
  SmithDesign s;
  TransferFunction Dd;    ///< the plant with its delay, z^-d B/A
  TransferFunction want;  ///< z^-d B T/(A R + B S)
};

TwoDofCase two_dof_case() {
  TwoDofCase c{smith_design(delayed_plant(0.4), paper001::paper_rst_spec(0.2)), {}, {}};
  const SmithPredictor& p = c.s.predictor;
  const Polynomial zd = Polynomial::monomial(c.s.d);
  c.Dd = TransferFunction(p.B, p.A * zd, p.Ts);
  c.want = TransferFunction(p.B * p.T, zd * (p.A * p.R + p.B * p.S), p.Ts);
  return c;
}

// sum_i c[i] v_{k - lag - i} (v_j = 0 for j < 0): a polynomial in the delay operator.
double taps(const std::vector<double>& c, const std::vector<double>& v, int k, int lag) {
  double s = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    const int j = k - lag - static_cast<int>(i);
    if (j >= 0) s += c[i] * v[static_cast<size_t>(j)];
  }
  return s;
}

// y_k of A(q) y = q^-delay B(q) u (A monic, strictly proper: y_k from past u only).
double filter_output(const Polynomial& A, const Polynomial& B, int delay,
                     const std::vector<double>& y, const std::vector<double>& u, int k) {
  const std::vector<double> a_tail(A.coeffs().begin() + 1, A.coeffs().end());
  return taps(B.coeffs(), u, k, A.degree() - B.degree() + delay) - taps(a_tail, y, k, 1);
}

constexpr int kSamples = 501;  // 100 s at 0.2 s: settled to far below 1e-9

// The predictor as its structure: model output without and with the delay, corrected
// measurement y_c = y + ym - ym_{k-d}, RST law R u = T r - S y_c; unit reference step.
std::vector<double> structural_step(const SmithPredictor& p) {
  std::vector<double> y(kSamples), u(kSamples), ym(kSamples), yc(kSamples), r(kSamples, 1.0);
  const std::vector<double> r_tail(p.R.coeffs().begin() + 1, p.R.coeffs().end());
  const int nR = p.R.degree();
  for (int k = 0; k < kSamples; ++k) {
    y[k] = filter_output(p.A, p.B, p.d, y, u, k);
    ym[k] = filter_output(p.A, p.B, 0, ym, u, k);
    yc[k] = y[k] + ym[k] - (k >= p.d ? ym[k - p.d] : 0.0);
    u[k] = taps(p.T.coeffs(), r, k, nR - p.T.degree()) -
           taps(p.S.coeffs(), yc, k, nR - p.S.degree()) - taps(r_tail, u, k, 1);
  }
  return y;
}

struct LoopRun {
  std::vector<double> y, u;  ///< plant output, applied input
};

// The loop around the delayed plant z^-d B/A: a unit reference step, `load` added at the plant
// input from sample 250 on; control(k, run) returns the applied u_k from y_0..y_k, u_0..u_{k-1}.
template <class Control>
LoopRun loop_step(const SmithPredictor& p, double load, Control&& control) {
  LoopRun o{std::vector<double>(kSamples), std::vector<double>(kSamples)};
  std::vector<double> w(kSamples);  // the plant input u + load
  for (int k = 0; k < kSamples; ++k) {
    o.y[k] = filter_output(p.A, p.B, p.d, o.y, w, k);
    o.u[k] = control(k, static_cast<const LoopRun&>(o));
    w[k] = o.u[k] + (k >= 250 ? load : 0.0);
  }
  return o;
}

// The tap form of control/smith.hpp, u = -F uF + H uH + GT r - G y, on the same plant.
std::vector<double> tap_form_step(const SmithPredictor& p, const SmithTaps& t) {
  const std::vector<double> r(kSamples, 1.0);
  return loop_step(p, 0.0, [&](int k, const LoopRun& o) {
    return -taps(t.F, o.u, k, t.F_lag) + taps(t.H, o.u, k, t.H_lag) + taps(t.GT, r, k, t.GT_lag) -
           taps(t.G, o.y, k, t.G_lag);
  }).y;
}

// The loop with a runtime controller of scalar T (runtime::Smith or runtime::Rst): r = 1 and
// y enter over y_fs, u leaves times u_fs (the Q31 full scales; 1 for double and float).
template <class T, class Ctl>
LoopRun runtime_step(const SmithPredictor& p, Ctl& C, double load, double y_fs = 1.0, double u_fs = 1.0) {
  return loop_step(p, load, [&](int k, const LoopRun& o) {
    T u{};
    if constexpr (std::is_same_v<T, runtime::Q31>) {
      u = C.compute(runtime::Q31::from_double(1.0 / y_fs), runtime::Q31::from_double(o.y[k] / y_fs));
    } else {
      u = C.compute(static_cast<T>(1.0), static_cast<T>(o.y[k]));
    }
    C.update(u);
    return runtime::scalar_traits<T>::to_double(u) * u_fs;
  });
}

// runtime::Smith's parameters: the non-zero taps of smith_taps(p), as src/sim/simulate.cpp fills
// them; the full scales for Q31.
runtime::SmithParams<16> smith_params(const SmithPredictor& p, double y_fs = 1.0, double u_fs = 1.0) {
  const SmithTaps t = smith_taps(p);
  runtime::SmithParams<16> q;
  const auto put = [](const std::vector<double>& v, int lag0, runtime::SmithTap* out, int& n) {
    for (size_t i = 0; i < v.size(); ++i)
      if (v[i] != 0.0) out[n++] = {lag0 + static_cast<int>(i), v[i]};
  };
  put(t.F, t.F_lag, q.F, q.nF);
  put(t.H, t.H_lag, q.H, q.nH);
  put(t.G, t.G_lag, q.G, q.nG);
  put(t.GT, t.GT_lag, q.GT, q.nGT);
  q.Ts = p.Ts; q.y_full_scale = y_fs; q.u_full_scale = u_fs;
  return q;
}

// runtime::Rst's parameters for equivalent_rst() (degree N = nA + nR + d, 8 in the worked case).
template <int N = 8>
runtime::RstParams<N> equivalent_params(const SmithPredictor& p, double y_fs = 1.0, double u_fs = 1.0) {
  const Rst K = p.equivalent_rst();
  runtime::RstParams<N> q;
  for (int i = 0; i <= N; ++i) {
    q.R[i] = K.R.coeff(N - i);
    q.S[i] = K.S.coeff(N - i);
    q.T[i] = K.T.coeff(N - i);
  }
  q.Ts = p.Ts; q.y_full_scale = y_fs; q.u_full_scale = u_fs;
  return q;
}

// cond = sum|G_i| / |sum G_i|: how much the tap form's steady state amplifies rounding.
double g_condition(const SmithTaps& t) {
  double sum = 0.0, sum_abs = 0.0;
  for (double g : t.G) sum += g, sum_abs += std::abs(g);
  return sum_abs / std::abs(sum);
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

}  // namespace

TEST(SmithDesign, TwoDofLoopFromRIsTheDelayedRstLoop) {
  const TwoDofCase c = two_dof_case();
  ASSERT_EQ(c.s.d, 2);
  const SmithPredictor& p = c.s.predictor;
  ASSERT_TRUE(p.two_dof());
  // Analytic: the gang of six of u = Cr r - Dcs y around z^-d B/A.  Gyr num * want den =
  // want num * Gyr den coefficient by coefficient (relative to the coefficients' size).
  const GangOfSix loop = closed_loop(p.Cr(), p.Dcs(), c.Dd);
  const Polynomial lhs = loop.Gyr.num() * c.want.den(), rhs = c.want.num() * loop.Gyr.den();
  double diff = 0.0, scale = 0.0;
  for (int k = 0; k <= std::max(lhs.degree(), rhs.degree()); ++k) {
    diff = std::max(diff, std::abs(lhs.coeff(k) - rhs.coeff(k)));
    scale = std::max({scale, std::abs(lhs.coeff(k)), std::abs(rhs.coeff(k))});
  }
  EXPECT_LT(diff, 1e-9 * scale);
  // want is the delay-free RST loop (001 part 1) shifted by d = 2 samples, and the
  // predictor's structure (y_c = y + ym - ym_{k-d}, R u = T r - S y_c) simulates it.
  const TimeResponse yw = step(c.want, 100.0);
  const TimeResponse y0 = step(closed_loop(c.s.rst->controller, c.s.plant_z).Gyr, 100.0);
  ASSERT_EQ(yw.y.size(), static_cast<size_t>(kSamples));
  std::vector<double> shifted(kSamples, 0.0);
  for (int k = 2; k < kSamples; ++k) shifted[k] = y0.y[k - 2];
  EXPECT_LT(max_diff(yw.y, shifted), 1e-12);
  const std::vector<double> y = structural_step(p);
  EXPECT_LT(max_diff(y, yw.y), 1e-9);
  // Zero steady-state error: Gyr(1) = B(1) T(1)/(A(1) R(1) + B(1) S(1)) = T(1)/S(1) = 1.
  EXPECT_NEAR(p.R(1.0), 0.0, 1e-12);
  EXPECT_NEAR(p.T(1.0) / p.S(1.0), 1.0, 1e-9);
  EXPECT_NEAR(y.back(), 1.0, 1e-9);
}

// The tap form (control/smith.hpp) and the equivalent RST controller run the same law.  Both
// multiply the law by A, whose value near z = 1 is 1.7e-4 here while A S has coefficients of
// ~3e3: the sums of G and GT that set the steady state lose cond = sum|G_i| / |sum G_i| = 4e8
// times the double's epsilon, so these two realizations agree with the loop to ~1e-8 (the
// predictor's structure, above, to 4e-12).
TEST(SmithDesign, TwoDofTapFormSimulatesTheDesignedLoop) {
  const TwoDofCase c = two_dof_case();
  const SmithPredictor& p = c.s.predictor;
  const SmithTaps& t = c.s.taps;
  ASSERT_FALSE(t.GT.empty());
  EXPECT_EQ(t.GT_lag, p.R.degree() - p.T.degree());
  EXPECT_EQ(t.u_history(), p.A.degree() + p.R.degree() + p.d);
  const Polynomial AT = p.A * p.T;
  for (size_t i = 0; i < t.GT.size(); ++i) EXPECT_DOUBLE_EQ(t.GT[i], AT.coeffs()[i]);
  const double cond = g_condition(t);
  const TimeResponse yw = step(c.want, 100.0);
  const std::vector<double> y = tap_form_step(p, t);
  const Rst K = p.equivalent_rst();
  EXPECT_EQ(K.R.degree(), p.A.degree() + p.R.degree() + p.d);
  const TimeResponse yk = step(closed_loop(K, c.Dd).Gyr, 100.0);
  const double tol = std::numeric_limits<double>::epsilon() * cond;  // 8.8e-8 (measured:
  EXPECT_LT(max_diff(y, yw.y), tol);                                 // taps 9.7e-9,
  EXPECT_LT(max_diff(yk.y, yw.y), tol);                              // RST 2.4e-8)
  EXPECT_NEAR(y.back(), 1.0, tol);  // steady-state error zero to that precision (-9.3e-9)
}

// runtime::Smith with the r taps GT (what `twodof simulate` and codegen run for
// examples/001_smith_rst.toml) against the recurrence above, against runtime::Rst running
// equivalent_rst() (the former route) and against the designed loop: all within the floor
// eps cond = 8.8e-8 of the test above.
TEST(SmithDesign, TwoDofRuntimeRunsTheDesign) {
  const TwoDofCase c = two_dof_case();
  const SmithPredictor& p = c.s.predictor;
  runtime::Smith<double, 16, 32> C(smith_params(p));
  runtime::Rst<double, 8> K(equivalent_params(p));
  ASSERT_TRUE(C.status().ok() && K.status().ok()) << C.status().field << K.status().field;
  const LoopRun rt = runtime_step<double>(p, C, 0.0), rst = runtime_step<double>(p, K, 0.0);
  const std::vector<double> rec = tap_form_step(p, c.s.taps), want = step(c.want, 100.0).y;
  ASSERT_EQ(want.size(), rt.y.size());
  const double tol = std::numeric_limits<double>::epsilon() * g_condition(c.s.taps);
  const double d_rec = max_diff(rt.y, rec), d_rst = max_diff(rt.y, rst.y), d_want = max_diff(rt.y, want);
  std::printf("2DOF Smith (001_smith_rst) runtime::Smith y against the recurrence %.2g, runtime::Rst "
              "(equivalent_rst) %.2g (u %.2g), the design %.2g; floor %.2g\n",
              d_rec, d_rst, max_diff(rt.u, rst.u), d_want, tol);
  EXPECT_LT(d_rec, tol);
  EXPECT_LT(d_rst, tol);
  EXPECT_LT(d_want, tol);
  EXPECT_NEAR(rt.y.back(), 1.0, tol);
  EXPECT_NEAR(rt.u[0], p.T.leading(), 1e-12);  // u(0) = t0 = 0.8785
  EXPECT_FALSE(C.fault());
}

// The same loop in float and Q31 against double, with a load step of 0.1 at 50 s.  Q31:
// y_full_scale = 2 and the headroom rule (docs/runtime.md rule 4): the tap form's u_full_scale = 16384
// (|G_i| up to 4.8e3 times y_full_scale), the equivalent RST's 4096 (its delta form's T, S
// products up to 801 y_full_scale).
// The tap form's floor eps cond is 48 in float (4.0e8 x 1.2e-7): it deviates by more than the
// signal (docs/papers.md 001 part 3, "Runtime").  The equivalent RST in
// runtime::Rst runs in the delta form there (RstForm::automatic, runtime/rst.hpp), whose
// coefficients near z = 1 keep their digits: float within 1e-5 of double (it was 97 in the
// coefficient form), Q31 within 5e-2.
TEST(SmithDesign, TwoDofRuntimeFloatAndQ31DeviationFromDouble) {
  const TwoDofCase c = two_dof_case();
  const SmithPredictor& p = c.s.predictor;
  runtime::Smith<double, 16, 32> D(smith_params(p));
  runtime::Smith<float, 16, 32> F(smith_params(p));
  runtime::Smith<runtime::Q31, 16, 32> Q(smith_params(p, 2.0, 16384.0));
  runtime::Rst<float, 8> KF(equivalent_params(p));
  runtime::Rst<runtime::Q31, 8> KQ(equivalent_params(p, 2.0, 4096.0));
  ASSERT_TRUE(D.status().ok() && F.status().ok() && Q.status().ok() && KF.status().ok() && KQ.status().ok());
  const LoopRun d = runtime_step<double>(p, D, 0.1);
  const LoopRun f = runtime_step<float>(p, F, 0.1), q = runtime_step<runtime::Q31>(p, Q, 0.1, 2.0, 16384.0);
  const LoopRun kf = runtime_step<float>(p, KF, 0.1), kq = runtime_step<runtime::Q31>(p, KQ, 0.1, 2.0, 4096.0);
  std::printf("2DOF Smith (001_smith_rst) max |u - u_double|: float %.3g, Q31 %.3g; max |y - y_double|: "
              "float %.3g, Q31 %.3g (equivalent RST in runtime::Rst, %s form: float %.3g, Q31 %.3g)\n",
              max_diff(f.u, d.u), max_diff(q.u, d.u), max_diff(f.y, d.y), max_diff(q.y, d.y),
              runtime::to_string(KF.coeffs().form), max_diff(kf.y, d.y), max_diff(kq.y, d.y));
  EXPECT_GT(std::numeric_limits<float>::epsilon() * g_condition(c.s.taps), 1.0);
  EXPECT_GT(max_diff(f.y, d.y), 1.0);  // float: eps cond = 48
  // Q31 in the tap form within the headroom rule: measured 5.9e-2 (1.9e3 at u_full_scale 4096,
  // which broke the rule: the saturated G y products, not the conditioning, lost the loop)
  EXPECT_LT(max_diff(q.y, d.y), 0.2);
  EXPECT_GT(max_diff(q.y, d.y), max_diff(kq.y, d.y));
  EXPECT_EQ(KF.coeffs().form, runtime::RstForm::delta);
  EXPECT_EQ(KQ.coeffs().form, runtime::RstForm::delta);
  EXPECT_LT(max_diff(kf.y, d.y), 1e-5);  // measured 8.9e-7
  EXPECT_LT(max_diff(kq.y, d.y), 5e-2);  // measured 1.5e-2
  EXPECT_NEAR(d.y.back(), 1.0, 1e-3);  // double rejects the load
  EXPECT_FALSE(F.fault() || Q.fault() || KF.fault() || KQ.fault());
}

// The point of the reference filter: the 2DOF predictor's step response has the RST design's
// overshoot (4.26 %, docs/papers.md part 1), the 1DOF predictor (T replaced by S) does not.
TEST(SmithDesign, TwoDofKeepsTheRstOvershoot) {
  const TwoDofCase c = two_dof_case();
  const SmithPredictor& p = c.s.predictor;
  const Rst& inner = c.s.rst->controller;
  const SmithDesign one_dof =
      smith_design(c.s.plant_z, c.s.d, rst(inner.R, inner.S, inner.S, inner.Ts));
  ASSERT_FALSE(one_dof.predictor.two_dof());
  const TransferFunction Dcs1 = one_dof.predictor.Dcs();
  const GangOfSix two = closed_loop(p.Cr(), p.Dcs(), c.Dd), one = closed_loop(Dcs1, Dcs1, c.Dd);
  const StepInfo rst_free = stepinfo(closed_loop(inner, c.s.plant_z).Gyr);
  const StepInfo s2 = stepinfo(c.want), s1 = stepinfo(one.Gyr);
  EXPECT_NEAR(s2.overshoot, rst_free.overshoot, 1e-9);
  EXPECT_NEAR(s2.overshoot, 4.264, 0.5e-3);
  EXPECT_NEAR(s2.rise_time, rst_free.rise_time, 1e-9);
  EXPECT_NEAR(s1.overshoot, 10.347, 0.5e-3);
  EXPECT_GT(s1.overshoot, 2.0 * s2.overshoot);
  // The first control move: T(inf) = t0 = 0.8785 with T, s0 = 316.8 without.
  EXPECT_NEAR(step(two.Gur, 1.0).y[0], inner.T.leading(), 1e-9);
  EXPECT_NEAR(step(one.Gur, 1.0).y[0], inner.S.leading(), 1e-6);
  EXPECT_NEAR(s1.steady_state, 1.0, 1e-7);
  EXPECT_NEAR(s2.steady_state, 1.0, 1e-9);
}

// The T taps by hand (the case of tests/control/test_smith.cpp with a reference filter):
// A = z - 0.5, B = 0.5, R = 2 z - 2, S = 4 z - 2, T = 3 z - 1, d = 2.  R is made monic, so
// R = z - 1, S = 2 z - 1, T = 1.5 z - 0.5; GT = A T = 1.5 z^2 - 1.25 z + 0.25 at r lags
// nR - nT = 0, 1, 2; F, H, G as without T.  Equivalent RST: R' = z^2 (A R + B S) - B S =
// z^4 - 0.5 z^3 - z + 0.5, S' = z^2 A S, T' = z^2 A T.
TEST(SmithDesign, ReferenceTapsByHand) {
  const SmithPredictor p =
      smith_predictor({1.0, -0.5}, {0.5}, {2.0, -2.0}, {4.0, -2.0}, 2, 0.1, {3.0, -1.0});
  ASSERT_TRUE(p.two_dof());
  EXPECT_EQ(p.T, Polynomial({1.5, -0.5}));
  const SmithTaps t = smith_taps(p);
  EXPECT_EQ(t.GT, (std::vector<double>{1.5, -1.25, 0.25}));
  EXPECT_EQ(t.GT_lag, 0);
  EXPECT_EQ(t.G, (std::vector<double>{2.0, -2.0, 0.5}));
  EXPECT_EQ(t.F, (std::vector<double>{-0.5, 0.0}));
  EXPECT_EQ(t.H, (std::vector<double>{1.0, -0.5}));
  EXPECT_EQ(t.H_lag, 3);
  const Rst K = p.equivalent_rst();
  EXPECT_EQ(K.R, Polynomial({1.0, -0.5, 0.0, -1.0, 0.5}));
  EXPECT_EQ(K.S, Polynomial({2.0, -2.0, 0.5, 0.0, 0.0}));
  EXPECT_EQ(K.T, Polynomial({1.5, -1.25, 0.25, 0.0, 0.0}));
  // Without T the same predictor is the paper's 1DOF one: no r taps, Cr = Dcs.
  const SmithPredictor q = smith_predictor({1.0, -0.5}, {0.5}, {2.0, -2.0}, {4.0, -2.0}, 2, 0.1);
  EXPECT_FALSE(q.two_dof());
  EXPECT_TRUE(smith_taps(q).GT.empty());
  const std::complex<double> z(0.3, 0.8);
  EXPECT_NEAR(std::abs(q.Cr()(z) - q.Dcs()(z)), 0.0, 1e-12);
  // z^d A T / (z^d (A R + B S) - B S) at a point, against the formula.
  const std::complex<double> zd = z * z, A = z - 0.5, T = 1.5 * z - 0.5;
  const std::complex<double> den = zd * (z * z - 0.5 * z) - 0.5 * (2.0 * z - 1.0);
  EXPECT_NEAR(std::abs(p.Cr()(z) - zd * A * T / den), 0.0, 1e-12);
  // A non-causal reference filter is rejected, naming T.
  try {
    smith_predictor({1.0, -0.5}, {0.5}, {1.0, -1.0}, {2.0, -1.0}, 2, 0.1, {1.0, 0.0, 0.0});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("T:", 0), 0u) << e.what();
  }
}

// ---- runtime::SmithRst: the 2DOF predictor in its own structure (runtime/smith_rst.hpp) -------
// The model D1 = B/A on the applied u, the ring of its output, y_c = y + ym_k - ym_{k-d} and
// runtime::Rst on (r, y_c): no product by A, so none of the tap form's cond = 4.0e8.

namespace {

// A second plant, with another delay: 1.5 e^{-1.2 s}/((1 + 2 s)(1 + 0.5 s)) at Ts = 0.1 (d = 12),
// inner RST by pole placement (xi 0.8, w0 1 rad/s, fast pole -2, observer -6, one integrator):
// deg A = deg R = 2, the tap form's cond = 1.2e5.
SmithDesign second_plant_design() {
  RstSpec r;
  r.Ts = 0.1; r.xi = 0.8; r.w0 = 1.0; r.fast_pole = -2.0; r.observer_pole = -6.0; r.integrators = 1;
  return smith_design(TransferFunction(Polynomial{1.5}, Polynomial{2.0, 1.0} * Polynomial{0.5, 1.0}, 0.0, 1.2), r);
}

constexpr double kSecondPlantUFullScale = 64.0;

template <class T, int NA, int NR>
using SmithRstOf = runtime::SmithRst<T, NA, NR, 16>;

template <int NA, int NR>
runtime::SmithRstParams<NA, NR> structure_params(const SmithPredictor& p, double y_fs = 1.0, double u_fs = 1.0) {
  runtime::SmithRstParams<NA, NR> q = smith_rst_params<NA, NR>(p);
  q.y_full_scale = y_fs; q.u_full_scale = u_fs;
  return q;
}

double peak(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

struct StructureDeviation {
  double u_fs = 0.0;
  double f = 0.0, q = 0.0;    ///< largest |u - u_double| / peak |u_double|: float, Q31
  double fy = 0.0, qy = 0.0;  ///< largest |y - y_double|
  double q_final = 0.0, d_final = 0.0;  ///< y at the end: Q31, double
  /// The floors, relative to the peak |u|: the rounding of y_c (float epsilon, Q31's quantum of
  /// y_full_scale) amplified by the law's sum |s_i|, plus Q31's quantum of u_full_scale.
  double f_floor = 0.0, q_floor = 0.0;
};

// float and Q31 (full scales y_fs, u_fs; u_fs / 2 must break the headroom rule: the smallest
// power of two) against double over the unit step and a load step of 0.1 at sample 250, each
// closed around its own plant.
template <int NA, int NR>
StructureDeviation structure_deviation(const SmithPredictor& p, double y_fs, double u_fs) {
  StructureDeviation r;
  r.u_fs = u_fs;
  SmithRstOf<double, NA, NR> D(structure_params<NA, NR>(p));
  SmithRstOf<float, NA, NR> F(structure_params<NA, NR>(p));
  SmithRstOf<runtime::Q31, NA, NR> Q(structure_params<NA, NR>(p, y_fs, u_fs));
  EXPECT_TRUE(D.status().ok() && F.status().ok() && Q.status().ok()) << Q.status().field;
  EXPECT_STREQ((SmithRstOf<runtime::Q31, NA, NR>(structure_params<NA, NR>(p, y_fs, u_fs / 2)).status().field),
               "u_full_scale");
  const LoopRun d = runtime_step<double>(p, D, 0.1), f = runtime_step<float>(p, F, 0.1);
  const LoopRun q = runtime_step<runtime::Q31>(p, Q, 0.1, y_fs, u_fs);
  EXPECT_FALSE(D.fault() || F.fault() || Q.fault());
  r.f = max_diff(f.u, d.u) / peak(d.u);
  r.q = max_diff(q.u, d.u) / peak(d.u);
  r.fy = max_diff(f.y, d.y);
  r.qy = max_diff(q.y, d.y);
  r.q_final = q.y.back();
  r.d_final = d.y.back();
  double sum_s = 0.0;
  for (double c : p.S.coeffs()) sum_s += std::abs(c);
  r.f_floor = sum_s * std::numeric_limits<float>::epsilon() / peak(d.u);
  r.q_floor = (sum_s * y_fs + u_fs) * std::ldexp(1.0, -31) / peak(d.u);
  return r;
}

}  // namespace

// examples/001_smith_rst.toml's predictor in double: the designed loop z^-d B T/(A R + B S) and
// the structure written out (structural_step) to 1e-11; the tap form and the equivalent RST (the
// two double realizations before) differ from it by their own floor eps cond = 8.8e-8 (they
// multiply the law by A), not more; with a load step the three u agree to that floor too.
TEST(SmithDesign, TwoDofStructureRunsTheDesign) {
  const TwoDofCase c = two_dof_case();
  const SmithPredictor& p = c.s.predictor;
  SmithRstOf<double, 3, 3> C(structure_params<3, 3>(p));
  runtime::Smith<double, 16, 32> tap(smith_params(p));
  runtime::Rst<double, 8> K(equivalent_params(p));
  ASSERT_TRUE(C.status().ok()) << C.status().field;
  const LoopRun s = runtime_step<double>(p, C, 0.0);
  const std::vector<double> want = step(c.want, 100.0).y, rec = structural_step(p);
  const double floor = std::numeric_limits<double>::epsilon() * g_condition(c.s.taps);
  std::printf("2DOF Smith (001_smith_rst) runtime::SmithRst y against the design %.2g, the structure %.2g; "
              "u against the tap form %.2g, the equivalent RST %.2g (peak u %.3g, floor %.2g)\n",
              max_diff(s.y, want), max_diff(s.y, rec), max_diff(s.u, runtime_step<double>(p, tap, 0.0).u),
              max_diff(s.u, runtime_step<double>(p, K, 0.0).u), peak(s.u), floor);
  EXPECT_LT(max_diff(s.y, want), 1e-11);
  EXPECT_LT(max_diff(s.y, rec), 1e-11);
  EXPECT_NEAR(s.u[0], p.T.leading(), 1e-15);  // u(0) = t0 = 0.8785
  SmithRstOf<double, 3, 3> CL(structure_params<3, 3>(p));
  runtime::Smith<double, 16, 32> tapL(smith_params(p));
  runtime::Rst<double, 8> KL(equivalent_params(p));
  const LoopRun sl = runtime_step<double>(p, CL, 0.1), tl = runtime_step<double>(p, tapL, 0.1),
                kl = runtime_step<double>(p, KL, 0.1);
  EXPECT_LT(max_diff(sl.u, tl.u), floor * peak(sl.u));
  EXPECT_LT(max_diff(sl.u, kl.u), floor * peak(sl.u));
  EXPECT_NEAR(sl.y.back(), 1.0, 1e-3);  // the load being rejected (slowly: the design's observer)
}

// The same in float and Q31 (docs/runtime.md's table), step and load step.  Float: the tap form
// deviates by more than the signal (eps cond = 48), the structure by 2.0e-4 of the peak |u| in u
// and 3.4e-7 in y: at its floor, y_c's rounding times the law's sum |s_i| = 2196 (3.0e-4 of the
// peak; the law's own high-frequency gain, which any float realization pays).  Q31 at
// y_full_scale 4 (the model's products a_2 ym = 2.51 x 1.04 need more than 2) and u_full_scale
// 2048 (the smallest power of two the law's headroom rule allows): 4.6e-6 in u, 2.1e-6 in y, at
// its floor too, where the tap form needed 16384 and deviated by 5.9e-2 in y and the equivalent
// RST by 1.5e-2 (TwoDofRuntimeFloatAndQ31DeviationFromDouble above).
TEST(SmithDesign, TwoDofStructureFloatAndQ31DeviationFromDouble) {
  const TwoDofCase c = two_dof_case();
  const StructureDeviation r = structure_deviation<3, 3>(c.s.predictor, 4.0, 2048.0);
  std::printf("2DOF Smith (001_smith_rst) runtime::SmithRst max |u - u_double| / peak |u|: float %.2g (floor %.2g), "
              "Q31 %.2g (floor %.2g; y_full_scale 4, u_full_scale %g); max |y - y_double|: float %.2g, Q31 %.2g\n",
              r.f, r.f_floor, r.q, r.q_floor, r.u_fs, r.fy, r.qy);
  EXPECT_LT(r.f, 3.0 * r.f_floor);
  EXPECT_LT(r.q, 3.0 * r.q_floor);
  EXPECT_LT(r.fy, 1e-6);  // measured 3.4e-7
  EXPECT_LT(r.qy, 1e-5);  // measured 2.1e-6
  EXPECT_NEAR(r.q_final, r.d_final, 1e-5);
  EXPECT_NEAR(r.d_final, 1.0, 1e-3);  // the load's rejection is slow (the design's observer)
}

// The second plant (d = 12): double as the design and as the tap form (to its floor eps cond =
// 2.7e-11: 1.1e-12), float and Q31 (y_full_scale 2, u_full_scale 64) against double at their floors.
TEST(SmithDesign, TwoDofStructureOnASecondPlant) {
  const SmithDesign s = second_plant_design();
  const SmithPredictor& p = s.predictor;
  ASSERT_EQ(p.d, 12);
  ASSERT_TRUE(p.two_dof());
  SmithRstOf<double, 2, 2> C(structure_params<2, 2>(p));
  runtime::Smith<double, 16, 32> tap(smith_params(p));
  runtime::Rst<double, 16> K(equivalent_params<16>(p));
  ASSERT_TRUE(C.status().ok() && tap.status().ok() && K.status().ok());
  const Polynomial zd = Polynomial::monomial(p.d);
  const TransferFunction want(p.B * p.T, zd * (p.A * p.R + p.B * p.S), p.Ts);
  const LoopRun a = runtime_step<double>(p, C, 0.0), t = runtime_step<double>(p, tap, 0.0), k = runtime_step<double>(p, K, 0.0);
  const double floor = std::numeric_limits<double>::epsilon() * g_condition(s.taps);
  const StructureDeviation r = structure_deviation<2, 2>(p, 2.0, kSecondPlantUFullScale);
  std::printf("2DOF Smith (second plant, d = 12) runtime::SmithRst y against the design %.2g; u against the tap "
              "form %.2g, the equivalent RST %.2g (peak %.3g, floor %.2g); max |u - u_double| / peak |u|: float %.2g, "
              "Q31 %.2g (u_full_scale %g)\n",
              max_diff(a.y, step(want, 50.0).y), max_diff(a.u, t.u), max_diff(a.u, k.u), peak(a.u), floor, r.f, r.q, r.u_fs);
  std::printf("  floors: float %.2g, Q31 %.2g; max |y - y_double|: float %.2g, Q31 %.2g\n", r.f_floor, r.q_floor, r.fy, r.qy);
  EXPECT_LT(max_diff(a.y, step(want, 50.0).y), 1e-11);
  EXPECT_LT(max_diff(a.u, t.u), floor * peak(a.u));
  EXPECT_LT(max_diff(a.u, k.u), floor * peak(a.u));
  EXPECT_LT(r.f, 3.0 * r.f_floor);   // measured 3.8e-6, floor 5.5e-6
  EXPECT_LT(r.q, 10.0 * r.q_floor);  // measured 2.2e-7, floor 7.5e-8
  EXPECT_NEAR(r.q_final, r.d_final, 1e-5);
}
