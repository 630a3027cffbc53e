// tests/design/test_h2hinf_pi.cpp -- design/h2hinf_pi.hpp and design/spectral_factor.hpp
// (003_16b843c326634719.txt): spectral factors, Theorem 1, the sweep's kernel against the
// analysis layer's norms, and the bad inputs.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "twodof/analysis/norms.hpp"
#include "twodof/design/h2hinf_pi.hpp"
#include "twodof/design/spectral_factor.hpp"

namespace twodof {
namespace {

TransferFunction plant() { return tf({1.0}, {1.0, 5.0, 8.0, 4.0}); }
TransferFunction load_path() { return tf({1.0, 3.0}, {1.0, 5.0, 8.0, 4.0}); }

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no throw";
}

// f(s) = (s + 1)(s^2 + s + 4): p = f f~ must give f back (LHP roots, positive leading).
TEST(SpectralFactor, RecoversAHurwitzFactor) {
  const Polynomial f = Polynomial({1.0, 1.0}) * Polynomial({1.0, 1.0, 4.0});
  const Polynomial g = spectral_factor(para_square(f));
  EXPECT_TRUE(approx_equal(g, f, 1e-10)) << g.str();
  // A right-half-plane factor gives the same para-square: the factor is its mirror.
  const Polynomial h = Polynomial({1.0, -1.0}) * Polynomial({1.0, 1.0, 4.0});
  EXPECT_TRUE(approx_equal(spectral_factor(para_square(h)), f, 1e-10));
}

TEST(SpectralFactor, RejectsNonSquares) {
  EXPECT_NE(error_of([] { spectral_factor(Polynomial({1.0, 1.0, 1.0})); }).find("even"),
            std::string::npos);
  // -s^2 + 1 = 1 + w^2 on the axis is fine; s^2 + 1 = 1 - w^2 changes sign.
  EXPECT_NO_THROW(spectral_factor(Polynomial({-1.0, 0.0, 1.0})));
  EXPECT_NE(error_of([] { spectral_factor(Polynomial({1.0, 0.0, 1.0})); }).find("p:"),
            std::string::npos);
}

// Theorem 1 (eq 35-36): 1 + k2^2 P1~ P1 = nA nA~ / (den den~) with nA from the Riccati
// solution; compare with the root-based factor of den den~ + k2^2 num num~.
TEST(SpectralFactor, Theorem1RiccatiMatchesRoots) {
  const ChoParkGains g{5.4, 5.6, 3.1};  // Table 1, alpha = 0.3
  // P1 = P0 (Kwp s + Ki)/(Kup s + Ki)
  const Polynomial num = Polynomial({1.0, 3.0}) * Polynomial({g.Kwp, g.Ki});
  const Polynomial den = Polynomial({1.0, 5.0, 8.0, 4.0}) * Polynomial({g.Kup, g.Ki});
  const double k2 = 1.0;
  const Polynomial nA = spectral_factor_riccati(num, den, k2);
  const Polynomial dm = den.monic(), nm = num * (1.0 / den.leading());
  const Polynomial ref = spectral_factor(para_square(dm) + k2 * k2 * para_square(nm));
  EXPECT_TRUE(approx_equal(nA, ref.monic(), 1e-8)) << nA.str() << " vs " << ref.str();
  EXPECT_NE(error_of([&] { spectral_factor_riccati(den, num, 1.0); }).find("strictly proper"),
            std::string::npos);
  EXPECT_NE(error_of([&] { spectral_factor_riccati(num, den, -1.0); }).find("k2"),
            std::string::npos);
}

// The sweep's allocation-free E2 kernel agrees with the analysis layer's h2norm (through
// h2hinf_E2) on every reported row, and Einf with hinfnorm_polynomial of the factor.
TEST(H2HinfPi, SweepRowsAgreeWithTheReferenceNorms) {
  H2HinfPiOptions opt;
  opt.alphas = {0.0, 0.3, 1.0};
  const H2HinfPiResult r = h2hinf_pi(plant(), load_path(), opt);
  for (const auto* rows : {&r.grid, &r.exact}) {
    for (const TradeoffRow& row : *rows) {
      EXPECT_NEAR(row.E2, h2hinf_E2(plant(), load_path(), row.gains, 1.0), 1e-9 * row.E2);
      EXPECT_NEAR(row.Einf, h2hinf_Einf(plant(), load_path(), row.gains, 1.0), 1e-9 * row.Einf);
    }
  }
  // The canonical controller: Kp = Kwp, b = Kup/Kwp.
  EXPECT_DOUBLE_EQ(r.controller.Kp, r.chosen.Kwp);
  EXPECT_DOUBLE_EQ(r.controller.Ki, r.chosen.Ki);
  EXPECT_DOUBLE_EQ(r.controller.b, r.chosen.Kup / r.chosen.Kwp);
}

// |G(jw)|^2 = |Ru(jw)|^2 + k2^2 |Rw(jw)|^2 for the spectral factor (eq 24, 34), k2 = 2.
TEST(H2HinfPi, SpectralFactorIdentity) {
  const ChoParkGains g{4.6, 5.1, 2.9};
  const TransferFunction G = h2hinf_spectral_factor(plant(), load_path(), g, 2.0);
  const TransferFunction Ru = h2hinf_Ru(plant(), g), Rw = h2hinf_Rw(plant(), load_path(), g);
  for (double w : {0.0, 0.3, 1.0, 2.0, 7.0, 40.0}) {
    const std::complex<double> s(0.0, w);
    const double lhs = std::norm(G(s)), rhs = std::norm(Ru(s)) + 4.0 * std::norm(Rw(s));
    EXPECT_NEAR(lhs, rhs, 1e-10 * rhs) << w;
  }
}

// Issue 10: 1/(s + 1) and 1/(s - 1) got "the Routh-Hurwitz region is empty" and
// 1/(s (0.5 s + 1)) "8e+18 grid points": their regions (dc = s^2 + (1 + Kwp) s + Ki,
// s^2 + (Kwp - 1) s + Ki, s^3 + 2 s^2 + 2 Kwp s + 2 Ki by Routh: Kwp > -1; Kwp > 1;
// 0 < Ki < 2 Kwp, all with Ki > 0) are unbounded.  The search is limited to
// Kwp^2 + (Ki/w_max)^2 <= Kmax^2, Kmax = 1/|P(j w_max)|, w_max = 4 w_P (w_P = 1, 1, 2):
//  * 1/(s + 1): Kmax = |4j + 1| = sqrt(17); the box -1 < Kwp < sqrt(17), Ki up to the
//    ellipse's top w_max Kmax = 4 sqrt(17) (at Kwp = 0 > -1);
//  * 1/(s - 1): Kmax = sqrt(17); Kwp > 1 cuts the ellipse's top at Ki = 4 sqrt(17 - 1) = 16;
//  * 1/(s (0.5 s + 1)) = 2/(s (s + 2)): Kmax = 8 |8j + 2|/2 = 4 sqrt(68); Ki = 2 Kwp meets the
//    ellipse at Kwp^2 (1 + 4/64) = Kmax^2, Kwp = 32, Ki = 64.
TEST(H2HinfPi, UnboundedRegionsAreSearchedWithinTheBandwidthLimit) {
  struct Case {
    TransferFunction P;
    double w_max, Kmax, Kwp_min, Kwp_max, Ki_max;
  };
  const double r17 = std::sqrt(17.0);
  const Case cases[] = {
      {tf({1.0}, {1.0, 1.0}), 4.0, r17, -1.0, r17, 4.0 * r17},
      {tf({1.0}, {1.0, -1.0}), 4.0, r17, 1.0, r17, 16.0},
      {tf({1.0}, {0.5, 1.0, 0.0}), 8.0, 4.0 * std::sqrt(68.0), 0.0, 4.0 * std::sqrt(68.0), 64.0},
  };
  for (const Case& c : cases) {
    const PiRegionBox box = h2hinf_region_box(c.P);
    EXPECT_TRUE(box.limited);
    EXPECT_NEAR(box.w_max, c.w_max, 1e-12);
    EXPECT_NEAR(box.Kmax, c.Kmax, 1e-12 * c.Kmax);
    EXPECT_NEAR(box.Kwp_min, c.Kwp_min, 1e-4);
    EXPECT_NEAR(box.Kwp_max, c.Kwp_max, 1e-4 * c.Kwp_max);
    EXPECT_NEAR(box.Ki_max, c.Ki_max, 1e-4 * c.Ki_max);
    H2HinfPiOptions o;
    o.alphas = {0.0, 0.2, 0.5, 1.0};
    const H2HinfPiResult r = h2hinf_pi(c.P, c.P, o);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings[0].find("bandwidth limit"), std::string::npos) << r.warnings[0];
    EXPECT_NE(r.warnings[0].find("w_max = " + std::to_string(static_cast<int>(c.w_max))),
              std::string::npos) << r.warnings[0];
    for (const auto* rows : {&r.grid, &r.exact}) {
      for (const TradeoffRow& row : *rows) {
        // Stabilizing: the roots of dc = s d0 + n (Kwp s + Ki) (the lti layer's, not Routh).
        const Polynomial dc = Polynomial({1.0, 0.0}) * c.P.den() +
                              c.P.num() * Polynomial({row.gains.Kwp, row.gains.Ki});
        for (const auto& z : dc.roots()) EXPECT_LT(z.real(), 0.0) << row.alpha;
        // Within the limit: the loop gain at w_max is at most 1.
        const std::complex<double> jw(0.0, c.w_max);
        EXPECT_LE(std::abs(c.P(jw) * (row.gains.Kwp + row.gains.Ki / jw)), 1.0 + 1e-9) << row.alpha;
        EXPECT_TRUE(std::isfinite(row.E2) && std::isfinite(row.Einf));
      }
    }
    EXPECT_TRUE(std::isfinite(r.controller.Kp));
  }
  // max_bandwidth sets w_max; a bounded region inside the limit is not limited.
  EXPECT_DOUBLE_EQ(h2hinf_region_box(tf({1.0}, {1.0, 1.0}), 2.0).w_max, 2.0);
  EXPECT_FALSE(h2hinf_region_box(plant()).limited);
  EXPECT_NE(error_of([] { h2hinf_region_box(tf({1.0}, {1.0, 1.0}), -1.0); }).find("max_bandwidth"),
            std::string::npos);
  // 1/((s - 1)(s + 10)) needs Kwp > 10 (dc = s^3 + 9 s^2 + (Kwp - 10) s + Ki); at
  // max_bandwidth = 0.1 the limit leaves Kwp < |(0.1j - 1)(0.1j + 10)| = 10.05: no grid point.
  H2HinfPiOptions o;
  o.max_bandwidth = 0.1;
  const std::string e = error_of([&] { h2hinf_pi(tf({1.0}, {1.0, 9.0, -10.0}), tf({1.0}, {1.0, 9.0, -10.0}), o); });
  EXPECT_EQ(e.rfind("max_bandwidth: no grid point", 0), 0u) << e;
}

// Issue 10 / the trial's finding 3: 1/(s + 1)^8 gave "1.59521e+08 grid points" (the box took
// the D-decomposition curve's far branches, Ki up to 1e30, that bound no stable gains).  Its
// region is -1 < Kwp < 1/cos(pi/8)^8 = 1.883984 (the curve crosses Ki = 0 at w = tan(pi/8)),
// 0 < Ki <= 0.3100013 (max of Re(-jw (1 + jw)^8) for 0 < w < tan(pi/8): numpy, 2e6 points).
TEST(H2HinfPi, EighthOrderLagRegionIsTheBoundedOne) {
  const TransferFunction P = tf({1.0}, {1.0, 8.0, 28.0, 56.0, 70.0, 56.0, 28.0, 8.0, 1.0});
  const PiRegionBox box = h2hinf_region_box(P);
  EXPECT_FALSE(box.limited);
  EXPECT_NEAR(box.Kwp_min, -1.0, 1e-4);
  EXPECT_NEAR(box.Kwp_max, 1.0 / std::pow(std::cos(std::acos(-1.0) / 8.0), 8), 1e-5);
  EXPECT_NEAR(box.Ki_max, 0.3100013, 1e-6);
  const H2HinfPiResult r = h2hinf_pi(P, P);
  // The region is 3 grid steps high: said so.
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("fewer than 10 steps"), std::string::npos) << r.warnings[0];
  EXPECT_TRUE(h2hinf_stable(P, r.chosen.Kwp, r.chosen.Ki));
}

// The sweep visits the grid coarse to fine (a coarse grid, a descent, a flood fill of the
// points within max alpha of min E2): a row must not depend on which other alphas are asked
// for (they change the flood's extent), and the single-alpha runs of the tuner must give the
// rows of the full table exactly.
TEST(H2HinfPi, GridRowsDoNotDependOnTheOtherAlphas) {
  const H2HinfPiResult all = h2hinf_pi(plant(), load_path());
  for (std::size_t k : {0u, 3u, 10u}) {
    H2HinfPiOptions o;
    o.alphas = {all.grid[k].alpha};
    o.refine = false;
    const H2HinfPiResult one = h2hinf_pi(plant(), load_path(), o);
    EXPECT_EQ(one.E2_min_grid, all.E2_min_grid) << k;
    EXPECT_EQ(one.grid[0].gains.Kup, all.grid[k].gains.Kup) << k;
    EXPECT_EQ(one.grid[0].gains.Kwp, all.grid[k].gains.Kwp) << k;
    EXPECT_EQ(one.grid[0].gains.Ki, all.grid[k].gains.Ki) << k;
    EXPECT_EQ(one.grid[0].Einf, all.grid[k].Einf) << k;
  }
}

void expect_same_design(const H2HinfPiResult& a, const H2HinfPiResult& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.region.Kwp_min, b.region.Kwp_min);
  EXPECT_EQ(a.region.Kwp_max, b.region.Kwp_max);
  EXPECT_EQ(a.region.Ki_max, b.region.Ki_max);
  EXPECT_EQ(a.region.w_max, b.region.w_max);
  EXPECT_EQ(a.region.limited, b.region.limited);
  EXPECT_EQ(a.E2_min_grid, b.E2_min_grid);
  EXPECT_EQ(a.E2_min_exact, b.E2_min_exact);
  ASSERT_EQ(a.grid.size(), b.grid.size());
  ASSERT_EQ(a.exact.size(), b.exact.size());
  const auto same_rows = [](const std::vector<TradeoffRow>& x, const std::vector<TradeoffRow>& y) {
    for (std::size_t k = 0; k < x.size(); ++k) {
      EXPECT_EQ(x[k].alpha, y[k].alpha) << k;
      EXPECT_EQ(x[k].gains.Kup, y[k].gains.Kup) << k;
      EXPECT_EQ(x[k].gains.Kwp, y[k].gains.Kwp) << k;
      EXPECT_EQ(x[k].gains.Ki, y[k].gains.Ki) << k;
      EXPECT_EQ(x[k].E2, y[k].E2) << k;
      EXPECT_EQ(x[k].Einf, y[k].Einf) << k;
    }
  };
  same_rows(a.grid, b.grid);
  same_rows(a.exact, b.exact);
  EXPECT_EQ(a.knee, b.knee);
  EXPECT_EQ(a.controller.Kp, b.controller.Kp);
  EXPECT_EQ(a.controller.Ki, b.controller.Ki);
  EXPECT_EQ(a.controller.b, b.controller.b);
  EXPECT_EQ(a.warnings, b.warnings);
}

// A tuner redesigns the same problem with other alphas (or k2): the grid's E2 quadratics
// (pass 1) are kept by P, P0, k1, resolution and max_bandwidth (keep_grid).  The kept result
// must equal the fresh one exactly, a point must not be computed twice, and any change of
// the inputs they depend on must compute them again.  (A plant no other test designs, so
// that what is kept is only this test's.)
TEST(H2HinfPi, KeptGridGivesTheFreshDesign) {
  const TransferFunction P = tf({2.0}, {1.0, 6.0, 11.0, 6.0}), P0 = tf({1.0, 2.0}, {1.0, 6.0, 11.0, 6.0});
  const auto design = [&](H2HinfPiOptions o, bool keep) {
    o.keep_grid = keep;
    return h2hinf_pi(P, P0, o);
  };
  H2HinfPiOptions o;
  o.alphas = {0.2};
  const H2HinfPiResult fresh02 = design(o, false);
  const H2HinfPiResult first = design(o, true);
  expect_same_design(first, fresh02, "alpha 0.2, first");
  EXPECT_GT(fresh02.evaluated_grid_points, 100u);
  EXPECT_EQ(first.evaluated_grid_points, fresh02.evaluated_grid_points);  // nothing kept yet
  const H2HinfPiResult again = design(o, true);
  expect_same_design(again, fresh02, "alpha 0.2, again");
  EXPECT_EQ(again.evaluated_grid_points, 0u);
  o.alphas = {0.1};  // a smaller flood: every point it visits is kept
  const H2HinfPiResult smaller = design(o, true);
  expect_same_design(smaller, design(o, false), "alpha 0.1");
  EXPECT_EQ(smaller.evaluated_grid_points, 0u);
  o.alphas = {0.8};  // a larger one: only the points beyond the kept ones are computed
  const H2HinfPiResult fresh08 = design(o, false), larger = design(o, true);
  expect_same_design(larger, fresh08, "alpha 0.8");
  EXPECT_GT(larger.evaluated_grid_points, 0u);
  EXPECT_LT(larger.evaluated_grid_points, fresh08.evaluated_grid_points);
  o.k2 = 3.0;  // Einf's weight: E2 does not depend on it
  const H2HinfPiResult k2 = design(o, true);
  expect_same_design(k2, design(o, false), "k2 3");
  EXPECT_EQ(k2.evaluated_grid_points, 0u);
  EXPECT_NE(k2.grid[0].Einf, larger.grid[0].Einf);
  o.k2 = 1.0;
  o.k1 = 2.0;  // E2's weight: everything again
  const H2HinfPiResult fresh_k1 = design(o, false), k1 = design(o, true);
  expect_same_design(k1, fresh_k1, "k1 2");
  EXPECT_EQ(k1.evaluated_grid_points, fresh_k1.evaluated_grid_points);
  o.k1 = 1.0;
  o.resolution = 0.2;
  const H2HinfPiResult fresh_res = design(o, false), res = design(o, true);
  expect_same_design(res, fresh_res, "resolution 0.2");
  EXPECT_EQ(res.evaluated_grid_points, fresh_res.evaluated_grid_points);
  o.resolution = 0.1;
  o.max_bandwidth = 20.0;  // the box and the limit
  const H2HinfPiResult fresh_bw = design(o, false), bw = design(o, true);
  expect_same_design(bw, fresh_bw, "max_bandwidth 20");
  EXPECT_EQ(bw.evaluated_grid_points, fresh_bw.evaluated_grid_points);
  o.max_bandwidth = 0.0;
  const TransferFunction P2 = tf({2.5}, {1.0, 6.0, 11.0, 6.0});  // another plant
  o.keep_grid = true;
  const H2HinfPiResult other = h2hinf_pi(P2, P0, o);
  o.keep_grid = false;
  const H2HinfPiResult other_fresh = h2hinf_pi(P2, P0, o);
  expect_same_design(other, other_fresh, "another plant");
  EXPECT_EQ(other.evaluated_grid_points, other_fresh.evaluated_grid_points);
  // Only the last two problems are kept: the first one, four problems ago, is computed again.
  const H2HinfPiResult back = design(o, true);
  expect_same_design(back, fresh08, "the first problem again");
  EXPECT_EQ(back.evaluated_grid_points, fresh08.evaluated_grid_points);
}

TEST(H2HinfPi, BadInputsNameTheArgument) {
  const TransferFunction P = plant(), P0 = load_path();
  // A zero at s = 0 cancels the integrator (section II).
  const std::string z = error_of([&] { h2hinf_pi(tf({1.0, 0.0}, {1.0, 5.0, 8.0, 4.0}), P0); });
  EXPECT_NE(z.find("P: has a zero at s = 0"), std::string::npos) << z;
  // No PI stabilizes 1/(s - 1)^3 (dc = s (s-1)^3 + Kwp s + Ki misses the s^3, s^2 signs).
  const std::string e = error_of([&] { h2hinf_pi(tf({1.0}, {1.0, -3.0, 3.0, -1.0}), P0); });
  EXPECT_NE(e.find("region is empty"), std::string::npos) << e;
  H2HinfPiOptions o;
  o.k1 = -1.0;
  EXPECT_NE(error_of([&] { h2hinf_pi(P, P0, o); }).find("k1"), std::string::npos);
  o = {};
  o.k2 = std::nan("");
  EXPECT_NE(error_of([&] { h2hinf_pi(P, P0, o); }).find("k2"), std::string::npos);
  o = {};
  o.alphas = {};
  EXPECT_NE(error_of([&] { h2hinf_pi(P, P0, o); }).find("alphas"), std::string::npos);
  o.alphas = {0.0, -0.1};
  EXPECT_NE(error_of([&] { h2hinf_pi(P, P0, o); }).find("alphas"), std::string::npos);
  o = {};
  o.resolution = 0.0;
  EXPECT_NE(error_of([&] { h2hinf_pi(P, P0, o); }).find("resolution"), std::string::npos);
  o.resolution = 1e-4;
  EXPECT_NE(error_of([&] { h2hinf_pi(P, P0, o); }).find("resolution"), std::string::npos);
  // Improper / delayed plants.
  EXPECT_NE(error_of([&] { h2hinf_pi(tf({1.0, 1.0}, {1.0, 2.0}), P0); }).find("strictly proper"),
            std::string::npos);
  EXPECT_NE(error_of([&] { h2hinf_pi(P.with_delay(0.1), P0); }).find("dead time"),
            std::string::npos);
  // A load path with its own unstable pole cannot be rejected.
  EXPECT_NE(error_of([&] { h2hinf_pi(P, tf({1.0}, {1.0, -1.0})); }).find("P0"),
            std::string::npos);
  // Unstable gains: E2 and Einf are infinite -> domain_error.
  EXPECT_THROW(h2hinf_E2(P, P0, {1.0, 40.0, 1.0}, 1.0), std::domain_error);
  EXPECT_THROW(h2hinf_Einf(P, P0, {1.0, 1.0, 20.0}, 1.0), std::domain_error);
  EXPECT_THROW(to_pid2({1.0, 0.0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace twodof
