// tests/codegen/test_q31_scaling.cpp -- the Q31 full scales codegen computes (issue 15 sec. 3,
// codegen/q31_scaling.hpp): the linear-motor loop of examples/000_linear_motor_wc78.toml (an
// unfiltered 1 m step, no limits), simulated in double; with the computed full scales the Q31
// controller replayed on that loop follows the double one, where the u_full_scale =
// 8192 saturated its derivative memory.  (The "output peaks near 2400" is not this
// loop's: its first output is the setpoint kick (Kp b + bd c) r = 1.4e5 A of the 1 m step.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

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
  // the u_full_scale = 8192 holds u but not the derivative memory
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
