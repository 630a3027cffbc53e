// src/codegen/q31_scaling.cpp -- include/twodof/codegen/q31_scaling.hpp.
#include "twodof/codegen/q31_scaling.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace twodof::codegen {
namespace {

// The power of two at or above x (x > 0).
double pow2_at_or_above(double x) {
  int e = 0;
  const double f = std::frexp(x, &e);  // x = f 2^e, 0.5 <= f < 1
  return f == 0.5 ? x : std::ldexp(1.0, e);
}

std::string number(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

}  // namespace

Q31Scaling q31_scaling(runtime::Pid2Params p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale) {
  if (r.size() != y.size() || r.size() != ua.size() || r.empty())
    throw std::invalid_argument("loop: r, y and u_a must be non-empty and of equal length");
  p.y_full_scale = p.u_full_scale = 1.0;  // double: physical units
  runtime::Pid2<double> C(p);
  if (!C.status().ok()) throw std::invalid_argument(std::string(C.status().field) + ": " + C.status().problem);
  const runtime::Pid2Coeffs<double>& k = C.coeffs();
  Q31Scaling s;
  const auto peak = [&s](double x, const char* what) {
    if (std::fabs(x) > s.u_peak) { s.u_peak = std::fabs(x); s.u_peak_of = what; }
  };
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r[i]) || !std::isfinite(y[i]) || !std::isfinite(ua[i]))
      throw std::invalid_argument("loop: a recorded sample is not finite (an unstable loop)");
    s.y_peak = std::max({s.y_peak, std::fabs(r[i]), std::fabs(y[i])});
    // the terms and partial sums of v in the order the Q31 code adds them (each saturates)
    const double c0r = k.c0 * r[i], c1y = k.c1 * y[i], xi = C.integral_state(), w = C.filter_state();
    peak(c0r, "c0 r");
    peak(c1y, "c1 y");
    peak(c0r - c1y, "c0 r - c1 y");
    peak(c0r - c1y + xi, "c0 r - c1 y + x_i");
    peak(xi, "x_i");
    peak(w, "w");
    const double u = C.compute(r[i], y[i]);
    peak(C.unsaturated_output(), "v");
    peak(u, "u");
    C.update(ua[i]);
    peak(C.integral_state(), "x_i");
    peak(C.filter_state(), "w");
  }
  if (std::isfinite(p.u_min)) peak(p.u_min, "limit");
  if (std::isfinite(p.u_max)) peak(p.u_max, "limit");
  s.headroom = std::max({std::fabs(k.c0), std::fabs(k.c1), std::fabs(k.wr) + std::fabs(k.wy)});
  s.y_full_scale = y_full_scale > 0.0 ? y_full_scale : pow2_at_or_above(s.y_peak > 0.0 ? kQ31Margin * s.y_peak : 1.0);
  const double by_peak = s.u_peak > 0.0 ? kQ31Margin * s.u_peak : 1.0;
  const double by_headroom = s.headroom * s.y_full_scale;
  s.headroom_governs = by_headroom > by_peak;
  s.u_full_scale = pow2_at_or_above(s.headroom_governs ? by_headroom : by_peak);
  return s;
}

Q31ScaleCheck check_full_scales(const Q31Scaling& need, double y_full_scale, double u_full_scale) {
  Q31ScaleCheck c;
  const auto judge = [&c](const char* field, double given, double peak, const std::string& of, double needed) {
    if (!c.field.empty()) return;
    if (given < peak) {
      c = {field, "the loop's peak " + number(peak) + of + " exceeds it (" + number(given) +
                      "): the Q31 code would saturate; needs >= " + number(needed), true};
    } else if (given < kQ31Margin * peak) {
      c = {field, number(given) + " holds the loop's peak " + number(peak) + of + " without the margin of " +
                      number(kQ31Margin) + " (codegen would use " + number(needed) + ")", false};
    }
  };
  // what codegen computes for y (need.y_full_scale is the given one when one was given)
  judge("y_full_scale", y_full_scale, need.y_peak, " (|r|, |y|)",
        pow2_at_or_above(need.y_peak > 0.0 ? kQ31Margin * need.y_peak : 1.0));
  judge("u_full_scale", u_full_scale, need.u_peak, " (" + need.u_peak_of + ")", need.u_full_scale);
  return c;
}

std::string scaling_note(const Q31Scaling& s, bool y_given, bool u_given) {
  std::string n = "Q31 full scales: y_full_scale ";
  n += y_given ? "given" : "computed from the loop's peak |r|, |y| = " + number(s.y_peak);
  n += "; u_full_scale ";
  if (u_given) n += "given";
  else if (s.headroom_governs) n += "computed from the headroom rule, " + number(s.headroom) + " y_full_scale (the loop's peak " + number(s.u_peak) + " in " + s.u_peak_of + ")";
  else n += "computed from the loop's peak " + number(s.u_peak) + " in " + s.u_peak_of;
  return n + (y_given && u_given ? "" : " (the power of two at or above " + number(kQ31Margin) + " times it; [simulation] run in double)");
}

}  // namespace twodof::codegen
