// tests/codegen/test_q31_scaling.cpp -- the Q31 full scales codegen computes (issue 15 sec. 3,
// codegen/q31_scaling.hpp): the linear-motor loop of examples/000_linear_motor_wc78.toml (an
// unfiltered 1 m step, no limits), simulated in double; with the computed full scales the Q31
// controller replayed on that loop follows the double one, where the issue's u_full_scale =
// 8192 saturated its derivative memory.  (The issue's "output peaks near 2400" is not this
// loop's: its first output is the setpoint kick (Kp b + bd c) r = 1.4e5 A of the 1 m step.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "common/run_command.hpp"
#include "design_runner.hpp"
#include "simulate_command.hpp"
#include "spec_fields.hpp"
#include "twodof/codegen/q31_scaling.hpp"
#include "twodof/control/any_controller.hpp"
#include "twodof/control/switching_pi.hpp"
#include "twodof/runtime/switching_pi.hpp"
#include "twodof/design/linear_motor.hpp"
#include "twodof/sim/simulate.hpp"

using namespace twodof;

namespace {

struct Loop {
  runtime::Pid2Params p;
  sim::TimeSeries ts;
};

// examples/000_linear_motor_wc78.toml: M = 16.7 kg, k = 33 N/A, wc = 78 rad/s, N = 20,
// Ts = 2e-4 s, tustin, a 1 m step, no limits
Loop motor_loop() {
  const LinearMotorDesign d = linear_motor_design(78.0, 16.7, 33.0, 20.0);
  Loop L;
  L.p.Kp = d.pid.Kp; L.p.Ki = d.pid.Ki; L.p.Kd = d.pid.Kd; L.p.Tf = d.pid.Tf; L.p.b = d.pid.b; L.p.c = d.pid.c;
  L.p.Ts = 2e-4;
  sim::Scenario s;
  s.Ts = 2e-4;
  s.horizon = 0.103;
  s.reference = sim::Step{};
  L.ts = sim::simulate(sim::LinearMotor{}, AnyController{d.pid}, s);
  return L;
}

// Pid2<T> on the recorded loop (r, y, applied u); the outputs in physical units.
template <class T>
std::vector<double> replay(const runtime::Pid2Params& p, const sim::TimeSeries& ts) {
  using tr = runtime::scalar_traits<T>;
  const double ys = tr::is_fixed ? p.y_full_scale : 1.0, us = tr::is_fixed ? p.u_full_scale : 1.0;
  runtime::Pid2<T> C(p);
  EXPECT_TRUE(C.status().ok());
  std::vector<double> u;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    u.push_back(tr::to_double(C.compute(tr::from_double(ts.r[i] / ys), tr::from_double(ts.y[i] / ys))) * us);
    C.update(tr::from_double(ts.u[i] / us));
  }
  return u;
}

}  // namespace

TEST(Q31Scaling, TheLinearMotorsFullScalesHoldEveryState) {
  const Loop L = motor_loop();
  const codegen::Q31Scaling s = codegen::q31_scaling(L.p, L.ts.r, L.ts.y, L.ts.u);
  // y: the 1 m step and its overshoot, with the margin, to a power of two
  EXPECT_GE(s.y_peak, 1.0);
  EXPECT_EQ(s.y_full_scale, 2.0);
  // u: a power of two holding the peak with the margin and the headroom rule
  EXPECT_GE(s.u_full_scale, codegen::kQ31Margin * s.u_peak);
  EXPECT_GE(s.u_full_scale, s.headroom * s.y_full_scale);
  EXPECT_EQ(std::exp2(std::round(std::log2(s.u_full_scale))), s.u_full_scale);
  // the peak of u over the loop: the full scale holds it, and the largest term inside v too
  double u_max = 0.0;
  for (double u : L.ts.u) u_max = std::max(u_max, std::fabs(u));
  EXPECT_GE(s.u_peak, u_max);
  // derive accepts them, and the Q31 controller follows the double one on the loop
  runtime::Pid2Params q = L.p;
  q.y_full_scale = s.y_full_scale;
  q.u_full_scale = s.u_full_scale;
  runtime::Pid2Coeffs<runtime::Q31> k;
  ASSERT_TRUE(runtime::derive<runtime::Q31>(q, k).ok());
  const std::vector<double> ud = replay<double>(L.p, L.ts), uq = replay<runtime::Q31>(q, L.ts);
  double worst = 0.0;
  int opposite = 0;
  for (std::size_t i = 0; i < ud.size(); ++i) {
    worst = std::max(worst, std::fabs(uq[i] - ud[i]));
    if (std::fabs(ud[i]) > 1.0 && uq[i] * ud[i] < 0.0) ++opposite;
  }
  EXPECT_LT(worst, 1e-4 * u_max) << "largest |u_q31 - u_double| [A]";
  EXPECT_EQ(opposite, 0);
}

TEST(Q31Scaling, GivenFullScalesThatCannotHoldAreRefused) {
  const Loop L = motor_loop();
  const codegen::Q31Scaling s = codegen::q31_scaling(L.p, L.ts.r, L.ts.y, L.ts.u);
  // the issue's u_full_scale = 8192 holds u but not the derivative memory
  const codegen::Q31ScaleCheck c = codegen::check_full_scales(s, 2.0, 8192.0);
  EXPECT_TRUE(c.refused);
  EXPECT_EQ(c.field, "u_full_scale");
  // y_full_scale below the step
  EXPECT_EQ(codegen::check_full_scales(s, 0.5, s.u_full_scale).field, "y_full_scale");
  // holding the peaks without the margin: a warning
  const codegen::Q31ScaleCheck w = codegen::check_full_scales(s, 1.1 * s.y_peak, s.u_full_scale);
  EXPECT_FALSE(w.refused);
  EXPECT_EQ(w.field, "y_full_scale");
  // the computed ones hold
  EXPECT_TRUE(codegen::check_full_scales(s, s.y_full_scale, s.u_full_scale).field.empty());
}

// Issue 15's goal, measured (docs/runtime.md "Q31 scaling of a design"): the Q31 controller at
// the full scales codegen computes, replayed on the double loop it was scaled from, against
// the double controller.  Relative to the peak of |u|: Pid2 of the linear motor (wc78) and
// the switching PI of the PMSM speed loop (examples/004_pmsm_speed.toml, the full scales the
// same rule gives: y 4096 rpm over the 2000 rpm reference, u 512 A by its headroom rule,
// (delta + mu Ts/2) 4096 = 345 A).
namespace {

struct Deviation { double worst, peak, final_double, final_q31; };

template <class Ctl, class Cq>
Deviation replay_deviation(Ctl& D, Cq& Q, double ys, double us, const sim::TimeSeries& ts) {
  using Q31 = runtime::Q31;
  Deviation d{0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double ud = D.compute(ts.r[i], ts.y[i]);
    const double uq = Q.compute(Q31::from_double(ts.r[i] / ys), Q31::from_double(ts.y[i] / ys)).to_double() * us;
    D.update(ts.u[i]);
    Q.update(Q31::from_double(ts.u[i] / us));
    d.worst = std::max(d.worst, std::fabs(uq - ud));
    d.peak = std::max(d.peak, std::fabs(ud));
    d.final_double = ud; d.final_q31 = uq;
  }
  return d;
}

void print(const char* what, const Deviation& d) {
  std::printf("%s: Q31 against double on the loop, largest |du| %.3g (%.3g of the peak |u| %.4g); final u "
              "double %.9g, Q31 %.9g (%.3g of the peak)\n",
              what, d.worst, d.worst / d.peak, d.peak, d.final_double, d.final_q31,
              std::fabs(d.final_q31 - d.final_double) / d.peak);
}

}  // namespace

TEST(Q31Scaling, TheLinearMotorAndPmsmControllersAgainstDouble) {
  {
    const Loop L = motor_loop();
    const codegen::Q31Scaling s = codegen::q31_scaling(L.p, L.ts.r, L.ts.y, L.ts.u);
    runtime::Pid2Params q = L.p;
    q.y_full_scale = s.y_full_scale; q.u_full_scale = s.u_full_scale;
    runtime::Pid2<double> D(L.p);
    runtime::Pid2<runtime::Q31> Q(q);
    ASSERT_TRUE(Q.status().ok());
    const Deviation d = replay_deviation(D, Q, q.y_full_scale, q.u_full_scale, L.ts);
    print("linear motor wc78 Pid2 (y_full_scale 2, u_full_scale 2^22)", d);
    EXPECT_LT(d.worst / d.peak, 1e-5);
    EXPECT_LT(std::fabs(d.final_q31 - d.final_double) / d.peak, 1e-5);
  }
  {
    const auto spec = twodof::cli::run_design_file(std::string(TWODOF_SOURCE_DIR) + "/examples/004_pmsm_speed.toml");
    const twodof::cli::SimulationSpec ss =
        twodof::cli::load_simulation(twodof::cli::optional_table(spec.spec, "simulation", ""), spec.design);
    const sim::TimeSeries ts =
        sim::simulate(twodof::cli::simulation_plant(spec.plant), *spec.design.controller, ss.scenario);
    runtime::SwitchingPiParams p = twodof::runtime_params(std::get<SwitchingPi>(*spec.design.controller));
    p.u_min = -8.0; p.u_max = 8.0; p.method = runtime::Discretization::tustin;  // [simulation]
    runtime::SwitchingPiParams q = p;
    q.y_full_scale = 4096.0; q.u_full_scale = 512.0;
    runtime::SwitchingPi<double> D(p);
    runtime::SwitchingPi<runtime::Q31> Q(q);
    ASSERT_TRUE(Q.status().ok());
    q.u_full_scale = 256.0;  // below the headroom rule: refused
    EXPECT_STREQ(runtime::SwitchingPi<runtime::Q31>(q).status().field, "u_full_scale");
    const Deviation d = replay_deviation(D, Q, 4096.0, 512.0, ts);
    print("PMSM speed switching PI (y_full_scale 4096, u_full_scale 512)", d);
    EXPECT_LT(d.worst / d.peak, 1e-5);
    EXPECT_LT(std::fabs(d.final_q31 - d.final_double) / d.peak, 1e-5);
  }
}

// ---- every controller codegen emits (issue 15 sec. 3): the Rst in both realizations, the
// switching PI, the Smith predictor's tap form (1DOF and 2DOF) and the 2DOF predictor's
// equivalent RST, each on its example of papers 001/004 and on a plant of this test's own (not
// an example).  The loop is the SPEC's [simulation] run in double (as codegen runs it); the
// full scales computed from it are powers of two holding every peak with the margin and the
// headroom rule; the runtime's Q31 controller at those full scales, replayed on the loop, stays
// within 1e-5 of the peak |u| of the double controller (the line printed is the figure of
// docs/runtime.md); full scales below a peak are refused, ones without the margin warned about.
#include "../../src/codegen/runtime_params.hpp"

namespace {

struct DesignedLoop {
  twodof::cli::DesignedSpec d;
  sim::TimeSeries ts;
  double u_min = -HUGE_VAL, u_max = HUGE_VAL;
};

DesignedLoop designed_loop(twodof::cli::DesignedSpec d) {
  DesignedLoop L;
  const toml::table* st = twodof::cli::optional_table(d.spec, "simulation", "");
  const twodof::cli::SimulationSpec ss = twodof::cli::load_simulation(st, d.design);
  L.ts = sim::simulate(twodof::cli::simulation_plant(d.plant), *d.design.controller, ss.scenario);
  L.u_min = ss.scenario.u_min;
  L.u_max = ss.scenario.u_max;
  L.d = std::move(d);
  return L;
}
DesignedLoop example_loop(const char* file) {
  return designed_loop(twodof::cli::run_design_file(std::string(TWODOF_SOURCE_DIR) + "/examples/" + file));
}
DesignedLoop own_loop(const std::string& spec) { return designed_loop(twodof::cli::run_design(toml::parse(spec))); }

// 004's motor with four times its inertia, bands +-20 rpm, 1500 -> -800 rpm, limits +-6 A
std::string own_pmsm() {
  std::string t = twodof::testing::read_text_file(std::string(TWODOF_SOURCE_DIR) + "/examples/004_pmsm_speed.toml");
  const auto set = [&t](const std::string& from, const std::string& to) {
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
  };
  set("J = 6.0e-5", "J = 2.0e-4");
  set("xi = 0.707\nrise_time = 0.01\ngamma1 = 10.0\ngamma2 = -10.0", "xi = 0.8\nrise_time = 0.02\ngamma1 = 20.0\ngamma2 = -20.0");
  set("horizon = 0.3", "horizon = 0.4");
  set("values = [2000.0, 1000.0]", "values = [1500.0, -800.0]");
  set("times = [0.0, 0.1]", "times = [0.0, 0.2]");
  set("amplitude = 0.2, at = 0.2", "amplitude = 0.1, at = 0.1");
  set("u_min = -8.0\nu_max = 8.0", "u_min = -6.0\nu_max = 6.0");
  return t;
}

// plants of this test's own: 2/((s+1)(s+2)) with RST; a 1500 -> -800 rpm PMSM with four times
// 004's inertia; 1/((5s+1)(s+1)) e^-2s with the bilinear Smith; 1/((3s+1)(s+1)) e^-0.6s with
// the RST Smith (2DOF)
constexpr const char* kOwnRst = R"(
[plant]
num = [2.0]
den = [1.0, 3.0, 2.0]
[design]
method = "rst"
Ts = 0.1
xi = 0.8
w0 = 1.5
fast_pole = -3.0
observer_pole = -6.0
integrators = 1
[simulation]
horizon = 20.0
Ts = 0.1
reference = { type = "step", amplitude = 5.0, at = 0.0 }
disturbance = { type = "step", amplitude = 0.5, at = 10.0 }
u_min = -20.0
u_max = 20.0
)";
constexpr const char* kOwnSmith = R"(
[plant]
num = [1.0]
den = [5.0, 6.0, 1.0]
delay = 2.0
[design]
method = "smith"
inner = "bilinear"
Ts = 0.5
phase_margin_deg = 50.0
u_max = 4.0
[simulation]
horizon = 40.0
Ts = 0.5
reference = { type = "step", amplitude = 2.0, at = 0.0 }
disturbance = { type = "step", amplitude = -0.3, at = 20.0 }
u_min = -4.0
u_max = 4.0
)";
constexpr const char* kOwnSmith2 = R"(
[plant]
num = [1.0]
den = [3.0, 4.0, 1.0]
delay = 0.6
[design]
method = "smith"
inner = "rst"
Ts = 0.2
xi = 0.8
w0 = 0.5
fast_pole = -1.0
observer_pole = -4.0
integrators = 1
[simulation]
horizon = 40.0
Ts = 0.2
reference = { type = "step", amplitude = 3.0, at = 0.0 }
disturbance = { type = "step", amplitude = 0.2, at = 20.0 }
)";

struct Scaled {
  codegen::Q31Scaling s;
  Deviation d;
};

bool power_of_two(double x) { int e = 0; return std::frexp(x, &e) == 0.5; }

// The assertions every controller's scaling must meet (see the block comment above).  bound:
// the largest |u_q31 - u_double| relative to the peak |u|: issue 15's goal of 1e-5 where the
// resolution allows it.  Where the headroom rule sets u_full_scale three to four decades above
// the peak |u| (|s_0| = 1200 for 001's dead-beat RST, the 2DOF Smith predictors' G taps),
// one Q31 step of u (u_full_scale 2^-31) is already 2e-6 of the peak |u| and a few steps of
// rounding exceed 1e-5: those cases are bounded by 1e-4 (the float goal of issue 15) and listed
// in docs/runtime.md with their measured figure.
void expect_scaled(const std::string& what, const Scaled& c, const sim::TimeSeries& ts, double bound = 1e-5) {
  const codegen::Q31Scaling& s = c.s;
  EXPECT_TRUE(power_of_two(s.y_full_scale)) << what << ": " << s.y_full_scale;
  EXPECT_TRUE(power_of_two(s.u_full_scale)) << what << ": " << s.u_full_scale;
  EXPECT_GE(s.y_full_scale, codegen::kQ31Margin * s.y_peak) << what;
  EXPECT_GE(s.u_full_scale, codegen::kQ31Margin * s.u_peak) << what;
  EXPECT_GE(s.u_full_scale, s.headroom * s.y_full_scale) << what;
  double ry = 0.0, u = 0.0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    ry = std::max({ry, std::fabs(ts.r[i]), std::fabs(ts.y[i])});
    u = std::max(u, std::fabs(ts.u[i]));
  }
  EXPECT_GE(s.y_peak, ry) << what;
  EXPECT_GE(s.u_peak, u) << what;
  EXPECT_GE(s.u_peak, c.d.peak) << what << ": the double controller's own |u|";
  std::printf("%s, y_full_scale %g, u_full_scale %g (peak %.4g in %s; headroom %.4g):\n  ", what.c_str(),
              s.y_full_scale, s.u_full_scale, s.u_peak, s.u_peak_of.c_str(), s.headroom);
  print("Q31 at the computed full scales", c.d);
  EXPECT_LT(c.d.worst / c.d.peak, bound) << what;
  std::printf("  one Q31 step of u is %.3g of the peak |u|\n", std::ldexp(s.u_full_scale, -31) / c.d.peak);
  // a u_full_scale below the peak is refused, one holding it without the margin warned about;
  // likewise y_full_scale
  const double below = std::ldexp(1.0, static_cast<int>(std::floor(std::log2(s.u_peak))) - 1);
  const codegen::Q31ScaleCheck refused = codegen::check_full_scales(s, s.y_full_scale, below);
  EXPECT_TRUE(refused.refused) << what;
  EXPECT_EQ(refused.field, "u_full_scale") << what;
  EXPECT_NE(refused.problem.find(s.u_peak_of), std::string::npos) << refused.problem;
  const codegen::Q31ScaleCheck warned = codegen::check_full_scales(s, s.y_full_scale, 1.1 * s.u_peak);
  EXPECT_FALSE(warned.refused) << what;
  EXPECT_EQ(warned.field, "u_full_scale") << what;
  EXPECT_NE(warned.problem.find("without the margin"), std::string::npos) << warned.problem;
  EXPECT_EQ(codegen::check_full_scales(s, 0.5 * s.y_peak, s.u_full_scale).field, "y_full_scale") << what;
  EXPECT_TRUE(codegen::check_full_scales(s, s.y_full_scale, s.u_full_scale).field.empty()) << what;
}

// Rst<double> (the double controller, its own realization unless r.form forces one) and
// Rst<Q31> at the computed full scales, on the loop.
Scaled rst_scaled(const codegen::RstRuntimeParams& r, const sim::TimeSeries& ts, runtime::RstForm* q31_form = nullptr) {
  const codegen::Q31Scaling s = codegen::q31_scaling(r, ts.r, ts.y, ts.u);
  return codegen::detail::with_rst_order(static_cast<int>(r.R.size()) - 1, [&](auto n) {
    constexpr int N = decltype(n)::value;
    runtime::RstParams<N> p = codegen::detail::rst_params_n<N>(r);
    runtime::Rst<double, N> D(p);
    p.y_full_scale = s.y_full_scale; p.u_full_scale = s.u_full_scale;
    runtime::Rst<runtime::Q31, N> Q(p);
    EXPECT_TRUE(Q.status().ok()) << Q.status().field << ": " << Q.status().problem;
    if (q31_form) *q31_form = Q.coeffs().form;
    return Scaled{s, replay_deviation(D, Q, s.y_full_scale, s.u_full_scale, ts)};
  });
}

Scaled smith_scaled(const codegen::SmithRuntimeParams& sp, const sim::TimeSeries& ts) {
  const codegen::Q31Scaling s = codegen::q31_scaling(sp, ts.r, ts.y, ts.u);
  int lag = 0;
  const auto p = codegen::detail::smith_params(sp, lag);
  using Cap = std::integral_constant<int, codegen::detail::kSmithMaxLag + 1>;
  const auto D = std::make_unique<runtime::Smith<double, codegen::detail::kSmithMaxTaps, Cap::value>>(*p);
  p->y_full_scale = s.y_full_scale; p->u_full_scale = s.u_full_scale;
  const auto Q = std::make_unique<runtime::Smith<runtime::Q31, codegen::detail::kSmithMaxTaps, Cap::value>>(*p);
  EXPECT_TRUE(Q->status().ok()) << Q->status().field << ": " << Q->status().problem;
  return Scaled{s, replay_deviation(*D, *Q, s.y_full_scale, s.u_full_scale, ts)};
}

Scaled switching_pi_scaled(const runtime::SwitchingPiParams& p, const sim::TimeSeries& ts) {
  const codegen::Q31Scaling s = codegen::q31_scaling(p, ts.r, ts.y, ts.u);
  runtime::SwitchingPiParams q = p;
  q.y_full_scale = s.y_full_scale; q.u_full_scale = s.u_full_scale;
  runtime::SwitchingPi<double> D(p);
  runtime::SwitchingPi<runtime::Q31> Q(q);
  EXPECT_TRUE(Q.status().ok()) << Q.status().field << ": " << Q.status().problem;
  return Scaled{s, replay_deviation(D, Q, s.y_full_scale, s.u_full_scale, ts)};
}

codegen::RstRuntimeParams rst_of(const DesignedLoop& L, runtime::RstForm form) {
  codegen::RstRuntimeParams r = codegen::rst_runtime_params(std::get<Rst>(*L.d.design.controller));
  r.u_min = L.u_min; r.u_max = L.u_max; r.form = form;
  return r;
}

}  // namespace

TEST(Q31Scaling, RstInBothRealizations) {
  using runtime::RstForm;
  // 001's RST designs: the Q31 code takes the delta form automatically (kappa u = 4.6e-6);
  // the bilinear design's Dc(z) the coefficient form; the own plant's RST the coefficient form
  for (const char* file : {"001_rst_worked_example.toml", "001_rst_deadbeat_observer.toml", "001_bilinear.toml"}) {
    const DesignedLoop L = example_loop(file);
    for (RstForm f : {RstForm::automatic, RstForm::coefficient, RstForm::delta}) {
      RstForm in_force = RstForm::automatic;
      const Scaled c = rst_scaled(rst_of(L, f), L.ts, &in_force);
      if (f != RstForm::automatic) EXPECT_EQ(in_force, f);
      if (f == RstForm::automatic && std::string(file) != "001_bilinear.toml") EXPECT_EQ(in_force, RstForm::delta) << file;
      // the dead-beat observer's S reaches 1200 y_full_scale: u_full_scale 4096 to 8192 for a peak |u| of 0.88
      const double bound = std::string(file) == "001_rst_deadbeat_observer.toml" ? 1e-4 : 1e-5;
      expect_scaled(std::string(file) + " Rst, Q31 realization " + runtime::to_string(in_force), c, L.ts, bound);
    }
  }
  const DesignedLoop L = own_loop(kOwnRst);
  for (RstForm f : {RstForm::automatic, RstForm::delta}) {
    RstForm in_force = RstForm::automatic;
    const Scaled c = rst_scaled(rst_of(L, f), L.ts, &in_force);
    if (f == RstForm::automatic) EXPECT_EQ(in_force, RstForm::coefficient);
    expect_scaled(std::string("own plant 2/((s+1)(s+2)) Rst, Q31 realization ") + runtime::to_string(in_force), c, L.ts);
  }
}

TEST(Q31Scaling, SwitchingPiOfThePmsmLoops) {
  for (const auto& [what, L] : {std::pair{std::string("004_pmsm_speed.toml switching PI"), example_loop("004_pmsm_speed.toml")},
                                std::pair{std::string("own PMSM (J 2e-4, 1500/-800 rpm) switching PI"), own_loop(own_pmsm())}}) {
    runtime::SwitchingPiParams p = runtime_params(std::get<SwitchingPi>(*L.d.design.controller), L.u_min, L.u_max,
                                                  runtime::Discretization::tustin);  // [simulation]'s default
    const Scaled c = switching_pi_scaled(p, L.ts);
    EXPECT_TRUE(c.s.y_peak_of == "|r - y|" || c.s.y_peak_of == "|r|, |y|") << c.s.y_peak_of;
    // both band-switch rules; the own motor's kicks keep v and x1 near 4300 A for |u| <= 6 A
    // (u_full_scale 8192: one Q31 step is 6.4e-7 of the peak |u|; measured 9.97e-6 and 1.1e-5)
    const double bound = what.rfind("own", 0) == 0 ? 1e-4 : 1e-5;
    expect_scaled(what, switching_pi_scaled(p, L.ts), L.ts, bound);
    p.band_switch = runtime::BandSwitch::bumpless;
    expect_scaled(what + " (bumpless)", switching_pi_scaled(p, L.ts), L.ts, bound);
  }
}

TEST(Q31Scaling, SmithTapFormOneAndTwoDof) {
  for (const auto& [what, L] : {std::pair{std::string("001_smith.toml 1DOF Smith"), example_loop("001_smith.toml")},
                                std::pair{std::string("own 1/((5s+1)(s+1)) e^-2s 1DOF Smith"), own_loop(kOwnSmith)},
                                std::pair{std::string("001_smith_rst.toml 2DOF Smith"), example_loop("001_smith_rst.toml")},
                                std::pair{std::string("own 1/((3s+1)(s+1)) e^-0.6s 2DOF Smith"), own_loop(kOwnSmith2)}}) {
    const SmithPredictor& P = std::get<SmithPredictor>(*L.d.design.controller);
    codegen::SmithRuntimeParams sp = codegen::smith_runtime_params(P);
    sp.u_min = L.u_min; sp.u_max = L.u_max;
    EXPECT_EQ(!sp.GT.empty(), P.two_dof());
    // 001_smith_rst's 2DOF predictor is ill-conditioned in Q31 in either form (its tap form's
    // A factor, docs/papers.md: 2.7e-2 and 2.5e-3 of the peak |u| measured here; codegen
    // refuses its Q31 code by the model-loop deviation, tests/codegen/test_codegen_command.cpp);
    // bounded here so that a scaling regression shows
    const bool ill = what.rfind("001_smith_rst", 0) == 0;
    expect_scaled(what + " tap form", smith_scaled(sp, L.ts), L.ts, ill ? 5e-2 : (P.two_dof() ? 1e-4 : 1e-5));
    if (P.two_dof()) {
      // what codegen emits for it: the equivalent RST (the tap form's saturated law)
      codegen::RstRuntimeParams r = codegen::rst_runtime_params(P);
      r.u_min = L.u_min; r.u_max = L.u_max;
      expect_scaled(what + " as its equivalent RST", rst_scaled(r, L.ts), L.ts, ill ? 5e-3 : 1e-4);
    }
  }
}
