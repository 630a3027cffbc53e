// tests/serve/test_tune_curves.cpp -- serve/tune_curves.hpp: the curves the page draws keep
// what its plots can show.  Against the full runs of the same library calls: every dropped
// sample lies within tolerance_px (in pixels of a plot spanning the signal) of the line
// through the kept ones, the peaks and the jump of u are kept, the kept samples are exact
// samples, and each number carries no more digits than 1e-4 of its signal's span needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "twodof/serve/tune_curves.hpp"

namespace {

using namespace twodof;
using nlohmann::json;

std::vector<double> numbers(const json& a) {
  std::vector<double> v;
  for (const auto& x : a) v.push_back(x.get<double>());
  return v;
}

double span_of(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

double quantum_of(double span) { return std::pow(10.0, std::floor(std::log10(span)) - 4.0); }

/// The index of the full-run sample at x (the kept x are rounded: the nearest one).
std::size_t index_of(const std::vector<double>& full_x, double x) {
  const auto it = std::lower_bound(full_x.begin(), full_x.end(), x);
  std::size_t i = static_cast<std::size_t>(it - full_x.begin());
  if (i == full_x.size() || (i > 0 && std::abs(full_x[i - 1] - x) < std::abs(full_x[i] - x))) --i;
  return i;
}

/// Checks one plotted signal against its full run: kept samples are samples (their x rounded
/// by at most x_quantum), values rounded to the signal's quantum, every sample within the
/// tolerance of the line through the kept ones (so the peaks too), first and last kept.
void expect_plotted(const std::vector<double>& full_x, const std::vector<double>& full_v, const json& kept_x,
                    const json& kept_v, double x_quantum, const serve::CurveAxes& axes, const char* what) {
  SCOPED_TRACE(what);
  const std::vector<double> kx = numbers(kept_x), kv = numbers(kept_v);
  ASSERT_EQ(kx.size(), kv.size());
  ASSERT_GE(kx.size(), 2u);
  const double span = span_of(full_v);
  const double q = quantum_of(span > 0.0 ? span : std::max(std::abs(full_v[0]), 1e-300));  // a constant: its own size
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < kx.size(); ++k) {
    idx.push_back(index_of(full_x, kx[k]));
    EXPECT_LE(std::abs(full_x[idx.back()] - kx[k]), 0.5 * x_quantum * (1 + 1e-9)) << k;
    EXPECT_NEAR(kv[k], full_v[idx.back()], 0.5 * q * (1 + 1e-9)) << k;
    EXPECT_NEAR(kv[k] / q, std::round(kv[k] / q), 1e-6) << "digits of " << kv[k];
    if (k > 0) EXPECT_GT(idx[k], idx[k - 1]) << "in order, each once";
  }
  EXPECT_EQ(idx.front(), 0u);
  EXPECT_EQ(idx.back(), full_x.size() - 1);
  // every sample within tolerance_px of the drawn line (plus the rounding of the kept values)
  const double tol = axes.tolerance_px * span / axes.plot_height_px + q;
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < idx.size(); ++k)
    for (std::size_t i = idx[k]; i <= idx[k + 1]; ++i) {
      const double dx = full_x[idx[k + 1]] - full_x[idx[k]];
      const double f = dx > 0.0 ? (full_x[i] - full_x[idx[k]]) / dx : 0.0;
      worst = std::max(worst, std::abs(full_v[i] - (kv[k] + f * (kv[k + 1] - kv[k]))));
    }
  EXPECT_LE(worst, tol);
  const auto [lo, hi] = std::minmax_element(full_v.begin(), full_v.end());
  EXPECT_NEAR(*std::max_element(kv.begin(), kv.end()), *hi, tol) << "the peak, to the tolerance";
  EXPECT_NEAR(*std::min_element(kv.begin(), kv.end()), *lo, tol) << "the minimum, to the tolerance";
}

TEST(TuneCurves, KeepWhatThePlotShowsWithTheDigitsItNeeds) {
  // 1/(s + 1)^3 with a PID whose derivative acts on the setpoint (c = 1): u jumps at t = 0
  const TransferFunction P = tf({1.0}, {1.0, 3.0, 3.0, 1.0});
  const AnyController C = Pid2{2.0, 1.0, 1.5, 0.1, 0.6, 1.0};
  const serve::LoopRun run{0.01, Method::tustin};
  const serve::CurveAxes axes = serve::session_axes(30.0, run.Ts);
  const serve::TuneCurves c = serve::tune_curves(C, P, run, axes);
  const json j = serve::curves_json(c, axes);
  ASSERT_TRUE(c.setpoint && c.load);
  const sim::TimeSeries& sp = c.setpoint->series;
  ASSERT_EQ(sp.size(), 3001u);
  const double tq = quantum_of(axes.horizon);
  expect_plotted(sp.t, sp.y, j["setpoint"]["t"], j["setpoint"]["y"], tq, axes, "setpoint y");
  expect_plotted(sp.t, sp.u, j["setpoint"]["t"], j["setpoint"]["u"], tq, axes, "setpoint u");
  expect_plotted(sp.t, sp.r, j["setpoint"]["t"], j["setpoint"]["r"], tq, axes, "setpoint r");
  const sim::TimeSeries& ld = c.load->series;
  expect_plotted(ld.t, ld.y, j["load"]["t"], j["load"]["y"], tq, axes, "load y");
  expect_plotted(ld.t, ld.u, j["load"]["t"], j["load"]["u"], tq, axes, "load u");
  // a smooth response needs far fewer samples than the 3001 of the run or the plot's columns
  EXPECT_LT(j["setpoint"]["t"].size(), 300u);
  EXPECT_LT(j["load"]["t"].size(), 300u);
  EXPECT_EQ(j["setpoint"]["t"][1].get<double>(), run.Ts);  // the jump of u (D on r): both of its sides

  // frequency curves on log10 w: kept frequencies are grid points to 5 significant digits
  const std::vector<double>& w = c.sensitivity.w;
  std::vector<double> lw, klw;
  for (double x : w) lw.push_back(std::log10(x));
  for (double x : numbers(j["frequency"]["w"])) klw.push_back(std::log10(x));
  const json kw = klw;
  expect_plotted(lw, c.loop.mag_db, kw, j["frequency"]["L_db"], 2.0 * 0.5e-4 / std::log(10.0), axes, "|L|");
  expect_plotted(lw, c.loop.phase_deg, kw, j["frequency"]["L_deg"], 2.0 * 0.5e-4 / std::log(10.0), axes, "phase");
  expect_plotted(lw, c.sensitivity.S_db, kw, j["frequency"]["S_db"], 2.0 * 0.5e-4 / std::log(10.0), axes, "|S|");
  expect_plotted(lw, c.sensitivity.T_db, kw, j["frequency"]["T_db"], 2.0 * 0.5e-4 / std::log(10.0), axes, "|T|");
  EXPECT_LT(j["frequency"]["w"].size(), w.size());

  // Nyquist: the kept point closest to -1 is the curve's closest approach, to the tolerance
  const std::vector<double> re = numbers(j["nyquist"]["re"]), im = numbers(j["nyquist"]["im"]);
  ASSERT_EQ(re.size(), im.size());
  EXPECT_LE(re.size(), c.nyquist.re.size());
  double closest = HUGE_VAL, full_closest = HUGE_VAL;
  for (std::size_t i = 0; i < re.size(); ++i) closest = std::min(closest, std::hypot(1.0 + re[i], im[i]));
  for (std::size_t i = 0; i < c.nyquist.re.size(); ++i)
    full_closest = std::min(full_closest, std::hypot(1.0 + c.nyquist.re[i], c.nyquist.im[i]));
  EXPECT_NEAR(closest, full_closest, axes.tolerance_px * axes.nyquist_window / axes.plot_height_px + 2e-4);
  EXPECT_NEAR(j["nyquist"]["min_distance"].get<double>(), c.nyquist.min_distance, 1e-6 * c.nyquist.min_distance);
}

TEST(TuneCurves, ADivergedRunIsItsErrorNotACurve) {
  const TransferFunction P = tf({1.0}, {1.0, 3.0, 3.0, 1.0});
  const AnyController C = Pid2{1000.0, 0.0, 0.0, 0.0, 1.0, 1.0};  // ultimate gain 8: poles at Re s > 4
  const serve::LoopRun run{0.01, Method::tustin};
  const serve::CurveAxes axes = serve::session_axes(400.0, run.Ts);
  const serve::TuneCurves c = serve::tune_curves(C, P, run, axes);
  EXPECT_FALSE(c.setpoint);
  const json j = serve::curves_json(c, axes);
  ASSERT_TRUE(j["setpoint"].contains("error"));
  EXPECT_EQ(j["setpoint"]["error"], c.setpoint_error);
  EXPECT_FALSE(c.setpoint_error.empty());
  EXPECT_THROW(serve::session_axes(0.0, 0.01), std::invalid_argument);
  EXPECT_THROW(serve::session_axes(1.0, -1.0), std::invalid_argument);
}

}  // namespace
