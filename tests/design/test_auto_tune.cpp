// tests/design/test_auto_tune.cpp -- twodof/design/auto_tune.hpp (method "auto", issue 11).
//
// The oracles are independent of the tuner's own numerics: Ms and Mt from a dense logarithmic
// sweep of closed_loop_freqresp (control layer), stability from the argument principle of
// taguchi_araki_unstable_poles (design layer, 002's optimizer; delay exact), from Routh on the
// rational characteristic polynomial (closed_loop_stable) or from Jury on the sampled loop,
// and setpoint overshoots from stepinfo (the continuous response).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/expect_error.hpp"
#include "twodof/analysis/frequency_response.hpp"
#include "twodof/analysis/margins.hpp"
#include "twodof/analysis/stepinfo.hpp"
#include "twodof/control/closed_loop.hpp"
#include "twodof/control/pid2_forms.hpp"
#include "twodof/control/to_rst.hpp"
#include "twodof/design/auto_tune.hpp"
#include "twodof/design/classic.hpp"
#include "twodof/design/taguchi_araki_optimal.hpp"
#include "twodof/lti/discretize.hpp"

using namespace twodof;

namespace {

struct Sweep {
  double Ms = 0.0, Mt = 0.0;
};

/// Dense sweep of |S| and |T| (continuous loop, delay exact): 20000 points over 8 decades.
Sweep dense_sweep(const TransferFunction& P, const Pid2& C) {
  const std::vector<double> w = logspace(-4.0, 4.0, 20000);
  Sweep s;
  for (const auto& v : closed_loop_freqresp(C.Cr(), C.Cy(), P, w)) {
    s.Ms = std::max(s.Ms, std::abs(v.S));
    s.Mt = std::max(s.Mt, std::abs(v.T));
  }
  return s;
}

/// Closed-loop poles with Re s >= 0 (argument principle with the exact delay).
int unstable_poles(const TransferFunction& P, const Pid2& C) {
  return taguchi_araki_unstable_poles(P, to_taguchi_araki(C));
}

AutoSpec pid_spec() { return AutoSpec{}; }
AutoSpec pi_spec() {
  AutoSpec s;
  s.controller = AutoController::pi;
  return s;
}

Polynomial lag_power(double T, int n) {
  Polynomial d({1.0});
  for (int i = 0; i < n; ++i) d *= Polynomial({T, 1.0});
  return d;
}

}  // namespace

// Issue 11, "AMIGO test batch" (classic.hpp's amigo_test_batch: Astrom and Hagglund, J.
// Process Control 14 (2004)): the achieved Ms within +-0.02 of the target, and Ki no lower
// than the AMIGO rule's wherever AMIGO's own Ms is at or below the target.
TEST(AutoTune, AmigoBatch) {
  int compared = 0;
  for (const auto type : {AutoController::pi, AutoController::pid}) {
    AutoSpec spec;
    spec.controller = type;
    for (const auto& [name, P] : amigo_test_batch()) {
      SCOPED_TRACE(name + (type == AutoController::pid ? " PID" : " PI"));
      const AutoResult r = auto_tune(P, spec);
      const Sweep s = dense_sweep(P, r.pid);
      EXPECT_NEAR(s.Ms, 1.4, 0.02);
      EXPECT_NEAR(r.achieved.Ms, s.Ms, 2e-3);
      EXPECT_LE(s.Mt, 1.4 + 0.02);  // Mt = Ms by default (focus balanced)
      EXPECT_EQ(unstable_poles(P, r.pid), 0);
      const Pid2 a = amigo(fopdt_fit(P), type == AutoController::pid ? PidType::pid : PidType::pi).controller;
      if (dense_sweep(P, a).Ms <= 1.4 && unstable_poles(P, a) == 0) {
        EXPECT_GE(r.pid.Ki, a.Ki);
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 18);  // AMIGO's own Ms is at or below 1.4 on 21 of the 40 cases
}

// Issue 11: "for e^{-s}/(1 + 0.1 s) a PID with Kp 0.031 and Td 7.1 beats the conventional
// local optimum by 25 %": the global search finds that unusual optimum.
TEST(AutoTune, FindsTheUnusualOptimumOfADelayDominantPlant) {
  const TransferFunction P = tf({1.0}, {0.1, 1.0}).with_delay(1.0);
  const AutoResult r = auto_tune(P, pid_spec());
  EXPECT_NEAR(r.pid.Kp, 0.031, 0.004);
  EXPECT_NEAR(r.pid.Kd / r.pid.Kp, 7.1, 0.5);
  // The conventional-shape optimum (Td below 1 s) of the same problem: a PID with Td fixed
  // through a fixed filter is no substitute, so compare with the best PI, which the PID
  // family contains (Td -> 0), and with AMIGO's PID.
  AutoSpec pi = pi_spec();
  EXPECT_GT(r.pid.Ki, 1.25 * auto_tune(P, pi).pid.Ki);
  EXPECT_GT(r.pid.Ki, amigo(fopdt_fit(P), PidType::pid).controller.Ki);
}

// Issue 11, "MATLAB's documented examples" (pidtune reference page and "Tune 2-DOF PID
// Controller (Command Line)", MathWorks documentation): at the Ms of MATLAB's design, a
// larger Ki and a setpoint overshoot no larger than MATLAB's.
TEST(AutoTune, BeatsMatlabPidtunePiOnThirdOrderLag) {
  const TransferFunction P(Polynomial({1.0}), lag_power(1.0, 3));
  const Pid2 matlab = pid2(1.14, 0.454);  // pidtune(sys, 'PI'): Kp 1.14, Ki 0.454, pm 60 deg
  const double matlab_Ms = dense_sweep(P, matlab).Ms;
  EXPECT_NEAR(matlab_Ms, 1.63, 0.005);  // the "its Ms is 1.63"
  const double matlab_overshoot = stepinfo(closed_loop(matlab, P).Gyr).overshoot;
  AutoSpec s = pi_spec();
  s.Ms = matlab_Ms;
  const AutoResult r = auto_tune(P, s);
  EXPECT_GT(r.pid.Ki, 0.454);
  EXPECT_LE(dense_sweep(P, r.pid).Ms, matlab_Ms + 1e-3);
  EXPECT_LE(stepinfo(closed_loop(r.pid, P).Gyr).overshoot, matlab_overshoot);
}

TEST(AutoTune, BeatsMatlabPidtunePidf2OnSecondOrderPlant) {
  const TransferFunction P = tf({1.0}, {1.0, 0.5, 0.1});
  // pidtune(G, 'pidf2', 1.5): Kp 1.12, Ki 0.23, Kd 1.3, Tf 0.122, b 0.664, c 0.0136.
  const Pid2 matlab = pid2(1.12, 0.23, 1.3, 0.122, 0.664, 0.0136);
  const double matlab_Ms = dense_sweep(P, matlab).Ms;
  EXPECT_NEAR(matlab_Ms, 1.14, 0.01);  // the "its Ms is 1.14"
  const double matlab_overshoot = stepinfo(closed_loop(matlab, P).Gyr).overshoot;
  // With Ms alone the problem is unbounded (below); MATLAB's design has the noise gain
  // Kp + Kd/Tf = 11.8, the same ceiling bounds ours.
  AutoSpec s = pid_spec();
  s.Ms = matlab_Ms;
  s.noise_gain = matlab.Kp + matlab.Kd / matlab.Tf;
  s.overshoot = matlab_overshoot;  // 0 %: MATLAB's response is monotone
  const AutoResult r = auto_tune(P, s);
  EXPECT_GT(r.pid.Ki, 1.3 * 0.23);
  EXPECT_LE(dense_sweep(P, r.pid).Ms, matlab_Ms + 1e-3);
  EXPECT_LE(r.pid.Kp + r.pid.Kd / r.pid.Tf, *s.noise_gain * (1.0 + 1e-9));
  EXPECT_LE(stepinfo(closed_loop(r.pid, P).Gyr).overshoot, matlab_overshoot + 1e-3);
  EXPECT_TRUE(r.setpoint.reaches_target);
  // The same comparison with MATLAB's crossover instead of its noise gain.
  s.noise_gain.reset();
  s.wc = 1.5;
  const AutoResult rw = auto_tune(P, s);
  EXPECT_GT(rw.pid.Ki, 1.3 * 0.23);
  EXPECT_NEAR(margin(P * rw.pid.Cy()).wcp, 1.5, 1.5e-3);
  EXPECT_LE(stepinfo(closed_loop(rw.pid, P).Gyr).overshoot, matlab_overshoot + 1e-3);
}

// Issue 11: "On 1/(s^2 + 0.5 s + 0.1), a scaled family of PIDs keeps Ms near 1.33 while Ki
// grows without limit" -- an error that asks for noise_gain or wc.
TEST(AutoTune, UnboundedProblemAsksForNoiseGainOrWc) {
  const TransferFunction P = tf({1.0}, {1.0, 0.5, 0.1});
  for (const AutoFocus f : {AutoFocus::balanced, AutoFocus::disturbance}) {
    AutoSpec s;
    s.focus = f;
    try {
      auto_tune(P, s);
      ADD_FAILURE() << "expected the unbounded-problem error";
    } catch (const std::domain_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("unbounded"), std::string::npos) << m;
      EXPECT_NE(m.find("noise_gain"), std::string::npos) << m;
      EXPECT_NE(m.find("wc"), std::string::npos) << m;
    }
  }
  AutoSpec bounded;
  bounded.noise_gain = 20.0;
  const AutoResult r = auto_tune(P, bounded);
  EXPECT_NEAR(dense_sweep(P, r.pid).Ms, 1.4, 0.02);
  EXPECT_NE(std::find(r.binding.begin(), r.binding.end(), "noise_gain"), r.binding.end());
}

// Issue 11, "No feasible PID": no PI stabilizes e^{-1.2 s}/(s - 1); for e^{-0.5 s}/(s - 1) the
// error names the best reachable Ms (the issue found 2.13; the global search here reaches
// 2.07, and the controller the message names is checked to have it).
TEST(AutoTune, NoFeasibleControllerNamesTheBestReachableMs) {
  try {
    auto_tune(tf({1.0}, {1.0, -1.0}).with_delay(1.2), pi_spec());
    ADD_FAILURE() << "expected an error";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("no PI stabilizes"), std::string::npos) << e.what();
  }
  const TransferFunction P = tf({1.0}, {1.0, -1.0}).with_delay(0.5);
  std::string msg;
  try {
    auto_tune(P, pid_spec());
    ADD_FAILURE() << "expected an error";
  } catch (const std::domain_error& e) {
    msg = e.what();
  }
  const auto at = msg.find("best reachable Ms is ");
  ASSERT_NE(at, std::string::npos) << msg;
  const double best = std::atof(msg.c_str() + at + 21);
  EXPECT_GT(best, 1.9);
  EXPECT_LT(best, 2.14);
  double Kp = 0, Ki = 0, Kd = 0, Tf = 0;
  ASSERT_EQ(std::sscanf(msg.c_str() + msg.find("(Kp "), "(Kp %lf, Ki %lf, Kd %lf, Tf %lf", &Kp, &Ki,
                        &Kd, &Tf),
            4)
      << msg;
  const Pid2 named = pid2(Kp, Ki, Kd, Tf);
  EXPECT_EQ(unstable_poles(P, named), 0);
  EXPECT_NEAR(dense_sweep(P, named).Ms, best, 0.01);
  // A target above it is feasible (Mt unconstrained: the best designs have Mt near 3).
  AutoSpec s = pid_spec();
  s.Ms = 2.3;
  s.focus = AutoFocus::disturbance;
  const AutoResult r = auto_tune(P, s);
  EXPECT_EQ(unstable_poles(P, r.pid), 0);
  EXPECT_NEAR(dense_sweep(P, r.pid).Ms, 2.3, 0.02);
}

// Issue 11: "AMIGO on 100/(s (s^2 + 0.4 s + 100)) is unstable"; the tuner's design is stable
// with its Ms on target (the rational loop: Routh, and the H-inf norm of S by a dense sweep).
TEST(AutoTune, LightlyDampedMotionAxis) {
  const TransferFunction P = tf({100.0}, {1.0, 0.4, 100.0, 0.0});
  EXPECT_FALSE(closed_loop_stable(amigo(fopdt_fit(P), PidType::pid).controller, P));
  const AutoResult r = auto_tune(P, pid_spec());
  EXPECT_TRUE(closed_loop_stable(r.pid, P));
  EXPECT_NEAR(dense_sweep(P, r.pid).Ms, 1.4, 0.02);
}

// Issue 11: "on a lightly damped plant the controller zeros land on the resonance" -- and a
// resonance with damping 0.0033 (its |S| peak narrower than the coarse grid) is met too.
TEST(AutoTune, LightlyDampedResonances) {
  const TransferFunction P = tf({1.0}, {1.0, 1.2, 1.2, 1.0});  // 1/((s+1)(s^2 + 0.2 s + 1))
  const AutoResult r = auto_tune(P, pid_spec());
  EXPECT_TRUE(closed_loop_stable(r.pid, P));
  EXPECT_NEAR(dense_sweep(P, r.pid).Ms, 1.4, 0.02);
  const auto z = r.pid.Cy().zeros();
  ASSERT_EQ(z.size(), 2u);
  EXPECT_GT(std::abs(z[0].imag()), 0.0);
  EXPECT_NEAR(std::abs(z[0]), 1.0, 0.15);  // the plant's resonance at 1 rad/s
  const TransferFunction Q(Polynomial({9.0}), lag_power(1.0, 2) * Polynomial({1.0, 0.02, 9.0}));
  const AutoResult q = auto_tune(Q, pid_spec());
  EXPECT_TRUE(closed_loop_stable(q.pid, Q));
  EXPECT_NEAR(q.achieved.Ms, 1.4, 0.02);  // the verdict's exact H-inf norm of S
}

TEST(AutoTune, UnstableAndNonMinimumPhasePlants) {
  struct Case {
    const char* name;
    TransferFunction P;
  };
  for (const Case& c : {Case{"1/(s-1) e^-0.2s", tf({1.0}, {1.0, -1.0}).with_delay(0.2)},
                        Case{"(1-2s)/(s+1)^3", TransferFunction(Polynomial({-2.0, 1.0}), lag_power(1.0, 3))},
                        Case{"-2 e^-s/(1+3s)", tf({-2.0}, {3.0, 1.0}).with_delay(1.0)}}) {
    SCOPED_TRACE(c.name);
    AutoSpec s = pid_spec();
    s.Ms = 2.0;
    const AutoResult r = auto_tune(c.P, s);
    EXPECT_EQ(unstable_poles(c.P, r.pid), 0);
    EXPECT_NEAR(dense_sweep(c.P, r.pid).Ms, 2.0, 0.02);
  }
}

// With [design] Ts the loop is the sampled one as the runtime runs it: its Ms (|S| of the
// discrete loop on |z| = 1, controller from to_rst with the runtime's discretization) is on
// target and the discrete loop is stable (Jury).
TEST(AutoTune, SampledLoopAsItRuns) {
  const TransferFunction P = tf({1.0}, {1.0, 1.0}).with_delay(1.03);  // fractional delay samples
  for (const Method m : {Method::tustin, Method::backward}) {
    AutoSpec s = pid_spec();
    s.Ts = 0.1;
    s.discretization = m;
    const AutoResult r = auto_tune(P, s);
    const TransferFunction Pd = c2d(P, 0.1, Method::zoh);
    const Rst K = to_rst(r.pid, 0.1, m);
    EXPECT_TRUE(closed_loop_stable(K, Pd));
    const std::vector<double> w = logspace(-3.0, std::log10(M_PI / 0.1), 20000);
    double Ms = 0.0;
    for (const auto& v : closed_loop_freqresp(K.Cr(), K.Cy(), Pd, w)) Ms = std::max(Ms, std::abs(v.S));
    EXPECT_NEAR(Ms, 1.4, 0.02);
    // Sampling costs load rejection: Ki below the continuous design's.
    EXPECT_LT(r.pid.Ki, auto_tune(P, pid_spec()).pid.Ki);
  }
}

TEST(AutoTune, PhaseMarginAndCrossoverTargets) {
  const TransferFunction P(Polynomial({1.0}), lag_power(1.0, 3));
  AutoSpec s = pi_spec();
  s.Ms_given = false;
  s.pm_deg = 60.0;
  const AutoResult r = auto_tune(P, s);
  const Margins m = margin(P * r.pid.Cy());
  EXPECT_GE(m.pm_deg, 60.0 - 0.2);
  EXPECT_NE(std::find(r.binding.begin(), r.binding.end(), "pm"), r.binding.end());
  // MATLAB's PI at pm 60 deg (pidtune reference page: Kp 1.14, Ki 0.454) is, to its printed
  // digits, the largest-Ki PI with that phase margin.
  EXPECT_NEAR(r.pid.Ki, 0.454, 0.002);
  EXPECT_NEAR(r.pid.Kp, 1.14, 0.015);

  AutoSpec w = pid_spec();
  w.wc = 1.0;
  w.Ms = 1.6;
  const AutoResult rw = auto_tune(P, w);
  EXPECT_NEAR(margin(P * rw.pid.Cy()).wcp, 1.0, 1e-3);
  EXPECT_LE(dense_sweep(P, rw.pid).Ms, 1.6 + 0.02);
  // wc alone: the most robust design at that bandwidth (its Ms within 0.02 + tolerance of the
  // smallest reachable).
  AutoSpec only = pid_spec();
  only.Ms_given = false;
  only.wc = 1.0;
  const AutoResult ro = auto_tune(P, only);
  EXPECT_NEAR(margin(P * ro.pid.Cy()).wcp, 1.0, 1e-3);
  EXPECT_LT(ro.Ms_target, 1.6);
}

TEST(AutoTune, FocusAndFilter) {
  const TransferFunction P = tf({1.0}, {1.0, 1.0}).with_delay(1.0);
  AutoSpec bal = pid_spec(), dist = pid_spec(), ref = pid_spec();
  dist.focus = AutoFocus::disturbance;
  ref.focus = AutoFocus::reference;
  const AutoResult rb = auto_tune(P, bal), rd = auto_tune(P, dist), rr = auto_tune(P, ref);
  EXPECT_GE(rd.pid.Ki, rb.pid.Ki * (1.0 - 1e-3));  // fewer constraints
  EXPECT_LE(rr.pid.Ki, rb.pid.Ki * (1.0 + 1e-3));  // more constraints
  // Reference focus: real zeros of Cy's numerator (Kp Tf + Kd) s^2 + (Kp + Ki Tf) s + Ki.
  const double a = rr.pid.Kp * rr.pid.Tf + rr.pid.Kd, bq = rr.pid.Kp + rr.pid.Ki * rr.pid.Tf;
  EXPECT_GE(bq * bq - 4.0 * a * rr.pid.Ki, -1e-6 * bq * bq);
  // A fixed filter time constant is kept.
  AutoSpec tf_fixed = pid_spec();
  tf_fixed.Tf = 0.05;
  EXPECT_DOUBLE_EQ(auto_tune(P, tf_fixed).pid.Tf, 0.05);
  // N sets Tf = Td/N.
  AutoSpec n5 = pid_spec();
  n5.N = 5.0;
  const AutoResult r5 = auto_tune(P, n5);
  EXPECT_NEAR(r5.pid.Tf, r5.pid.Kd / r5.pid.Kp / 5.0, 1e-12);
}

// The setpoint weights: the criterion is stated; when b, c in [0, 1] reach the overshoot
// target the continuous response meets it, otherwise the reference-filter form does.
TEST(AutoTune, SetpointWeightsAndReferenceFilter) {
  {
    const TransferFunction P(Polynomial({1.0}), lag_power(1.0, 4));
    const AutoResult r = auto_tune(P, pi_spec());
    EXPECT_NE(r.setpoint.criterion.find("minimum IAE"), std::string::npos);
    ASSERT_TRUE(r.setpoint.reaches_target);
    EXPECT_LE(stepinfo(closed_loop(r.pid, P).Gyr).overshoot, 2.0 + 1e-3);
    EXPECT_NEAR(r.achieved.overshoot, stepinfo(closed_loop(r.pid, P).Gyr).overshoot, 0.05);
  }
  {
    // MIGO's PID on 1/(s+1)^3 has complex controller zeros and a lightly damped closed-loop
    // pair near them: no b, c in [0, 1] gets below 10 % (issue 11).
    const TransferFunction P(Polynomial({1.0}), lag_power(1.0, 3));
    const AutoResult r = auto_tune(P, pid_spec());
    EXPECT_FALSE(r.setpoint.reaches_target);
    EXPECT_GT(stepinfo(closed_loop(r.pid, P).Gyr).overshoot, 8.0);
    ASSERT_TRUE(r.setpoint.reference_filter);
    const AutoReferenceFilter& f = *r.setpoint.reference_filter;
    EXPECT_TRUE(f.reaches_target);
    EXPECT_LE(f.overshoot, 2.0 + 1e-3);
    EXPECT_FALSE(r.warnings.empty());
    // Its feedback is the design's: Cy unchanged.
    EXPECT_DOUBLE_EQ(f.pid.Kp, r.pid.Kp);
    EXPECT_DOUBLE_EQ(f.pid.Ki, r.pid.Ki);
    if (f.form == "pid2") {
      EXPECT_LE(stepinfo(closed_loop(f.pid, P).Gyr).overshoot, 2.0 + 0.05);
    } else {
      EXPECT_EQ(f.form, "rst");
      EXPECT_GT(f.lag, 0.0);
      // u = Cy (F r - y) with F = Cr/Cy and the lag: Gyr of the Pid2 times the lag.
      const TransferFunction Gyr = closed_loop(f.pid, P).Gyr * tf({1.0}, {f.lag, 1.0});
      EXPECT_LE(stepinfo(Gyr).overshoot, 2.0 + 0.05);
    }
  }
}

TEST(AutoTune, TradeoffOverMs) {
  const TransferFunction P = tf({1.0}, {1.0, 1.0}).with_delay(1.0);
  const AutoTradeoff t = auto_tradeoff(P, pid_spec());
  ASSERT_EQ(t.rows.size(), 9u);
  EXPECT_TRUE(t.unreachable.empty());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_NEAR(t.rows[i].Ms, 1.2 + 0.1 * static_cast<double>(i), 1e-12);
    EXPECT_NEAR(dense_sweep(P, t.rows[i].pid).Ms, t.rows[i].Ms, 0.02);
    if (i > 0) {
      EXPECT_GE(t.rows[i].pid.Ki, t.rows[i - 1].pid.Ki * (1.0 - 1e-3));  // looser target: more Ki
      EXPECT_LE(t.rows[i].iae_load, t.rows[i - 1].iae_load * 1.05);
    }
  }
}

// The rows are the designs auto_tune gives for their Ms (the row skips only the
// reference-filter form), and a trade-off is kept by its inputs: another Ms (which every row
// sets itself) gives the same rows, another N other rows.
TEST(AutoTune, TradeoffRowsAreTheDesignsAndAreKeptByTheirInputs) {
  const TransferFunction P = tf({1.0}, {1.0, 3.0, 3.0, 1.0});
  AutoSpec spec = pid_spec();
  spec.Ts = 0.05;  // 011_auto_third_order_pid: its weights fall short, a reference filter is sought
  const AutoTradeoff t = auto_tradeoff(P, spec);
  ASSERT_EQ(t.rows.size(), 9u);
  for (const AutoTradeoffRow& row : t.rows) {
    AutoSpec s = spec;
    s.Ms = row.Ms;
    const AutoResult r = auto_tune(P, s);
    EXPECT_EQ(r.pid.Kp, row.pid.Kp) << row.Ms;
    EXPECT_EQ(r.pid.Ki, row.pid.Ki) << row.Ms;
    EXPECT_EQ(r.pid.Kd, row.pid.Kd) << row.Ms;
    EXPECT_EQ(r.pid.b, row.pid.b) << row.Ms;
    EXPECT_EQ(r.pid.c, row.pid.c) << row.Ms;
    EXPECT_EQ(r.achieved.iae_load, row.iae_load) << row.Ms;
    EXPECT_EQ(r.achieved.overshoot, row.overshoot) << row.Ms;
    EXPECT_EQ(r.achieved.max_abs_u, row.max_abs_u) << row.Ms;
  }
  EXPECT_TRUE(auto_tune(P, spec).setpoint.reference_filter.has_value());
  AutoSpec other_ms = spec;
  other_ms.Ms = 1.7;
  const AutoTradeoff t2 = auto_tradeoff(P, other_ms);  // kept
  const AutoTradeoff fresh = compute_auto_tradeoff(P, other_ms);
  ASSERT_EQ(t2.rows.size(), t.rows.size());
  ASSERT_EQ(fresh.rows.size(), t.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t2.rows[i].pid.Ki, t.rows[i].pid.Ki);
    EXPECT_EQ(fresh.rows[i].pid.Kp, t2.rows[i].pid.Kp);
    EXPECT_EQ(fresh.rows[i].pid.Ki, t2.rows[i].pid.Ki);
    EXPECT_EQ(fresh.rows[i].pid.b, t2.rows[i].pid.b);
    EXPECT_EQ(fresh.rows[i].iae_load, t2.rows[i].iae_load);
  }
  EXPECT_EQ(fresh.unreachable, t2.unreachable);
  AutoSpec other_n = spec;
  other_n.N = 5.0;
  const AutoTradeoff t3 = auto_tradeoff(P, other_n);
  ASSERT_FALSE(t3.rows.empty());
  EXPECT_NE(t3.rows.front().pid.Ki, t.rows.front().pid.Ki);
  const Pid2& p5 = t3.rows.front().pid;
  EXPECT_NEAR(p5.Tf, p5.Kd / p5.Kp / 5.0, 1e-12 * p5.Tf);  // Tf = Td/N
}

// Given setpoint weights (the tuner's b and c knobs) replace the choice and leave the feedback
// alone; the overshoot stated is the one of the step response with them (stepinfo of the
// continuous loop's Gyr); a weight not given is still the choice.
TEST(AutoTune, GivenSetpointWeightsReplaceTheChoice) {
  const TransferFunction P = tf({1.0}, {1.0, 3.0, 3.0, 1.0});
  const AutoResult chosen = auto_tune(P, pid_spec());
  AutoSpec s = pid_spec();
  s.b = 0.9;
  const AutoResult r = auto_tune(P, s);
  EXPECT_EQ(r.pid.Kp, chosen.pid.Kp);
  EXPECT_EQ(r.pid.Ki, chosen.pid.Ki);
  EXPECT_EQ(r.pid.Kd, chosen.pid.Kd);
  EXPECT_EQ(r.pid.b, 0.9);
  EXPECT_EQ(r.pid.c, chosen.pid.c);
  const double os = stepinfo(closed_loop(r.pid, P).Gyr).overshoot;
  EXPECT_NEAR(r.achieved.overshoot, os, 0.05 + 0.02 * os);
  EXPECT_GT(r.achieved.overshoot, chosen.achieved.overshoot);
  EXPECT_EQ(r.setpoint.reaches_target, r.achieved.overshoot <= s.overshoot);
  EXPECT_NE(r.setpoint.criterion.find("given"), std::string::npos) << r.setpoint.criterion;
  EXPECT_FALSE(r.setpoint.reference_filter.has_value());
  s.c = 0.0;
  const AutoResult rc = auto_tune(P, s);
  EXPECT_EQ(rc.pid.c, 0.0);
  EXPECT_EQ(rc.pid.b, 0.9);
  // the trade-off's rows use them too (and are kept apart from the chosen ones)
  const AutoTradeoff t = auto_tradeoff(P, s);
  ASSERT_FALSE(t.rows.empty());
  for (const AutoTradeoffRow& row : t.rows) EXPECT_EQ(row.pid.b, 0.9) << row.Ms;
  EXPECT_NE(auto_tradeoff(P, pid_spec()).rows.front().pid.b, 0.9);
  // another b: the kept rows' feedback stages with the weights rechosen, exactly the fresh rows
  AutoSpec sb = pid_spec();
  sb.b = 0.6;
  const AutoTradeoff kept = auto_tradeoff(P, sb), fresh = compute_auto_tradeoff(P, sb);
  const AutoTradeoff chosen_rows = auto_tradeoff(P, pid_spec());
  ASSERT_EQ(kept.rows.size(), fresh.rows.size());
  ASSERT_EQ(kept.rows.size(), chosen_rows.rows.size());
  for (std::size_t i = 0; i < kept.rows.size(); ++i) {
    const AutoTradeoffRow &k = kept.rows[i], &f = fresh.rows[i];
    EXPECT_EQ(k.pid.Kp, f.pid.Kp);
    EXPECT_EQ(k.pid.Ki, f.pid.Ki);
    EXPECT_EQ(k.pid.Kd, f.pid.Kd);
    EXPECT_EQ(k.pid.b, 0.6);
    EXPECT_EQ(k.pid.c, f.pid.c);
    EXPECT_EQ(k.overshoot, f.overshoot);
    EXPECT_EQ(k.iae_load, f.iae_load);
    EXPECT_EQ(k.max_abs_u, f.max_abs_u);
    EXPECT_EQ(k.pid.Ki, chosen_rows.rows[i].pid.Ki);  // the weights leave the feedback alone
  }
}

TEST(AutoTune, Errors) {
  const TransferFunction P = tf({1.0}, {1.0, 1.0}).with_delay(1.0);
  AutoSpec s;
  s.Ms = 1.0;
  expect_error_on("Ms", [&] { auto_tune(P, s); });
  s = AutoSpec{};
  s.Mt = 0.9;
  expect_error_on("Mt", [&] { auto_tune(P, s); });
  s = AutoSpec{};
  s.pm_deg = 95.0;
  expect_error_on("pm", [&] { auto_tune(P, s); });
  s = AutoSpec{};
  s.N = 0.0;
  expect_error_on("N", [&] { auto_tune(P, s); });
  s = AutoSpec{};
  s.Ts = 0.1;
  s.wc = 40.0;
  expect_error_on("wc", [&] { auto_tune(P, s); });
  s = AutoSpec{};
  s.discretization = Method::matched;
  expect_error_on("discretization", [&] { auto_tune(P, s); });
  expect_error_on("plant", [&] { auto_tune(tf({1.0}, {1.0, -0.5}, 0.1), AutoSpec{}); });
  expect_error_on("plant", [&] { auto_tune(tf({1.0, 1.0, 1.0}, {1.0, 2.0}), AutoSpec{}); });
  expect_error_on("plant", [&] { auto_tune(tf({1.0, 0.0}, {1.0, 2.0, 1.0}), AutoSpec{}); });
  expect_error_on("plant", [&] { auto_tune(tf({1.0}, {1.0, 0.0, 4.0}), AutoSpec{}); });
}
