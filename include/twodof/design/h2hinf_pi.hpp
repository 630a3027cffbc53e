#pragma once
// twodof/design/h2hinf_pi.hpp -- 2DOF PI by the mixed H2/H-inf method of
// 003_16b843c326634719.txt (Cho & Park 1996).
//
// Controller (eq 5): r = Cu u - Cw w with Cu = Kup + Ki/s, Cw = Kwp + Ki/s (the paper's
// letters: u reference, w measured output, r plant input).  Canonical form: Pid2 with
// Kp = Kwp, Ki = Ki, b = Kup/Kwp (Kd = 0).
//
// Costs, for unit steps of reference and load (eq 7, 11):
//   Eu = (1 + P (Cw - Cu))/(1 + P Cw) * 1/s,  Ed = P0/(1 + P Cw) * 1/s   (P0: the load path,
//   P0 = P when the load enters at the plant input)
//   E2   = ||Eu||_2^2 + k1 ||Ed||_2^2      (squared H2 norms, i.e. the two ISEs)
//   Einf = || [Ru  k2 Rw] ||_inf,  Ru = Cu/(1 + P Cw),  Rw = P0 Cw/(1 + P Cw)   (eq 9-10, 26)
// With P = n/d0 (coprime), the characteristic polynomial is dc = d0 s + n (Kwp s + Ki)
// (eq 15, 29).  Einf is computed as the scalar norm of the spectral factor G = d1/dc with
// d1 d1~ = nu nu~ + k2^2 nw nw~ (eq 24-34), nu = d0 (Kup s + Ki) (eq 27 with the erratum
// corrected: the paper prints Kwp), nw = n0 (Kwp s + Ki) (eq 28); the scalar H-inf norm comes
// from the real roots of a(w) b'(w) - b(w) a'(w) (eq 18-22).
//
// Design (section III.2): the Routh-Hurwitz region of (Kwp, Ki); min E2; for each alpha the
// minimum of Einf subject to E2 <= min E2 + alpha (eq 12-14); the knee of the trade-off.
//
// Two facts make the sweep fast (they are the structure of eq 11, not approximations):
//  * for fixed (Kwp, Ki), E2 is a quadratic in Kup (Eu's numerator is affine in Kup);
//  * for fixed (Kwp, Ki), |Ru(jw)|^2 = |d0|^2 (Kup^2 w^2 + Ki^2)/|dc|^2 grows with Kup^2 at
//    every w, so Einf is minimized over the admissible Kup interval at its point nearest 0.
// Hence the three-dimensional direct search reduces to a two-dimensional one with one
// closed-form Kup per (Kwp, Ki, alpha); the H-inf norm is evaluated exactly only for
// candidates whose cheap lower bound (the gain at sampled frequencies) can beat the best.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "twodof/control/pid2.hpp"
#include "twodof/lti/transfer_function.hpp"

namespace twodof {

/// The Cu/Cw gains of eq 5.
struct ChoParkGains {
  double Kup = 0.0;  ///< proportional gain on the reference u
  double Kwp = 0.0;  ///< proportional gain on the feedback w
  double Ki = 0.0;   ///< common integral gain (eq 4-5)
};

/// Canonical form: Kp = Kwp, Ki, b = Kup/Kwp (throws when Kwp = 0: b is undefined).
Pid2 to_pid2(const ChoParkGains& g);

/// E2 of eq 11 (squared H2 norms).  P0 is the load path.  Throws std::invalid_argument for
/// an unsuitable plant (see h2hinf_pi) and std::domain_error when the loop is unstable.
double h2hinf_E2(const TransferFunction& P, const TransferFunction& P0, const ChoParkGains& g,
                 double k1);
/// The spectral factor G = d1/dc of eq 34 (|G(jw)|^2 = |Ru(jw)|^2 + k2^2 |Rw(jw)|^2).
TransferFunction h2hinf_spectral_factor(const TransferFunction& P, const TransferFunction& P0,
                                        const ChoParkGains& g, double k2);
/// Einf = ||[Ru k2 Rw]||_inf, as the scalar H-inf norm of the spectral factor (eq 18-22, 34).
double h2hinf_Einf(const TransferFunction& P, const TransferFunction& P0, const ChoParkGains& g,
                   double k2);
/// Ru and Rw of eq 26 (for cross-checks and plots).
TransferFunction h2hinf_Ru(const TransferFunction& P, const ChoParkGains& g);
TransferFunction h2hinf_Rw(const TransferFunction& P, const TransferFunction& P0,
                           const ChoParkGains& g);

/// The search region of (Kwp, Ki): the Routh-Hurwitz region (eq 15, Ki > 0 side) within the
/// bandwidth limit below, and the box that contains it, from the D-decomposition boundary
/// dc(jw) = 0 (Ki = Re(-jw d0/n), Kwp = Im(-jw d0/n)/w) and the limit's own edge.
/// For the paper's example: -4 < Kwp < 36, 0 < Ki <= 16 (the limit does not cut it).
///
/// The bandwidth limit.  Some regions are unbounded (1/(s + 1): Kwp > -1, Ki > 0;
/// 1/(s (0.5 s + 1)): 0 < Ki < 2 Kwp), and along them E2 falls towards 0 as the gains grow
/// without end: the paper's search, which assumes a bounded region, has no optimum there, and
/// no actuator could follow it.  So the search is limited to loops whose gain |P Cw| at
/// w_max is at most 1, i.e. Kwp^2 + (Ki/w_max)^2 <= Kmax^2, Kmax = 1/|P(j w_max)|: the loop
/// crosses over below w_max (for the usual falling |P Cw|).  By default w_max = 4 w_P, where
/// w_P is the plant's fastest dynamics (its largest non-zero pole or zero magnitude; for
/// k/s^m, the frequency where |P| = 1): a loop at most two octaves faster than the plant.
/// For a lag 1/(T s + 1) that allows Kwp (the feedback's gain to measurement noise at high
/// frequencies) up to sqrt(17) = 4.1 times 1/P(0).  Bounded regions of
/// ordinary plants lie well inside the limit (the paper's: Kmax = 548 against Kwp < 36), so
/// it changes nothing there; `limited` says when it cuts stabilizing gains off.
struct PiRegionBox {
  double Kwp_min = 0.0, Kwp_max = 0.0, Ki_max = 0.0;
  double w_max = 0.0;    ///< the bandwidth limit's frequency [rad/s]
  double Kmax = 0.0;     ///< 1/|P(j w_max)|: the limit's largest |Kwp| (Ki = 0)
  bool limited = false;  ///< the limit cuts stabilizing gains off (e.g. an unbounded region)
  /// True when (Kwp, Ki) satisfies the bandwidth limit (not a stability test).
  bool within_limit(double Kwp, double Ki) const {
    const double ki = Ki / w_max;
    return Kwp * Kwp + ki * ki <= Kmax * Kmax;
  }
};
/// max_bandwidth: w_max [rad/s]; 0 picks 4 w_P.  Throws std::invalid_argument "P: ..." when no
/// PI stabilizes P at all, "max_bandwidth: ..." when none does within the limit, or when
/// max_bandwidth is negative or not finite.
PiRegionBox h2hinf_region_box(const TransferFunction& P, double max_bandwidth = 0.0);
/// The plant's frequency scale w_P of the bandwidth limit (see PiRegionBox) [rad/s].
double h2hinf_plant_frequency_scale(const TransferFunction& P);
/// True when dc = d0 s + n (Kwp s + Ki) is strictly Hurwitz (Routh-Hurwitz, eq 15).
bool h2hinf_stable(const TransferFunction& P, double Kwp, double Ki);

struct H2HinfPiOptions {
  double k1 = 1.0;  ///< weight of the load-error ISE in E2 (eq 11), >= 0
  double k2 = 1.0;  ///< weight of Rw in Einf (eq 11), >= 0
  /// The E2 slacks alpha (eq 13), each >= 0; the paper's 0, 0.1, ..., 1.
  std::vector<double> alphas = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  /// Grid step of Kup, Kwp and Ki (the paper's 0.1), > 0.
  double resolution = 0.1;
  /// The bandwidth limit's w_max [rad/s] (see PiRegionBox); 0: 4 times the plant's w_P.
  double max_bandwidth = 0.0;
  /// Also refine every row off the grid (pattern search to 1e-6) for the exact optimum.
  bool refine = true;
  /// Called with the fraction done in [0, 1] (e.g. a progress bar on a terminal).
  std::function<void(double)> progress;
  /// Keep the region box and the grid's E2 quadratics (pass 1) of the last designs, for the
  /// next design of the same P, P0, k1, resolution and max_bandwidth (a tuner's moves of
  /// alpha or k2): the same result, without computing a point twice.  false: all afresh.
  bool keep_grid = true;
};

/// One row of the trade-off (Tables 1-2 of the paper).
struct TradeoffRow {
  double alpha = 0.0;
  ChoParkGains gains;
  double E2 = 0.0;
  double Einf = 0.0;
};

struct H2HinfPiResult {
  PiRegionBox region;
  double E2_min_grid = 0.0;   ///< min E2 over the grid (Table row alpha = 0)
  double E2_min_exact = 0.0;  ///< min E2 off the grid (equal to E2_min_grid if !refine)
  std::vector<TradeoffRow> grid;   ///< on the resolution grid, one row per alpha
  std::vector<TradeoffRow> exact;  ///< refined off the grid (empty if !refine)
  /// Index (into grid) of the knee: the row farthest from the chord joining the first and
  /// last rows in the (E2, Einf) plane, both normalized to [0, 1].
  std::size_t knee = 0;
  ChoParkGains chosen;  ///< the knee row's gains (the refined row when refine)
  Pid2 controller;      ///< chosen, canonical
  std::vector<std::string> warnings;
  /// Grid points whose E2 quadratic this call computed (the others visited were kept from an
  /// earlier design of the same problem, H2HinfPiOptions::keep_grid).
  std::size_t evaluated_grid_points = 0;
};

/// The whole design.  Throws std::invalid_argument naming the argument: P or P0 not strictly
/// proper, continuous and delay-free; P with a zero at s = 0 (it cancels the PI's integrator
/// pole: the loop cannot be internally stable, eq 1 text); P0 with a pole in the closed right
/// half-plane other than those of P; an empty stability region; k1 or k2 negative or not
/// finite; an empty alphas list or a negative alpha; resolution <= 0 or so fine that the grid
/// exceeds 10^7 points; max_bandwidth negative or so low that no stabilizing PI is within it.
/// Warnings: the bandwidth limit cuts the region (with w_max and the box searched); the region
/// spans fewer than 10 grid steps in Kwp or Ki (a finer resolution resolves it better).
H2HinfPiResult h2hinf_pi(const TransferFunction& P, const TransferFunction& P0,
                         const H2HinfPiOptions& options = {});

}  // namespace twodof
