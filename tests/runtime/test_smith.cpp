// tests/runtime/test_smith.cpp -- runtime::Smith (include/twodof/runtime/smith.hpp): the tap
// form u_k = -F.uF + H.uH + G.e of 001_7230bee9adfb29eb.txt part 3 on a ring buffer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <random>
#include <vector>

#include "twodof/runtime/smith.hpp"

using namespace twodof::runtime;

namespace {

// The paper's tap table (001_7230bee9adfb29eb.txt part 3, README digest): d = 10,
// F at u lags 1-5, H (printed x10) at u lags 11-15, G (printed x0.1) at e lags 0-5.
SmithParams<6> paper_taps() {
  SmithParams<6> p;
  const double F[] = {-3.21792, 3.88277, -2.00864, 0.28241, 0.06287};
  const double H[] = {0.36950, 0.54792, -1.64206, 0.53965, 0.19983};
  const double G[] = {1.00000, -4.15376, 6.84851, -5.59487, 2.26074, -0.36060};
  for (int i = 0; i < 5; ++i) { p.F[i] = {i + 1, F[i]}; p.H[i] = {11 + i, H[i] / 10.0}; }
  for (int i = 0; i < 6; ++i) p.G[i] = {i, G[i] / 0.1};
  p.nF = 5; p.nH = 5; p.nG = 6;
  p.Ts = 0.6;
  return p;
}

}  // namespace

// The ring buffer gives exactly the tap sum over a plain full history: with the anti-windup
// (the default) F on the past unsaturated outputs v and H on the applied u; without it both on
// the applied u (the paper's plain tap form).
TEST(RuntimeSmith, RingBufferEqualsFullHistory) {
  for (const bool aw : {true, false}) {
    SmithParams<6> p = paper_taps();
    p.anti_windup = aw;
    Smith<double, 6, 16> C(p);
    ASSERT_TRUE(C.status().ok());
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    std::vector<double> u, vs, e;
    for (int k = 0; k < 300; ++k) {
      const double r = uni(rng), y = uni(rng);
      e.push_back(r - y);
      const std::vector<double>& f = aw ? vs : u;
      double v = 0.0;
      for (int i = 0; i < p.nF; ++i) v += k - p.F[i].lag >= 0 ? -p.F[i].coef * f[k - p.F[i].lag] : 0.0;
      for (int i = 0; i < p.nH; ++i) v += k - p.H[i].lag >= 0 ? p.H[i].coef * u[k - p.H[i].lag] : 0.0;
      for (int i = 0; i < p.nG; ++i) v += k - p.G[i].lag >= 0 ? p.G[i].coef * e[k - p.G[i].lag] : 0.0;
      const double uc = C.compute(r, y);  // no limits: uc = v
      ASSERT_NEAR(uc, v, 1e-12 * (1.0 + std::fabs(v))) << k << (aw ? " anti-windup" : " plain");
      // an actuator that applies something else (0.01 keeps the plain form's recursion through
      // u bounded; with the anti-windup v recurs through A R + B S, the stable inner loop)
      const double ua = 0.01 * uc;
      u.push_back(ua);
      vs.push_back(uc);
      C.update(ua);
    }
  }
}

// A hand-derived case: plant 0.5/(z - 0.5) with d = 10 samples of dead time, inner PI
// Dc = (z - 0.5)/(z - 1) (cancels the plant pole).  Then A R + B S = (z - 0.5)(z - 0.5),
// B S = 0.5 (z - 0.5), A S = (z - 0.5)^2 (001 part 3), i.e. in z^-1 with the leading 1 off:
// F = {-1, 0.25}, H = {0.5, -0.25} at lags d+1, d+2, G = {1, -1, 0.25}.  The Smith loop's
// output is the delay-free loop's (0.5/(z - 0.5)) delayed by d: checked sample by sample.
TEST(RuntimeSmith, RemovesTheDeadTimeFromTheLoop) {
  const int d = 10;
  SmithParams<4> p;
  p.F[0] = {1, -1.0}; p.F[1] = {2, 0.25};
  p.H[0] = {d + 1, 0.5}; p.H[1] = {d + 2, -0.25};
  p.G[0] = {0, 1.0}; p.G[1] = {1, -1.0}; p.G[2] = {2, 0.25};
  p.nF = 2; p.nH = 2; p.nG = 3; p.Ts = 1.0;
  Smith<double, 4, 16> C(p);
  ASSERT_TRUE(C.status().ok());
  std::deque<double> line(d, 0.0);  // the plant's dead time
  double y = 0.0, yf = 0.0;          // Smith loop, delay-free reference loop
  std::vector<double> ys, yref;
  for (int k = 0; k < 80; ++k) {
    ys.push_back(y);
    yref.push_back(yf);
    const double u = C.compute(1.0, y);
    C.update(u);
    line.push_back(u);
    y = 0.5 * y + 0.5 * line.front();
    line.pop_front();
    yf = 0.5 * yf + 0.5 * 1.0;  // closed loop 0.5/(z - 0.5): y+ = 0.5 y + 0.5 r
  }
  for (int k = d; k < 80; ++k) ASSERT_NEAR(ys[k], yref[k - d], 1e-12) << k;
  EXPECT_NEAR(ys.back(), 1.0, 1e-9);
}

TEST(RuntimeSmith, ValidationAndGuards) {
  SmithParams<6> p = paper_taps();
  p.H[0].lag = 16;  // beyond the ring
  EXPECT_STREQ((Smith<double, 6, 16>(p).status().field), "H");
  p = paper_taps(); p.G[0].lag = -1;
  EXPECT_STREQ((Smith<double, 6, 16>(p).status().field), "G");
  p = paper_taps(); p.nF = 7;
  EXPECT_STREQ((Smith<double, 6, 16>(p).status().field), "nF");
  p = paper_taps(); p.u_min = -1.0; p.u_max = 1.0;
  Smith<double, 6, 16> C(p);
  double u = 0.0;
  for (int k = 0; k < 20; ++k) { u = C.compute(1.0, 0.0); ASSERT_LE(std::fabs(u), 1.0); C.update(u); }
  EXPECT_EQ(C.compute(1.0, std::numeric_limits<double>::quiet_NaN()), u);
  EXPECT_TRUE(C.fault());
  C.reset();
  EXPECT_FALSE(C.fault());
  p.u_full_scale = 128.0;  // Q31 headroom rule: the G taps (up to 68.5) times e within y_full_scale 1
  Smith<Q31, 6, 16> Q(p);  // and they fit a Q31Gain
  EXPECT_TRUE(Q.status().ok()) << Q.status().field;
}

namespace {
// The hand-derived predictor above (plant 0.5/(z - 0.5), d = 10, inner PI with integral action:
// 1 + sum F = sum H = 0.25), closed around that plant started at rest at y = 1 with u = 1 (the
// dead-time line full of 1); the outputs of n samples with reference 1.
std::vector<double> run_from_rest(Smith<double, 4, 16>& C, int n) {
  const int d = 10;
  std::deque<double> line(d, 1.0);
  double y = 1.0;
  std::vector<double> us;
  for (int k = 0; k < n; ++k) {
    const double u = C.compute(1.0, y);
    C.update(u);
    us.push_back(u);
    line.push_back(u);
    y = 0.5 * y + 0.5 * line.front();
    line.pop_front();
  }
  return us;
}
SmithParams<4> pi_predictor() {
  SmithParams<4> p;
  p.F[0] = {1, -1.0}; p.F[1] = {2, 0.25};
  p.H[0] = {11, 0.5}; p.H[1] = {12, -0.25};
  p.G[0] = {0, 1.0}; p.G[1] = {1, -1.0}; p.G[2] = {2, 0.25};
  p.nF = 2; p.nH = 2; p.nG = 3; p.Ts = 1.0;
  return p;
}
}  // namespace

// Issue 14: the initialised reset.  reset() leaves empty rings, so a predictor started on a
// plant at rest at y = 1 (u = 1) first pulls u away (the model's history says u was 0);
// reset(u0, r0, y0) fills the rings with that rest, and the loop stays there.
TEST(RuntimeSmith, ResetToStartsALoopAtRest) {
  Smith<double, 4, 16> C(pi_predictor());
  ASSERT_TRUE(C.status().ok());
  C.reset();
  double kick = 0.0;
  for (double u : run_from_rest(C, 40)) kick = std::fmax(kick, std::fabs(u - 1.0));
  C.reset(1.0, 1.0, 1.0);
  EXPECT_EQ(C.last_output(), 1.0);
  double dev = 0.0;
  for (double u : run_from_rest(C, 40)) dev = std::fmax(dev, std::fabs(u - 1.0));
  std::printf("start on a loop at rest (u = y = 1): reset() moves u by %.3g, reset(1, 1, 1) by %.3g\n", kick, dev);
  EXPECT_GT(kick, 0.1);
  EXPECT_LE(dev, 1e-12);
  // with limits below u0 the rings hold the applied (clamped) u, the v ring u0
  SmithParams<4> p = pi_predictor();
  p.u_max = 0.5;
  Smith<double, 4, 16> L(p);
  L.reset(1.0, 1.0, 1.0);
  EXPECT_EQ(L.last_output(), 0.5);
}

// Issue 14: retune and the shadow set.  At rest the rings hold signals, so a new law with
// integral action (G x 1.2, the F and H of the same inner loop) continues from the output: no
// correction is needed (runtime::Rst's partial sums needed one, test_rst.cpp).  Invalid taps
// are refused and change nothing.
TEST(RuntimeSmith, RetuneAtRestIsBumpless) {
  Smith<double, 4, 16> C(pi_predictor());
  run_from_rest(C, 5);
  C.reset(1.0, 1.0, 1.0);
  run_from_rest(C, 30);
  SmithParams<4> q = pi_predictor();
  for (int i = 0; i < q.nG; ++i) q.G[i].coef *= 1.2;
  Smith<double, 4, 16> D = C;
  ASSERT_TRUE(C.retune(q).ok());
  ASSERT_TRUE(D.stage(q).ok());
  EXPECT_STREQ(D.stage(q).field, "stage");  // a second set before the swap
  EXPECT_TRUE(D.apply_staged());
  EXPECT_FALSE(D.apply_staged());
  const std::vector<double> a = run_from_rest(C, 40), b = run_from_rest(D, 40);
  for (int k = 0; k < 40; ++k) {
    EXPECT_NEAR(a[k], 1.0, 1e-12) << k;
    EXPECT_EQ(a[k], b[k]) << k;
  }
  SmithParams<4> bad = q;
  bad.G[0].lag = 16;  // beyond the ring
  EXPECT_STREQ(C.retune(bad).field, "G");
  EXPECT_EQ(run_from_rest(C, 1)[0], run_from_rest(D, 1)[0]);  // the refused set changed nothing
}
