#pragma once
// twodof/design/auto_tune.hpp -- robustness-targeted automatic 2DOF PID / PI tuning for any
// SISO LTI plant (method "auto").
//
// Feedback gains: MIGO, "M-constrained integral gain optimization" (K. J. Astrom, H.
// Panagopoulos, T. Hagglund, "Design of PI controllers based on non-convex optimization",
// Automatica 34 (1998) 585-601; H. Panagopoulos, K. J. Astrom, T. Hagglund, "Design of PID
// controllers based on constrained optimisation", IEE Proc. Control Theory Appl. 149 (2002)
// 32-40): maximize the integral gain Ki (the integrated error of a unit load step at the
// plant input is 1/Ki) subject to
//   * max |S(jw)| <= Ms and max |T(jw)| <= Mt (S = 1/(1 + L), T = L/(1 + L), L = P Cy);
//   * optionally a phase margin >= pm, a crossover |L(j wc)| = 1, a ceiling on the noise gain
//     Kp + Kd/Tf (Cy's high-frequency gain), and (focus = "reference") real controller zeros;
//   * closed-loop stability, exact for the dead time (no Pade approximation).
// The controller is Cy = Kp + Ki/s + Kd s/(Tf s + 1) with Kd = Kp Td and Tf = Td/N (or a fixed
// Tf), the filter inside the loop.  With Ts > 0 the loop is the sampled one as it will run: the
// plant's zero-order-hold equivalent (fractional dead time included, c2d) and the controller
// discretized exactly as runtime::Pid2 does (integral and filter formulas of
// twodof/runtime/pid2.hpp), the frequency response taken on |z| = 1 up to the Nyquist
// frequency and stability from the roots of the discrete characteristic polynomial (Jury).
//
// Search (why it is global): for fixed (Kp, Td) the loop is affine in Ki, L = A(jw) + Ki B(jw),
// and every circle constraint |L - c| >= rho excludes one interval of Ki per frequency, so the
// largest feasible Ki on a frequency grid is exact (a union of intervals, then one stability
// test per remaining segment: the number of unstable closed-loop poles cannot change inside a
// segment, where 1 + L stays away from 0).  That inner maximum is searched over (log Kp,
// log Td) on a coarse grid (the feasible region can be disconnected and its optima narrow),
// the best cells are polished with NLopt (derivative-free, bounded), and the frequency grid is
// refined at the peaks of |S| and |T| until the continuous peaks meet the targets.
//
// Setpoint weights (2DOF): b (and c for a PID) minimize the IAE of a unit setpoint step subject
// to an overshoot <= `overshoot` percent, b, c in [0, 1] (the criterion is stated in
// AutoResult::setpoint).  The responses are linear in b and c, so the problem is convex and is
// solved on the exact responses of the loop as the runtime runs it.  When no b, c in [0, 1]
// reach the overshoot target, the weights minimize the overshoot instead and the reference-
// filter form of 002_f7890065227f6cd7.txt (Fig 4, u = C (F r - y), F = Cr/Cy) is offered: with
// b, c free (a Pid2 whose weights leave [0, 1]) when that reaches the target, otherwise with an
// extra first-order lag in F (then an Rst, which needs Ts).
//
// Errors: std::invalid_argument naming the argument ("plant: ...", "Ms: ..."); std::domain_error
// when no controller meets the targets (the message names the best reachable Ms) or when the
// problem is unbounded (the message asks for noise_gain or wc).
#include <optional>
#include <string>
#include <vector>

#include "twodof/control/pid2.hpp"
#include "twodof/control/rst.hpp"
#include "twodof/control/verdict.hpp"
#include "twodof/lti/discretize.hpp"
#include "twodof/lti/transfer_function.hpp"

namespace twodof {

enum class AutoController { pid, pi };
/// disturbance: Ms only (Mt unconstrained unless given); balanced: Mt = Ms unless given (as the
/// AMIGO rules were fitted); reference: as balanced and real controller zeros, so that the
/// setpoint weights can shape the reference response without a reference filter.
enum class AutoFocus { balanced, disturbance, reference };

struct AutoSpec {
  AutoController controller = AutoController::pid;
  double Ms = 1.4;                 ///< maximum sensitivity target (> 1)
  std::optional<double> Mt;        ///< complementary sensitivity target (> 1); default by focus
  std::optional<double> pm_deg;    ///< phase margin target [deg] (in (0, 90)); replaces Ms/Mt
                                   ///< unless they are given too (Ms then must be set explicitly)
  bool Ms_given = true;            ///< false: Ms was not stated (pm or wc alone)
  std::optional<double> wc;        ///< gain crossover target [rad/s]
  AutoFocus focus = AutoFocus::balanced;
  double N = 10.0;                 ///< derivative filter Tf = Td/N (ignored when Tf is set)
  std::optional<double> Tf;        ///< fixed derivative filter time constant [s]
  std::optional<double> noise_gain;  ///< ceiling on Kp + Kd/Tf
  double overshoot = 2.0;          ///< setpoint overshoot target [%]
  /// Setpoint weights given (a tuner's knobs): used instead of the choice for the overshoot
  /// target; a weight not given is still chosen (c is 1 for a PI).  No reference-filter form
  /// is sought for given weights.
  std::optional<double> b, c;
  double Ts = 0.0;                 ///< > 0: design for the sampled loop
  Method discretization = Method::tustin;  ///< how the runtime discretizes the Pid2 (Ts > 0)
};

/// Achieved loop properties of the design: Ms, Mt and the margins from the verdict of the loop
/// as it will run (control/verdict.hpp), the rest from its time responses.
struct AutoAchieved {
  double Ms = 0.0, Mt = 0.0;
  double pm_deg = 0.0;          ///< phase margin [deg] (inf: no crossover)
  double gm = 0.0;              ///< the gain margin closest to 1 (ratio; inf: none)
  double wc = 0.0;              ///< gain crossover where pm is measured [rad/s]
  double delay_margin = 0.0;    ///< [s]
  double bandwidth = 0.0;       ///< -3 dB bandwidth of T [rad/s]
  double iae_load = 0.0;        ///< IAE of y after a unit load step at the plant input
  double overshoot = 0.0;       ///< setpoint step overshoot [%] with the chosen b, c
  double max_abs_u = 0.0;       ///< peak |u| of the unit setpoint step
  double iae_setpoint = 0.0;    ///< IAE of the unit setpoint step
};

/// The reference-filter form (002 Fig 4): u = Cy (F r - y).
struct AutoReferenceFilter {
  bool reaches_target = false;   ///< overshoot <= target
  std::string form;              ///< "pid2" (b, c outside [0, 1]) or "rst" (extra lag)
  Pid2 pid;                      ///< form pid2: Cr = pid.Cr(); form rst: the weights before the lag
  double lag = 0.0;              ///< form rst: time constant of the extra lag in F [s]
  TransferFunction F;            ///< F = Cr/Cy (continuous)
  std::optional<Rst> rst;        ///< form rst with Ts > 0
  double overshoot = 0.0, iae_setpoint = 0.0, max_abs_u = 0.0;
};

struct AutoSetpoint {
  std::string criterion;         ///< e.g. "minimum IAE of a unit setpoint step, overshoot <= 2 %"
  bool reaches_target = false;
  std::optional<AutoReferenceFilter> reference_filter;  ///< when b, c in [0, 1] cannot
};

struct AutoResult {
  Pid2 pid;
  Verdict verdict;                   ///< of the loop as it will run (Ts, discretization)
  std::vector<std::string> binding;  ///< active constraints: "Ms", "Mt", "pm", "wc", "noise_gain", "real_zeros"
  AutoAchieved achieved;
  AutoSetpoint setpoint;
  double Ms_target = 0.0, Mt_target = 0.0;  ///< 0: not constrained
  int evaluations = 0;               ///< inner problems solved
  std::vector<std::string> warnings;
};

/// One design.  plant: continuous (Ts == 0), proper, SISO, input delay allowed.
AutoResult auto_tune(const TransferFunction& plant, const AutoSpec& spec = {});

/// One row of the trade-off curve over the Ms target.
struct AutoTradeoffRow {
  double Ms = 0.0;  ///< the target (Mt = Ms unless the spec fixes Mt or the focus drops it)
  Pid2 pid;
  double iae_load = 0.0, overshoot = 0.0, max_abs_u = 0.0;
};

/// The designs for Ms = 1.2, 1.3, ..., 2.0 (targets with no feasible design are left out and
/// named in `unreachable`).
struct AutoTradeoff {
  std::vector<AutoTradeoffRow> rows;
  std::vector<double> unreachable;
};
/// The last 8 trade-offs are kept by their inputs (the plant and the spec but Ms and pm, which
/// each row sets), and the last 4 sets of the rows' feedback designs by theirs (also without
/// overshoot, b and c): a tuner dragging Ms gets the same rows without nine designs, one
/// dragging b, c or overshoot only the rows' weights chosen again.
AutoTradeoff auto_tradeoff(const TransferFunction& plant, const AutoSpec& spec = {});
/// The same rows, always computed (what auto_tradeoff keeps; bench/bench_auto.cpp times this).
AutoTradeoff compute_auto_tradeoff(const TransferFunction& plant, const AutoSpec& spec = {});

}  // namespace twodof
