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
// Start and parameter changes (issue 14): reset(u0, r0, y0) fills the rings with the history of
// a loop at rest at (r0, y0) with output u0 (v = u0, applied u = u0 clamped), so the model's
// delayed output starts where the plant is.  retune(p) and the shadow set (stage() +
// apply_staged()) swap in new taps and limits with no state correction: the rings hold signals
// (u, v, e or y, r), not sums of the old coefficients, so the new law reads the true history;
// at rest its first output is the new law's rest output there -- the old output when the new
// law keeps integral action (1 + sum F = sum H, and for the 2DOF predictor sum GT = sum G at
// r = y) -- which is what runtime::Rst's corrected apply_staged() gives at rest too (the
// equivalent RST, control/smith.hpp: R' = z^d P - B S, R'(1) = 1 + sum F - sum H).
#include <cmath>

#include "twodof/runtime/fixed_point.hpp"
#include "twodof/runtime/shadow_set.hpp"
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
    status_ = derive(p, c_);
    reset();
    return status_;
  }

  T compute(T r, T y) {
    if (fault_) return u_;
    if (c_.two_dof) {  // x_k = y_k, r_k at the head; lag L is at head - L
      xh_[head_] = y;
      rh_[head_] = r;
    } else {
      xh_[head_] = r - y;  // e_k
    }
    T v = T{};
    for (int i = 0; i < c_.nu; ++i) v = v + c_.ku[i] * (c_.fv[i] ? vh_ : uh_)[index(c_.lu[i])];
    for (int i = 0; i < c_.nr; ++i) v = v + c_.kr[i] * rh_[index(c_.lr[i])];
    for (int i = 0; i < c_.nx; ++i) v = v + c_.kx[i] * xh_[index(c_.lx[i])];
    if (!traits::is_normal(v)) {  // as runtime/rst.hpp: a fault, or a v to flush to 0
      if (!traits::is_finite(v)) { fault_ = true; return u_; }
      v = T{};
    }
    v_ = v;
    u_ = clamp(v, c_.u_min, c_.u_max);
    return u_;
  }

  void update(T u_applied) {
    if (fault_) return;
    if (!traits::is_finite(u_applied)) { fault_ = true; return; }
    uh_[head_] = u_applied;  // becomes lag 1 after the advance
    vh_[head_] = v_;
    head_ = head_ + 1 == Capacity ? 0 : head_ + 1;
  }

  void reset() { fill(T{}, T{}, T{}, T{}, T{}); }
  /// Initialised reset: the rings hold the history of a loop at rest at reference r0 and
  /// measurement y0 with output u0 (every past v = u0, every applied u = u0 clamped into the
  /// limits, e = r0 - y0, or y = y0 and r = r0 for the 2DOF predictor); the output is held at
  /// u0 clamped until the first compute(), which with integral action at that rest returns u0
  /// (to the rounding of the sums).  A controller with invalid parameters stays faulted.
  void reset(T u0, T r0, T y0) {
    const T ua = status_.ok() ? clamp(u0, c_.u_min, c_.u_max) : T{};
    fill(ua, u0, c_.two_dof ? y0 : r0 - y0, r0, u0);
  }

  /// New taps and limits at run time (between update() and the next compute()): validated as
  /// configure() does, then swapped in without touching the rings (see the header comment:
  /// bumpless at rest whenever the new law keeps integral action).  Invalid parameters are
  /// refused and nothing changes.
  Status retune(const SmithParams<MaxTaps>& p) {
    Taps k;
    const Status s = derive(p, k);
    if (s.ok()) c_ = k;
    return s;
  }
  /// Shadow parameter set (shadow_set.hpp, as runtime/pid2.hpp): stage() validates and stores
  /// (from a background task), apply_staged() at a sample boundary swaps it in; a second
  /// stage() before the swap is refused.
  Status stage(const SmithParams<MaxTaps>& p) { return shadow_.stage([&](Taps& k) { return derive(p, k); }); }
  bool apply_staged() { return shadow_.apply([this](const Taps& k) { c_ = k; }); }

  /// New output limits at run time (between update() and the next compute()), without a full
  /// parameter set.  No state needs correcting: the model's H taps read the applied values and,
  /// with the anti-windup, the F taps the unsaturated v, so the next output is the law's,
  /// clamped into the new limits.  Refused (nothing changes) unless u_min < u_max.
  Status set_limits(T u_min, T u_max) {
    if (!(u_min < u_max)) return invalid("u_max", "must be greater than u_min");
    c_.u_min = u_min; c_.u_max = u_max;
    return Status{};
  }

  bool fault() const { return fault_; }
  Status status() const { return status_; }
  T last_output() const { return u_; }

 private:
  // The law's coefficients: what configure(), retune() and stage() derive.
  struct Taps {
    G ku[2 * MaxTaps]{};  ///< u taps (-F, +H), non-zero only
    int lu[2 * MaxTaps]{};
    bool fv[2 * MaxTaps]{}; ///< the tap reads the v ring (F with anti-windup), else the u ring
    G kx[MaxTaps]{};      ///< taps on x = e (G) or x = y (-G, 2DOF), non-zero only
    int lx[MaxTaps]{};
    G kr[MaxTaps]{};      ///< r taps (GT, 2DOF only), non-zero only
    int lr[MaxTaps]{};
    int nu = 0, nx = 0, nr = 0;
    bool two_dof = false; ///< nGT > 0: x = y and r is stored, else x = e = r - y
    T u_min{}, u_max{};
  };

  int index(int lag) const { const int i = head_ - lag; return i < 0 ? i + Capacity : i; }

  // reset()'s rings: applied u = ua, v = v0, x = x0, r = r0; the output held at v0 clamped
  void fill(T ua, T v0, T x0, T r0, T u0) {
    for (int i = 0; i < Capacity; ++i) { uh_[i] = ua; vh_[i] = v0; xh_[i] = x0; rh_[i] = r0; }
    v_ = v0;
    head_ = 0;
    fault_ = !status_.ok();
    u_ = status_.ok() ? clamp(u0, c_.u_min, c_.u_max) : T{};
  }

  static Status derive(const SmithParams<MaxTaps>& p, Taps& k) {
    using tr = scalar_traits<T>;
    k.nu = k.nx = k.nr = 0;
    k.two_dof = false;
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
      k.ku[k.nu] = tr::gain_from_double(f ? -t.coef : t.coef, ok);
      if (!ok) return invalid(f ? "F" : "H", "tap out of the scalar type's range");
      k.fv[k.nu] = f && p.anti_windup;
      k.lu[k.nu++] = t.lag;
    }
    const bool two = p.nGT > 0;  // GT on r and -G on y, else G on e
    for (int i = 0; i < p.nGT + p.nG; ++i) {  // GT (r) and G (e or y): same scaling, same checks
      const bool r = i < p.nGT;
      const SmithTap t = r ? p.GT[i] : p.G[i - p.nGT];
      if (t.lag < 0 || t.lag >= Capacity) return invalid(r ? "GT" : "G", "lag must be in [0, Capacity)");
      if (t.coef == 0.0) continue;
      const G g = tr::gain_from_double((two && !r ? -t.coef : t.coef) * ks, ok);
      if (!ok) return invalid(r ? "GT" : "G", "tap out of the scalar type's range (rescale)");
      if (r) { k.kr[k.nr] = g; k.lr[k.nr++] = t.lag; } else { k.kx[k.nx] = g; k.lx[k.nx++] = t.lag; }
    }
    k.two_dof = two;
    if (const Status s = scalar_limits(p.u_min, p.u_max, us, k.u_min, k.u_max); !s.ok()) return s;
    // Q31 rule 4 (headroom, docs/runtime.md; issue 15 sec. 3): every product of a tap with r, y
    // or e stays inside u_full_scale for them within y_full_scale (a saturated term gives v the
    // wrong value; status ok before).  The u taps act on values already inside u_full_scale;
    // their partial sums are the loop's (codegen emits the 2DOF predictor as its equivalent
    // RST, whose rule is runtime/rst.hpp's).
    if constexpr (tr::is_fixed) {
      for (int i = 0; i < k.nx + k.nr; ++i)
        if (std::fabs((i < k.nx ? k.kx[i] : k.kr[i - k.nx]).to_double()) > 1.0)
          return invalid("u_full_scale", "breaks the headroom rule: a tap times r, y or e (G, GT) exceeds it for "
                                         "them within y_full_scale (docs/runtime.md)");
    }
    return Status{};
  }

  Taps c_{};
  T uh_[Capacity]{};     ///< ring of applied u; uh_[head_ - L] = u_{k-L}
  T vh_[Capacity]{};     ///< ring of unsaturated v (read by F with anti-windup)
  T xh_[Capacity]{};     ///< ring of x (e, or y for the 2DOF predictor); xh_[head_ - L] = x_{k-L}
  T rh_[Capacity]{};     ///< ring of r (2DOF only); rh_[head_ - L] = r_{k-L}
  int head_ = 0;
  T v_{};                ///< last compute()'s unsaturated output
  T u_{};
  bool fault_ = false;
  Status status_{};
  ShadowSet<Taps> shadow_{};
};

}  // namespace twodof::runtime
