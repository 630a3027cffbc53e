// src/design/auto_tune.cpp -- method "auto": MIGO feedback gains, setpoint weights on the
// setpoint response, the reference-filter form, the trade-off over Ms
// (twodof/design/auto_tune.hpp; the loop numerics in auto_loop.hpp, the time responses in
// auto_setpoint.hpp).
#include "twodof/design/auto_tune.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "auto_loop.hpp"
#include "auto_setpoint.hpp"
#include "kept_values.hpp"
#include "nlopt_search.hpp"
#include "twodof/analysis/margins.hpp"
#include "twodof/control/runtime_pid2.hpp"
#include "twodof/control/to_rst.hpp"
#include "twodof/control/verdict.hpp"

namespace twodof {

namespace {

using namespace auto_detail;
constexpr double kPi = std::numbers::pi;

std::string fmt(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

/// What is searched: the largest Ki, or (for the error message and wc without Ms) the largest
/// distance of the Nyquist curve from -1.
enum class Goal { max_ki, best_sensitivity };

struct Point {
  double x1 = 0.0, x2 = 0.0;  ///< search coordinates (Search's header)
  double value = -1.0;        ///< Ki (max_ki) or the distance r (best_sensitivity); < 0: none
  double Kp = 0.0, Td = 0.0, Ki = -1.0;
  bool capped = false;
};

/// One search problem: a sign-normalized plant, its grid, the structure and the constraints.
/// Coordinates: (log Kp, log Td) with Ki the inner maximum; with a crossover target wc,
/// (phase margin at wc [rad], log Td) with Kp, Ki solved from L(j wc) on the unit circle
/// (crossover_gains).  A PI has only the first coordinate.
class Search {
 public:
  Search(LoopPlant plant, Structure st, Constraints c)
      : plant_(std::move(plant)), st_(st), c_(c), dims_(st.pid ? 2 : 1) {
    grid_ = make_grid(plant_);
    if (c_.wc > 0.0) insert_frequency(grid_, plant_, c_.wc);
    const double ks = plant_.k_scale, ws = plant_.w_scale;
    if (c_.wc > 0.0) {
      lo1_ = 1.0 * kPi / 180.0;  // phase margin at wc, 1 to 100 deg
      hi1_ = 100.0 * kPi / 180.0;
    } else {
      lo1_ = std::log(1e-3 * std::min(ks, plant_.k_low));
      hi1_ = std::log(1e2 * ks);
      if (std::isfinite(c_.noise_gain)) {
        // Kp + Kd/Tf = Kp (1 + N) with Tf = Td/N; with a fixed Tf the inner test applies.
        const double kmax =
            st_.Tf_fixed > 0.0 || !st_.pid ? c_.noise_gain : c_.noise_gain / (1.0 + st_.N);
        hi1_ = std::min(hi1_, std::log(kmax));
        lo1_ = std::min(lo1_, hi1_ - std::log(1e4));
      }
    }
    lo2_ = std::log(1e-3 / ws);
    hi2_ = std::log(1e2 / ws);
    ki_cap_ = 1e4 * ks * ws;
  }

  long evaluations() const { return ws_.evaluations; }
  /// The optimum sits at the upper end of the Kp or Td range (the problem may be unbounded).
  bool at_upper_edge(const Point& p) const {
    if (c_.wc > 0.0) return false;
    // (Td at its upper end is no sign of it: with Tf = Td/N a very long Td turns the PID into
    // a PI of gain (1 + N) Kp, a bounded limit.)
    return !std::isfinite(c_.noise_gain) && p.x1 > hi1_ - 0.05;
  }
  bool at_noise_limit(const Point& p) const {
    return c_.wc == 0.0 && std::isfinite(c_.noise_gain) && p.x1 > hi1_ - 1e-3;
  }

  Point eval(double x1, double x2, Goal goal) {
    Point p;
    p.x1 = x1, p.x2 = x2;
    p.Td = dims_ == 2 ? std::exp(x2) : 0.0;
    if (c_.wc > 0.0) {
      double Kp = 0.0, Ki = 0.0;
      p.value = -3.0;
      if (!crossover_gains(plant_, st_, c_.wc, x1, p.Td, Kp, Ki) || !(Kp > 0.0) || Ki > ki_cap_)
        return p;
      p.Kp = Kp;
      if (goal == Goal::max_ki) {
        if (meets_constraints(plant_, grid_, st_, c_, Kp, Ki, p.Td, ws_)) {
          p.value = p.Ki = Ki;
        } else if (ws_.A.size() == grid_.w.size()) {
          // Infeasible: graded by how far (value < -1), so that the polish finds the region.
          p.value = -1.0 - std::min(1.0, circle_violation(ws_, c_, Ki)) - (Ki > 0.0 ? 0.0 : 1.0);
        }
      } else {
        Constraints cc = c_;
        cc.Ms = 1e3;  // keeps -1 off the curve; the distance itself is the objective
        cc.Mt = 0.0;
        if (meets_constraints(plant_, grid_, st_, cc, Kp, Ki, p.Td, ws_)) {
          p.Ki = Ki;
          p.value = return_difference(ws_, Ki);
        }
      }
      return p;
    }
    p.Kp = std::exp(x1);
    if (goal == Goal::max_ki) {
      const InnerResult r = max_stable_ki(plant_, grid_, st_, c_, p.Kp, p.Td, ki_cap_, ws_);
      p.value = p.Ki = r.Ki;
      p.capped = r.capped;
    } else {
      double ki = -1.0;
      const double r = best_sensitivity_distance(plant_, grid_, st_, c_, p.Kp, p.Td, ki_cap_,
                                                 sens_floor_, sens_tol_, ws_, &ki);
      p.value = r > 0.0 ? r : -1.0;
      p.Ki = ki;
    }
    return p;
  }

  /// Coarse grid over the box, then NLopt from the best local maxima.
  Point global(Goal goal) {
    const int n1 = dims_ == 2 ? 19 : 31, n2 = dims_ == 2 ? 16 : 1;  // 4 and 3 per decade
    std::vector<Point> cells(static_cast<std::size_t>(n1 * n2));
    for (int i = 0; i < n1; ++i)
      for (int j = 0; j < n2; ++j) {
        const double x1 = lo1_ + (hi1_ - lo1_) * i / (n1 - 1);
        const double x2 = n2 > 1 ? lo2_ + (hi2_ - lo2_) * j / (n2 - 1) : 0.0;
        cells[static_cast<std::size_t>(i * n2 + j)] = eval(x1, x2, goal);
      }
    std::vector<Point> peaks;
    for (int i = 0; i < n1; ++i)
      for (int j = 0; j < n2; ++j) {
        const Point& p = cells[static_cast<std::size_t>(i * n2 + j)];
        if (!(p.value > 0.0)) continue;
        bool top = true;
        for (int di = -1; di <= 1 && top; ++di)
          for (int dj = -1; dj <= 1 && top; ++dj) {
            const int a = i + di, b = j + dj;
            if ((di == 0 && dj == 0) || a < 0 || a >= n1 || b < 0 || b >= n2) continue;
            if (cells[static_cast<std::size_t>(a * n2 + b)].value > p.value) top = false;
          }
        if (top) peaks.push_back(p);
      }
    if (peaks.empty()) {
      if (c_.wc == 0.0 || goal != Goal::max_ki) return Point{};
      // A crossover target can leave a narrow feasible band between grid cells: follow the
      // graded violation from the least violating cell.
      const Point start = *std::max_element(
          cells.begin(), cells.end(), [](const Point& a, const Point& b) { return a.value < b.value; });
      const Point q = polish(start, 0.5 * (hi1_ - lo1_) / (n1 - 1),
                             n2 > 1 ? 0.5 * (hi2_ - lo2_) / (n2 - 1) : 1.0, goal, 200);
      return q.value > 0.0 ? q : Point{};
    }
    std::sort(peaks.begin(), peaks.end(),
              [](const Point& a, const Point& b) { return a.value > b.value; });
    const double d1 = (hi1_ - lo1_) / (n1 - 1), d2 = n2 > 1 ? (hi2_ - lo2_) / (n2 - 1) : 1.0;
    Point best = peaks.front();
    for (std::size_t i = 0; i < std::min<std::size_t>(peaks.size(), 2); ++i) {
      if (goal == Goal::best_sensitivity) {
        // The polish resolves r finely, searching only above most of the peak's coarse value.
        sens_floor_ = 0.9 * peaks[i].value;
        sens_tol_ = 2e-4;
      }
      const Point q = polish(peaks[i], 0.5 * d1, 0.5 * d2, goal);
      if (q.value > best.value) best = q;
      sens_floor_ = 0.0;
      sens_tol_ = 1e-2;
    }
    return best;
  }

  /// Local derivative-free maximization from p (NLopt Subplex, bounded to the box).
  Point polish(Point p, double step1, double step2, Goal goal, int max_evaluations = 100) {
    design_detail::NloptProblem prob;
    prob.algorithm = nlopt::LN_SBPLX;
    prob.lower = {lo1_};
    prob.upper = {hi1_};
    prob.initial_step = {step1};
    std::vector<double> x0 = {p.x1};
    if (dims_ == 2) {
      prob.lower.push_back(lo2_);
      prob.upper.push_back(hi2_);
      prob.initial_step.push_back(step2);
      x0.push_back(p.x2);
    }
    prob.xtol_abs = 2e-4;
    prob.ftol_rel = 1e-6;
    prob.max_evaluations = max_evaluations;
    Point best = p;
    const auto f = [&](const std::vector<double>& x) {
      const Point q = eval(x[0], dims_ == 2 ? x[1] : 0.0, goal);
      if (q.value > best.value) best = q;
      return -q.value;  // feasible values are > 0, infeasible ones <= -1
    };
    design_detail::nlopt_minimize(prob, f, x0);
    return best;
  }

  /// True when the continuous peaks of |S| or |T| exceed their targets.
  bool over_target(const Peaks& pk) const {
    return (c_.Ms > 0.0 && pk.Ms > c_.Ms * (1.0 + 2e-5)) ||
           (c_.Mt > 0.0 && pk.Mt > c_.Mt * (1.0 + 2e-5));
  }

  /// A dense cluster of frequencies (+-3 % in steps of 0.4 %) around every peak within 3 % of
  /// its target, so that the search cannot slip a peak between grid points.
  void densify(const Peaks& pk) {
    for (const auto& l : pk.local) {
      const double target = l.sensitivity ? c_.Ms : c_.Mt;
      if (!(target > 0.0) || l.value < 0.97 * target) continue;
      for (int j = -8; j <= 8; ++j) {
        const double w = l.w * (1.0 + 0.004 * j);
        if (w > grid_.w.front() && w < grid_.w.back()) insert_frequency(grid_, plant_, w);
      }
    }
  }

  /// The best feasible point of a small grid around p (after the frequency grid grew).
  Point restore(const Point& p, Goal goal) {
    Point best;
    for (int i = -2; i <= 2; ++i)
      for (int j = (dims_ == 2 ? -2 : 0); j <= (dims_ == 2 ? 2 : 0); ++j) {
        const Point q = eval(p.x1 + 0.03 * i, p.x2 + 0.03 * j, goal);
        if (q.value > best.value) best = q;
      }
    return best;
  }

  /// Grid refinement at the optimum until the continuous peaks meet the targets.
  Point refine(Point p, Goal goal) {
    for (int round = 0; p.value > 0.0 && round < 5; ++round) {
      const Peaks pk = peaks(p);
      if (!over_target(pk)) break;
      densify(pk);
      Point q = eval(p.x1, p.x2, goal);
      if (!(q.value > 0.0)) q = restore(p, goal);
      if (!(q.value > 0.0)) return q;
      p = polish(q, 0.02, 0.02, goal, 60);
    }
    return p;
  }

  Peaks peaks(const Point& p) const { return loop_peaks(plant_, grid_, st_, p.Kp, p.Ki, p.Td); }

 private:
  LoopPlant plant_;
  FrequencyGrid grid_;
  Structure st_;
  Constraints c_;
  int dims_;
  Workspace ws_;
  double lo1_ = 0, hi1_ = 0, lo2_ = 0, hi2_ = 0, ki_cap_ = 0;
  double sens_floor_ = 0.0, sens_tol_ = 1e-2;  ///< best_sensitivity: bisection range and tolerance
};

/// Which signs of the controller gains to try: the plant's low-frequency gain sign for a
/// stable plant (integral action needs it), both for an unstable one.
std::vector<double> gain_signs(const TransferFunction& plant) {
  const std::vector<double> na = plant.num().ascending(), da = plant.den().ascending();
  std::size_t i = 0, j = 0;
  while (i < na.size() && na[i] == 0.0) ++i;
  while (j < da.size() && da[j] == 0.0) ++j;
  const double lf = (i < na.size() && j < da.size()) ? na[i] / da[j] : 1.0;
  int unstable = 0;
  for (const auto& p : plant.poles())
    if (p.real() > 1e-12 * std::max(1.0, std::abs(p))) ++unstable;
  const double s = lf < 0.0 ? -1.0 : 1.0;
  if (unstable == 0) return {s};
  return {s, -s};
}

struct Resolved {
  Constraints c;
  double Ms_target = 0.0, Mt_target = 0.0;
  bool robust_at_wc = false;  ///< wc given without Ms or pm: the most robust design at wc
};

Resolved resolve_targets(const AutoSpec& spec) {
  auto positive = [](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string(name) + ": must be positive and finite, got " + fmt(v));
  };
  if (!spec.Ms_given && !spec.pm_deg && !spec.wc)
    throw std::invalid_argument("Ms: a robustness target is needed (Ms, pm or wc)");
  if (spec.Ms_given && (!(spec.Ms > 1.0) || !std::isfinite(spec.Ms)))
    throw std::invalid_argument("Ms: must be > 1 (|S| = 1 at high frequency), got " + fmt(spec.Ms));
  if (spec.Mt && (!(*spec.Mt > 1.0) || !std::isfinite(*spec.Mt)))
    throw std::invalid_argument("Mt: must be > 1 (the integral action makes |T(0)| = 1), got " +
                                fmt(*spec.Mt));
  if (spec.pm_deg && (!(*spec.pm_deg > 0.0) || !(*spec.pm_deg < 90.0)))
    throw std::invalid_argument("pm: must be in (0, 90) degrees, got " + fmt(*spec.pm_deg));
  if (spec.wc) positive("wc", *spec.wc);
  if (spec.noise_gain) positive("noise_gain", *spec.noise_gain);
  positive("N", spec.N);
  if (spec.Tf) positive("Tf", *spec.Tf);
  if (!(spec.overshoot >= 0.0) || !std::isfinite(spec.overshoot))
    throw std::invalid_argument("overshoot: must be >= 0 (percent), got " + fmt(spec.overshoot));
  if (!(spec.Ts >= 0.0) || !std::isfinite(spec.Ts))
    throw std::invalid_argument("Ts: must be >= 0, got " + fmt(spec.Ts));
  if (spec.Ts > 0.0 && spec.wc && !(*spec.wc < kPi / spec.Ts))
    throw std::invalid_argument("wc: must be below the Nyquist frequency pi/Ts = " +
                                fmt(kPi / spec.Ts) + " rad/s, got " + fmt(*spec.wc));
  Resolved r;
  r.robust_at_wc = spec.wc && !spec.Ms_given && !spec.pm_deg;
  r.Ms_target = spec.Ms_given ? spec.Ms : 0.0;
  r.c.Ms = r.Ms_target;
  r.c.pm = spec.pm_deg ? *spec.pm_deg * kPi / 180.0 : 0.0;
  r.c.wc = spec.wc.value_or(0.0);
  r.c.noise_gain = spec.noise_gain.value_or(kNone);
  r.c.real_zeros = spec.focus == AutoFocus::reference && spec.controller == AutoController::pid;
  if (spec.Mt) r.Mt_target = *spec.Mt;
  else if (spec.focus != AutoFocus::disturbance) r.Mt_target = r.Ms_target;
  r.c.Mt = r.Mt_target;
  return r;
}

Structure structure_of(const AutoSpec& spec) {
  Structure st;
  st.pid = spec.controller == AutoController::pid;
  st.N = spec.N;
  st.Tf_fixed = spec.Tf.value_or(0.0);
  return st;
}

/// The feedback design for one set of constraints: the best over the gain signs.
struct Feedback {
  bool found = false;
  Point point;
  double sign = 1.0;
  Peaks peaks;
  long evaluations = 0;
  bool unbounded = false;
  bool kp_at_noise_limit = false;
};

/// seed: a known point (search coordinates) and its gain sign to polish from when the coarse
/// grid finds no feasible cell (a feasible region can be narrower than a cell).
Feedback design_feedback(const TransferFunction& plant, const AutoSpec& spec,
                         const Constraints& c, const Point* seed = nullptr,
                         double seed_sign = 1.0) {
  const Structure st = structure_of(spec);
  const runtime::Discretization m = runtime_discretization(spec.discretization);
  Feedback best;
  for (double sign : gain_signs(plant)) {
    if (seed && sign != seed_sign) continue;
    Search s(make_loop_plant(plant, sign, spec.Ts, m), st, c);
    Point start = seed ? s.eval(seed->x1, seed->x2, Goal::max_ki) : s.global(Goal::max_ki);
    if (seed && start.value > 0.0) start = s.polish(start, 0.1, 0.1, Goal::max_ki, 150);
    Point p = s.refine(start, Goal::max_ki);
    // A refinement that finds the optimum's cell infeasible (a peak the coarse frequency grid
    // had missed, e.g. beside a lightly damped resonance) searches again on the grown grid.
    for (int again = 0; again < 2 && start.value > 0.0 && !(p.value > 0.0); ++again)
      p = s.refine(s.global(Goal::max_ki), Goal::max_ki);
    best.evaluations += s.evaluations();
    if (p.value > 0.0 && (!best.found || p.value > best.point.value)) {
      best.found = true;
      best.point = p;
      best.sign = sign;
      best.peaks = s.peaks(p);
      best.kp_at_noise_limit = s.at_noise_limit(p);
      best.unbounded = p.capped || s.at_upper_edge(p);
    }
  }
  return best;
}

/// The smallest Ms any controller of the structure reaches (other constraints kept, Mt off),
/// as the continuous peak of that controller's |S|; inf when none stabilizes.
struct Reachable {
  double Ms = kNone;
  Point point;
  double sign = 1.0;
};

Reachable best_reachable_Ms(const TransferFunction& plant, const AutoSpec& spec, Constraints c) {
  const Structure st = structure_of(spec);
  const runtime::Discretization m = runtime_discretization(spec.discretization);
  c.Mt = 0.0;
  Reachable best;
  for (double sign : gain_signs(plant)) {
    Search s(make_loop_plant(plant, sign, spec.Ts, m), st, c);
    const Point p = s.global(Goal::best_sensitivity);
    if (!(p.value > 0.0) || !(p.Ki > 0.0)) continue;
    const double Ms = s.peaks(p).Ms;
    if (Ms < best.Ms) best = {Ms, p, sign};
  }
  return best;
}

Pid2 signed_pid(const Point& p, double sign, const Structure& st) {
  Pid2 C;
  C.Kp = sign * p.Kp;
  C.Ki = sign * p.Ki;
  C.Kd = sign * p.Kp * p.Td;
  C.Tf = st.pid ? st.filter(p.Td) : 0.0;
  C.b = 1.0;
  C.c = 1.0;
  return C;
}

std::string structure_name(const AutoSpec& spec) {
  return spec.controller == AutoController::pid ? "PID" : "PI";
}

std::string targets_text(const Resolved& r, const AutoSpec& spec) {
  std::string t;
  auto add = [&](const std::string& s) { t += (t.empty() ? "" : ", ") + s; };
  if (r.c.Ms > 0.0) add("Ms <= " + fmt(r.c.Ms));
  if (r.c.Mt > 0.0) add("Mt <= " + fmt(r.c.Mt));
  if (r.c.pm > 0.0) add("pm >= " + fmt(*spec.pm_deg) + " deg");
  if (r.c.wc > 0.0) add("crossover at wc = " + fmt(r.c.wc) + " rad/s");
  if (std::isfinite(r.c.noise_gain)) add("noise gain <= " + fmt(r.c.noise_gain));
  if (r.c.real_zeros) add("real controller zeros");
  return t;
}

/// What a design computes besides the controller and its achieved numbers.
enum class Extras {
  all,            ///< auto_tune: also the reference-filter form when the weights fall short
  tradeoff_row,   ///< a trade-off row: the row reads only pid, iae_load, overshoot, max_abs_u
};

struct FeedbackStage {
  AutoResult res;      ///< everything but the setpoint weights and what depends on them
  LoopResponses resp;  ///< the responses the weights are chosen on
  double wc = 0.0;     ///< the crossover that set their time scale [rad/s]
  bool pid = true;
};
FeedbackStage feedback_stage(const TransferFunction& plant, const AutoSpec& spec);
AutoResult weights_stage(FeedbackStage f, const AutoSpec& spec, Extras extras);
AutoResult auto_design(const TransferFunction& plant, const AutoSpec& spec, Extras extras) {
  return weights_stage(feedback_stage(plant, spec), spec, extras);
}

/// The inputs auto_tradeoff's rows depend on, written exactly (%a): the plant and every field
/// of the spec but Ms, Ms_given and pm_deg, which each row sets itself; without the weights
/// (overshoot, b, c), those of the rows' feedback stages.
std::string tradeoff_key(const TransferFunction& plant, const AutoSpec& spec, bool with_weights) {
  design_detail::ExactKey k;
  const auto opt = [&](const std::optional<double>& v) {
    if (v) k.num(*v);
    else k.text("-");
  };
  k.tf(plant);
  k.text(std::to_string(static_cast<int>(spec.controller)) + ',' + std::to_string(static_cast<int>(spec.focus)) +
         ',' + std::to_string(static_cast<int>(spec.discretization)));
  opt(spec.Mt);
  opt(spec.wc);
  k.num(spec.N);
  opt(spec.Tf);
  opt(spec.noise_gain);
  k.num(spec.Ts);
  if (with_weights) {
    k.num(spec.overshoot);
    opt(spec.b);
    opt(spec.c);
  }
  return k.str();
}

}  // namespace

AutoResult auto_tune(const TransferFunction& plant, const AutoSpec& spec) {
  return auto_design(plant, spec, Extras::all);
}

namespace {

// The feedback gains, their verdict and the time responses the weights are chosen on: all
// that does not depend on the setpoint weights (b, c) or the overshoot target.
FeedbackStage feedback_stage(const TransferFunction& plant, const AutoSpec& spec) {
  Resolved r = resolve_targets(spec);
  runtime_discretization(spec.discretization);  // validates
  AutoResult res;
  const Structure st = structure_of(spec);
  if (r.robust_at_wc) {
    // The most robust design at that bandwidth: the smallest Ms reachable with the crossover
    // at wc, then the largest Ki within 0.02 of it.
    const double best = best_reachable_Ms(plant, spec, r.c).Ms;
    if (!std::isfinite(best))
      throw std::domain_error("wc: no " + structure_name(spec) + " stabilizes the plant with its "
                              "gain crossover at " + fmt(*spec.wc) + " rad/s");
    r.Ms_target = best + 0.02;
    r.c.Ms = r.Ms_target;
    if (!spec.Mt && spec.focus != AutoFocus::disturbance) r.c.Mt = r.Mt_target = r.Ms_target;
    res.warnings.push_back("wc given without Ms: the most robust design at wc = " + fmt(*spec.wc) +
                           " rad/s has Ms " + fmt(best) + "; Ki is maximized for Ms <= " +
                           fmt(r.Ms_target));
  }
  Feedback fb = design_feedback(plant, spec, r.c);
  res.evaluations = static_cast<int>(fb.evaluations);
  Reachable reach;
  if (!fb.found) {
    reach = best_reachable_Ms(plant, spec, r.c);
    if (std::isfinite(reach.Ms) && (r.c.Ms == 0.0 || reach.Ms < r.c.Ms)) {
      // Reachable, but narrower than the coarse grid: from the most robust controller.
      fb = design_feedback(plant, spec, r.c, &reach.point, reach.sign);
      res.evaluations += static_cast<int>(fb.evaluations);
    }
  }
  if (!fb.found) {
    const double best = reach.Ms;
    if (!std::isfinite(best))
      throw std::domain_error("plant: no " + structure_name(spec) + " stabilizes this plant" +
                              (r.c.wc > 0.0 ? " with its crossover at wc" : "") +
                              (spec.controller == AutoController::pi ? " (try controller = \"pid\")" : ""));
    std::string msg = "Ms: no " + structure_name(spec) + " meets " + targets_text(r, spec) +
                      "; the best reachable Ms is " + fmt(best);
    const Pid2 b = signed_pid(reach.point, reach.sign, st);
    msg += " (Kp " + fmt(b.Kp, 4) + ", Ki " + fmt(b.Ki, 4) +
           (st.pid ? ", Kd " + fmt(b.Kd, 4) + ", Tf " + fmt(b.Tf, 4) : std::string()) + ")";
    if (best <= r.c.Ms && r.c.Mt > 0.0) msg += " (the Mt target is what cannot be met: raise Mt)";
    throw std::domain_error(msg);
  }
  if (fb.unbounded)
    throw std::domain_error("Ms: the problem is unbounded for " + targets_text(r, spec) +
                            ": the integral gain grows without limit as the gains scale up; "
                            "set noise_gain (a ceiling on Kp + Kd/Tf) or wc (the crossover)");
  res.Ms_target = r.c.Ms;
  res.Mt_target = r.c.Mt;
  res.pid = signed_pid(fb.point, fb.sign, st);

  // The final check and the achieved numbers: the verdict of the loop as it will run (exact
  // stability with the dead time, Ms, Mt, margins), not the search's own grid.
  VerdictOptions vo;
  vo.Ts = spec.Ts;
  vo.discretization = spec.discretization;
  res.verdict = verdict(res.pid, plant, vo);
  const LoopVerdict& v = res.verdict.result;
  if (!v.stable)
    throw std::domain_error("plant: the design's loop fails the exact stability check of the "
                            "verdict (" + res.verdict.loop + "); this is a defect of the tuner's "
                            "search, please report the plant");
  res.achieved.Ms = v.Ms;
  res.achieved.Mt = v.Mt;
  res.achieved.pm_deg = v.phase_margin_deg;
  res.achieved.wc = v.wc;
  res.achieved.delay_margin = v.delay_margin;
  res.achieved.bandwidth = v.bandwidth;
  res.achieved.gm = kNone;
  for (const GainMargin& g : v.gain_margins)
    if (std::abs(std::log(g.gm)) < std::abs(std::log(res.achieved.gm))) res.achieved.gm = g.gm;
  // Binding constraints at the optimum.
  const double tol = 2e-3;
  if (r.c.Ms > 0.0 && v.Ms >= r.c.Ms * (1.0 - tol)) res.binding.push_back("Ms");
  if (r.c.Mt > 0.0 && v.Mt >= r.c.Mt * (1.0 - tol)) res.binding.push_back("Mt");
  if (r.c.pm > 0.0 && res.achieved.pm_deg <= *spec.pm_deg * (1.0 + 1e-2)) res.binding.push_back("pm");
  if (r.c.wc > 0.0) res.binding.push_back("wc");
  if (fb.kp_at_noise_limit ||
      (std::isfinite(r.c.noise_gain) &&
       std::abs(res.pid.Kp) + std::abs(res.pid.Kd) / (res.pid.Tf > 0 ? res.pid.Tf : 1.0) >=
           r.c.noise_gain * (1.0 - tol)))
    res.binding.push_back("noise_gain");
  if (r.c.real_zeros) {
    const double Kp = std::abs(res.pid.Kp), Ki = std::abs(res.pid.Ki), Kd = std::abs(res.pid.Kd),
                 Tf = res.pid.Tf;
    const double disc = (Kp + Ki * Tf) * (Kp + Ki * Tf) - 4.0 * Ki * (Kp * Tf + Kd);
    if (disc <= tol * (Kp + Ki * Tf) * (Kp + Ki * Tf)) res.binding.push_back("real_zeros");
  }

  // Setpoint weights on the setpoint response of the loop as it runs.
  const double wc = v.wc > 0.0 && std::isfinite(v.wc) ? v.wc : v.w_Ms;
  LoopResponses resp = loop_responses(plant, res.pid, spec.Ts, spec.discretization, wc);
  return {std::move(res), std::move(resp), wc, st.pid};
}

AutoResult weights_stage(FeedbackStage f, const AutoSpec& spec, Extras extras) {
  AutoResult res = std::move(f.res);
  const LoopResponses& resp = f.resp;
  const double wc = f.wc;
  const bool pid = f.pid;
  WeightChoice w = choose_weights(resp, pid, spec.overshoot, 0.0, 1.0);
  const bool given = spec.b || (pid && spec.c);
  if (given) {  // the person's weights; the other one stays the choice
    w.b = spec.b.value_or(w.b);
    w.c = pid ? spec.c.value_or(w.c) : 1.0;
    w.metrics = setpoint_metrics(resp, w.b, w.c);
    w.reaches_target = w.metrics.overshoot <= spec.overshoot;
  }
  res.pid.b = w.b;
  res.pid.c = pid ? w.c : 1.0;
  res.achieved.iae_load = load_iae(resp);
  res.achieved.overshoot = w.metrics.overshoot;
  res.achieved.max_abs_u = w.metrics.max_abs_u;
  res.achieved.iae_setpoint = w.metrics.iae;
  res.setpoint.reaches_target = w.reaches_target;
  if (extras == Extras::tradeoff_row) return res;
  if (given) {
    res.setpoint.criterion = std::string("setpoint weights given: b = ") + fmt(w.b, 4) +
                             (pid ? ", c = " + fmt(w.c, 4) : std::string()) + "; overshoot " +
                             fmt(w.metrics.overshoot) + " % against the target " + fmt(spec.overshoot) + " %";
    if (!w.reaches_target)
      res.warnings.push_back("the given setpoint weights overshoot " + fmt(w.metrics.overshoot) +
                             " % (target " + fmt(spec.overshoot) + " %)");
    return res;
  }
  res.setpoint.criterion = std::string("minimum IAE of a unit setpoint step subject to overshoot <= ") +
                           fmt(spec.overshoot) + " %, " + (pid ? "b, c" : "b") + " in [0, 1]" +
                           (w.reaches_target ? "" : "; out of reach: the smallest overshoot instead");
  if (!w.reaches_target) {
    // 002's filter-type realization: u = Cy (F r - y) with F = Cr/Cy.  First with the weights
    // free (still a Pid2), then with an extra first-order lag in F (an Rst).
    AutoReferenceFilter rf;
    const WeightChoice wf = choose_weights(resp, pid, spec.overshoot, -3.0, 3.0);
    Pid2 Cf = res.pid;
    if (wf.reaches_target) {
      Cf.b = wf.b;
      Cf.c = pid ? wf.c : 1.0;
      rf.form = "pid2";
      rf.pid = Cf;
      rf.reaches_target = true;
      rf.F = minreal(Cf.Cr() / Cf.Cy());
      rf.overshoot = wf.metrics.overshoot;
      rf.iae_setpoint = wf.metrics.iae;
      rf.max_abs_u = wf.metrics.max_abs_u;
    } else {
      // The smallest lag that reaches the target (bisection on log lag: the overshoot falls
      // as the lag grows), then the weights for it.
      const double T0 = 1.0 / std::max(wc, 1e-12);
      double lo = std::log(0.01 * T0), hi = std::log(100.0 * T0);
      WeightChoice wl = choose_weights(with_reference_lag(resp, std::exp(hi)), pid, spec.overshoot, 0.0, 1.0);
      if (wl.reaches_target) {
        for (int it = 0; it < 7; ++it) {
          const double mid = 0.5 * (lo + hi);
          const WeightChoice wm = choose_weights(with_reference_lag(resp, std::exp(mid)), pid, spec.overshoot, 0.0, 1.0);
          if (wm.reaches_target) hi = mid, wl = wm;
          else lo = mid;
        }
        const double lag = std::exp(hi);
        Cf.b = wl.b;
        Cf.c = pid ? wl.c : 1.0;
        rf.form = "rst";
        rf.pid = Cf;
        rf.lag = lag;
        rf.reaches_target = true;
        rf.F = minreal(Cf.Cr() / Cf.Cy()) * tf({1.0}, {lag, 1.0});
        rf.overshoot = wl.metrics.overshoot;
        rf.iae_setpoint = wl.metrics.iae;
        rf.max_abs_u = wl.metrics.max_abs_u;
        if (spec.Ts > 0.0)
          rf.rst = to_rst(Cf.Cr() * tf({1.0}, {lag, 1.0}), Cf.Cy(), spec.Ts, spec.discretization);
        else
          res.warnings.push_back("the reference-filter form needs an extra lag, an RST: set "
                                 "[design] Ts to get it discretized");
      }
    }
    res.setpoint.reference_filter = rf;
    res.warnings.push_back("no setpoint weights in [0, 1] bring the overshoot to " +
                           fmt(spec.overshoot) + " % (best " + fmt(w.metrics.overshoot) + " %)" +
                           (rf.reaches_target ? "; the reference-filter form does (" + fmt(rf.overshoot) + " %)"
                                              : "; neither does the reference-filter form"));
  }
  return res;
}

}  // namespace

namespace {

/// The spec of row i of the trade-off: Ms = 1.2 + 0.1 i.
AutoSpec row_spec(const AutoSpec& spec, int i) {
  AutoSpec s = spec;
  s.Ms = 1.2 + 0.1 * i;
  s.Ms_given = true;
  s.pm_deg.reset();
  s.wc = spec.wc;
  return s;
}

constexpr int kRows = 9;
using RowStages = std::vector<std::optional<FeedbackStage>>;  ///< per row; none: unreachable

RowStages tradeoff_stages(const TransferFunction& plant, const AutoSpec& spec) {
  RowStages out;
  for (int i = 0; i < kRows; ++i) {
    try {
      out.push_back(feedback_stage(plant, row_spec(spec, i)));
    } catch (const std::domain_error&) {
      out.push_back(std::nullopt);
    }
  }
  return out;
}

AutoTradeoff tradeoff_rows(const RowStages& stages, const AutoSpec& spec) {
  AutoTradeoff out;
  for (int i = 0; i < kRows; ++i) {
    const AutoSpec s = row_spec(spec, i);
    try {
      if (!stages[static_cast<std::size_t>(i)]) throw std::domain_error("unreachable");
      const AutoResult r = weights_stage(*stages[static_cast<std::size_t>(i)], s, Extras::tradeoff_row);
      AutoTradeoffRow row;
      row.Ms = s.Ms;
      row.pid = r.pid;
      row.iae_load = r.achieved.iae_load;
      row.overshoot = r.achieved.overshoot;
      row.max_abs_u = r.achieved.max_abs_u;
      out.rows.push_back(row);
    } catch (const std::domain_error&) {
      out.unreachable.push_back(s.Ms);
    }
  }
  return out;
}

}  // namespace

AutoTradeoff compute_auto_tradeoff(const TransferFunction& plant, const AutoSpec& spec) {
  return tradeoff_rows(tradeoff_stages(plant, spec), spec);
}

// A tuner (`twodof tune`) redesigns on every move of a knob, and the trade-off, nine designs,
// does not depend on the Ms a person drags: the last 8 trade-offs are kept by their inputs
// (tradeoff_key), and the last 4 sets of the rows' feedback stages by theirs, which leave out
// the weights (a move of b, c or overshoot then only rechooses the rows' weights).
AutoTradeoff auto_tradeoff(const TransferFunction& plant, const AutoSpec& spec) {
  static design_detail::KeptValues<AutoTradeoff> kept_rows(8);
  static design_detail::KeptValues<RowStages> kept_stages(4);
  return kept_rows.get(tradeoff_key(plant, spec, true), [&] {
    return tradeoff_rows(kept_stages.get(tradeoff_key(plant, spec, false), [&] { return tradeoff_stages(plant, spec); }),
                         spec);
  });
}

}  // namespace twodof
