#pragma once
// twodof/control/smith.hpp -- discrete Smith predictor (001_7230bee9adfb29eb.txt, part 3),
// in the paper's 1DOF form and as a 2DOF predictor around an RST law.
//
//   Dcs(z) = Dc(z) / (1 + (1 - z^-d) D1(z) Dc(z)),  D1 = B/A (plant without its delay),
//   Dc = S/R (the inner controller, acting on e = r - y), dead time Th = d Ts.
//   (A R + B S) u - z^-d B S u = A S e, run as u_k = -F uF + H uH + G e (tap form).
//
// 2DOF predictor (T set): the predictor corrects the measurement,
//   y_c = y + (B/A)(1 - z^-d) u      (model output without the delay minus the delayed one),
// and the inner RST law runs on it, R u = T r - S y_c.  Multiplying by A:
//   (A R + B S) u - z^-d B S u = A T r - A S y,
// so with the plant z^-d B/A the loop from r is exactly z^-d B T/(A R + B S) (the delay-free
// RST loop, delayed) and from y the feedback path is Dcs.  T = S gives the paper's form.
//
// Tap semantics (what runtime/smith.hpp and generated code execute).  With nA = deg A,
// nB = deg B, nR = deg R, nS = deg S and P = A R + B S normalised to a leading 1 (A and R
// monic, deg B S < deg A R), multiplying the paper's equation by z^-(nA + nR) gives
//   u_k = - sum_i F[i] u_{k - (F_lag + i)}     F = P without its leading 1, F_lag = 1
//         + sum_i H[i] u_{k - (H_lag + i)}     H = B S,  H_lag = nA + nR + d - nB - nS
//         + sum_i G[i] e_{k - (G_lag + i)}     G = A S,  G_lag = nR - nS
// (all three divided by P's leading coefficient when it is not 1).  For the 2DOF predictor
// the last line splits into
//         + sum_i GT[i] r_{k - (GT_lag + i)}   GT = A T, GT_lag = nR - nT
//         - sum_i G[i]  y_{k - (G_lag + i)}
// (GT is empty for the 1DOF predictor, and G then acts on e).  Only these taps are kept:
// the u lags between F_lag + nF - 1 and H_lag carry zeros and are not stored.  The u history
// must hold nA + nR + d past values (u_{k-1} .. u_{k-(nA+nR+d)}); F and H may overlap when d is
// small (both then read the same past u).  The paper's table (T = 0.6, d = 10) has F at u lags
// 1..5, H at u lags 11..15 and G at e lags 0..5; it prints H x 10 and G x 0.1, our taps are
// unscaled.  runtime/smith.hpp stores u_{k-1} as the applied (saturated) actuator value and
// executes both forms (G on e; or GT on r and G on y, negated, when GT is given), with its
// anti-windup the F taps on the past unsaturated outputs.  The same law as one RST controller
// is equivalent_rst() (the F and H taps merged into one dense R), which runtime/rst.hpp
// executes with the same anti-windup under the observer Ao = observer().
#include <stdexcept>
#include <string>
#include <vector>

#include "twodof/control/rst.hpp"
#include "twodof/lti/polynomial.hpp"
#include "twodof/lti/transfer_function.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/smith_rst.hpp"

namespace twodof {

struct SmithPredictor {
  Polynomial A, B;   ///< discrete plant model D1 = B/A, delay excluded (descending powers of z)
  Polynomial R, S;   ///< inner controller Dc = S/R
  int d = 0;         ///< plant dead time in whole samples
  double Ts = 0.0;   ///< sample time [s]
  /// Reference filter of the 2DOF inner law R u = T r - S y_c (deg T <= deg R).  The zero
  /// polynomial (the default) means T = S: the paper's 1DOF predictor acting on e = r - y.
  Polynomial T;

  /// True when T is set (the predictor has a reference filter of its own).
  bool two_dof() const { return !T.is_zero(); }
  /// T, or S for the 1DOF predictor.
  const Polynomial& reference_filter() const { return two_dof() ? T : S; }
  /// Dcs(z), the feedback path from y to u (from e to u for the 1DOF predictor):
  /// z^d A S / (z^d (A R + B S) - B S).
  TransferFunction Dcs() const;
  /// The reference path from r to u, z^d A T / (z^d (A R + B S) - B S) (= Dcs when T = S).
  TransferFunction Cr() const;
  /// The same law as one RST controller: R' = z^d (A R + B S) - B S, S' = z^d A S,
  /// T' = z^d A T (R' u = T' r - S' y), degree nA + nR + d.
  Rst equivalent_rst() const;
  /// The anti-windup observer of equivalent_rst(), Ao = z^d (A R + B S) (monic, degree
  /// nA + nR + d): runtime::Rst with this Ao runs the same saturated loop as runtime::Smith's
  /// tap form with anti-windup (Ao - R' = B S, so P v = A T r - A S y + z^-d B S u_a).
  Polynomial observer() const;
};

/// The tap form above.
struct SmithTaps {
  std::vector<double> F;  ///< taps on past u entering with a minus sign
  std::vector<double> H;  ///< taps on past u entering with a plus sign
  std::vector<double> G;  ///< taps on e (1DOF) or, entering with a minus sign, on y (2DOF)
  std::vector<double> GT; ///< taps on r (2DOF only: A T; empty for the 1DOF predictor)
  int F_lag = 1;          ///< F[i] multiplies u_{k - (F_lag + i)}
  int H_lag = 0;          ///< H[i] multiplies u_{k - (H_lag + i)}
  int G_lag = 0;          ///< G[i] multiplies e_{k - (G_lag + i)} (y_{k - (G_lag + i)} if 2DOF)
  int GT_lag = 0;         ///< GT[i] multiplies r_{k - (GT_lag + i)}
  /// Past u values the predictor reads: max(F_lag + nF - 1, H_lag + nH - 1).
  int u_history() const;
};

/// Validated constructor: A monic-normalisable and non-zero, deg B < deg A, R, S non-zero with
/// deg S <= deg R, d >= 0, Ts > 0, deg T <= deg R when T is given; the message names the field.
/// A and R are made monic (B, S and T scaled to keep B/A, S/R and T/R).  T = the zero
/// polynomial (the default) is the paper's 1DOF predictor.
SmithPredictor smith_predictor(Polynomial A, Polynomial B, Polynomial R, Polynomial S, int d,
                               double Ts, Polynomial T = Polynomial());

/// Samples of delay in `delay` seconds at Ts: throws std::invalid_argument ("delay: 6.1 s is
/// not a whole number of samples of Ts = 0.6 (10.17)") unless it is within 1e-9 relative.
int whole_samples(double delay, double Ts);

/// The tap form of a predictor.
SmithTaps smith_taps(const SmithPredictor& p);

/// The runtime's parameters of p (runtime::Smith): the non-zero taps of smith_taps(p) in order
/// (F, H, G, and GT for the 2DOF predictor) and Ts; limits, full scales and the anti-windup
/// stay at the runtime's defaults for the caller to set.  Throws std::invalid_argument
/// ("smith.F: 40 non-zero taps, more than the 32 the runtime holds") when a list does not fit.
template <int MaxTaps>
runtime::SmithParams<MaxTaps> runtime_params(const SmithPredictor& p) {
  const SmithTaps t = smith_taps(p);
  runtime::SmithParams<MaxTaps> q;
  const auto fill = [](const std::vector<double>& v, int lag0, runtime::SmithTap* out, int& n, const char* what) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] == 0.0) continue;  // only the non-zero taps are stored (001 part 3)
      if (n == MaxTaps) {
        std::size_t nz = 0;
        for (double c : v) nz += c != 0.0;
        throw std::invalid_argument(std::string("smith.") + what + ": " + std::to_string(nz) +
                                    " non-zero taps, more than the " + std::to_string(MaxTaps) +
                                    " the runtime holds");
      }
      out[n++] = runtime::SmithTap{lag0 + static_cast<int>(i), v[i]};
    }
  };
  fill(t.F, t.F_lag, q.F, q.nF, "F");
  fill(t.H, t.H_lag, q.H, q.nH, "H");
  fill(t.G, t.G_lag, q.G, q.nG, "G");
  fill(t.GT, t.GT_lag, q.GT, q.nGT, "GT");  // 2DOF: v = ... + GT r - G y
  q.Ts = p.Ts;
  return q;
}

/// runtime::SmithRst's parameters of p (the predictor's own structure, runtime/smith_rst.hpp):
/// the model A, B (B padded to deg A + 1, so B[0] = 0), d, the law R, S and T (T = S for the
/// 1DOF predictor) and Ts; limits, full scales, the observer Ao and the realizations stay at the
/// runtime's defaults for the caller to set.  Throws std::invalid_argument ("smith.A: degree 3,
/// the runtime's NA is 2") unless deg A = NA and deg R = NR (the runtime's compile-time sizes).
template <int NA, int NR>
runtime::SmithRstParams<NA, NR> smith_rst_params(const SmithPredictor& p) {
  const auto degree = [](const Polynomial& P, int n, const char* what, const char* size) {
    if (P.degree() != n)
      throw std::invalid_argument(std::string("smith.") + what + ": degree " + std::to_string(P.degree()) +
                                  ", the runtime's " + size + " is " + std::to_string(n));
  };
  degree(p.A, NA, "A", "NA");
  degree(p.R, NR, "R", "NR");
  runtime::SmithRstParams<NA, NR> q;
  const auto pad = [](const Polynomial& P, int n, double* out) {
    const int off = n - P.degree();
    for (int i = 0; i <= P.degree(); ++i) out[off + i] = P.coeffs()[static_cast<std::size_t>(i)];
  };
  pad(p.A, NA, q.A);
  pad(p.B, NA, q.B);  // deg B < deg A: B[0] = 0
  pad(p.R, NR, q.R);
  pad(p.S, NR, q.S);
  pad(p.reference_filter(), NR, q.T);
  q.d = p.d;
  q.Ts = p.Ts;
  return q;
}

}  // namespace twodof
