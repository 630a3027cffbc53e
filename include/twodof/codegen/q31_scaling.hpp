#pragma once
// twodof/codegen/q31_scaling.hpp -- the Q31 full scales a controller needs (issue 15 sec. 3),
// from the loop it will run: the double controller (runtime::Pid2, Rst, SwitchingPi or Smith
// in double, physical units, in the realization the Q31 code uses) replayed on a recorded loop
// (its reference r, measurement y and applied u_a, sample by sample: the SPEC's reference and
// disturbances simulated in double by sim::simulate), tracking the peak of every signal and
// state the Q31 code holds, in the order the code adds them (each addition saturates):
//  * in units of y_full_scale: r, y, and what the code forms from them (the switching PI's and
//    the 1DOF Smith predictor's e = r - y, the switching PI's bands gamma1, gamma2);
//  * in units of u_full_scale: u, the unsaturated v, every product of a gain with a signal,
//    every partial sum and every state, and the finite limits.  Per controller:
//    - Pid2: c0 r, c1 y, their partial sums with x_i, v = c0 r - c1 y + x_i + w, x_i, w;
//    - Rst (coefficient form): t_0 r, s_0 y, their sum, v; in update() every product t_j r,
//      s_j y, ao_j v, g_j u_a and each partial sum p_{j+1} + t_j r + ... (the new p_j);
//      (delta form): likewise with D x_{j+1}, e_w = u_a - v, g_j e_w and x_j + the increment;
//    - switching PI: k1 e, k1 e + x1, k2 gamma y, k2 gamma y + x2, v, the bumpless shift
//      k2 (s_old - s), the integrals' increments b1 e, b2 gamma y and the back-calculation
//      ar (u_a - v), x1, x2;
//    - Smith tap form (1DOF on e, 2DOF on r and y): every tap product on v or u_a (F, H) and on
//      r, y or e (GT, G) and every partial sum of v in the runtime's order (-F, H, GT, G).
// Rule: a full scale is the power of two at or above kQ31Margin times the peak it must hold
// (a power of two keeps the scaled gains exact in their exponent), and u_full_scale also
// satisfies the headroom rule of runtime::derive (docs/runtime.md, Q31 rule 4): u_full_scale >=
// h y_full_scale, h the largest gain from r, y (or e) to a term of v: Pid2 max(|c0|, |c1|,
// |wr| + |wy|); Rst runtime::rst_headroom; switching PI max(|k1|, |k2|); Smith max |G|, |GT|.
// One algorithm (q31_scaling.cpp: scale_loop), parameterised by the controller's probe.
#include <string>
#include <vector>

#include "twodof/codegen/c_codegen.hpp"
#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/switching_pi.hpp"

namespace twodof::codegen {

/// The margin of a computed full scale over the peak it holds.
inline constexpr double kQ31Margin = 1.25;

struct Q31Scaling {
  double y_full_scale = 1.0;  ///< power of two >= kQ31Margin y_peak
  double u_full_scale = 1.0;  ///< power of two >= max(kQ31Margin u_peak, headroom y_full_scale)
  double y_peak = 0.0;        ///< largest input-side magnitude over the loop (y_peak_of says which)
  std::string y_peak_of = "|r|, |y|";  ///< "|r|, |y|", "|r - y|", "|gamma1|", "|gamma2|"
  double u_peak = 0.0;        ///< largest output-side magnitude over the loop (u_peak_of says which)
  std::string u_peak_of;      ///< e.g. "u", "v", "x_i", "w", "c0 r", "a partial sum p_j", "u_max"
  double headroom = 0.0;      ///< h of the headroom rule (physical units of u per unit of y)
  bool headroom_governs = false;  ///< u_full_scale is set by the headroom rule, not by u_peak
};

/// The full scales of a controller for the recorded loop (r, y, ua of equal length, at the
/// controller's Ts); the parameters' own full scales are ignored.  y_full_scale > 0: the given
/// one, used for the headroom rule (and returned), else computed.  Throws std::invalid_argument
/// ("field: problem") for invalid parameters, series of unequal length or non-finite values.
/// Rst: in the realization the Q31 code takes (p.form, or for automatic runtime::rst_form<Q31>).
/// Smith: the tap form, 1DOF (GT empty) or 2DOF.
Q31Scaling q31_scaling(const runtime::Pid2Params& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale = 0.0);
Q31Scaling q31_scaling(const RstRuntimeParams& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale = 0.0);
Q31Scaling q31_scaling(const runtime::SwitchingPiParams& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale = 0.0);
Q31Scaling q31_scaling(const SmithRuntimeParams& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale = 0.0);
/// The 2DOF Smith predictor in its own structure (runtime::SmithRst; smith_rst_scaling.cpp): the
/// scaler above on its two Rst blocks -- the law on (r, y_c), the model on (u_a, 0), its output
/// side in units of y_full_scale -- with y_full_scale holding both and u_full_scale the law's.
Q31Scaling q31_scaling(const SmithRstRuntimeParams& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale = 0.0);

/// One line for the generated header: each full scale computed (its peak, what set it) or given.
std::string scaling_note(const Q31Scaling& s, bool y_given, bool u_given);

/// Given full scales against the loop's needs: an empty string when they hold with the
/// margin; "warning: ..." when they hold the peaks but not the margin; "error: ..." when a peak
/// exceeds its full scale (the Q31 code would saturate there).  field names the full scale.
struct Q31ScaleCheck {
  std::string field;    ///< "y_full_scale" or "u_full_scale"; empty when fine
  std::string problem;  ///< the one-line reason
  bool refused = false; ///< a peak beyond the full scale
};
Q31ScaleCheck check_full_scales(const Q31Scaling& need, double y_full_scale, double u_full_scale);

}  // namespace twodof::codegen
