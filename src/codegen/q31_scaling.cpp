// src/codegen/q31_scaling.cpp -- include/twodof/codegen/q31_scaling.hpp.  One algorithm,
// scale_loop(): replay a double controller on the recorded loop, take the peak of everything
// the Q31 code holds, and pick the full scales.  What the code holds is the controller's: a
// probe per controller (Pid2Probe, RstProbe, SwitchingPiProbe, SmithProbe) runs the runtime's
// double controller one sample and reports each product, partial sum and state in the order
// the Q31 code forms them (runtime/pid2.hpp, rst.hpp, switching_pi.hpp, smith.hpp; the emitter
// repeats those operations, c_codegen.cpp).
#include "twodof/codegen/q31_scaling.hpp"

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "runtime_params.hpp"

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

void require_ok(const runtime::Status& s) {
  if (!s.ok()) throw std::invalid_argument(std::string(s.field) + ": " + s.problem);
}

// The peaks of a loop, on the input side (units of y_full_scale) and the output side (units of
// u_full_scale), each with what set it.
class Peaks {
 public:
  explicit Peaks(Q31Scaling& s) : s_(s) {}
  void y(double x, const char* what) {
    if (std::fabs(x) > s_.y_peak) { s_.y_peak = std::fabs(x); s_.y_peak_of = what; }
  }
  void u(double x, const char* what) {
    if (std::fabs(x) > s_.u_peak) { s_.u_peak = std::fabs(x); s_.u_peak_of = what; }
  }
  void limits(double u_min, double u_max) {
    if (std::isfinite(u_min)) u(u_min, "u_min");
    if (std::isfinite(u_max)) u(u_max, "u_max");
  }

 private:
  Q31Scaling& s_;
};

// The one algorithm.  Probe: constants(Peaks&) (the limits and other fixed values the code
// holds), sample(r, y, u_a, Peaks&) (one compute() and update() of the double controller, with
// every quantity the Q31 code holds reported), headroom() (h, u per unit of y).
template <class Probe>
Q31Scaling scale_loop(Probe& c, const std::vector<double>& r, const std::vector<double>& y,
                      const std::vector<double>& ua, double y_full_scale) {
  if (r.size() != y.size() || r.size() != ua.size() || r.empty())
    throw std::invalid_argument("loop: r, y and u_a must be non-empty and of equal length");
  Q31Scaling s;
  s.y_peak_of = "|r|, |y|";
  Peaks pk(s);
  c.constants(pk);
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r[i]) || !std::isfinite(y[i]) || !std::isfinite(ua[i]))
      throw std::invalid_argument("loop: a recorded sample is not finite (an unstable loop)");
    pk.y(r[i], "|r|, |y|");
    pk.y(y[i], "|r|, |y|");
    c.sample(r[i], y[i], ua[i], pk);
  }
  s.headroom = c.headroom();
  s.y_full_scale = y_full_scale > 0.0 ? y_full_scale : pow2_at_or_above(s.y_peak > 0.0 ? kQ31Margin * s.y_peak : 1.0);
  const double by_peak = s.u_peak > 0.0 ? kQ31Margin * s.u_peak : 1.0;
  const double by_headroom = s.headroom * s.y_full_scale;
  s.headroom_governs = by_headroom > by_peak;
  s.u_full_scale = pow2_at_or_above(s.headroom_governs ? by_headroom : by_peak);
  return s;
}

// runtime::Pid2: v = c0 r - c1 y + x_i + w, each partial sum saturating in Q31.
class Pid2Probe {
 public:
  explicit Pid2Probe(runtime::Pid2Params p) : p_(physical(p)), C_(p_) { require_ok(C_.status()); }
  void constants(Peaks& pk) const { pk.limits(p_.u_min, p_.u_max); }
  void sample(double r, double y, double ua, Peaks& pk) {
    const runtime::Pid2Coeffs<double>& k = C_.coeffs();
    const double c0r = k.c0 * r, c1y = k.c1 * y, xi = C_.integral_state(), w = C_.filter_state();
    pk.u(c0r, "c0 r");
    pk.u(c1y, "c1 y");
    pk.u(c0r - c1y, "c0 r - c1 y");
    pk.u(c0r - c1y + xi, "c0 r - c1 y + x_i");
    pk.u(xi, "x_i");
    pk.u(w, "w");
    pk.u(C_.compute(r, y), "u");
    pk.u(C_.unsaturated_output(), "v");
    C_.update(ua);
    pk.u(C_.integral_state(), "x_i");
    pk.u(C_.filter_state(), "w");
  }
  double headroom() const {
    const runtime::Pid2Coeffs<double>& k = C_.coeffs();
    return std::max({std::fabs(k.c0), std::fabs(k.c1), std::fabs(k.wr) + std::fabs(k.wy)});
  }

 private:
  static runtime::Pid2Params physical(runtime::Pid2Params p) {
    p.y_full_scale = p.u_full_scale = 1.0;  // double: physical units
    return p;
  }
  runtime::Pid2Params p_;
  runtime::Pid2<double> C_;
};

// runtime::Rst in the realization of the Q31 code: compute() v = (t0 r + s0 y) + p_1;
// update() the coefficient form's p_j = ((((p_{j+1} + t_j r) + s_j y) + ao_j v) + g_j u_a), or
// the delta form's x_j += ((((D x_{j+1} + t_j r) + s_j y) + r_j v) + g_j e_w), e_w = u_a - v.
template <int N>
class RstProbe {
 public:
  explicit RstProbe(const runtime::RstParams<N>& p) : p_(physical(p)), C_(p_) { require_ok(C_.status()); }
  void constants(Peaks& pk) const { pk.limits(p_.u_min, p_.u_max); }
  void sample(double r, double y, double ua, Peaks& pk) {
    const runtime::RstCoeffs<double, N>& k = C_.coeffs();
    const bool delta = k.form == runtime::RstForm::delta;
    const double t0r = k.t[0] * r, s0y = k.ms[0] * y;
    pk.u(t0r, "t_0 r");
    pk.u(s0y, "s_0 y");
    pk.u(t0r + s0y, "t_0 r + s_0 y");
    pk.u(C_.compute(r, y), "u");
    const double v = C_.unsaturated_output(), ew = ua - v;
    pk.u(v, "v");
    if (delta) pk.u(ew, "e_w = u_a - v");
    for (int j = 1; j <= N; ++j) {
      const double tr = k.t[j] * r, sy = k.ms[j] * y, av = k.mao[j] * v, gw = k.g[j] * (delta ? ew : ua);
      pk.u(tr, "t_j r");
      pk.u(sy, "s_j y");
      pk.u(av, "a_j v");
      pk.u(gw, delta ? "g_j e_w" : "g_j u_a");
      double a = tr;
      if (j < N) {
        const double next = delta ? k.dl * C_.state(j + 1) : C_.state(j + 1);
        pk.u(next, delta ? "D x_{j+1}" : "p_{j+1}");
        a = next + tr;
        pk.u(a, delta ? "D x_{j+1} + t_j r" : "p_{j+1} + t_j r");
      }
      const char* sum = delta ? "a partial sum of x_j's increment" : "a partial sum of p_j";
      a = a + sy;
      pk.u(a, sum);
      a = a + av;
      pk.u(a, sum);
      a = a + gw;
      pk.u(a, sum);
    }
    C_.update(ua);
    for (int j = 1; j <= N; ++j) pk.u(C_.state(j), delta ? "x_j" : "p_j");
  }
  double headroom() const { return runtime::rst_headroom<double, N>(C_.coeffs()); }

 private:
  static runtime::RstParams<N> physical(runtime::RstParams<N> p) {
    p.form = runtime::rst_form<runtime::Q31, N>(p);  // the Q31 code's realization
    p.y_full_scale = p.u_full_scale = 1.0;
    return p;
  }
  runtime::RstParams<N> p_;
  runtime::Rst<double, N> C_;
};

// runtime::SwitchingPi: e = r - y, v = (k1 e + x1) + (k2 gamma y + x2); a bumpless band
// change first moves x1 by k2 (s_old - s); update() x1 += b1 e (+ ar (u_a - v)), x2 += b2 s.
class SwitchingPiProbe {
 public:
  explicit SwitchingPiProbe(runtime::SwitchingPiParams p) : p_(physical(p)), C_(p_) { require_ok(C_.status()); }
  void constants(Peaks& pk) const {
    pk.limits(p_.u_min, p_.u_max);
    pk.y(p_.gamma1, "|gamma1|");
    pk.y(p_.gamma2, "|gamma2|");
  }
  void sample(double r, double y, double ua, Peaks& pk) {
    const runtime::SwitchingPiCoeffs<double>& k = C_.coeffs();
    const double e = r - y;
    pk.y(e, "|r - y|");
    pk.u(C_.compute(r, y), "u");
    const int g = C_.gamma();
    const double s = g > 0 ? y : (g < 0 ? -y : 0.0), x1 = C_.integral_state(), x2 = C_.g2_integral_state();
    if (g != gamma_ && started_ && k.band_switch == runtime::BandSwitch::bumpless) {
      pk.u(k.k2 * s_, "k2 gamma y");
      pk.u(k.k2 * s_ - k.k2 * s, "k2 (s_old - s)");
    }
    const double v = C_.unsaturated_output();
    pk.u(k.k1 * e, "k1 e");
    pk.u(k.k1 * e + x1, "k1 e + x1");
    pk.u(k.k2 * s, "k2 gamma y");
    pk.u(k.k2 * s + x2, "k2 gamma y + x2");
    pk.u(x1, "x1");
    pk.u(x2, "x2");
    pk.u(v, "v");
    const double inc = k.b1 * e;
    pk.u(inc, "b1 e");
    pk.u(x1 + inc, "x1 + b1 e");
    // back-calculation in force (runtime update(): clamping in an outer band under restart)
    if (k.anti_windup == runtime::AntiWindup::back_calculation && !(g != 0 && k.band_switch == runtime::BandSwitch::restart)) {
      pk.u(ua - v, "u_a - v");
      pk.u(k.ar * (ua - v), "ar (u_a - v)");
    }
    pk.u(k.b2 * s, "b2 gamma y");
    C_.update(ua);
    pk.u(C_.integral_state(), "x1");
    pk.u(C_.g2_integral_state(), "x2");
    gamma_ = g; s_ = s; started_ = true;
  }
  double headroom() const { return std::max(std::fabs(C_.coeffs().k1), std::fabs(C_.coeffs().k2)); }

 private:
  static runtime::SwitchingPiParams physical(runtime::SwitchingPiParams p) {
    p.y_full_scale = p.u_full_scale = 1.0;
    return p;
  }
  runtime::SwitchingPiParams p_;
  runtime::SwitchingPi<double> C_;
  int gamma_ = 0;
  double s_ = 0.0;
  bool started_ = false;
};

// runtime::Smith's tap form: v = sum of the non-zero taps in the runtime's order, -F on the
// past v (anti-windup; else on u_a), H on the past u_a, then GT on r and -G on y (2DOF) or G on
// e (1DOF), each partial sum saturating in Q31.  The double controller runs without limits,
// so that its output is v (the limits change neither its rings nor its v: update() stores the
// recorded u_a and v); the terms are read from the loop's histories (before the start: rest,
// as reset() fills the rings).
class SmithProbe {
 public:
  explicit SmithProbe(const SmithRuntimeParams& sp) : sp_(sp) {
    int max_lag = 0;
    std::unique_ptr<detail::SmithParamsMax> p = detail::smith_params(sp, max_lag);
    p->y_full_scale = p->u_full_scale = 1.0;
    p->u_min = -HUGE_VAL;
    p->u_max = HUGE_VAL;
    C_ = std::make_unique<detail::SmithMax>(*p);
    require_ok(C_->status());
  }
  void constants(Peaks& pk) const { pk.limits(sp_.u_min, sp_.u_max); }
  void sample(double r, double y, double ua, Peaks& pk) {
    const bool two = !sp_.GT.empty();
    rh_.push_back(r);
    xh_.push_back(two ? y : r - y);
    if (!two) pk.y(r - y, "|r - y|");
    const double v = C_->compute(r, y);
    // sample i's value at lag L: x(i - L) (r, x: stored up to i; u_a, v: up to i - 1, L >= 1)
    const std::size_t i = rh_.size() - 1;
    double acc = 0.0;
    const auto taps = [&](const std::vector<runtime::SmithTap>& list, double sign, const std::vector<double>& h,
                          const char* what) {
      for (const runtime::SmithTap& t : list) {
        if (t.coef == 0.0) continue;  // the runtime keeps the non-zero taps only
        const std::size_t lag = static_cast<std::size_t>(t.lag);
        const double term = sign * t.coef * (lag <= i ? h[i - lag] : 0.0);
        pk.u(term, what);
        acc = acc + term;
        pk.u(acc, "a partial sum of v");
      }
    };
    taps(sp_.F, -1.0, sp_.anti_windup ? vh_ : uh_, "an F tap times v or u_a");
    taps(sp_.H, 1.0, uh_, "an H tap times u_a");
    if (two) taps(sp_.GT, 1.0, rh_, "a GT tap times r");
    taps(sp_.G, two ? -1.0 : 1.0, xh_, two ? "a G tap times y" : "a G tap times e");
    pk.u(v, "v");
    C_->update(ua);
    uh_.push_back(ua);
    vh_.push_back(v);
  }
  double headroom() const {
    double h = 0.0;
    for (const auto* list : {&sp_.G, &sp_.GT})
      for (const runtime::SmithTap& t : *list) h = std::max(h, std::fabs(t.coef));
    return h;
  }

 private:
  SmithRuntimeParams sp_;
  std::unique_ptr<detail::SmithMax> C_;
  std::vector<double> uh_, vh_, xh_, rh_;  // applied u, v, x = e or y, r, by sample
};

}  // namespace

namespace {
// scale_loop with Probe's controller of p
template <class Probe, class Params>
Q31Scaling scale_with(const Params& p, const std::vector<double>& r, const std::vector<double>& y,
                      const std::vector<double>& ua, double y_full_scale) {
  Probe c(p);
  return scale_loop(c, r, y, ua, y_full_scale);
}
}  // namespace

Q31Scaling q31_scaling(const runtime::Pid2Params& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale) {
  return scale_with<Pid2Probe>(p, r, y, ua, y_full_scale);
}

Q31Scaling q31_scaling(const RstRuntimeParams& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale) {
  if (p.R.empty()) throw std::invalid_argument("R: must not be empty");
  if (p.R[0] == 0.0) throw std::invalid_argument("R: leading coefficient must be non-zero");
  return detail::with_rst_order(static_cast<int>(p.R.size()) - 1, [&](auto n) {
    constexpr int N = decltype(n)::value;
    return scale_with<RstProbe<N>>(detail::rst_params_n<N>(p), r, y, ua, y_full_scale);
  });
}

Q31Scaling q31_scaling(const runtime::SwitchingPiParams& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale) {
  return scale_with<SwitchingPiProbe>(p, r, y, ua, y_full_scale);
}

Q31Scaling q31_scaling(const SmithRuntimeParams& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale) {
  return scale_with<SmithProbe>(p, r, y, ua, y_full_scale);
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
  judge("y_full_scale", y_full_scale, need.y_peak, " (" + need.y_peak_of + ")",
        pow2_at_or_above(need.y_peak > 0.0 ? kQ31Margin * need.y_peak : 1.0));
  judge("u_full_scale", u_full_scale, need.u_peak, " (" + need.u_peak_of + ")", need.u_full_scale);
  return c;
}

std::string scaling_note(const Q31Scaling& s, bool y_given, bool u_given) {
  std::string n = "Q31 full scales: y_full_scale ";
  n += y_given ? "given" : "computed from the loop's peak " + s.y_peak_of + " = " + number(s.y_peak);
  n += "; u_full_scale ";
  if (u_given) n += "given";
  else if (s.headroom_governs) n += "computed from the headroom rule, " + number(s.headroom) + " y_full_scale (the loop's peak " + number(s.u_peak) + " in " + s.u_peak_of + ")";
  else n += "computed from the loop's peak " + number(s.u_peak) + " in " + s.u_peak_of;
  return n + (y_given && u_given ? "" : " (the power of two at or above " + number(kQ31Margin) + " times it; [simulation] run in double)");
}

}  // namespace twodof::codegen
