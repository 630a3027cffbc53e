// tests/runtime/test_q31_rules.cpp -- what cannot work in Q31 is refused by derive(), with a
// status naming the field (issue 15 sec. 3): a limit beyond the output full scale (clipped
// silently before), a Pid2 that breaks the headroom rule (status ok before, and a third of its
// samples had the opposite sign to the double controller), a rate limit below one Q31 step per
// sample (froze the output before).  Double and float, in physical units, take the same
// parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/switching_pi.hpp"

using namespace twodof::runtime;

namespace {

// A PD-heavy loop in the units of the linear motor of examples/000_linear_motor_wc78.toml
// (Kp 7.4e4 A/m, Kd/Tf 1.5e6 A/m): y in metres (steps of 1 m), u in A.
Pid2Params motor_pid() {
  Pid2Params p;
  p.Kp = 73892.9; p.Ki = 3.84243e6; p.Kd = 355.255; p.Tf = 0.000240385; p.b = 1.0 / 3.0; p.c = 1.0 / 9.0;
  p.Ts = 2e-4; p.u_min = -3000.0; p.u_max = 3000.0;
  p.y_full_scale = 2.0; p.u_full_scale = 4194304.0;  // 2^22 >= (Kp + bd) y_full_scale = 2.2e6
  return p;
}

std::string field(const Status& s) { return s.ok() ? std::string("ok") : std::string(s.field); }

}  // namespace

TEST(Q31Rules, Pid2WithinTheRulesIsAccepted) {
  Pid2Coeffs<Q31> k;
  EXPECT_EQ(field(derive<Q31>(motor_pid(), k)), "ok");
}

TEST(Q31Rules, ALimitBeyondTheOutputFullScaleIsRefused) {
  Pid2Params p = motor_pid();
  p.u_max = 5e6;  // above u_full_scale = 4.2e6
  Pid2Coeffs<Q31> k;
  EXPECT_EQ(field(derive<Q31>(p, k)), "u_max");
  p.u_max = 3000.0; p.u_min = -5e6;
  EXPECT_EQ(field(derive<Q31>(p, k)), "u_min");
  // physical units: no full scale applies
  Pid2Coeffs<float> kf;
  EXPECT_EQ(field(derive<float>(p, kf)), "ok");
  // infinite limits mean none: the full scale bounds the output
  p.u_min = -HUGE_VAL; p.u_max = HUGE_VAL;
  EXPECT_EQ(field(derive<Q31>(p, k)), "ok");
}

TEST(Q31Rules, TheHeadroomRuleIsEnforced) {
  // issue 15 sec. 3: u_full_scale = 8192 holds the output (peak near 2400 A) but not the
  // terms of v: (Kp + bd) y_full_scale = 2.2e6
  Pid2Params p = motor_pid();
  p.u_full_scale = 8192.0;
  Pid2Coeffs<Q31> k;
  const Status s = derive<Q31>(p, k);
  EXPECT_EQ(field(s), "u_full_scale");
  if (!s.ok()) EXPECT_NE(std::string(s.problem).find("headroom"), std::string::npos);
  // the runtime object reports it too, and stays faulted
  Pid2<Q31> C(p);
  EXPECT_FALSE(C.status().ok());
  EXPECT_TRUE(C.fault());
}

TEST(Q31Rules, ARateLimitOfZeroStepsPerSampleIsRefused) {
  Pid2Params p = motor_pid();
  p.rate_max = 1e-3;  // A/s: 2e-7 A per sample, below one step of 4.2e6 / 2^31 = 2e-3 A
  Pid2Coeffs<Q31> k;
  EXPECT_EQ(field(derive<Q31>(p, k)), "rate_max");
  p.rate_max = 1e5;  // 20 A per sample
  EXPECT_EQ(field(derive<Q31>(p, k)), "ok");
  EXPECT_GT(k.du.raw, 0);
}

TEST(Q31Rules, EveryControllerRefusesALimitBeyondTheFullScale) {
  RstParams<1> r;
  r.R[0] = 1.0; r.R[1] = -1.0; r.S[0] = 0.5; r.S[1] = -0.4; r.T[0] = 0.1; r.T[1] = 0.0;
  r.Ts = 0.01; r.u_min = -2.0; r.u_max = 2.0;  // u_full_scale = 1
  RstCoeffs<Q31, 1> rk;
  EXPECT_EQ(field(derive<Q31, 1>(r, rk)), "u_max");
  r.u_full_scale = 2.0;
  EXPECT_EQ(field(derive<Q31, 1>(r, rk)), "ok");

  SwitchingPiParams sp;
  sp.delta = 0.2; sp.mu = 1.0; sp.delta1 = 0.1; sp.mu1 = 0.5; sp.gamma1 = 0.3; sp.gamma2 = -0.3; sp.Ts = 0.001;
  sp.u_min = -1.5; sp.u_max = 0.5;
  SwitchingPiCoeffs<Q31> sk;
  EXPECT_EQ(field(derive<Q31>(sp, sk)), "u_min");

  SmithParams<4> sm;
  sm.G[0] = {0, 0.5}; sm.nG = 1; sm.F[0] = {1, 0.2}; sm.nF = 1; sm.Ts = 0.1; sm.u_min = -1.0; sm.u_max = 3.0;
  Smith<Q31, 4, 8> S(sm);
  EXPECT_EQ(field(S.status()), "u_max");
  sm.u_full_scale = 4.0;
  Smith<Q31, 4, 8> S2(sm);
  EXPECT_EQ(field(S2.status()), "ok");
}

// The headroom rule of Rst, the switching PI and the Smith predictor (docs/runtime.md rule 4):
// a product of r, y or e with a gain beyond u_full_scale / y_full_scale saturates and gives v
// the wrong value; derive() returned ok before (issue 15 sec. 3).
TEST(Q31Rules, RstHeadroomRuleIsEnforced) {
  RstParams<2> p;  // R = (z - 1)(z - 0.5), S = 3 z^2 - 4 z + 1.2, T = 0.2 z^2
  p.R[0] = 1.0; p.R[1] = -1.5; p.R[2] = 0.5;
  p.S[0] = 3.0; p.S[1] = -4.0; p.S[2] = 1.2;
  p.T[0] = 0.2;
  p.Ts = 0.01; p.u_min = -1.0; p.u_max = 1.0; p.form = RstForm::coefficient;
  RstCoeffs<Q31, 2> k;
  EXPECT_EQ(field(derive<Q31, 2>(p, k)), "u_full_scale");  // |s_1| = 4 > 1
  p.u_full_scale = 4.0;  // the products fit; the rest value of p_1 from y, |s_1 + s_2| = 2.8, too
  EXPECT_EQ(field(derive<Q31, 2>(p, k)), "ok");
  p.y_full_scale = 2.0;  // 4 y_full_scale = 8 > 4
  EXPECT_EQ(field(derive<Q31, 2>(p, k)), "u_full_scale");
  p.form = RstForm::delta;
  EXPECT_EQ(field(derive<Q31, 2>(p, k)), "u_full_scale");
  p.u_full_scale = 8.0;
  p.form = RstForm::coefficient;
  EXPECT_EQ(field(derive<Q31, 2>(p, k)), "ok");
  RstCoeffs<float, 2> kf;  // physical units: no rule
  p.u_full_scale = 1.0;
  EXPECT_EQ(field(derive<float, 2>(p, kf)), "ok");
}

TEST(Q31Rules, SwitchingPiHeadroomRuleIsEnforced) {
  // the PMSM speed loop of examples/004_pmsm_speed.toml (rpm, A): delta = 0.083 A/rpm
  SwitchingPiParams sp;
  sp.delta = 0.0831; sp.mu = 23.1; sp.delta1 = 0.0406; sp.mu1 = 14.1; sp.gamma1 = 10.0; sp.gamma2 = -10.0;
  sp.Ts = 1e-4; sp.u_min = -8.0; sp.u_max = 8.0;
  sp.y_full_scale = 4096.0; sp.u_full_scale = 16.0;  // G1's term on e within 4096 rpm: 340 A
  SwitchingPiCoeffs<Q31> k;
  Status s = derive<Q31>(sp, k);
  EXPECT_EQ(field(s), "u_full_scale");
  if (!s.ok()) EXPECT_NE(std::string(s.problem).find("G1"), std::string::npos);
  sp.u_full_scale = 512.0;
  EXPECT_EQ(field(derive<Q31>(sp, k)), "ok");
  sp.delta = 0.0; sp.delta1 = 0.2;  // G2's term on gamma y: 819 A
  s = derive<Q31>(sp, k);
  EXPECT_EQ(field(s), "u_full_scale");
  if (!s.ok()) EXPECT_NE(std::string(s.problem).find("G2"), std::string::npos);
  SwitchingPiCoeffs<double> kd;
  EXPECT_EQ(field(derive<double>(sp, kd)), "ok");
}

TEST(Q31Rules, SmithHeadroomRuleIsEnforced) {
  SmithParams<4> sm;
  sm.G[0] = {0, 3.0}; sm.G[1] = {1, -2.5}; sm.nG = 2; sm.F[0] = {1, -0.5}; sm.nF = 1;
  sm.Ts = 0.1; sm.u_min = -1.0; sm.u_max = 1.0;
  Smith<Q31, 4, 8> A(sm);  // 3 e for e within y_full_scale 1
  EXPECT_EQ(field(A.status()), "u_full_scale");
  EXPECT_TRUE(A.fault());
  sm.u_full_scale = 4.0;
  Smith<Q31, 4, 8> B(sm);
  EXPECT_EQ(field(B.status()), "ok");
  sm.GT[0] = {0, 5.0}; sm.nGT = 1;  // 2DOF: the r tap too
  Smith<Q31, 4, 8> C(sm);
  EXPECT_EQ(field(C.status()), "u_full_scale");
  Smith<float, 4, 8> F(sm);
  EXPECT_EQ(field(F.status()), "ok");
}
