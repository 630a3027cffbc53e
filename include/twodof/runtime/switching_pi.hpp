#pragma once
// twodof/runtime/switching_pi.hpp -- error-judgment switching 2DOF PI for a target
// (004_e21bc31723e2cafe.txt Fig 4, eq 13-14; include/twodof/control/switching_pi.hpp):
//   u = G1 (r - y) + gamma G2 y,  G1 = delta + mu/s,  G2 = delta1 + mu1/s,
//   gamma = 1 if e > gamma1, 0 if gamma2 < e <= gamma1, -1 if e <= gamma2  (e = r - y).
// Realization and the rule at band switches (the paper leaves both open; docs/papers.md (004)):
//  * G2 acts on s = gamma y, its integral integrates gamma y (never the absolute speed).
//  * BandSwitch::restart (the default; Fig 4 and eq 13 read literally, a PI block G2 on y):
//    at every band change G2's integral restarts from zero, so in an outer band G2's term
//    delta1 gamma y appears in full.  That jump is the mechanism of the scheme: at 1000 rpm it
//    is ~delta1 1000, far beyond the current limit, so an outer band applies the full current
//    towards the reference (bang-bang) and the middle band is the plain PI G1.  Its state stays
//    bounded (one band's integral of y).  It needs actuator limits (u_min, u_max) to make sense.
//  * BandSwitch::bumpless: when gamma changes, the jump of the direct term (delta1 +
//    feedthrough) (s_new - s_old) is absorbed into G1's integral state, so u is continuous at
//    the switching sample; G2's integral continues (held in the middle band).  Within a band
//    the loop is then the linear loop of eq 13 -- and that loop cannot beat the MDPM PI on
//    disturbance decay (the sum of the closed-loop poles is 1/T2 for both, docs/papers.md).
//  * Integrals discretized as Pid2 (tustin, the default, backward or forward; zoh = forward:
//    the integral of a held input).
//  * Scaling as runtime/pid2.hpp: double and float in physical units, the full scales are Q31's.
//  * G1's integral has the anti-windup of runtime/anti_windup.hpp, fed by the applied u.  In an
//    outer band under BandSwitch::restart the gap u - v is the intended G2 kick, and
//    back-calculation would cancel the kick through G1's integral; there G1's integral is
//    protected by clamping (conditional integration) instead.
//  * Start and parameter changes (issue 14): reset(u0, r0, y0) sets the states of a loop at
//    rest at (r0, y0) with output u0 (G1's integral holds the rest of u0, the band is that of
//    r0 - y0, so the first compute() makes no band-switch shift); retune() and the shadow set
//    (stage() + apply_staged()) are bumpless as runtime/pid2.hpp's: G1's integral absorbs the
//    change of the direct terms k1 e + k2 gamma y at the last inputs.  A target without double
//    constructs the controller from host-computed SwitchingPiCoeffs (check()).
#include <cmath>

#include "twodof/runtime/anti_windup.hpp"
#include "twodof/runtime/discretization.hpp"
#include "twodof/runtime/fixed_point.hpp"
#include "twodof/runtime/shadow_set.hpp"
#include "twodof/runtime/status.hpp"

namespace twodof::runtime {

/// What the controller does when the error band (gamma of eq 14) changes.
enum class BandSwitch : unsigned char {
  restart,   ///< eq 13 literally: G2's integral restarts at zero, its term appears in full
  bumpless,  ///< u continuous: the jump goes into G1's integral, G2's integral continues
};

struct SwitchingPiParams {
  double delta = 0.0, mu = 0.0;    ///< G1 = delta + mu/s
  double delta1 = 0.0, mu1 = 0.0;  ///< G2 = delta1 + mu1/s
  double gamma1 = 0.0;             ///< upper error band, > 0
  double gamma2 = 0.0;             ///< lower error band, < 0
  double Ts = 0.0;                 ///< sample time [s]
  double Tt = 0.0;                 ///< tracking time (0: the rule of anti_windup.hpp, Ti = delta/mu)
  double u_min = -HUGE_VAL, u_max = HUGE_VAL;
  double y_full_scale = 1.0, u_full_scale = 1.0;  ///< Q31 only (runtime/pid2.hpp)
  Discretization method = Discretization::tustin;  ///< runtime/discretization.hpp
  AntiWindup anti_windup = AntiWindup::back_calculation;
  BandSwitch band_switch = BandSwitch::restart;  ///< the rule at band changes (see above)
};

template <class T>
struct SwitchingPiCoeffs {
  using G = typename scalar_traits<T>::gain;
  G k1{};   ///< delta + mu Ts f (direct part of G1)
  G b1{};   ///< mu Ts
  G k2{};   ///< delta1 + mu1 Ts f (direct part of G2)
  G b2{};   ///< mu1 Ts
  G ar{};   ///< back-calculation gain
  T gamma1{}, gamma2{}, u_min{}, u_max{};
  AntiWindup anti_windup = AntiWindup::back_calculation;
  BandSwitch band_switch = BandSwitch::restart;
};

template <class T>
Status derive(const SwitchingPiParams& p, SwitchingPiCoeffs<T>& k) {
  using tr = scalar_traits<T>;
  const auto fin = [](double x) { return std::isfinite(x); };
  if (!fin(p.Ts) || !(p.Ts > 0.0)) return invalid("Ts", "must be positive and finite");
  if (!fin(p.delta) || !fin(p.mu)) return invalid("delta", "G1's gains must be finite");
  if (!fin(p.delta1) || !fin(p.mu1)) return invalid("delta1", "G2's gains must be finite");
  if (!fin(p.gamma1) || !(p.gamma1 > 0.0)) return invalid("gamma1", "must be positive");
  if (!fin(p.gamma2) || !(p.gamma2 < 0.0)) return invalid("gamma2", "must be negative");
  if (!fin(p.y_full_scale) || !(p.y_full_scale > 0.0)) return invalid("y_full_scale", "must be positive");
  if (!fin(p.u_full_scale) || !(p.u_full_scale > 0.0)) return invalid("u_full_scale", "must be positive");
  if (std::isnan(p.u_min) || std::isnan(p.u_max) || !(p.u_min < p.u_max))
    return invalid("u_max", "must be greater than u_min");
  if (const Status s = limits_within_full_scale<T>(p.u_min, p.u_max, p.u_full_scale); !s.ok()) return s;
  if (p.method == Discretization::matched)
    return invalid("method", "matched is not offered for a PI (zoh, tustin, forward or backward)");
  double ar = 0.0;
  const Status aw = tracking_gain(p.anti_windup, p.Tt, p.Ts, p.mu != 0.0 ? p.delta / p.mu : 0.0, 0.0, ar, "mu");
  if (!aw.ok()) return aw;
  // the full scales are Q31's: double and float work in physical units
  const double f = integral_feedthrough(p.method);
  const double ks = tr::is_fixed ? p.y_full_scale / p.u_full_scale : 1.0;
  const double ys = tr::is_fixed ? p.y_full_scale : 1.0, us = tr::is_fixed ? p.u_full_scale : 1.0;
  // a gain out of the scalar type's range names the parameter whose term dominates it
  const auto big = [](double a, double b) { return std::fabs(a) >= std::fabs(b); };
  const char* range = "a derived gain is out of the scalar type's range (rescale)";
  bool ok = true;
  k.k1 = tr::gain_from_double((p.delta + f * p.mu * p.Ts) * ks, ok);
  if (!ok) return invalid(big(p.delta, f * p.mu * p.Ts) ? "delta" : "mu", range);
  k.b1 = tr::gain_from_double(p.mu * p.Ts * ks, ok);
  if (!ok) return invalid("mu", range);
  k.k2 = tr::gain_from_double((p.delta1 + f * p.mu1 * p.Ts) * ks, ok);
  if (!ok) return invalid(big(p.delta1, f * p.mu1 * p.Ts) ? "delta1" : "mu1", range);
  k.b2 = tr::gain_from_double(p.mu1 * p.Ts * ks, ok);
  if (!ok) return invalid("mu1", range);
  k.ar = tr::gain_from_double(ar, ok);
  if (!ok) return invalid("Tt", range);
  k.gamma1 = tr::from_double(p.gamma1 / ys);
  k.gamma2 = tr::from_double(p.gamma2 / ys);
  if (const Status s = scalar_limits(p.u_min, p.u_max, us, k.u_min, k.u_max); !s.ok()) return s;
  k.anti_windup = p.anti_windup;
  if (p.band_switch != BandSwitch::restart && p.band_switch != BandSwitch::bumpless)
    return invalid("band_switch", "must be restart or bumpless");
  k.band_switch = p.band_switch;
  // Q31 rule 4 (headroom, docs/runtime.md; issue 15 sec. 3): the direct terms of v = k1 e + x1
  // + (k2 gamma y + x2) stay inside u_full_scale for e, y within y_full_scale; a saturated term
  // gives v the wrong value (status ok before).  e = r - y itself must fit y_full_scale (the
  // loop's peaks: codegen/q31_scaling.hpp).
  if constexpr (tr::is_fixed) {
    if (std::fabs(k.k1.to_double()) > 1.0)
      return invalid("u_full_scale", "breaks the headroom rule: G1's direct term (delta + mu Ts/2) e exceeds it for e "
                                     "within y_full_scale (docs/runtime.md)");
    if (std::fabs(k.k2.to_double()) > 1.0)
      return invalid("u_full_scale", "breaks the headroom rule: G2's direct term (delta1 + mu1 Ts/2) gamma y exceeds it "
                                     "for y within y_full_scale (docs/runtime.md)");
  }
  return Status{};
}

/// Validate coefficients computed elsewhere (a target's SwitchingPi(const SwitchingPiCoeffs<T>&),
/// retune(), stage()): T only, no double.  Gains finite (Q31: shifts in [-31, 30]), gamma1 > 0 >
/// gamma2, u_min < u_max, a known anti-windup mode and band-switch rule.
template <class T>
Status check(const SwitchingPiCoeffs<T>& k) {
  using tr = scalar_traits<T>;
  const typename tr::gain g[] = {k.k1, k.b1, k.k2, k.b2, k.ar};
  for (const auto& x : g)
    if (!tr::gain_ok(x)) return invalid("coeffs", "a gain is not finite (Q31: a shift is outside [-31, 30])");
  if (!tr::is_finite(k.gamma1) || !(k.gamma1 > T{})) return invalid("gamma1", "must be positive");
  if (!tr::is_finite(k.gamma2) || !(k.gamma2 < T{})) return invalid("gamma2", "must be negative");
  if (!(k.u_min < k.u_max)) return invalid("u_max", "must be greater than u_min");
  if (k.anti_windup != AntiWindup::back_calculation && k.anti_windup != AntiWindup::clamping &&
      k.anti_windup != AntiWindup::none)
    return invalid("anti_windup", "unknown mode");
  if (k.band_switch != BandSwitch::restart && k.band_switch != BandSwitch::bumpless)
    return invalid("band_switch", "must be restart or bumpless");
  return Status{};
}

template <class T>
class SwitchingPi {
 public:
  using traits = scalar_traits<T>;

  explicit SwitchingPi(const SwitchingPiParams& p = SwitchingPiParams{}) { configure(p); }
  /// From host-computed coefficients: no double arithmetic on the target (check()).
  explicit SwitchingPi(const SwitchingPiCoeffs<T>& k) { configure(k); }

  Status configure(const SwitchingPiParams& p) {
    status_ = derive<T>(p, c_);
    reset();
    return status_;
  }
  Status configure(const SwitchingPiCoeffs<T>& k) {
    status_ = check(k);
    c_ = k;
    reset();
    return status_;
  }

  T compute(T r, T y) {
    if (fault_) return u_;
    const T e = r - y;
    const int g = band(e);
    const T s = band_signal(g, y);
    if (g != gamma_ && started_) {
      if (c_.band_switch == BandSwitch::restart) x2_ = T{};          // G2 starts afresh
      else x1_ = x1_ + (c_.k2 * s_ - c_.k2 * s);  // bumpless: v(new band) = v(old band)
    }
    const T v = c_.k1 * e + x1_ + (c_.k2 * s + x2_);
    if (!traits::is_finite(v)) { fault_ = true; return u_; }
    const T u = clamp(v, c_.u_min, c_.u_max);
    e_ = e; s_ = s; gamma_ = g; v_ = v; u_ = u;
    started_ = true;
    return u;
  }

  void update(T u_applied) {
    if (fault_) return;
    if (!traits::is_finite(u_applied)) { fault_ = true; return; }
    // restart rule, outer band: the gap u - v is the intended kick; protect G1 by clamping
    const AntiWindup aw = (gamma_ != 0 && c_.band_switch == BandSwitch::restart &&
                           c_.anti_windup == AntiWindup::back_calculation)
                              ? AntiWindup::clamping
                              : c_.anti_windup;
    x1_ = integrate(aw, x1_, c_.b1 * e_, c_.ar, u_applied, v_);
    x2_ = x2_ + c_.b2 * s_;
    if (!traits::is_finite(x1_) || !traits::is_finite(x2_)) fault_ = true;
  }

  void reset() {
    x1_ = x2_ = e_ = s_ = v_ = T{};
    gamma_ = 0;
    started_ = false;
    fault_ = !status_.ok();
    u_ = status_.ok() ? clamp(T{}, c_.u_min, c_.u_max) : T{};
  }
  /// Initialised reset: the states of a loop at rest with reference r0, measurement y0 and
  /// output u0, so that compute(r0, y0) returns u0 (clamped; to the rounding of the sum): the
  /// band is that of e0 = r0 - y0 (no band-switch shift at the first compute()), G2's integral
  /// 0, G1's integral the rest of u0.  A controller with invalid parameters stays faulted.
  void reset(T u0, T r0, T y0) {
    reset();
    if (!status_.ok()) return;
    const T e = r0 - y0;
    const int g = band(e);
    const T s = band_signal(g, y0);
    x1_ = u0 - (c_.k1 * e + (c_.k2 * s + x2_));
    e_ = e; s_ = s; gamma_ = g; v_ = u0;
    u_ = clamp(u0, c_.u_min, c_.u_max);
    started_ = true;
  }

  /// Bumpless parameter change (between update() and the next compute()): G1's integral
  /// absorbs the change of the direct terms k1 e + k2 gamma y at the last inputs, so that the
  /// new law gives there the unsaturated output the old one gave (as runtime/pid2.hpp).
  /// Invalid parameters are refused and nothing changes.
  Status retune(const SwitchingPiParams& p) { SwitchingPiCoeffs<T> k; return retune_if(derive<T>(p, k), k); }
  Status retune(const SwitchingPiCoeffs<T>& k) { return retune_if(check(k), k); }
  /// Shadow parameter set (shadow_set.hpp, as runtime/pid2.hpp): stage() validates and
  /// stores (from a background task), apply_staged() at a sample boundary swaps it in
  /// bumplessly; a second stage() before the swap is refused.
  Status stage(const SwitchingPiParams& p) {
    return shadow_.stage([&](SwitchingPiCoeffs<T>& k) { return derive<T>(p, k); });
  }
  Status stage(const SwitchingPiCoeffs<T>& k) { return shadow_.stage(check(k), k); }
  bool apply_staged() { return shadow_.apply([this](const SwitchingPiCoeffs<T>& k) { retune_coeffs(k); }); }

  /// New output limits at run time (between update() and the next compute()), without a full
  /// parameter set.  G1's integral is fed by the applied value (its anti-windup), so no state
  /// needs correcting: the next output is the law's, clamped into the new limits.  Refused
  /// (nothing changes) unless u_min < u_max.
  Status set_limits(T u_min, T u_max) {
    if (!(u_min < u_max)) return invalid("u_max", "must be greater than u_min");
    c_.u_min = u_min; c_.u_max = u_max;
    return Status{};
  }

  bool fault() const { return fault_; }
  Status status() const { return status_; }
  /// The band of the last compute(): 1, 0 or -1.
  int gamma() const { return gamma_; }
  T last_output() const { return u_; }
  const SwitchingPiCoeffs<T>& coeffs() const { return c_; }
  T integral_state() const { return x1_; }
  /// G2's integral (of gamma y) and the last compute()'s unsaturated output (codegen's Q31
  /// scaler reads what the code holds).
  T g2_integral_state() const { return x2_; }
  T unsaturated_output() const { return v_; }

 private:
  // eq 14: the band of e, and the signal G2 acts on (gamma y)
  int band(T e) const { return e > c_.gamma1 ? 1 : (e <= c_.gamma2 ? -1 : 0); }
  static T band_signal(int g, T y) { return g > 0 ? y : (g < 0 ? -y : T{}); }
  Status retune_if(const Status& s, const SwitchingPiCoeffs<T>& k) {
    if (s.ok()) retune_coeffs(k);
    return s;
  }
  void retune_coeffs(const SwitchingPiCoeffs<T>& k) {
    x1_ = x1_ + ((c_.k1 * e_ + c_.k2 * s_) - (k.k1 * e_ + k.k2 * s_));
    c_ = k;
  }

  SwitchingPiCoeffs<T> c_{};
  Status status_{};
  T x1_{}, x2_{};            ///< integral states of G1 (on e) and G2 (on gamma y)
  T e_{}, s_{}, v_{}, u_{};  ///< last compute()'s e, gamma y, unsaturated and limited output
  int gamma_ = 0;
  bool started_ = false;     ///< a first compute() sets the band without a bumpless shift
  bool fault_ = false;
  ShadowSet<SwitchingPiCoeffs<T>> shadow_{};
};

}  // namespace twodof::runtime
