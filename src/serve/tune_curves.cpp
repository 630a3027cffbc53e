// The tuner's curves; conventions in twodof/serve/tune_curves.hpp.
#include "twodof/serve/tune_curves.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "twodof/report/decimate.hpp"
#include "twodof/report/results.hpp"

namespace twodof::serve {
namespace {

using nlohmann::json;

/// v with the digits a plot of a signal spanning `span` needs: rounded to a multiple of
/// 10^(floor(log10 span) - 4), at least 1e4 steps over the span (a 0.02 px step on a 208 px
/// plot; the page's plots are SVG, so a zoomed page still shows no steps).  nlohmann prints
/// the shortest form that reads back as the rounded value.  Non-finite: null.
json plot_number(double v, double span) {
  if (!std::isfinite(v)) return nullptr;
  if (!(span > 0.0) || !std::isfinite(span)) span = v != 0.0 ? std::abs(v) : 1.0;
  const int decimals = std::max(0, 4 - static_cast<int>(std::floor(std::log10(span))));
  char buf[48];
  if (decimals > 30) std::snprintf(buf, sizeof buf, "%.6g", v);
  else std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return std::strtod(buf, nullptr);
}

/// 6 significant digits (the numbers beside the curves); non-finite: null.
json rounded(double v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return std::strtod(buf, nullptr);
}

/// max - min of the finite values (0 when there are none).
double span_of(const std::vector<double>& v) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return hi >= lo ? hi - lo : 0.0;
}

bool all_finite(const std::vector<const std::vector<double>*>& signals) {
  for (const auto* s : signals)
    for (double v : *s)
      if (!std::isfinite(v)) return false;
  return true;
}

/// The samples a plot needs (tune_curves.hpp "Curves for a plot"): x_px is each sample's
/// horizontal position in pixels of the plot (non-decreasing), px_per_unit[s] the vertical
/// pixels per unit of signal s.  Every sample farther than tolerance_px (vertically, in any
/// signal) from the line through its neighbours is kept: report::significance, the exact
/// Ramer-Douglas-Peucker result.  When that leaves more than max_per_column samples per
/// pixel column (noise, a fast oscillation) or a signal is not finite, the bucket extrema per
/// pixel column of those (report/decimate.hpp: first, last, minimum and maximum of every
/// signal, the first non-finite one) are kept instead: the plot then shows the same pixels.
std::vector<std::size_t> plotted_samples(const std::vector<double>& x_px,
                                         const std::vector<const std::vector<double>*>& signals,
                                         const std::vector<double>& px_per_unit, const CurveAxes& axes) {
  constexpr double max_per_column = 4.0;
  std::vector<std::size_t> keep;
  const bool finite = all_finite(signals);
  if (finite) {
    std::vector<double> scales;  // units per pixel
    for (double p : px_per_unit) scales.push_back(p > 0.0 && std::isfinite(p) ? 1.0 / p : 0.0);
    const std::vector<double> sig = report::significance(x_px, signals, scales);
    for (std::size_t i = 0; i < sig.size(); ++i)
      if (sig[i] > axes.tolerance_px) keep.push_back(i);
  } else {
    for (std::size_t i = 0; i < x_px.size(); ++i) keep.push_back(i);
  }
  if (finite && static_cast<double>(keep.size()) <= max_per_column * axes.plot_width_px) return keep;
  std::vector<long> column(keep.size());
  std::vector<std::vector<double>> v(signals.size(), std::vector<double>(keep.size()));
  std::vector<const std::vector<double>*> vp;
  for (std::size_t k = 0; k < keep.size(); ++k) column[k] = static_cast<long>(std::floor(x_px[keep[k]]));
  for (std::size_t s = 0; s < signals.size(); ++s) {
    for (std::size_t k = 0; k < keep.size(); ++k) v[s][k] = (*signals[s])[keep[k]];
    vp.push_back(&v[s]);
  }
  std::vector<std::size_t> out;
  for (std::size_t k : report::bucket_extrema(column, vp)) out.push_back(keep[k]);
  return out;
}

/// Pixels per unit of a signal drawn over the plot's height (its own span: the page's axis
/// spans at least that, so the tolerance holds in pixels of the page).
double px_per_unit(const std::vector<double>& v, double height_px) {
  const double s = span_of(v);
  return s > 0.0 ? height_px / s : 0.0;
}

json plotted_json(const std::vector<double>& v, const std::vector<std::size_t>& keep, double span) {
  json a = json::array();
  for (std::size_t i : keep) a.push_back(plot_number(v[i], span));
  return a;
}

json step_json(const std::optional<sim::StepResponse>& r, const std::string& error, bool with_r,
               const CurveAxes& axes) {
  if (!r) return {{"error", error}};
  const sim::TimeSeries& s = r->series;
  std::vector<const std::vector<double>*> signals = {&s.y, &s.u};
  if (with_r) signals.push_back(&s.r);
  std::vector<double> x_px(s.size()), scale;
  for (std::size_t i = 0; i < s.size(); ++i) x_px[i] = s.t[i] / axes.horizon * axes.plot_width_px;
  for (const auto* v : signals) scale.push_back(px_per_unit(*v, axes.plot_height_px));
  const std::vector<std::size_t> keep = plotted_samples(x_px, signals, scale, axes);
  json j = {{"t", plotted_json(s.t, keep, axes.horizon)},
            {"y", plotted_json(s.y, keep, span_of(s.y))},
            {"u", plotted_json(s.u, keep, span_of(s.u))}};
  if (with_r) j["r"] = plotted_json(s.r, keep, span_of(s.r));
  return j;
}

template <class F>
std::optional<sim::StepResponse> simulated(F&& f, std::string& error) {
  try {
    return f();
  } catch (const std::domain_error& e) {  // the signals left the finite range: unstable
    error = e.what();
    return std::nullopt;
  }
}

json frequency_json(const TuneCurves& c, const CurveAxes& axes) {
  const std::vector<double>& w = c.sensitivity.w;
  const std::vector<const std::vector<double>*> signals = {&c.loop.mag_db, &c.loop.phase_deg,
                                                           &c.sensitivity.S_db, &c.sensitivity.T_db};
  std::vector<double> x_px(w.size()), scale;
  const double l0 = std::log10(axes.w_lo), l1 = std::log10(axes.w_hi);
  for (std::size_t i = 0; i < w.size(); ++i) x_px[i] = (std::log10(w[i]) - l0) / (l1 - l0) * axes.plot_width_px;
  for (const auto* v : signals) scale.push_back(px_per_unit(*v, axes.plot_height_px));
  const std::vector<std::size_t> keep = plotted_samples(x_px, signals, scale, axes);
  json wj = json::array();
  for (std::size_t i : keep) wj.push_back(plot_number(w[i], w[i]));  // 5 digits on a log axis
  return {{"w", wj},
          {"L_db", plotted_json(c.loop.mag_db, keep, span_of(c.loop.mag_db))},
          {"L_deg", plotted_json(c.loop.phase_deg, keep, span_of(c.loop.phase_deg))},
          {"S_db", plotted_json(c.sensitivity.S_db, keep, span_of(c.sensitivity.S_db))},
          {"T_db", plotted_json(c.sensitivity.T_db, keep, span_of(c.sensitivity.T_db))}};
}

json nyquist_json(const NyquistCurve& n, const CurveAxes& axes) {
  // A parametric curve, drawn in the page's smallest window (nyquist_window units over the
  // plot's height: every window is at least that large, so the pixels below are at most the
  // page's).  First the runs of consecutive points in one cell of half a pixel keep only their
  // ends (a delay's spiral around the origin, hundreds of points within a pixel or two), then
  // RDP with the sample's index as the parameter (the error at equal parameter bounds the
  // distance to the chord).
  const double ppu = axes.plot_height_px / axes.nyquist_window;
  const std::size_t m = n.re.size();
  const std::vector<const std::vector<double>*> signals = {&n.re, &n.im};
  std::vector<std::size_t> keep;
  if (all_finite(signals)) {
    const auto cell = [&](std::size_t i) {
      return std::pair<double, double>{std::floor(2.0 * ppu * n.re[i]), std::floor(2.0 * ppu * n.im[i])};
    };
    std::vector<std::size_t> ends;
    for (std::size_t i = 0; i < m; ++i)
      if (i == 0 || i + 1 == m || cell(i) != cell(i - 1) || cell(i) != cell(i + 1)) ends.push_back(i);
    std::vector<double> p(ends.size()), re(ends.size()), im(ends.size());
    for (std::size_t k = 0; k < ends.size(); ++k)
      p[k] = static_cast<double>(ends[k]), re[k] = n.re[ends[k]], im[k] = n.im[ends[k]];
    const std::vector<double> sig = report::significance(p, {&re, &im}, {1.0 / ppu, 1.0 / ppu});
    for (std::size_t k = 0; k < sig.size(); ++k)
      if (sig[k] > axes.tolerance_px) keep.push_back(ends[k]);
  } else {
    for (std::size_t i = 0; i < m; ++i) keep.push_back(i);
  }
  json re = json::array(), im = json::array();
  for (std::size_t i : keep) {
    re.push_back(plot_number(n.re[i], std::max(1.0, std::abs(n.re[i]))));
    im.push_back(plot_number(n.im[i], std::max(1.0, std::abs(n.im[i]))));
  }
  return {{"re", re}, {"im", im}, {"min_distance", rounded(n.min_distance)},
          {"w_min_distance", rounded(n.w_min_distance)}};
}

}  // namespace

CurveAxes session_axes(double horizon, double Ts) {
  if (!(horizon > 0.0) || !std::isfinite(horizon))
    throw std::invalid_argument("horizon: must be positive and finite");
  if (!(Ts > 0.0) || !std::isfinite(Ts)) throw std::invalid_argument("Ts: must be positive and finite");
  CurveAxes a;
  a.horizon = horizon;
  a.w_lo = 0.1 / horizon;
  a.w_hi = M_PI / Ts;
  if (!(a.w_hi > a.w_lo)) a.w_lo = a.w_hi / 1000.0;
  return a;
}

TuneCurves tune_curves(const AnyController& c, const TransferFunction& P, const LoopRun& run,
                       const CurveAxes& axes) {
  if (!(run.Ts > 0.0)) throw std::invalid_argument("Ts: must be positive");
  TuneCurves out;
  out.setpoint = simulated([&] { return sim::sampled_step(c, P, run.Ts, run.discretization, axes.horizon); },
                           out.setpoint_error);
  out.load = simulated([&] { return sim::sampled_load_step(c, P, run.Ts, run.discretization, axes.horizon); },
                       out.load_error);
  // the loop as it will run (a discrete controller at its own Ts)
  const Sampling s = sample_time(c) > 0.0 ? Sampling{} : Sampling{run.Ts, run.discretization};
  out.sensitivity = report::sensitivity_curves("", c, P, axes.w_lo, axes.w_hi, axes.frequencies, s);
  const LinearLoop loop = linear_loops(c, P, s).front();
  const TransferFunction L = loop.L();
  out.loop = bode(L, out.sensitivity.w);
  out.nyquist = nyquist(L, out.sensitivity.w.front(), out.sensitivity.w.back(), axes.nyquist_points);
  return out;
}

json curves_json(const TuneCurves& c, const CurveAxes& axes) {
  json j;
  j["setpoint"] = step_json(c.setpoint, c.setpoint_error, true, axes);
  j["load"] = step_json(c.load, c.load_error, false, axes);
  j["frequency"] = frequency_json(c, axes);
  j["nyquist"] = nyquist_json(c.nyquist, axes);
  return j;
}

json curve_metrics_json(const TuneCurves& c) {
  return {{"setpoint", c.setpoint ? report::metrics_json(c.setpoint->metrics) : json(nullptr)},
          {"load", c.load ? report::metrics_json(c.load->metrics) : json(nullptr)}};
}

}  // namespace twodof::serve
