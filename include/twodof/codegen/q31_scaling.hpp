#pragma once
// twodof/codegen/q31_scaling.hpp -- the Q31 full scales a Pid2 needs (issue 15 sec. 3), from the
// loop it will run: the double controller (runtime::Pid2<double>, physical units) replayed on a
// recorded loop (its reference r, measurement y and applied u_a, sample by sample: the SPEC's
// reference and disturbances simulated in double by sim::simulate), tracking the peak of every
// signal and internal state the Q31 code holds: r and y (in units of y_full_scale); u, the
// unsaturated v, each term of v = c0 r - c1 y + x_i + w and each partial sum in the order the
// code adds them, the integral x_i, the derivative's memory w and the finite limits (in units of
// u_full_scale).
// Rule: a full scale is the power of two at or above kQ31Margin times the peak it must hold
// (a power of two keeps the scaled gains exact in their exponent), and u_full_scale also
// satisfies the headroom rule of runtime::derive (docs/runtime.md, Q31 rule 4): u_full_scale >=
// h y_full_scale with h = max(|c0|, |c1|, |wr| + |wy|), the gains from r and y to the terms of v.
#include <string>
#include <vector>

#include "twodof/runtime/pid2.hpp"

namespace twodof::codegen {

/// The margin of a computed full scale over the peak it holds.
inline constexpr double kQ31Margin = 1.25;

struct Q31Scaling {
  double y_full_scale = 1.0;  ///< power of two >= kQ31Margin y_peak
  double u_full_scale = 1.0;  ///< power of two >= max(kQ31Margin u_peak, headroom y_full_scale)
  double y_peak = 0.0;        ///< largest |r|, |y| over the loop
  double u_peak = 0.0;        ///< largest output-side magnitude over the loop (u_peak_of says which)
  std::string u_peak_of;      ///< "u", "v", "x_i", "w", "c0 r", "c1 y", "c0 r - c1 y", "c0 r - c1 y + x_i", "limit"
  double headroom = 0.0;      ///< h of the headroom rule (physical units of u per unit of y)
  bool headroom_governs = false;  ///< u_full_scale is set by the headroom rule, not by u_peak
};

/// The full scales of p for the recorded loop (r, y, ua of equal length, at p.Ts); p's own full
/// scales are ignored.  y_full_scale > 0: the given one, used for the headroom rule (and
/// returned), else computed.  Throws std::invalid_argument ("field: problem") for invalid p or
/// series of unequal length or non-finite values.
Q31Scaling q31_scaling(runtime::Pid2Params p, const std::vector<double>& r, const std::vector<double>& y,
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
