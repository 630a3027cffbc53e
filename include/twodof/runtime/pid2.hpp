#pragma once
// twodof/runtime/pid2.hpp -- discrete 2DOF PID for a target (C++17; no heap, no exceptions,
// no RTTI), in double, float or saturating Q31 (fixed_point.hpp).
//
// Continuous law (canonical Pid2, include/twodof/control/pid2.hpp, MATLAB pid2 parallel form):
//   u = Kp (b r - y) + Ki/s (r - y) + Kd s/(Tf s + 1) (c r - y)
// Discretization (Pid2Params::method), one choice for the integral and the filter, so that the
// linear part equals to_rst(pid2(...), Ts, method) of the control layer exactly:
//   integral  x_i(k+1) = x_i(k) + Ki Ts e(k) [+ anti-windup];  I(k) = x_i(k) + bi0 e(k),
//             bi0 = 0 (forward, zoh), Ki Ts (backward), Ki Ts / 2 (tustin).
//   filter    D(k) = ad D(k-1) + bd (xd(k) - xd(k-1)),  xd = c r - y, with
//             forward ad = 1 - Ts/Tf,            bd = Kd/Tf
//             backward ad = Tf/(Tf + Ts),        bd = Kd/(Tf + Ts)   (DiscretePIDs.jl's choice)
//             tustin  ad = (2Tf - Ts)/(2Tf + Ts), bd = 2 Kd/(2Tf + Ts)
//             zoh     ad = exp(-Ts/Tf),          bd = Kd/Tf          (exact for a held input)
//   v(k) = Kp b r - Kp y + I(k) + D(k) (unsaturated), u(k) = rate_limit(sat(v(k))).
// Realization (minimal work per sample, the callgrind budget of ARCHITECTURE.md): with
// w(k) = ad D(k-1) - bd xd(k-1) the filter's memory, v(k) = c0 r - c1 y + x_i + w where
// c0 = Kp b + bi0 + bd c and c1 = Kp + bi0 + bd, and update() advances
// w <- ad w + (ad - 1) bd c r + (1 - ad) bd y and x_i as below.
// Anti-windup, fed by the APPLIED actuator value u_a given to update() (Simulink's tracking
// port): back-calculation x_i += Ts/Tt (u_a - v), or clamping (conditional integration: the
// integral step is skipped when it would push v further beyond u_a).
// Use: u = compute(r, y) as soon as y is sampled; apply u (or a further limited value u_a);
// update(u_a) afterwards (TI DCL's split: the states' update leaves the critical path).
// Guards: a non-finite r, y, u_a or a non-finite result sets fault(): compute() then returns
// the last output, update() does nothing, until reset().
// Start: reset(u0, r0, y0) sets the states of a loop at rest at (r0, y0) with output u0 (the
// derivative's memory holds c r0 - y0, the integral the rest of u0); reset(u0) leaves the
// measurement to the first compute(): the derivative's memory takes that sample's y as the
// previous one (the previous reference is 0, as for a step from rest), so the first output
// carries no derivative kick from a non-zero y.  Both keep the mode (manual or automatic).
// Scaling: double and float take and return physical units.  Q31 works on r, y in units of
// y_full_scale and u in units of u_full_scale (derive() rescales the gains by
// y_full_scale/u_full_scale and the limits by u_full_scale), chosen so that every signal is
// |x| < 1 (docs/runtime.md); the full scales are ignored by double and float.
// A target without double arithmetic constructs the controller from coefficients computed on
// the host (Pid2(const Pid2Coeffs<T>&): derive<T>() on the host, or the constants of the
// generated C): compute(), update(), reset(), the mode, set_limits() and the shadow set then
// use T only.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "twodof/runtime/anti_windup.hpp"
#include "twodof/runtime/discretization.hpp"
#include "twodof/runtime/fixed_point.hpp"
#include "twodof/runtime/status.hpp"

namespace twodof::runtime {

/// Who sets the output: the law (automatic) or the operator (manual, set_manual()).
enum class Mode : std::uint8_t { automatic, manual };

struct Pid2Params {
  double Kp = 0.0;      ///< proportional gain
  double Ki = 0.0;      ///< integral gain [1/s]
  double Kd = 0.0;      ///< derivative gain [s]
  double Tf = 0.0;      ///< derivative filter time constant [s] (0 only with backward, or Kd = 0)
  double b = 1.0;       ///< setpoint weight on P
  double c = 1.0;       ///< setpoint weight on D
  double Ts = 0.0;      ///< sample time [s], required
  double Tt = 0.0;      ///< tracking time of back-calculation [s]; 0: sqrt(Ti Td), else Ti
  double u_min = -HUGE_VAL;  ///< lower output limit (physical units)
  double u_max = HUGE_VAL;   ///< upper output limit (physical units)
  double rate_max = HUGE_VAL;  ///< output rate limit [units of u per second], > 0
  double y_full_scale = 1.0;   ///< Q31 only: r and y are given in units of this (|r|,|y| < it)
  double u_full_scale = 1.0;   ///< Q31 only: u is given in units of this
  Discretization method = Discretization::tustin;
  AntiWindup anti_windup = AntiWindup::back_calculation;
};

/// Coefficients derived once from Pid2Params (derive()), in the units the controller works in
/// (physical for double and float, full scales for Q31).  A target may also receive them
/// from the host (derive<T>() there, or the generated C's constants) and run without double.
template <class T>
struct Pid2Coeffs {
  using G = typename scalar_traits<T>::gain;
  G c0{};   ///< gain on r in v: Kp b + bi0 + bd c
  G c1{};   ///< gain on y in v: Kp + bi0 + bd
  G c1s{};  ///< gain on y at the first sample after reset(u0): Kp + bi0 (no derivative of y)
  G ad{};   ///< filter pole
  G gr{};   ///< filter memory input from r: (ad - 1) bd c
  G gy{};   ///< filter memory input from y: (1 - ad) bd
  G bi{};   ///< integral step Ki Ts
  G ar{};   ///< back-calculation gain Ts / Tt (0 without back-calculation)
  G wr{};   ///< filter memory at rest from r: bd c (reset(u0, r0, y0): w = wy y0 - wr r0)
  G wy{};   ///< filter memory at rest from y: bd
  T u_min{}, u_max{};  ///< output limits
  T du{};              ///< largest output step per sample (rate_max Ts)
  bool rate_limited = false;
  AntiWindup anti_windup = AntiWindup::back_calculation;
};

namespace detail {
/// The field whose term dominates a derived gain t1 + t2 + t3 (the one to blame when the gain
/// is out of the scalar type's range).
inline const char* dominant(const char* f1, double t1, const char* f2, double t2, const char* f3, double t3) {
  const double a1 = std::fabs(t1), a2 = std::fabs(t2), a3 = std::fabs(t3);
  if (!(a1 < a2) && !(a1 < a3)) return f1;
  return !(a2 < a3) ? f2 : f3;
}
}  // namespace detail

/// Validate p and compute the coefficients; on error k is unspecified.  The status names the
/// field the user set: a derived gain out of range blames the parameter whose term dominates
/// it, an automatic tracking time (Tt = 0) below Ts/2 blames Ki.
template <class T>
Status derive(const Pid2Params& p, Pid2Coeffs<T>& k) {
  using tr = scalar_traits<T>;
  const auto fin = [](double x) { return std::isfinite(x); };
  if (!fin(p.Ts) || !(p.Ts > 0.0)) return invalid("Ts", "must be positive and finite");
  if (!fin(p.Kp)) return invalid("Kp", "must be finite");
  if (!fin(p.Ki)) return invalid("Ki", "must be finite");
  if (!fin(p.Kd)) return invalid("Kd", "must be finite");
  if (!fin(p.Tf) || p.Tf < 0.0) return invalid("Tf", "must be finite and >= 0");
  if (!fin(p.b)) return invalid("b", "must be finite");
  if (!fin(p.c)) return invalid("c", "must be finite");
  if (!fin(p.y_full_scale) || !(p.y_full_scale > 0.0)) return invalid("y_full_scale", "must be positive");
  if (!fin(p.u_full_scale) || !(p.u_full_scale > 0.0)) return invalid("u_full_scale", "must be positive");
  if (std::isnan(p.u_min) || std::isnan(p.u_max) || !(p.u_min < p.u_max))
    return invalid("u_max", "must be greater than u_min");
  if (std::isnan(p.rate_max) || !(p.rate_max > 0.0)) return invalid("rate_max", "must be positive");
  if (const Status s = limits_within_full_scale<T>(p.u_min, p.u_max, p.u_full_scale); !s.ok()) return s;
  // the full scales are Q31's: double and float work in physical units
  const double ks = tr::is_fixed ? p.y_full_scale / p.u_full_scale : 1.0;
  const double us = tr::is_fixed ? p.u_full_scale : 1.0;
  const double Ts = p.Ts, Tf = p.Tf;
  double ad = 0.0, bd = 0.0;
  const double bi0 = integral_feedthrough(p.method) * p.Ki * Ts;
  switch (p.method) {
    case Discretization::forward:
      if (p.Kd != 0.0 && !(2.0 * Tf > Ts)) return invalid("Tf", "must exceed Ts/2 with forward Euler");
      if (p.Kd != 0.0) { ad = 1.0 - Ts / Tf; bd = p.Kd / Tf; }
      break;
    case Discretization::backward:
      ad = Tf / (Tf + Ts); bd = p.Kd / (Tf + Ts);
      break;
    case Discretization::tustin:
      if (p.Kd != 0.0 && !(Tf > 0.0)) return invalid("Tf", "must be positive with tustin when Kd != 0");
      ad = (2.0 * Tf - Ts) / (2.0 * Tf + Ts); bd = 2.0 * p.Kd / (2.0 * Tf + Ts);
      break;
    case Discretization::zoh:
      if (p.Kd != 0.0 && !(Tf > 0.0)) return invalid("Tf", "must be positive with zoh when Kd != 0");
      if (p.Kd != 0.0) { ad = std::exp(-Ts / Tf); bd = p.Kd / Tf; }
      break;
    case Discretization::matched:
      return invalid("method", "matched is not offered for a PID (zoh, tustin, forward or backward)");
    default: return invalid("method", "unknown discretization");
  }
  if (p.Kd == 0.0) { ad = 0.0; bd = 0.0; }
  double ar = 0.0;
  const double Ti = (p.Ki != 0.0) ? p.Kp / p.Ki : 0.0, Td = (p.Kp != 0.0) ? p.Kd / p.Kp : 0.0;
  const Status aw = tracking_gain(p.anti_windup, p.Tt, Ts, Ti, Td, ar, "Ki");
  if (!aw.ok()) return aw;
  bool ok = true;
  const double bdk = bd * ks, P = p.Kp * ks, I0 = bi0 * ks;
  k.c0 = tr::gain_from_double(P * p.b + I0 + bdk * p.c, ok);
  if (!ok) return invalid(detail::dominant("Kp", P * p.b, "Ki", I0, "Kd", bdk * p.c), "the gain on r (Kp b + Ki Ts/2 + c bd) is out of the scalar type's range (rescale)");
  k.c1 = tr::gain_from_double(P + I0 + bdk, ok);
  if (!ok) return invalid(detail::dominant("Kp", P, "Ki", I0, "Kd", bdk), "the gain on y (Kp + Ki Ts/2 + bd) is out of the scalar type's range (rescale)");
  k.c1s = tr::gain_from_double(P + I0, ok);
  if (!ok) return invalid(detail::dominant("Kp", P, "Ki", I0, "Kd", 0.0), "the gain on y (Kp + Ki Ts/2) is out of the scalar type's range (rescale)");
  k.ad = tr::gain_from_double(ad, ok);
  if (!ok) return invalid("Tf", "the filter pole is out of the scalar type's range");
  k.gr = tr::gain_from_double((ad - 1.0) * bdk * p.c, ok);
  const bool d_ok = ok;
  k.gy = tr::gain_from_double((1.0 - ad) * bdk, ok);
  const bool d_ok2 = ok;
  k.wr = tr::gain_from_double(bdk * p.c, ok);
  const bool d_ok3 = ok;
  k.wy = tr::gain_from_double(bdk, ok);
  if (!(d_ok && d_ok2 && d_ok3 && ok)) return invalid("Kd", "the derivative's gain Kd/Tf is out of the scalar type's range (rescale)");
  k.bi = tr::gain_from_double(p.Ki * Ts * ks, ok);
  if (!ok) return invalid("Ki", "the integral step Ki Ts is out of the scalar type's range (rescale)");
  k.ar = tr::gain_from_double(ar, ok);
  if (!ok) return invalid("Tt", "the tracking gain Ts/Tt is out of the scalar type's range");
  if (const Status s = scalar_limits(p.u_min, p.u_max, us, k.u_min, k.u_max); !s.ok()) return s;
  k.rate_limited = std::isfinite(p.rate_max);
  k.du = k.rate_limited ? tr::from_double(p.rate_max * Ts / us) : T{};
  k.anti_windup = p.anti_windup;
  if constexpr (tr::is_fixed) {
    // Q31 (issue 15 sec. 3).  The headroom rule (docs/runtime.md, Q31 rule 4): for r and y
    // inside y_full_scale every term of v = c0 r - c1 y + x_i + w must stay inside
    // u_full_scale, the filter memory's rest value w = wy y - wr r included; a term beyond it
    // saturates and v then has the wrong value, even the wrong sign.
    const double head = std::max({std::fabs(P * p.b + I0 + bdk * p.c), std::fabs(P + I0 + bdk),
                                  std::fabs(bdk * p.c) + std::fabs(bdk)});
    if (head > 1.0)
      return invalid("u_full_scale", "breaks the headroom rule: a term of the output ((Kp b + Ki Ts/2 + bd c) r, "
                                     "(Kp + Ki Ts/2 + bd) y or the derivative memory bd (c r - y), bd ~ Kd/Tf) exceeds "
                                     "it for r, y within y_full_scale (docs/runtime.md)");
    // a rate limit below one Q31 step per sample would freeze the output
    if (k.rate_limited && k.du.raw == 0)
      return invalid("rate_max", "quantizes to zero Q31 steps per sample (rate_max Ts < 2^-31 u_full_scale): the output would freeze");
  }
  return Status{};
}

/// Validate coefficients computed elsewhere (a target's Pid2(const Pid2Coeffs<T>&)): T only,
/// no double.  Gains finite (Q31: shifts in [-31, 30]), u_min < u_max, du > 0 with a rate
/// limit, a known anti-windup mode.
template <class T>
Status check(const Pid2Coeffs<T>& k) {
  using tr = scalar_traits<T>;
  const typename tr::gain g[] = {k.c0, k.c1, k.c1s, k.ad, k.gr, k.gy, k.bi, k.ar, k.wr, k.wy};
  for (const auto& x : g)
    if (!tr::gain_ok(x)) return invalid("coeffs", "a gain is not finite (Q31: a shift is outside [-31, 30])");
  if (!(k.u_min < k.u_max)) return invalid("u_max", "must be greater than u_min");
  if (k.rate_limited && !(k.du > T{})) return invalid("rate_max", "must be positive");
  if (k.anti_windup != AntiWindup::back_calculation && k.anti_windup != AntiWindup::clamping &&
      k.anti_windup != AntiWindup::none)
    return invalid("anti_windup", "unknown mode");
  return Status{};
}

template <class T>
class Pid2 {
 public:
  using traits = scalar_traits<T>;
  using gain = typename traits::gain;

  /// Invalid parameters leave the controller faulted (fault() true, output 0); see status().
  explicit Pid2(const Pid2Params& p = Pid2Params{}) { configure(p); }
  /// From host-computed coefficients: no double arithmetic on the target (check()).
  explicit Pid2(const Pid2Coeffs<T>& k) { configure(k); }

  /// Set new parameters and reset the states (reset(): the mode is kept); returns the
  /// validation status.
  Status configure(const Pid2Params& p) {
    Pid2Coeffs<T> k;
    const Status s = derive<T>(p, k);
    return install(s, k);
  }
  Status configure(const Pid2Coeffs<T>& k) { return install(check(k), k); }

  /// u(k) from the reference r(k) and the measurement y(k).
  T compute(T r, T y) {
    // Floating point: a fault poisons x_i with NaN (poison()), so the range test of v is the
    // only branch: a non-finite r or y makes v non-finite (c0 r or c1 y is +-Inf or NaN, and a
    // sum holding +-Inf is +-Inf or NaN), so one test of v covers r, y, the states and overflow.
    // The same test (scalar_traits::is_normal) sends |v| below the smallest normal number (0
    // included) off the normal path: v is flushed to 0 there and the next update() flushes the
    // states (fixed_point.hpp flush_subnormal()); a subnormal v means they decay into the
    // subnormal range (the filter memory after a pulse, with zero inputs) and would stay there.
    // Q31 cannot overflow and keeps an explicit flag.
    // r, y are stored before the test (on a fault they are never used: x_i is NaN, so update()
    // keeps it NaN whatever they are, and reset() clears them), so that both paths leave the same
    // values for update() and the compiler keeps them in registers.
    if constexpr (traits::is_fixed) { if (fault_) return u_; }
    T v = c_.c0 * r - k1_ * y + xi_ + w_;
    r_ = r; y_ = y; v_ = v;
    if (TWODOF_RUNTIME_UNLIKELY(!traits::is_normal(v))) {
      if (!traits::is_finite(v)) { poison(); return u_; }
      // |v| below the normal range: v is flushed now, the states by the next update()
      v = T{}; v_ = v;
      flush_ = true; fast_update_ = false;
    }
    // [lo_, hi_] holds the output limits with the rate limit around u_ already applied (bounds())
    const T u = clamp(v, lo_, hi_);
    u_ = u;
    return u;
  }

  /// Advance the states once the actuator has u_applied (the value really applied).  A
  /// non-finite u_applied faults the controller (floating point: it poisons x_i, so fault()
  /// is true at once and compute() holds the output).  It also sets the bounds of the next
  /// compute(): the rate limit is taken around the output of the compute() just made.
  void update(T u_applied) {
    // back-calculation (a non-finite u_applied makes x_i NaN) without rate limit is the short
    // path, one test; with a rate limit it also sets the bounds; clamping, none and the first
    // sample after reset() run out of line
    if (TWODOF_RUNTIME_UNLIKELY(!fast_update_)) {
      if (mode_ != AntiWindup::back_calculation || start_ || flush_) { update_general(u_applied); return; }
      advance(AntiWindup::back_calculation, u_applied);  // with a rate limit
      rate_bounds();
      return;
    }
    advance(AntiWindup::back_calculation, u_applied);
  }

  /// Clear the states and the fault; keep the mode.  The output is held at u0 (clamped into
  /// the mode's limits) until the first compute(), which starts bumplessly: the integral starts
  /// at that held output and the derivative's memory takes the first measurement as the
  /// previous one (see the header comment: at that sample y enters with c1s = Kp + bi0, and
  /// update() sets the memory to bd y).  A controller with invalid parameters stays faulted.
  void reset(T u0 = T{}) {
    clear(u0);
    xi_ = u_;
    start_ = true;
    k1_ = c_.c1s;
    apply_mode();
    if (!status_.ok()) poison();
  }
  /// Initialised reset: the states of a loop at rest with reference r0, measurement y0 and
  /// output u0, so that compute(r0, y0) returns u0 (clamped) and steady inputs keep it there
  /// (the derivative's memory is its rest value for c r0 - y0; the integral holds the rest).
  void reset(T u0, T r0, T y0) {
    clear(u0);
    w_ = traits::flush(c_.wy * y0 - c_.wr * r0);
    xi_ = (u0 - (c_.c0 * r0 - c_.c1 * y0)) - w_;
    r_ = r0; y_ = y0;
    if (!status_.ok()) poison();
  }

  /// Bumpless parameter change (between update() and the next compute()): the integral state
  /// absorbs the difference so that the new law gives, at the last (r, y), the output the old
  /// one would have given.  Invalid parameters are refused and nothing changes.  The mode is
  /// kept.
  Status retune(const Pid2Params& p) {
    Pid2Coeffs<T> k;
    const Status s = derive<T>(p, k);
    if (s.ok()) retune_coeffs(k);
    return s;
  }
  Status retune(const Pid2Coeffs<T>& k) {
    const Status s = check(k);
    if (s.ok()) retune_coeffs(k);
    return s;
  }

  /// Shadow parameter set (TI DCL style): stage() from a background task validates and stores
  /// the set; apply_staged() at a sample boundary swaps it in, bumplessly.  A second stage()
  /// before the swap is refused, so the sampling task never reads a half-written set.
  Status stage(const Pid2Params& p) {
    if (pending_.get()) return invalid("stage", "a staged parameter set is still pending");
    const Status s = derive<T>(p, shadow_);
    if (s.ok()) pending_.set(true);
    return s;
  }
  Status stage(const Pid2Coeffs<T>& k) {
    if (pending_.get()) return invalid("stage", "a staged parameter set is still pending");
    const Status s = check(k);
    if (s.ok()) { shadow_ = k; pending_.set(true); }
    return s;
  }
  bool apply_staged() {
    if (!pending_.get()) return false;
    retune_coeffs(shadow_);
    pending_.set(false);
    return true;
  }

  /// New output limits at run time (between update() and the next compute()), bumplessly: the
  /// integral absorbs the part of the last unsaturated output that the old limits hid, so the
  /// output continues from the last one (clamped into the new limits) instead of jumping to
  /// where the wound-up v points.  Refused (nothing changes) unless u_min < u_max.
  Status set_limits(T u_min, T u_max) {
    if (!(u_min < u_max)) return invalid("u_max", "must be greater than u_min");
    c_.u_min = u_min; c_.u_max = u_max;
    const T u = clamp(u_, u_min, u_max);
    if (!manual_ && !start_) xi_ = xi_ + (u - v_);
    else if (start_) xi_ = u;  // the start's integral is the held output
    u_ = u;
    apply_mode();
    bounds();
    return Status{};
  }

  /// Manual mode: compute() returns u_manual (clamped to the limits; the rate limit still
  /// applies) and the integral tracks the applied value exactly, so that set_auto()
  /// continues without a jump.  Realized as limits [u_manual, u_manual] and tracking gain 1.
  /// The mode stays until set_auto(): reset(), configure(), retune() and set_limits() keep it.
  /// A non-finite u_manual faults the controller, as a non-finite input does (else, with
  /// unbounded limits, compute() would hand it to the actuator; a fuzz_runtime finding).
  void set_manual(T u_manual) {
    if (!traits::is_finite(u_manual)) {
      poison();
      u_manual = T{};
    }
    manual_ = true;
    u_manual_ = u_manual;
    apply_mode();
    bounds();
  }
  void set_auto() {
    manual_ = false;
    apply_mode();
    bounds();
  }
  Mode mode() const { return manual_ ? Mode::manual : Mode::automatic; }
  bool manual() const { return manual_; }

  bool fault() const { return fault_ || !traits::is_finite(xi_); }
  Status status() const { return status_; }
  const Pid2Coeffs<T>& coeffs() const { return c_; }
  T integral_state() const { return xi_; }
  T filter_state() const { return w_; }           ///< the derivative's memory w
  T unsaturated_output() const { return v_; }     ///< v of the last compute()
  T last_output() const { return u_; }

 private:
  Status install(const Status& s, const Pid2Coeffs<T>& k) {
    status_ = s;
    c_ = k;
    reset();
    return status_;
  }
  // reset()'s common part: states cleared, the output held at u0 within the mode's limits.
  void clear(T u0) {
    fault_ = false; start_ = false; flush_ = false;
    k1_ = c_.c1;
    xi_ = T{}; w_ = T{}; r_ = T{}; y_ = T{};
    v_ = u0;
    apply_mode();
    u_ = status_.ok() ? clamp(u0, mlo_, mhi_) : T{};
    bounds();
  }
  // The states' step: the integral with the protection mode (a constant in update(): the
  // switch folds), the filter memory.
  void advance(AntiWindup mode, T u_applied) {
    const T inc = bi_ * (r_ - y_);
    xi_ = integrate(mode, xi_, inc, ar_, u_applied, v_);
    w_ = c_.ad * w_ + c_.gr * r_ + c_.gy * y_;
  }
  // update() for clamping or none, with or without a rate limit, and the first update() after
  // reset(): the derivative's memory the first compute() assumed, bd y (its y entered with
  // c1s), and the full gain on y from now on.  u_applied does not reach x_i under clamping or
  // none, so it is tested here.
  // After a compute() whose v was below the normal range, the states are flushed
  // (fixed_point.hpp flush_subnormal()): they decay into the subnormal range, and would stay.
  TWODOF_RUNTIME_NOINLINE void update_general(T u_applied) {
    if (start_) {
      start_ = false;
      w_ = traits::flush(c_.wy * y_);
      k1_ = c_.c1;
    }
    if (!traits::is_finite(u_applied)) poison();
    advance(mode_, u_applied);
    if (flush_) {
      flush_ = false;
      xi_ = traits::flush(xi_);
      w_ = traits::flush(w_);
    }
    apply_mode();
    bounds();
  }
  // Fault: the flag, and for floating point a NaN integral state that keeps v non-finite.
  void poison() {
    fault_ = true;
    if constexpr (!traits::is_fixed) xi_ = traits::nan();
  }
  // The state absorbs the change of the direct gains at the last inputs (the filter memory
  // w is kept: it is a valid state of the new filter too).
  void retune_coeffs(const Pid2Coeffs<T>& k) {
    xi_ = xi_ + ((c_.c0 * r_ - c_.c1 * y_) - (k.c0 * r_ - k.c1 * y_));
    c_ = k;
    k1_ = start_ ? c_.c1s : c_.c1;
    apply_mode();
    bounds();
  }
  // The mode's limits and integral gains: [u_min, u_max] and the coefficients' gains, or in
  // manual [u_manual, u_manual] (clamped) with no integral step and tracking gain 1; and
  // update()'s path.
  void apply_mode() {
    if (manual_) {
      mlo_ = mhi_ = clamp(u_manual_, c_.u_min, c_.u_max);
      bi_ = gain{};
      ar_ = traits::unit_gain();
      mode_ = AntiWindup::back_calculation;
    } else {
      mlo_ = c_.u_min; mhi_ = c_.u_max; bi_ = c_.bi; ar_ = c_.ar; mode_ = c_.anti_windup;
    }
    fast_update_ = mode_ == AntiWindup::back_calculation && !c_.rate_limited && !start_ && !flush_;
  }
  // The bounds of the next compute(), set whenever u_, the limits or the mode change (update(),
  // reset(), set_manual(), set_auto(), retune, set_limits): the limits of the mode, and with a
  // rate limit the limits clamped into [u_ - du, u_ + du].  Clamping v into them gives exactly
  // clamp(clamp(v, mlo, mhi), u_ - du, u_ + du) (clamping into [a, b] then [c, d] is clamping
  // into [clamp(a, c, d), clamp(b, c, d)], also when the intervals are disjoint), so compute()
  // clamps once and has no rate-limit test.
  void bounds() {
    if (c_.rate_limited) rate_bounds();
    else { lo_ = mlo_; hi_ = mhi_; }
  }
  void rate_bounds() {
    const T a = u_ - c_.du, b = u_ + c_.du;
    lo_ = clamp(mlo_, a, b); hi_ = clamp(mhi_, a, b);
  }

  Pid2Coeffs<T> c_{};
  Status status_{};
  // states, interleaved with the last compute()'s values (r, y, v) that update() uses; the
  // order keeps the stores of compute() apart (gcc would otherwise pack them with shuffles)
  T r_{};
  T xi_{};   ///< integral state x_i(k)
  T y_{};
  T w_{};    ///< filter memory ad D(k-1) - bd xd(k-1)
  T v_{};    ///< unsaturated output
  // bounds of the next compute() (bounds()), and the integral gains (the coefficients', or
  // manual mode's)
  T lo_{};
  T u_{};    ///< last output (held on fault, and until the first compute() after reset())
  T hi_{};
  gain bi_{}, ar_{};
  gain k1_{};  ///< the gain on y of the next compute(): c1, or c1s at the first sample
  AntiWindup mode_ = AntiWindup::back_calculation;
  bool fast_update_ = true;  ///< back-calculation without rate limit (one test in update())
  bool manual_ = false;
  bool fault_ = false;
  bool start_ = false;       ///< reset(u0) done: the first update() sets the derivative's memory
  bool flush_ = false;       ///< the last v was below the normal range: update() flushes the states
  T mlo_{}, mhi_{};  ///< output limits of the mode: [u_min, u_max], or [u_manual, u_manual]
  T u_manual_{};     ///< the operator's value (set_manual())
  // shadow set
  Pid2Coeffs<T> shadow_{};
  PendingFlag pending_{};
};

}  // namespace twodof::runtime
