#pragma once
// twodof/serve/tune_curves.hpp -- the curves the tuner draws for one controller on a plant,
// each computed by the library function every command uses:
//  * setpoint step, y and u: sim::sampled_step (exactly `twodof simulate` of a unit step on
//    the linear plant, no limits, no noise);
//  * load step, y and u: sim::sampled_load_step (a unit load at the plant input);
//  * the loop's Bode magnitude and phase: analysis bode() of L = P Cy of the loop as it will
//    run (control/linear_loop.hpp: a continuous Pid2 sampled at Ts as the runtime samples it);
//  * |S| and |T|: report::sensitivity_curves (the report's S/T curves);
//  * Nyquist: analysis nyquist() of the same L, with its closest approach to -1 (1/Ms).
// Axes are fixed for a tuning session (CurveAxes), so that every design's curves share them:
// the step horizon is the SPEC's [simulation] horizon and the frequencies span
// [0.1/horizon, pi/Ts] (the report's S/T range).  Units: time s, frequency rad/s, magnitude
// dB, phase deg; y and u in the plant's units.
// Curves for a plot of the page (web/tune.js: a plot area of 368 x 208 px): every curve keeps
// only the exact samples its plot can show -- those farther than tolerance_px, vertically, from
// the line through the others (Ramer-Douglas-Peucker, each signal's span over the plot's
// height; report/decimate.hpp), and where that leaves more than 4 per pixel column (noise),
// the first, last, minimum and maximum per column instead (bucket extrema: peaks and jumps
// kept) -- and the JSON prints each number with the digits the plot needs (a step of at most
// 1e-4 of the signal's span; frequencies to 5 significant digits).  Metrics are taken on the
// full runs, never on the thinned curves.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "twodof/analysis/frequency_response.hpp"
#include "twodof/analysis/nyquist.hpp"
#include "twodof/control/any_controller.hpp"
#include "twodof/control/linear_loop.hpp"
#include "twodof/report/html_report.hpp"
#include "twodof/sim/step_response.hpp"

namespace twodof::serve {

struct CurveAxes {
  double horizon = 1.0;          ///< [s] of both step responses
  double w_lo = 0.1, w_hi = 1e3; ///< [rad/s]
  int frequencies = 240;         ///< points of the Bode and S/T grid
  int nyquist_points = 120;      ///< starting points of the Nyquist curve (refined near -1)
  double plot_width_px = 368;    ///< the page's plot area (web/tune.js: W - M.l - M.r)
  double plot_height_px = 208;   ///< (H - M.t - M.b)
  double tolerance_px = 0.25;    ///< largest vertical distance of a dropped sample to the line
  double nyquist_window = 1.98;  ///< height of the page's smallest Nyquist window [-]
};

/// The session's axes for a SPEC run at sample time Ts [s] over horizon [s].
CurveAxes session_axes(double horizon, double Ts);

/// How the loop runs: the scenario's sample time and a continuous controller's discretization.
struct LoopRun {
  double Ts = 0.0;                         ///< [s], > 0
  Method discretization = Method::tustin;  ///< for a continuous Pid2
};

struct TuneCurves {
  /// The step responses; empty when the simulation diverged (`setpoint_error` says why).
  std::optional<sim::StepResponse> setpoint, load;
  std::string setpoint_error, load_error;
  Bode loop;                        ///< of L on the grid of `sensitivity`
  report::SensitivityCurves sensitivity;
  NyquistCurve nyquist;
};

/// Throws std::invalid_argument (bad axes or run) naming the argument.
TuneCurves tune_curves(const AnyController& c, const TransferFunction& P, const LoopRun& run,
                       const CurveAxes& axes);

/// {"setpoint": {"t", "r", "y", "u"} | {"error"}, "load": {"t", "y", "u"} | {"error"},
///  "frequency": {"w", "L_db", "L_deg", "S_db", "T_db"}, "nyquist": {"re", "im",
///  "min_distance", "w_min_distance"}}; non-finite numbers are null.
nlohmann::json curves_json(const TuneCurves& c, const CurveAxes& axes);

/// {"setpoint": metrics_json, "load": metrics_json} (report/results.hpp); null when absent.
nlohmann::json curve_metrics_json(const TuneCurves& c);

}  // namespace twodof::serve
