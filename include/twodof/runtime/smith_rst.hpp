#pragma once
// twodof/runtime/smith_rst.hpp -- the 2DOF Smith predictor for a target in its own structure
// (001_7230bee9adfb29eb.txt part 3; include/twodof/control/smith.hpp), C++17, no heap, in
// double, float or saturating Q31 (fixed_point.hpp):
//   ym = D1 u_a (the delay-free model B/A driven by the APPLIED u),   y_c = y + ym_k - ym_{k-d},
//   R u = T r - S y_c (runtime::Rst: its realization, anti-windup and limits).
// Why a class of its own and not a mode of runtime::Smith (smith.hpp): the tap form multiplies
// the law by A (u_k = -F.uF + H.uH + GT.r - G.y with G = A S), and near z = 1 the sums of its
// taps that set the loop lose cond = sum|G_i| / |sum G_i| times the scalar's epsilon (4.0e8 on
// examples/001_smith_rst.toml: float deviates by more than the signal; in Q31 the taps reach
// 4.8e3 y_full_scale, so the headroom rule needs u_full_scale 16384 and the loop deviates by
// 5.9e-2).  This class never forms A S: it holds two runtime::Rst realizations -- the law on
// (r, y_c) of the design's own degree, and the model -- and a ring of the model's output, so
// its parameters (A, B, d, R, S, T) and states (the model's, the ring, the law's) are not the
// tap form's; one header per concept.
//  * Model: ym_{k+1} = (z B/A) u_k, i.e. runtime::Rst<T, NA> with R = A, T = z B (proper: deg B
//    < deg A), S = 0, no limits and no anti-windup, run as compute(u_a, 0) in update(); it
//    takes the Rst's realization (RstForm; automatic: the delta form where the coefficient
//    form's rounding of A near z = 1 would cost more than 1e-6 relative, rst_conditioning()),
//    so it stays exact at fast sampling as the law does; in Q31 automatic falls back to the
//    coefficient form when the delta form breaks the model's headroom rule (its coefficients
//    and states carry 1/D^(j-1)).  Its input u is in units of u_full_scale and its output ym in
//    units of y_full_scale (Q31), the Rst full scales swapped; in the coefficient form its
//    products a_j ym and partial sums must stay inside y_full_scale too (the loop's peaks:
//    y_full_scale >= max |a_j| |ym|, 4 for examples/001_smith_rst.toml where 2 holds y).
//  * Delay line: a ring of Capacity > d past model outputs (compile-time size, no heap);
//    y_c = y + (ym_k - ym_{k-d}) in that order (Q31: saturating adds).
//  * Law: runtime::Rst<T, NR> on (r, y_c) with its observer-form anti-windup (Ao, default z^NR)
//    and the output limits.  Unsaturated this is the tap form's law exactly (control/smith.hpp:
//    multiply by A).  Saturated it is the Smith predictor's classic anti-windup: the model sees
//    what the plant received, so y_c stays the delay-free prediction, and the law's observer
//    keeps its own states consistent with the applied u (a saturated loop settles; tested).
//    The tap form's anti-windup (Ao = z^d (A R + B S) on the equivalent RST) is another choice.
// API as runtime::Rst/Smith: compute(r, y) / update(u_applied); reset() and reset(u0, r0, y0)
// (the model and the ring at the rest of the applied u0 clamped, ym = D1(1) u_a; the law at rest
// at (r0, y0 = y_c, u0)); set_limits(); retune() and stage() + apply_staged()
// (shadow_set.hpp): the law's states are corrected as runtime::Rst::apply_staged() does
// (bumpless at rest), a changed model restarts at the rest of the last applied u (y_c = y then,
// exact at rest; away from rest the prediction restarts from there), an unchanged model and the
// ring keep their signals; the law's realization and delta step must stay (as Rst's stage()).
// derive() validates and names the field: the law's as runtime::Rst's; the model's as "A", "B"
// (B must be strictly proper: B[0] = 0), "d" (in [0, Capacity)); the Q31 headroom rule of both
// (docs/runtime.md): the law's on r, y_c within y_full_scale (u_full_scale), the model's on u
// within u_full_scale (refused as y_full_scale: B's products exceed it).  The peaks of the
// states are the loop's: codegen computes them (codegen/c_codegen.hpp smith_rst_peaks()).
// Guards as runtime::Rst: a non-finite r, y or u_a faults, the output is held until reset().
#include <cmath>
#include <cstring>

#include "twodof/runtime/fixed_point.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/shadow_set.hpp"
#include "twodof/runtime/status.hpp"

namespace twodof::runtime {

template <int NA, int NR>
struct SmithRstParams {
  static_assert(NA >= 1 && NA <= 32 && NR >= 0 && NR <= 32, "SmithRst: NA in [1, 32], NR in [0, 32]");
  double A[NA + 1] = {};  ///< model denominator, descending powers of z, A[0] != 0
  double B[NA + 1] = {};  ///< model numerator padded to NA + 1 coefficients, B[0] = 0 (strictly proper)
  int d = 0;              ///< dead time in whole samples, in [0, Capacity)
  double R[NR + 1] = {};  ///< the law, as runtime::RstParams (R[0] != 0; S, T padded)
  double S[NR + 1] = {};
  double T[NR + 1] = {};
  double Ao[NR + 1] = {};  ///< the law's anti-windup observer, monic (all zero: z^NR)
  double Ts = 0.0;         ///< sample time [s], positive
  double u_min = -HUGE_VAL, u_max = HUGE_VAL;
  double y_full_scale = 1.0, u_full_scale = 1.0;  ///< Q31 only: r, y, y_c and ym; u
  bool anti_windup = true;                        ///< the law's observer form
  RstForm form = RstForm::automatic;              ///< the law's realization
  RstForm model_form = RstForm::automatic;        ///< the model's realization
};

template <class Tp, int NA, int NR>
struct SmithRstCoeffs {
  RstCoeffs<Tp, NR> law{};
  RstCoeffs<Tp, NA> model{};
  typename scalar_traits<Tp>::gain dc{};  ///< D1(1) (0 for a model with an integrator), u to y units
  int d = 0;
};

namespace smith_rst_detail {
/// The model as runtime::Rst parameters: R = A, T = z B, S = 0, no limits, no anti-windup; its
/// "r" is u (u_full_scale) and its output ym (y_full_scale).
template <int NA, int NR>
RstParams<NA> model_params(const SmithRstParams<NA, NR>& p) {
  RstParams<NA> m;
  for (int i = 0; i <= NA; ++i) {
    m.R[i] = p.A[i];
    m.T[i] = i < NA ? p.B[i + 1] : 0.0;
  }
  m.Ts = p.Ts;
  m.y_full_scale = p.u_full_scale;
  m.u_full_scale = p.y_full_scale;
  m.anti_windup = false;
  m.form = p.model_form;
  return m;
}
template <int NA, int NR>
RstParams<NR> law_params(const SmithRstParams<NA, NR>& p) {
  RstParams<NR> q;
  for (int i = 0; i <= NR; ++i) { q.R[i] = p.R[i]; q.S[i] = p.S[i]; q.T[i] = p.T[i]; q.Ao[i] = p.Ao[i]; }
  q.Ts = p.Ts; q.u_min = p.u_min; q.u_max = p.u_max;
  q.y_full_scale = p.y_full_scale; q.u_full_scale = p.u_full_scale;
  q.anti_windup = p.anti_windup; q.form = p.form;
  return q;
}
/// runtime::Rst's status for the model, in the model's field names.
inline Status model_status(Status s) {
  if (s.ok()) return s;
  const auto is = [&](const char* f) { return std::strcmp(s.field, f) == 0; };
  if (is("u_full_scale"))
    return invalid("y_full_scale", "breaks the headroom rule for the model: a product of u (within u_full_scale) "
                                   "with a coefficient of B exceeds it (docs/runtime.md)");
  if (is("y_full_scale")) return invalid("u_full_scale", s.problem);
  if (is("R") || is("Ao")) return invalid("A", s.problem);
  if (is("T") || is("S")) return invalid("B", s.problem);
  return s;
}
/// D1(1) = B(1)/A(1) of A, B given with n + 1 coefficients (descending powers), or 0 for a model
/// with an integrator: A(1) below the rounding of its sum (rst_detail::shift_to_w's floor, so an
/// integrator's A(1) is exactly 0).  Not a template: codegen computes the same number.
inline double model_dc(const double* A, const double* B, int n) {
  double a = 0.0, b = 0.0, w = 0.0;
  for (int i = 0; i <= n; ++i) { a += A[i]; b += B[i]; w += std::fabs(A[i]); }
  return std::fabs(a) <= 32.0 * (n + 1) * 1.1102230246251565e-16 * w ? 0.0 : b / a;
}
/// The checks runtime::Rst's derive() does not make: Ts, the delay d in [0, capacity), A and B
/// finite, A[0] != 0, B strictly proper (B[0] = 0).  Not a template: codegen makes the same.
inline Status check_structure(const double* A, const double* B, int n, int d, int capacity, double Ts) {
  if (!std::isfinite(Ts) || !(Ts > 0.0)) return invalid("Ts", "must be positive and finite");
  if (d < 0 || d >= capacity) return invalid("d", "must be in [0, Capacity) (the delay line's size)");
  for (int i = 0; i <= n; ++i) {
    if (!std::isfinite(A[i])) return invalid("A", "coefficients must be finite");
    if (!std::isfinite(B[i])) return invalid("B", "coefficients must be finite");
  }
  if (A[0] == 0.0) return invalid("A", "leading coefficient must be non-zero (pad B, not A)");
  if (B[0] != 0.0) return invalid("B", "the model B/A must be strictly proper: B[0] = 0 (pad B to NA + 1)");
  return Status{};
}
}  // namespace smith_rst_detail

/// The coefficients of p (runtime::derive of the law and the model, the DC gain, d), validated
/// for a delay line of `capacity` past model outputs.
template <class Tp, int NA, int NR>
Status derive(const SmithRstParams<NA, NR>& p, SmithRstCoeffs<Tp, NA, NR>& k, int capacity) {
  using tr = scalar_traits<Tp>;
  if (const Status s = smith_rst_detail::check_structure(p.A, p.B, NA, p.d, capacity, p.Ts); !s.ok()) return s;
  if (const Status s = derive<Tp, NR>(smith_rst_detail::law_params(p), k.law); !s.ok()) return s;
  RstParams<NA> mp = smith_rst_detail::model_params(p);
  Status ms = derive<Tp, NA>(mp, k.model);
  // Q31, automatic: the delta form's coefficients and states carry 1/D^(j-1) (rst.hpp), which the
  // model's products of u rarely have the headroom for; then the coefficient form (its rounding,
  // kappa 2^-31, is 1.9e-5 for 001_smith_rst's model)
  if (tr::is_fixed && p.model_form == RstForm::automatic && !ms.ok() && k.model.form == RstForm::delta &&
      std::strcmp(ms.field, "u_full_scale") == 0) {
    mp.form = RstForm::coefficient;
    ms = derive<Tp, NA>(mp, k.model);
  }
  if (const Status s = smith_rst_detail::model_status(ms); !s.ok()) return s;
  const double ks = tr::is_fixed ? p.u_full_scale / p.y_full_scale : 1.0;  // u units to y units
  bool ok = true;
  k.dc = tr::gain_from_double(smith_rst_detail::model_dc(p.A, p.B, NA) * ks, ok);
  if (!ok) return invalid("B", "the model's DC gain B(1)/A(1) is out of the scalar type's range (rescale)");
  k.d = p.d;
  return Status{};
}

/// Validate coefficients computed elsewhere (a target's SmithRst(const SmithRstCoeffs&)).
template <class Tp, int NA, int NR>
Status check(const SmithRstCoeffs<Tp, NA, NR>& k, int capacity) {
  if (k.d < 0 || k.d >= capacity) return invalid("d", "must be in [0, Capacity) (the delay line's size)");
  if (const Status s = check(k.law); !s.ok()) return s;
  if (!scalar_traits<Tp>::gain_ok(k.dc)) return invalid("coeffs", "the DC gain is not finite");
  return smith_rst_detail::model_status(check(k.model));
}

template <class Tp, int NA, int NR, int Capacity>
class SmithRst {
  static_assert(Capacity >= 1, "SmithRst: Capacity >= 1 (more than the delay d)");

 public:
  using traits = scalar_traits<Tp>;
  using Params = SmithRstParams<NA, NR>;
  using Coeffs = SmithRstCoeffs<Tp, NA, NR>;

  explicit SmithRst(const Params& p = Params{}) { configure(p); }
  /// From host-computed coefficients: no double arithmetic on the target (check()).
  explicit SmithRst(const Coeffs& k) { configure(k); }

  Status configure(const Params& p) {
    Coeffs k;
    status_ = derive<Tp, NA, NR>(p, k, Capacity);
    install(k);
    return status_;
  }
  Status configure(const Coeffs& k) {
    status_ = check<Tp, NA, NR>(k, Capacity);
    install(k);
    return status_;
  }

  /// ym_k (computed by the last update()) enters the ring; u = the law at (r, y + ym_k - ym_{k-d}).
  Tp compute(Tp r, Tp y) {
    ymh_[head_] = ym_;
    const Tp yc = y + (ym_ - ymh_[index(c_.d)]);
    return law_.compute(r, yc);
  }

  /// The law's update, then the model driven by the applied u: ym_{k+1}.
  void update(Tp u_applied) {
    law_.update(u_applied);
    ua_ = u_applied;
    ym_ = model_.compute(u_applied, Tp{});
    model_.update(ym_);  // (no anti-windup: the value is not read)
    head_ = head_ + 1 == Capacity ? 0 : head_ + 1;
  }

  /// Clear every state and the fault (invalid parameters stay faulted).
  void reset() {
    law_.reset();
    rest_model(Tp{});
  }
  /// Initialised reset: the loop at rest at (r0, y0) with output u0 -- the model and the ring
  /// at the rest of the applied u_a = u0 clamped into the limits (ym = D1(1) u_a, so y_c = y0),
  /// the law at rest at (r0, y_c = y0, u0) (runtime::Rst::reset(u0, r0, y0)).  The first
  /// compute(r0, y0) returns u0 (to the rounding of the sums).
  void reset(Tp u0, Tp r0, Tp y0) {
    law_.reset(u0, r0, y0);
    rest_model(status_.ok() ? clamp(u0, law_.coeffs().u_min, law_.coeffs().u_max) : Tp{});
  }

  /// New parameters at run time (between update() and the next compute()): validated as
  /// configure() does, and the law's realization and delta step must stay; swapped in as the
  /// header comment says (bumpless at rest).  Refused: nothing changes.
  Status retune(const Params& p) {
    Coeffs k;
    const Status s = derive_for_swap(p, k);
    if (s.ok()) swap(k);
    return s;
  }
  /// Shadow parameter set (shadow_set.hpp): stage() validates and stores, apply_staged() at a
  /// sample boundary swaps it in as retune() does; a second stage() before the swap is refused.
  Status stage(const Params& p) { return shadow_.stage([&](Coeffs& k) { return derive_for_swap(p, k); }); }
  bool apply_staged() { return shadow_.apply([this](const Coeffs& k) { swap(k); }); }

  /// New output limits (the law's; runtime::Rst::set_limits): no state needs correcting, the
  /// model and the law's observer read the applied values.  Refused unless u_min < u_max.
  Status set_limits(Tp u_min, Tp u_max) { return law_.set_limits(u_min, u_max); }

  bool fault() const { return law_.fault() || model_.fault(); }
  Status status() const { return status_; }
  Tp last_output() const { return law_.last_output(); }
  /// The coefficients in force (the law's limits are those of set_limits()).
  Coeffs coeffs() const { Coeffs k = c_; k.law = law_.coeffs(); return k; }
  /// The model's next output ym_{k+1} (y units), for the peaks a Q31 scaling needs.
  Tp model_output() const { return ym_; }

 private:
  int index(int lag) const { const int i = head_ - lag; return i < 0 ? i + Capacity : i; }

  void install(const Coeffs& k) {
    c_ = k;
    if (status_.ok()) {
      law_.configure(k.law);
      model_.configure(k.model);
    } else {  // a set that check() refuses (u_min = u_max = 0): both stay faulted
      law_.configure(RstCoeffs<Tp, NR>{});
      model_.configure(RstCoeffs<Tp, NA>{});
    }
    reset();
  }

  // the model and the ring at the rest of the applied ua: ym = D1(1) ua
  void rest_model(Tp ua) {
    const Tp ym0 = status_.ok() ? c_.dc * ua : Tp{};
    model_.reset(ym0, ua, Tp{});
    for (int i = 0; i < Capacity; ++i) ymh_[i] = ym0;
    ym_ = ym0;
    ua_ = ua;
    head_ = 0;
  }

  Status derive_for_swap(const Params& p, Coeffs& k) const {
    Status s = derive<Tp, NA, NR>(p, k, Capacity);
    const RstCoeffs<Tp, NR>& now = law_.coeffs();
    if (s.ok() && (k.law.form != now.form ||
                   (now.form == RstForm::delta && std::memcmp(&k.law.dl, &now.dl, sizeof now.dl) != 0)))
      s = invalid("form", "a new set must keep the law's realization (and delta step) in force; configure() changes it");
    if (s.ok() && !status_.ok()) s = invalid("configure", "the parameters in force are invalid: configure() first");
    return s;
  }

  static bool same_model(const RstCoeffs<Tp, NA>& a, const RstCoeffs<Tp, NA>& b) {
    return a.form == b.form && std::memcmp(a.t, b.t, sizeof a.t) == 0 && std::memcmp(a.ms, b.ms, sizeof a.ms) == 0 &&
           std::memcmp(a.mao, b.mao, sizeof a.mao) == 0 && std::memcmp(&a.dl, &b.dl, sizeof a.dl) == 0;
  }

  // law: runtime::Rst's bumpless swap at the last applied u; model: kept when unchanged, else
  // restarted at the rest of the last applied u under the new one
  void swap(const Coeffs& k) {
    law_.stage(k.law);  // validated by derive_for_swap(): keeps the realization
    law_.apply_staged(ua_);
    const bool model_changed = !same_model(k.model, c_.model) || std::memcmp(&k.dc, &c_.dc, sizeof k.dc) != 0;
    c_ = k;
    if (model_changed) {
      model_.configure(k.model);
      rest_model(ua_);  // the ring holds ym of the new model at rest: y_c = y
    }
  }

  Coeffs c_{};
  Rst<Tp, NR> law_{};
  Rst<Tp, NA> model_{};
  Tp ymh_[Capacity]{};  ///< ring of model outputs; ymh_[head_ - L] = ym_{k-L}
  Tp ym_{};             ///< ym_k for the next compute()
  Tp ua_{};             ///< the last applied u
  int head_ = 0;
  Status status_{};
  ShadowSet<Coeffs> shadow_{};
};

}  // namespace twodof::runtime
