#pragma once
// twodof/runtime/smith.hpp -- discrete Smith predictor for a target, in the tap form of
// 001_7230bee9adfb29eb.txt part 3 (include/twodof/control/smith.hpp):
//   (A R + B S) u - z^-d B S u = A S e   run as   u_k = -F.uF + H.uH + G.e,  e = r - y,
// where F are the taps of A R + B S without its leading 1 (lags 1..), H those of B S delayed
// by d (lags d+1..), G those of A S (lags 0..); only non-zero taps are stored (the paper's
// table: F at u lags 1-5, H at u lags 11-15, G at e lags 0-5 for d = 10).
// 2DOF predictor around an RST law (y_c = y + D1 (1 - z^-d) u, R u = T r - S y_c): with r taps
// GT = A T given (nGT > 0) the right-hand side is A T r - A S y, run as
//   u_k = -F.uF + H.uH + GT.r - G.y      (control/smith.hpp, smith_taps: GT, GT_lag),
// G then acts on y and enters negated; GT and G are scaled alike (y_full_scale/u_full_scale).
// nGT = 0 is the 1DOF predictor on e, unchanged.  Summation order: -F, H, then GT, then G.
// Storage: fixed-capacity ring buffers (past u, past v, past e or y, past r), Capacity > the
// largest lag.
// Anti-windup (SmithParams::anti_windup, the default): the F taps act on the past UNSATURATED
// outputs v and the H taps on the APPLIED actuator values u_a given to update():
//   v_k = -F.vF + H.uH (+ GT.r) + G.e,   u_k = sat(v_k).
// That is the observer form of runtime/rst.hpp (Astrom & Wittenmark, Ao v = T r - S y +
// (Ao - R) u_a) for the equivalent RST (control/smith.hpp equivalent_rst(): R' = z^d P - B S,
// P = A R + B S) with the observer Ao = z^d P (SmithPredictor::observer()), since then
// Ao - R' = B S: P v = A S e + z^-d B S u_a.  The inner loop's own poles P govern v (the
// delay-free loop closed around the model), and the model's delayed output is driven by what
// the plant really received, so a saturated loop settles.  Without it (anti_windup = false)
// both F and H act on u_a: Ao = z^N, under which the saturated loop of examples/001_smith.toml
// with limits +-8 (its steady state needs 0.2) runs bang-bang forever.  Unsaturated, u_a = v
// and the two forms are the same law.
// Guards and scaling as runtime/pid2.hpp (double and float in physical units; the full scales
// are Q31's); a v below the normal range is flushed to 0 (as runtime/rst.hpp), so that the
// inner loop's decay to rest ends at 0, not in the subnormal range.
#include <cmath>

#include "twodof/runtime/fixed_point.hpp"
#include "twodof/runtime/status.hpp"

namespace twodof::runtime {

struct SmithTap {
  int lag = 0;        ///< samples back (0 = now: e, y and r taps only)
  double coef = 0.0;  ///< tap value
};

template <int MaxTaps>
struct SmithParams {
  SmithTap F[MaxTaps] = {};  ///< u taps entering with a minus sign (lags >= 1)
  SmithTap H[MaxTaps] = {};  ///< u taps entering with a plus sign (lags >= 1)
  SmithTap G[MaxTaps] = {};  ///< e taps (lags >= 0); y taps entering negated when nGT > 0
  SmithTap GT[MaxTaps] = {}; ///< r taps of the 2DOF predictor (lags >= 0); nGT = 0: 1DOF on e
  int nF = 0, nH = 0, nG = 0, nGT = 0;
  double Ts = 0.0;           ///< sample time [s], must be positive
  double u_min = -HUGE_VAL, u_max = HUGE_VAL;
  double y_full_scale = 1.0, u_full_scale = 1.0;  ///< Q31 only
  bool anti_windup = true;   ///< F taps on the past unsaturated v (Ao = z^d P), else on u_a
};

template <class T, int MaxTaps, int Capacity>
class Smith {
  static_assert(MaxTaps >= 1 && Capacity >= 2, "Smith: MaxTaps >= 1, Capacity >= 2");
  using G = typename scalar_traits<T>::gain;

 public:
  using traits = scalar_traits<T>;

  explicit Smith(const SmithParams<MaxTaps>& p = SmithParams<MaxTaps>{}) { configure(p); }

  Status configure(const SmithParams<MaxTaps>& p) {
    status_ = derive(p);
    reset();
    return status_;
  }

  T compute(T r, T y) {
    if (fault_) return u_;
    if (two_dof_) {  // x_k = y_k, r_k at the head; lag L is at head - L
      xh_[head_] = y;
      rh_[head_] = r;
    } else {
      xh_[head_] = r - y;  // e_k
    }
    T v = T{};
    for (int i = 0; i < nu_; ++i) v = v + ku_[i] * (fv_[i] ? vh_ : uh_)[index(lu_[i])];
    for (int i = 0; i < nr_; ++i) v = v + kr_[i] * rh_[index(lr_[i])];
    for (int i = 0; i < nx_; ++i) v = v + kx_[i] * xh_[index(lx_[i])];
    if (!traits::is_normal(v)) {  // as runtime/rst.hpp: a fault, or a v to flush to 0
      if (!traits::is_finite(v)) { fault_ = true; return u_; }
      v = T{};
    }
    v_ = v;
    u_ = clamp(v, u_min_, u_max_);
    return u_;
  }

  void update(T u_applied) {
    if (fault_) return;
    if (!traits::is_finite(u_applied)) { fault_ = true; return; }
    uh_[head_] = u_applied;  // becomes lag 1 after the advance
    vh_[head_] = v_;
    head_ = head_ + 1 == Capacity ? 0 : head_ + 1;
  }

  void reset() {
    for (int i = 0; i < Capacity; ++i) { uh_[i] = T{}; vh_[i] = T{}; xh_[i] = T{}; rh_[i] = T{}; }
    v_ = T{};
    head_ = 0;
    fault_ = !status_.ok();
    u_ = status_.ok() ? clamp(T{}, u_min_, u_max_) : T{};
  }

  /// New output limits at run time (between update() and the next compute()), without a full
  /// parameter set.  No state needs correcting: the model's H taps read the applied values and,
  /// with the anti-windup, the F taps the unsaturated v, so the next output is the law's,
  /// clamped into the new limits.  Refused (nothing changes) unless u_min < u_max.
  Status set_limits(T u_min, T u_max) {
    if (!(u_min < u_max)) return invalid("u_max", "must be greater than u_min");
    u_min_ = u_min; u_max_ = u_max;
    return Status{};
  }

  bool fault() const { return fault_; }
  Status status() const { return status_; }
  T last_output() const { return u_; }

 private:
  int index(int lag) const { const int i = head_ - lag; return i < 0 ? i + Capacity : i; }

  Status derive(const SmithParams<MaxTaps>& p) {
    using tr = scalar_traits<T>;
    nu_ = nx_ = nr_ = 0;
    two_dof_ = false;
    if (!std::isfinite(p.Ts) || !(p.Ts > 0.0)) return invalid("Ts", "must be positive and finite");
    if (p.nF < 0 || p.nF > MaxTaps) return invalid("nF", "must be in [0, MaxTaps]");
    if (p.nH < 0 || p.nH > MaxTaps) return invalid("nH", "must be in [0, MaxTaps]");
    if (p.nG < 0 || p.nG > MaxTaps) return invalid("nG", "must be in [0, MaxTaps]");
    if (p.nGT < 0 || p.nGT > MaxTaps) return invalid("nGT", "must be in [0, MaxTaps]");
    if (!std::isfinite(p.y_full_scale) || !(p.y_full_scale > 0.0)) return invalid("y_full_scale", "must be positive");
    if (!std::isfinite(p.u_full_scale) || !(p.u_full_scale > 0.0)) return invalid("u_full_scale", "must be positive");
    if (std::isnan(p.u_min) || std::isnan(p.u_max) || !(p.u_min < p.u_max))
      return invalid("u_max", "must be greater than u_min");
    if (const Status s = limits_within_full_scale<T>(p.u_min, p.u_max, p.u_full_scale); !s.ok()) return s;
    // the full scales are Q31's: double and float work in physical units
    const double ks = tr::is_fixed ? p.y_full_scale / p.u_full_scale : 1.0;
    const double us = tr::is_fixed ? p.u_full_scale : 1.0;
    bool ok = true;
    for (int i = 0; i < p.nF + p.nH; ++i) {  // F and H both act on past u: one list
      const bool f = i < p.nF;
      const SmithTap t = f ? p.F[i] : p.H[i - p.nF];
      if (t.lag < 1 || t.lag >= Capacity) return invalid(f ? "F" : "H", "lag must be in [1, Capacity)");
      if (t.coef == 0.0) continue;
      ku_[nu_] = tr::gain_from_double(f ? -t.coef : t.coef, ok);
      if (!ok) return invalid(f ? "F" : "H", "tap out of the scalar type's range");
      fv_[nu_] = f && p.anti_windup;
      lu_[nu_++] = t.lag;
    }
    const bool two = p.nGT > 0;  // GT on r and -G on y, else G on e
    for (int i = 0; i < p.nGT + p.nG; ++i) {  // GT (r) and G (e or y): same scaling, same checks
      const bool r = i < p.nGT;
      const SmithTap t = r ? p.GT[i] : p.G[i - p.nGT];
      if (t.lag < 0 || t.lag >= Capacity) return invalid(r ? "GT" : "G", "lag must be in [0, Capacity)");
      if (t.coef == 0.0) continue;
      const G k = tr::gain_from_double((two && !r ? -t.coef : t.coef) * ks, ok);
      if (!ok) return invalid(r ? "GT" : "G", "tap out of the scalar type's range (rescale)");
      if (r) { kr_[nr_] = k; lr_[nr_++] = t.lag; } else { kx_[nx_] = k; lx_[nx_++] = t.lag; }
    }
    two_dof_ = two;
    return scalar_limits(p.u_min, p.u_max, us, u_min_, u_max_);
  }

  G ku_[2 * MaxTaps]{};  ///< u taps (-F, +H), non-zero only
  int lu_[2 * MaxTaps]{};
  bool fv_[2 * MaxTaps]{}; ///< the tap reads the v ring (F with anti-windup), else the u ring
  G kx_[MaxTaps]{};      ///< taps on x = e (G) or x = y (-G, 2DOF), non-zero only
  int lx_[MaxTaps]{};
  G kr_[MaxTaps]{};      ///< r taps (GT, 2DOF only), non-zero only
  int lr_[MaxTaps]{};
  int nu_ = 0, nx_ = 0, nr_ = 0;
  bool two_dof_ = false; ///< nGT > 0: x = y and r is stored, else x = e = r - y
  T u_min_{}, u_max_{};
  T uh_[Capacity]{};     ///< ring of applied u; uh_[head_ - L] = u_{k-L}
  T vh_[Capacity]{};     ///< ring of unsaturated v (read by F with anti-windup)
  T xh_[Capacity]{};     ///< ring of x (e, or y for the 2DOF predictor); xh_[head_ - L] = x_{k-L}
  T rh_[Capacity]{};     ///< ring of r (2DOF only); rh_[head_ - L] = r_{k-L}
  int head_ = 0;
  T v_{};                ///< last compute()'s unsaturated output
  T u_{};
  bool fault_ = false;
  Status status_{};
};

}  // namespace twodof::runtime
