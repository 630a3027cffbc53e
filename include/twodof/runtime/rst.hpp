#pragma once
// twodof/runtime/rst.hpp -- discrete RST controller of order N for a target (C++17; no heap,
// no exceptions, no RTTI), in double, float or saturating Q31 (fixed_point.hpp).
//
//   R(q) u = T(q) r - S(q) y      (001_7230bee9adfb29eb.txt part 1; include/twodof/control/rst.hpp)
// R, S, T in descending powers of z, each given with N + 1 coefficients (pad S and T with
// leading zeros; R's leading coefficient must be non-zero, and R is normalised to monic).
// Anti-windup in the observer-polynomial form of Astrom & Wittenmark (Computer-Controlled
// Systems, 3rd ed., sec. 9.4 "Integrator windup", Fig 9.13):
//   Ao(q) v = T(q) r - S(q) y + (Ao(q) - R(q)) u_a,   u = sat(v),
// with u_a the applied actuator value given to update() and Ao monic of degree N (the
// observer polynomial; Ao = z^N, the default, uses the applied past outputs directly).  When
// u_a = v the law is R v = T r - S y exactly.  anti_windup = false runs R v = T r - S y on
// the unsaturated v.
// Realizations (RstForm; RstParams::form = automatic picks one by rst_conditioning()):
//  * coefficient: transposed direct form in powers of z; compute() does v = t0 r - s0 y + p1
//    (three products), update(u_a) moves the partial sums p_j (j = 1..N):
//      p_j <- p_{j+1} + t_j r - s_j y - ao_j v + (ao_j - r_j) u_a,   p_{N+1} = 0 (not added).
//    Near z = 1 it loses digits: a root of R, S or T at distance e from 1 is set by
//    coefficient differences of relative size e^m, and rounding to the scalar's epsilon moves
//    the loop by kappa eps (rst_conditioning; kappa ~ 6e4 for the linear-motor PID at
//    Ts = 5e-5 s: float settled 0.36 % off).
//  * delta: the same law in the delta operator delta = (z - 1)/D with a step D = 2^k
//    (Middleton & Goodwin, "Digital Control and Estimation: A Unified Approach", 1990,
//    ch. 2-3: the transposed direct form in delta), written on the windup error e_w = u_a - v:
//      R v = T r - S y + (Ao - R) e_w     (Ao v = T r - S y + (Ao - R) u_a rearranged),
//    compute() as above (v = t0 r - s0 y + x_1), update(u_a) integrates the states
//      x_j <- x_j + (D x_{j+1} + t_j r - s_j y - r_j v + g_j e_w),   x_{N+1} = 0,
//    with t_j, s_j, r_j, g_j the coefficients of T, S, R, Ao - R in powers of w = z - 1 over
//    D^(j-1).  A root of R at z = 1 (the integrator) has the w-coefficient 0 exactly (below
//    double's rounding of the z-coefficients it is set to 0), so float keeps the integrator
//    exact and the loop's DC gain T(1)/S(1) from coefficients of full relative precision.
// Guards and scaling as runtime/pid2.hpp: a non-finite input or result raises fault() and
// holds the last output until reset(); double and float in physical units, Q31 with r, y in
// units of y_full_scale and u of u_full_scale.  A v below the normal range is flushed to 0
// (see compute()), so that a loop decaying to rest ends at 0, not in the subnormal range.
// Coefficient change (stage() + apply_staged()): the partial sums are corrected for the new
// coefficients as if the last inputs (r, y, v, u_a) had been constant over the last N samples,
// so that at rest the new law continues from the old output (bumpless; see apply_staged()).
// A target without double constructs the controller from host-computed RstCoeffs (derive()).
#include <cmath>
#include <cstring>
#include <limits>

#include "twodof/runtime/fixed_point.hpp"
#include "twodof/runtime/status.hpp"

namespace twodof::runtime {

/// The realization of runtime::Rst (see above).  automatic: delta when the coefficient form's
/// rounding amplification kappa times the scalar's rounding unit exceeds kRstFormTolerance.
enum class RstForm : unsigned char { automatic, coefficient, delta };

inline const char* to_string(RstForm f) {
  return f == RstForm::delta ? "delta" : (f == RstForm::coefficient ? "coefficient" : "automatic");
}

/// kappa u above this picks the delta form (u the scalar's rounding unit): the coefficient
/// form then moves the loop by more than 1e-6 relative (the goal is 1e-4: issue 15).
constexpr double kRstFormTolerance = 1e-6;

/// The rounding unit of the scalar's coefficients: 2^-53 (double), 2^-24 (float), 2^-31
/// (Q31: a gain keeps a 31-bit mantissa).
template <class Tp>
constexpr double rounding_unit() {
  if constexpr (scalar_traits<Tp>::is_fixed) return 4.656612873077393e-10;
  else return std::numeric_limits<Tp>::epsilon() / 2;
}

template <int N>
struct RstParams {
  static_assert(N >= 0 && N <= 32, "Rst order N must be in [0, 32]");
  double R[N + 1] = {};   ///< R(z), descending powers, R[0] != 0
  double S[N + 1] = {};   ///< S(z), descending powers
  double T[N + 1] = {};   ///< T(z), descending powers
  double Ao[N + 1] = {};  ///< observer polynomial, monic (all zero: z^N)
  double Ts = 0.0;        ///< sample time [s] (informational; must be positive)
  double u_min = -HUGE_VAL;  ///< lower output limit (physical units)
  double u_max = HUGE_VAL;   ///< upper output limit (physical units)
  double y_full_scale = 1.0;  ///< Q31 only (runtime/pid2.hpp)
  double u_full_scale = 1.0;  ///< Q31 only
  bool anti_windup = true;
  RstForm form = RstForm::automatic;  ///< the realization; automatic: by rst_conditioning()
};

template <class Tp, int N>
struct RstCoeffs {
  using G = typename scalar_traits<Tp>::gain;
  // coefficient form: the z-coefficients; delta form: index 0 as here, j >= 1 the
  // w-coefficients (w = z - 1) over D^(j-1) of T, -S, -R and Ao - R (0 without anti-windup)
  G t[N + 1]{};   ///< T / R[0] (scaled)
  G ms[N + 1]{};  ///< -S / R[0] (scaled)
  G mao[N + 1]{}; ///< -ao_j (anti-windup on) or -r_j (off); delta: -r_j; index 0 unused
  G g[N + 1]{};   ///< ao_j - r_j (on) or 0 (off); index 0 unused
  Tp u_min{}, u_max{};
  RstForm form = RstForm::coefficient;  ///< the realization in force (never automatic)
  G dl{};         ///< delta form: the step D = 2^k
  G idl{};        ///< delta form: 1/D (apply_staged's correction)
};

/// The numbers behind the choice of realization (rst_conditioning()).
struct RstConditioning {
  /// The coefficient form's amplification of coefficient rounding: max over R, S, T, Ao and
  /// over the non-zero w-coefficients c_j (P(1 + w) = sum c_j w^(N-j)) of
  /// (sum_i |p_i| C(N-i, N-j)) / |c_j|, i.e. how much a relative rounding of the z-coefficients
  /// moves the roots near z = 1.  kappa u (u = rounding_unit<T>()) estimates the relative
  /// error of the loop in the coefficient form.
  double kappa = 1.0;
  int delta_exp = 0;  ///< the delta form's step D = 2^delta_exp, from R's root scale in w
};

namespace rst_detail {
/// c = P(1 + w) in descending powers of w (Taylor shift by repeated synthetic division: only
/// additions), and a = the same of |p| (the weights of the rounding bound).  Coefficients
/// below double's rounding of the shift (|c_j| <= 32 (N + 1) 2^-53 a_j) are set to 0: a root
/// at z = 1 (the integrator) then gives an exact 0.
template <int N>
void shift_to_w(const double* p, double* c, double* a) {
  for (int i = 0; i <= N; ++i) { c[i] = p[i]; a[i] = std::fabs(p[i]); }
  for (int i = 0; i < N; ++i)
    for (int j = 1; j <= N - i; ++j) { c[j] += c[j - 1]; a[j] += a[j - 1]; }
  for (int j = 0; j <= N; ++j)
    if (std::fabs(c[j]) <= 32.0 * (N + 1) * 1.1102230246251565e-16 * a[j]) c[j] = 0.0;
}
/// The polynomials of the law, normalised by R[0]: R, S, T and Ao (z^N when all zero).
template <int N>
void normalised(const RstParams<N>& p, double (*P)[N + 1]) {
  bool ao_zero = true;
  for (int i = 0; i <= N; ++i) ao_zero = ao_zero && p.Ao[i] == 0.0;
  for (int i = 0; i <= N; ++i) {
    P[0][i] = p.R[i] / p.R[0];
    P[1][i] = p.S[i] / p.R[0];
    P[2][i] = p.T[i] / p.R[0];
    P[3][i] = ao_zero ? (i == 0 ? 1.0 : 0.0) : p.Ao[i];
  }
}
}  // namespace rst_detail

/// kappa and the delta step of p (validated parameters: R[0] != 0, finite).  Double
/// arithmetic with + - * / and frexp only, so the target computes what the host does.
template <int N>
RstConditioning rst_conditioning(const RstParams<N>& p) {
  RstConditioning c;
  double P[4][N + 1], w[N + 1], a[N + 1];
  rst_detail::normalised<N>(p, P);
  int k = 0;
  bool scaled = false;
  for (int q = 0; q < 4; ++q) {
    rst_detail::shift_to_w<N>(P[q], w, a);
    for (int j = 1; j <= N; ++j) {
      if (w[j] == 0.0) continue;
      c.kappa = std::fmax(c.kappa, a[j] / std::fabs(w[j]));
      if (q == 0) {  // R's root scale: D ~ max_j |w_j|^(1/j), as a power of two
        int e = 0;
        std::frexp(w[j], &e);
        const int kj = e >= 0 ? e / j : -((-e + j - 1) / j);  // floor(e / j)
        k = scaled ? (kj > k ? kj : k) : kj;
        scaled = true;
      }
    }
  }
  // D in [2^-29, 1]: both D and 1/D are Q31 gains of full precision
  c.delta_exp = k > 0 ? 0 : (k < -29 ? -29 : k);
  return c;
}

/// The delta form's coefficients (see the header comment); false when one is out of range.
template <class Tp, int N>
bool derive_delta(const RstParams<N>& p, RstCoeffs<Tp, N>& k) {
  using tr = scalar_traits<Tp>;
  const double ks = tr::is_fixed ? p.y_full_scale / p.u_full_scale : 1.0;
  const int e = rst_conditioning<N>(p).delta_exp;
  double P[4][N + 1], W[4][N + 1], a[N + 1];
  rst_detail::normalised<N>(p, P);
  for (int q = 0; q < 4; ++q) rst_detail::shift_to_w<N>(P[q], W[q], a);
  bool ok = true, all = true;
  k.dl = tr::gain_from_double(std::ldexp(1.0, e), ok); all = all && ok;
  k.idl = tr::gain_from_double(std::ldexp(1.0, -e), ok); all = all && ok;
  k.t[0] = tr::gain_from_double(P[2][0] * ks, ok); all = all && ok;
  k.ms[0] = tr::gain_from_double(-P[1][0] * ks, ok); all = all && ok;
  k.mao[0] = tr::gain_from_double(0.0, ok);
  k.g[0] = tr::gain_from_double(0.0, ok);
  for (int j = 1; j <= N; ++j) {
    const int sh = -e * (j - 1);  // c_j / D^(j-1), exact (a power of two)
    k.t[j] = tr::gain_from_double(std::ldexp(W[2][j], sh) * ks, ok); all = all && ok;
    k.ms[j] = tr::gain_from_double(-std::ldexp(W[1][j], sh) * ks, ok); all = all && ok;
    k.mao[j] = tr::gain_from_double(-std::ldexp(W[0][j], sh), ok); all = all && ok;
    k.g[j] = tr::gain_from_double(p.anti_windup ? std::ldexp(W[3][j] - W[0][j], sh) : 0.0, ok); all = all && ok;
  }
  return all;
}

/// Q31 rule 4 (headroom, docs/runtime.md) for the coefficients in force, in Q31 units (u per
/// unit of y, scaled by y_full_scale / u_full_scale): every product of r or y with a coefficient
/// (t_j r, ms_j y, j = 0..N, in either form) and, in the coefficient form, the part of each
/// partial sum at rest that r and y set, p_j = sum_{i >= j} (t_i r + ms_i y) (as Pid2's filter
/// memory at rest), stay inside u_full_scale for r, y within y_full_scale.  The largest of
/// them: above 1 a term saturates and v is wrong, even of the wrong sign.  The part the
/// outputs set (-r_i u at rest) is the loop's, not a rule of the coefficients: codegen's loop
/// peaks cover it (codegen/q31_scaling.hpp).
/// (Any scalar: for double coefficients, derived in physical units, h is the rule's u_full_scale
/// per y_full_scale, which codegen's scaler needs.)
template <class Tp, int N>
double rst_headroom(const RstCoeffs<Tp, N>& k) {
  using tr = scalar_traits<Tp>;
  double h = 0.0, tail_t = 0.0, tail_s = 0.0;
  for (int j = N; j >= 0; --j) {
    const double t = tr::gain_to_double(k.t[j]), s = tr::gain_to_double(k.ms[j]);
    h = std::fmax(h, std::fmax(std::fabs(t), std::fabs(s)));
    if (k.form == RstForm::coefficient && j >= 1) {
      tail_t += t; tail_s += s;
      h = std::fmax(h, std::fabs(tail_t) + std::fabs(tail_s));
    }
  }
  return h;
}

/// The realization derive() puts in force for the scalar Tp: p.form, or for automatic the
/// delta form when kappa times Tp's rounding unit exceeds kRstFormTolerance.
template <class Tp, int N>
RstForm rst_form(const RstParams<N>& p) {
  if (p.form != RstForm::automatic) return p.form;
  return rst_conditioning<N>(p).kappa * rounding_unit<Tp>() > kRstFormTolerance ? RstForm::delta : RstForm::coefficient;
}

template <class Tp, int N>
Status derive(const RstParams<N>& p, RstCoeffs<Tp, N>& k) {
  using tr = scalar_traits<Tp>;
  if (!std::isfinite(p.Ts) || !(p.Ts > 0.0)) return invalid("Ts", "must be positive and finite");
  for (int i = 0; i <= N; ++i) {
    if (!std::isfinite(p.R[i])) return invalid("R", "coefficients must be finite");
    if (!std::isfinite(p.S[i])) return invalid("S", "coefficients must be finite");
    if (!std::isfinite(p.T[i])) return invalid("T", "coefficients must be finite");
    if (!std::isfinite(p.Ao[i])) return invalid("Ao", "coefficients must be finite");
  }
  if (p.R[0] == 0.0) return invalid("R", "leading coefficient must be non-zero (pad S and T, not R)");
  bool ao_zero = true;
  for (int i = 0; i <= N; ++i) ao_zero = ao_zero && p.Ao[i] == 0.0;
  if (!ao_zero && p.Ao[0] != 1.0) return invalid("Ao", "must be monic (Ao[0] = 1) or all zero");
  if (!std::isfinite(p.y_full_scale) || !(p.y_full_scale > 0.0)) return invalid("y_full_scale", "must be positive");
  if (!std::isfinite(p.u_full_scale) || !(p.u_full_scale > 0.0)) return invalid("u_full_scale", "must be positive");
  if (std::isnan(p.u_min) || std::isnan(p.u_max) || !(p.u_min < p.u_max))
    return invalid("u_max", "must be greater than u_min");
  if (const Status s = limits_within_full_scale<Tp>(p.u_min, p.u_max, p.u_full_scale); !s.ok()) return s;
  // the full scales are Q31's: double and float work in physical units
  const double r0 = p.R[0], ks = tr::is_fixed ? p.y_full_scale / p.u_full_scale : 1.0;
  const double us = tr::is_fixed ? p.u_full_scale : 1.0;
  bool ok = true, all = true;
  const RstForm form = rst_form<Tp, N>(p);
  k.form = form;
  if (form == RstForm::delta) {
    if (!derive_delta<Tp, N>(p, k)) return invalid("R", "a coefficient is out of the scalar type's range (rescale)");
  } else {
    for (int j = 0; j <= N; ++j) {
      const double rj = p.R[j] / r0, aoj = ao_zero ? 0.0 : p.Ao[j];
      k.t[j] = tr::gain_from_double(p.T[j] / r0 * ks, ok); all = all && ok;
      k.ms[j] = tr::gain_from_double(-p.S[j] / r0 * ks, ok); all = all && ok;
      k.mao[j] = tr::gain_from_double(j == 0 ? 0.0 : (p.anti_windup ? -aoj : -rj), ok); all = all && ok;
      k.g[j] = tr::gain_from_double(j == 0 ? 0.0 : (p.anti_windup ? aoj - rj : 0.0), ok); all = all && ok;
    }
    if (!all) return invalid("R", "a coefficient is out of the scalar type's range (rescale)");
  }
  if (const Status s = scalar_limits(p.u_min, p.u_max, us, k.u_min, k.u_max); !s.ok()) return s;
  if constexpr (tr::is_fixed) {
    // issue 15 sec. 3: status ok before, and the saturated terms gave v the wrong value
    if (rst_headroom<Tp, N>(k) > 1.0)
      return invalid("u_full_scale", "breaks the headroom rule: a product of r or y with a coefficient of T or S "
                                     "(or, in the coefficient form, a partial sum's part from r and y at rest) exceeds it "
                                     "for r, y within y_full_scale (docs/runtime.md)");
  }
  return Status{};
}

/// Validate coefficients computed elsewhere (a target's Rst(const RstCoeffs&)): Tp only.
template <class Tp, int N>
Status check(const RstCoeffs<Tp, N>& k) {
  using tr = scalar_traits<Tp>;
  for (int j = 0; j <= N; ++j)
    if (!tr::gain_ok(k.t[j]) || !tr::gain_ok(k.ms[j]) || !tr::gain_ok(k.mao[j]) || !tr::gain_ok(k.g[j]))
      return invalid("coeffs", "a coefficient is not finite (Q31: a shift is outside [-31, 30])");
  if (k.form != RstForm::coefficient && k.form != RstForm::delta) return invalid("form", "must be coefficient or delta");
  if (k.form == RstForm::delta && (!tr::gain_ok(k.dl) || !tr::gain_ok(k.idl)))
    return invalid("coeffs", "the delta step is not finite (Q31: a shift is outside [-31, 30])");
  if (!(k.u_min < k.u_max)) return invalid("u_max", "must be greater than u_min");
  return Status{};
}

template <class Tp, int N>
class Rst {
 public:
  using traits = scalar_traits<Tp>;

  explicit Rst(const RstParams<N>& p = RstParams<N>{}) { configure(p); }
  /// From host-computed coefficients: no double arithmetic on the target (check()).
  explicit Rst(const RstCoeffs<Tp, N>& k) { configure(k); }

  Status configure(const RstParams<N>& p) {
    status_ = derive<Tp, N>(p, c_);
    reset();
    return status_;
  }
  Status configure(const RstCoeffs<Tp, N>& k) {
    status_ = check(k);
    c_ = k;
    reset();
    return status_;
  }

  Tp compute(Tp r, Tp y) {
    // Floating point: a fault poisons p_1 and the stored r with NaN (poison()), so the
    // finiteness test of v is the only branch (as runtime/pid2.hpp); Q31 cannot overflow and
    // keeps an explicit flag.  One test covers r, y and the state: a non-finite r or y makes
    // t0 r or s0 y, and so v, non-finite (a zero gain times Inf or NaN is NaN).
    if constexpr (traits::is_fixed) { if (fault_) return last_output(); }
    Tp v = c_.t[0] * r + c_.ms[0] * y + p_[0];
    // one test (scalar_traits::is_normal): a non-finite v faults; a v below the normal range
    // is flushed to 0.  That is enough for the states: they hold no recursion of their own (a
    // partial sum shifts out in N samples), only through v and u_a, so with v flushed a loop
    // decaying to rest ends at exactly 0 instead of in the subnormal range.
    if (TWODOF_RUNTIME_UNLIKELY(!traits::is_normal(v))) {
      if (!traits::is_finite(v)) { poison(); return last_output(); }
      v = Tp{};
    }
    r_ = r; y_ = y; v_ = v;
    return clamp(v, c_.u_min, c_.u_max);
  }

  /// A non-finite u_applied reaches p_1 (IEEE: 0 x NaN = NaN), so fault() is true at once
  /// and the next compute() holds the output (and poisons, so the hold lasts until reset()).
  void update(Tp u_applied) {
    if (c_.form == RstForm::delta) { update_delta(u_applied); return; }
#if defined(__GNUC__)
#pragma GCC unroll 32
#endif
    for (int j = 1; j < N; ++j)
      p_[j - 1] = p_[j] + c_.t[j] * r_ + c_.ms[j] * y_ + c_.mao[j] * v_ + c_.g[j] * u_applied;
    // p_{N+1} = 0: the last partial sum starts at its first product (0 + x is x, but for the
    // sign of a zero)
    if constexpr (N > 0)
      p_[N - 1] = c_.t[N] * r_ + c_.ms[N] * y_ + c_.mao[N] * v_ + c_.g[N] * u_applied;
  }

  /// Clear the states and the fault (a controller with invalid parameters stays faulted).
  void reset() {
    for (int j = 0; j <= N; ++j) p_[j] = Tp{};
    r_ = y_ = v_ = Tp{};
    fault_ = false;
    if (!status_.ok()) poison();
  }

  /// Initialised reset: the states of a loop at rest at reference r0 and measurement y0 with
  /// output v = u0 and applied value u0 clamped into the limits, as if these had been constant
  /// for the last N samples (coefficient form: update()'s recurrence at constant inputs, so the
  /// partial sums are exactly those N such updates leave; delta form: every increment D x_{j+1}
  /// + q_j zero, x_{j+1} = -q_j/D, and x_1 = u0 - t0 r0 - s0 y0).  The first compute(r0, y0)
  /// then returns u0 (to the rounding of the sums), and the states stay there when (r0, y0, u0)
  /// is a rest of the law (R(1) u0 = T(1) r0 - S(1) y0; with an integrator r0 = y0 T(1)/S(1)),
  /// so a loop started there is bumpless.  A controller with invalid parameters stays faulted.
  void reset(Tp u0, Tp r0, Tp y0) {
    reset();
    if (!status_.ok()) return;
    const Tp ua = clamp(u0, c_.u_min, c_.u_max);
    r_ = r0; y_ = y0; v_ = u0;
    if (c_.form == RstForm::delta) {
      const Tp ew = ua - u0;
      for (int j = 1; j < N; ++j)
        p_[j] = -(c_.idl * (((c_.t[j] * r0 + c_.ms[j] * y0) + c_.mao[j] * u0) + c_.g[j] * ew));
    } else {
      for (int j = N; j >= 1; --j)  // update()'s sum, p_{N+1} = 0
        p_[j - 1] = (((j < N ? p_[j] + c_.t[j] * r0 : c_.t[j] * r0) + c_.ms[j] * y0) + c_.mao[j] * u0) + c_.g[j] * ua;
    }
    if (c_.form == RstForm::delta && N > 0) p_[0] = u0 - (c_.t[0] * r0 + c_.ms[0] * y0);
  }

  /// Shadow coefficient set (TI DCL style): stage() validates and stores (from a background
  /// task), apply_staged() at a sample boundary (after update(), before the next compute())
  /// swaps it in bumplessly.
  Status stage(const RstParams<N>& p) {
    if (pending_.get()) return invalid("stage", "a staged parameter set is still pending");
    RstCoeffs<Tp, N> k;
    const Status s = derive<Tp, N>(p, k);
    return s.ok() ? stage(k) : s;
  }
  /// The staged set must keep the realization in force and, in the delta form, its step D
  /// (the states of another realization mean other things: configure() changes it).
  Status stage(const RstCoeffs<Tp, N>& k) {
    if (pending_.get()) return invalid("stage", "a staged parameter set is still pending");
    Status s = check(k);
    if (s.ok() && (k.form != c_.form || (k.form == RstForm::delta && std::memcmp(&k.dl, &c_.dl, sizeof k.dl) != 0)))
      s = invalid("form", "a staged set must keep the realization (and delta step) in force; configure() changes it");
    if (s.ok()) { shadow_ = k; pending_.set(true); }
    return s;
  }
  /// The swap.  The partial sums p_j = sum_{i >= j} c_i x_{k+j-i} (c_i the coefficients of
  /// update(), x the inputs r, y, v, u_a of the samples since) are corrected by
  /// sum_{i >= j} (c_i' - c_i) x_k: exact when the inputs were constant over the last N
  /// samples (a loop at rest: the new law then continues from the old output, as Pid2's
  /// retune does), approximate otherwise; no history is stored, so the sample costs nothing.
  /// u_applied is the value given to the last update(); without it the last output is taken
  /// (the same unless the actuator limited further).
  bool apply_staged() { return apply_staged(last_output()); }
  bool apply_staged(Tp u_applied) {
    if (!pending_.get()) return false;
    if (!fault() && c_.form == RstForm::delta) {
      apply_delta_correction(u_applied);
    } else if (!fault()) {
      Tp acc{};
      for (int i = N; i >= 1; --i) {
        acc = acc + ((shadow_.t[i] * r_ - c_.t[i] * r_) + (shadow_.ms[i] * y_ - c_.ms[i] * y_) +
                     (shadow_.mao[i] * v_ - c_.mao[i] * v_) + (shadow_.g[i] * u_applied - c_.g[i] * u_applied));
        p_[i - 1] = p_[i - 1] + acc;
      }
    }
    c_ = shadow_;
    pending_.set(false);
    return true;
  }

  /// New output limits at run time.  The observer form already feeds the applied values back,
  /// so the states need no correction: the next output is the law's, clamped into the new
  /// limits.  Refused (nothing changes) unless u_min < u_max.
  Status set_limits(Tp u_min, Tp u_max) {
    if (!(u_min < u_max)) return invalid("u_max", "must be greater than u_min");
    c_.u_min = u_min; c_.u_max = u_max;
    return Status{};
  }

  bool fault() const { return fault_ || !traits::is_finite(p_[0]); }
  Status status() const { return status_; }
  const RstCoeffs<Tp, N>& coeffs() const { return c_; }
  /// The state p_j (coefficient form: the partial sum; delta form: x_j), j = 1..N, and the
  /// last compute()'s unsaturated v (codegen's Q31 scaler reads what the code holds).
  Tp state(int j) const { return p_[j - 1]; }
  Tp unsaturated_output() const { return v_; }
  /// The last output (held on fault): the limited last v; 0 with invalid parameters.
  Tp last_output() const { return status_.ok() ? clamp(v_, c_.u_min, c_.u_max) : Tp{}; }

 private:
  // The delta form's update (header comment): x_j += D x_{j+1} + t_j r + ms_j y + mao_j v +
  // g_j e_w in this order, the increment summed first (it is small against x_j), ascending j
  // so that x_{j+1} is still the old one.
  void update_delta(Tp u_applied) {
    const Tp ew = u_applied - v_;
#if defined(__GNUC__)
#pragma GCC unroll 32
#endif
    for (int j = 1; j < N; ++j)
      p_[j - 1] = p_[j - 1] + ((((c_.dl * p_[j] + c_.t[j] * r_) + c_.ms[j] * y_) + c_.mao[j] * v_) + c_.g[j] * ew);
    if constexpr (N > 0)
      p_[N - 1] = p_[N - 1] + (((c_.t[N] * r_ + c_.ms[N] * y_) + c_.mao[N] * v_) + c_.g[N] * ew);
  }
  // apply_staged() in the delta form: at rest D x_{j+1} = -q_j (q_j = t_j r + ms_j y +
  // mao_j v + g_j e_w, j = 1..N-1), so x_{j+1} moves by (q_j - q_j')/D; x_1 keeps v.
  void apply_delta_correction(Tp u_applied) {
    const Tp ew = u_applied - v_;
    for (int j = 1; j < N; ++j) {
      const Tp d = ((c_.t[j] * r_ - shadow_.t[j] * r_) + (c_.ms[j] * y_ - shadow_.ms[j] * y_)) +
                   ((c_.mao[j] * v_ - shadow_.mao[j] * v_) + (c_.g[j] * ew - shadow_.g[j] * ew));
      p_[j] = p_[j] + c_.idl * d;
    }
    if constexpr (N > 0)
      p_[0] = p_[0] + ((c_.t[0] * r_ - shadow_.t[0] * r_) + (c_.ms[0] * y_ - shadow_.ms[0] * y_));
  }

  // Fault: the flag, and for floating point NaN in p_1 (the next v) and in r_: update() does
  // not read p_1, but t_j r_ is NaN for every j (also t_j = 0) and compute() stores r only
  // after a finite v, so every partial sum stays NaN through update() until reset().
  void poison() {
    fault_ = true;
    if constexpr (!traits::is_fixed) p_[0] = r_ = traits::nan();
  }

  RstCoeffs<Tp, N> c_{};
  Tp r_{};         ///< last compute()'s r, y, v (kept apart: see runtime/pid2.hpp)
  Tp p_[N + 1]{};  ///< partial sums p_1..p_N (p_[N] stays 0: read only when N = 0)
  Tp y_{};
  bool fault_ = false;
  Tp v_{};
  Status status_{};
  RstCoeffs<Tp, N> shadow_{};
  PendingFlag pending_{};
};

}  // namespace twodof::runtime
