// tests/runtime/test_rst_fast_sampling.cpp -- issue 15 sec. 2 "Float RST": runtime::Rst in
// float and Q31 against double at Ts = 1e-5 .. 1e-2 s, each closed around its plant sampled
// zoh and simulated in double (state space), on the linear-motor design of
// examples/000_linear_motor_wc78.toml (wc = 78 rad/s, N = 20, M = 16.7 kg, k = 33 N/A) and
// the MDPM speed PI of examples/004_pmsm_speed.toml (its motor is PmsmParams' defaults), both
// sampled by tustin.  Goal: float within 1e-4 of double in the final value and the largest
// deviation of the unit step response (relative to the step); the automatic realization is
// checked to be the delta form where the coefficient form would miss that.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iterator>
#include <vector>

#include "twodof/control/to_rst.hpp"
#include "twodof/design/linear_motor.hpp"
#include "twodof/design/pmsm_cascade.hpp"
#include "twodof/lti/discretize.hpp"
#include "twodof/lti/state_space.hpp"
#include "twodof/runtime/rst.hpp"

using namespace twodof::runtime;

namespace {

constexpr int kOrder = 2;  // the PID's RST order (the PI's order 1 is padded to 2)

struct Example {
  const char* name;
  twodof::Pid2 C;
  twodof::TransferFunction G;
  double horizon;  // [s], the step response settles within it
  double step;     // reference step [plant output units]
  double Ts_min = 1e-5;  // the sweep starts here
};

// examples/000_linear_motor_wc78.toml (horizon 8 closed-loop time constants, as there) and
// 000_linear_motor_wc4.toml (wc = 4 rad/s: the loop that still settles at Ts = 1e-2 s)
Example linear_motor(double wc = 78.0) {
  const twodof::LinearMotorDesign d = twodof::linear_motor_design(wc, 16.7, 33.0, 20.0);
  // wc = 4 from Ts = 5e-5 s: below, float's state resolution (2^-24 against a change of about
  // wc Ts per sample) limits any float realization -- measured 1e-4 at 2e-5 s, 2.6e-4 at 1e-5 s
  return {wc == 78.0 ? "linear motor wc = 78" : "linear motor wc = 4", d.pid,
          twodof::linear_motor_plant(16.7, 33.0, 0.0), 8.0 / wc, 1.0, wc == 78.0 ? 1e-5 : 5e-5};
}

Example pmsm() {
  const twodof::PmsmParams m;  // = the [plant] of examples/004_pmsm_speed.toml
  const twodof::PmsmCascadeDesign d = twodof::pmsm_cascade(m);
  return {"PMSM speed PI", d.speed_1dof, twodof::pmsm_speed_plant(m), 0.05, 1000.0};
}

RstParams<kOrder> rst_params(const Example& e, double Ts) {
  const twodof::Rst K = twodof::to_rst(e.C, Ts, twodof::Method::tustin);
  RstParams<kOrder> p;
  const int n = K.R.degree();  // as z^(kOrder - n) R, S, T: the same law, delayed states only
  for (int i = 0; i <= kOrder; ++i) {
    const int pw = n - i;
    p.R[i] = pw >= 0 ? K.R.coeff(pw) : 0.0;
    p.S[i] = pw >= 0 ? K.S.coeff(pw) : 0.0;
    p.T[i] = pw >= 0 ? K.T.coeff(pw) : 0.0;
  }
  p.Ts = Ts;
  return p;
}

// The unit step response of the loop: y(k) for the controller of scalar Tp (Q31: r and y in
// units of y_fs, u of u_fs), the plant in double.
template <class Tp>
std::vector<double> step_response(const Example& e, const RstParams<kOrder>& p, double y_fs = 1.0, double u_fs = 1.0) {
  const twodof::StateSpace P = twodof::c2d(twodof::ss(e.G), p.Ts, twodof::Method::zoh);
  Rst<Tp, kOrder> C(p);
  EXPECT_TRUE(C.status().ok()) << C.status().field << ": " << C.status().problem;
  const int n = static_cast<int>(std::lround(e.horizon / p.Ts));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(P.A.rows());
  std::vector<double> y(n);
  for (int k = 0; k < n; ++k) {
    y[k] = (P.C * x)(0);
    double u;
    if constexpr (scalar_traits<Tp>::is_fixed) {
      const Q31 uq = C.compute(Q31::from_double(e.step / y_fs), Q31::from_double(y[k] / y_fs));
      C.update(uq);
      u = uq.to_double() * u_fs;
    } else {
      const Tp ut = C.compute(static_cast<Tp>(e.step), static_cast<Tp>(y[k]));
      C.update(ut);
      u = static_cast<double>(ut);
    }
    x = P.A * x + P.B * u;
  }
  return y;
}

struct Deviation {
  double final_value, largest;  // relative to the step
};

Deviation deviation(const std::vector<double>& y, const std::vector<double>& ref, double step) {
  Deviation d{std::fabs(y.back() - ref.back()) / step, 0.0};
  for (std::size_t k = 0; k < y.size(); ++k) d.largest = std::fmax(d.largest, std::fabs(y[k] - ref[k]) / step);
  return d;
}

const double kSweep[] = {1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2};

}  // namespace

// The sweep: float (automatic realization) within 1e-4 of double at every Ts where the double
// loop settles (within 1 % of the step at the horizon); wc = 78 and the PMSM speed loop do not
// settle beyond Ts = 2e-3 s (tustin at wc Ts ~ 0.4), wc = 4 covers the slow end.
TEST(RstFastSampling, FloatWithinOneInTenThousandOfDouble) {
  int compared[std::size(kSweep)] = {};
  for (const Example& e : {linear_motor(78.0), linear_motor(4.0), pmsm()}) {
    for (std::size_t i = 0; i < std::size(kSweep); ++i) {
      const double Ts = kSweep[i];
      if (Ts < e.Ts_min) continue;
      const RstParams<kOrder> p = rst_params(e, Ts);
      const std::vector<double> yd = step_response<double>(e, p);
      if (!(std::fabs(yd.back() - e.step) < 0.01 * e.step)) {
        // the loop does not settle at this Ts (tustin PID at wc Ts ~ 1): nothing to compare
        std::printf("%s, Ts = %g: double loop does not settle (y_end = %g), skipped\n", e.name, Ts, yd.back());
        EXPECT_GE(Ts, 2e-3) << e.name;  // only the slowest samplings may be outside
        continue;
      }
      ++compared[i];
      const Deviation d = deviation(step_response<float>(e, p), yd, e.step);
      const RstCoeffs<float, kOrder> k = Rst<float, kOrder>(p).coeffs();
      std::printf("%s, Ts = %g: kappa %.3g, float %s form: final %.2g, largest %.2g\n", e.name, Ts,
                  rst_conditioning<kOrder>(p).kappa, to_string(k.form), d.final_value, d.largest);
      EXPECT_LT(d.final_value, 1e-4) << e.name << ", Ts = " << Ts;
      EXPECT_LT(d.largest, 1e-4) << e.name << ", Ts = " << Ts;
      // double keeps the coefficient form over the whole sweep (its results stay bit-identical)
      EXPECT_EQ((Rst<double, kOrder>(p).coeffs().form), RstForm::coefficient);
    }
  }
  for (std::size_t i = 0; i < std::size(kSweep); ++i) EXPECT_GE(compared[i], 1) << "Ts = " << kSweep[i];
}

// Q31 on the PMSM speed loop (u_full_scale = 1024 A against a peak of 83 A, y_full_scale =
// 2000 rpm: the headroom rule holds): within 1e-5 of double over the sweep.  (The linear
// motor's Q31 misses in either realization: its integral increment Ki Ts e falls below one
// step of u_full_scale at the full scale its derivative term needs -- issue 15 sec. 3.)
TEST(RstFastSampling, Q31WithinOneInHundredThousandWhereTheHeadroomHolds) {
  const Example e = pmsm();
  for (double Ts : kSweep) {
    RstParams<kOrder> p = rst_params(e, Ts);
    const std::vector<double> yd = step_response<double>(e, p);
    if (!(std::fabs(yd.back() - e.step) < 0.01 * e.step)) continue;  // as above: Ts >= 5e-3
    p.y_full_scale = 2.0 * e.step;
    p.u_full_scale = 1024.0;
    const Deviation d = deviation(step_response<Q31>(e, p, p.y_full_scale, p.u_full_scale), yd, e.step);
    std::printf("PMSM Q31, Ts = %g: %s form, final %.2g, largest %.2g\n", Ts,
                to_string(Rst<Q31, kOrder>(p).coeffs().form), d.final_value, d.largest);
    EXPECT_LT(d.final_value, 1e-5) << "Ts = " << Ts;
    EXPECT_LT(d.largest, 1e-5) << "Ts = " << Ts;
  }
}

// The finding, kept as the reason for the delta form: the coefficient form in float
// settles 0.36 % off at Ts = 5e-5 s and 4 % off at 1e-5 s on the linear motor.
TEST(RstFastSampling, CoefficientFormInFloatLosesTheSetpoint) {
  const Example e = linear_motor();
  for (double Ts : {5e-5, 1e-5}) {
    RstParams<kOrder> p = rst_params(e, Ts);
    const std::vector<double> yd = step_response<double>(e, p);
    p.form = RstForm::coefficient;
    const Deviation d = deviation(step_response<float>(e, p), yd, e.step);
    std::printf("coefficient form, Ts = %g: final %.3g\n", Ts, d.final_value);
    EXPECT_GT(d.final_value, 1e-3) << "Ts = " << Ts;
    p.form = RstForm::automatic;
    EXPECT_EQ((Rst<float, kOrder>(p).coeffs().form), RstForm::delta) << "Ts = " << Ts;
  }
}

