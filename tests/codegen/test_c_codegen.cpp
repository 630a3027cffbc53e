// tests/codegen/test_c_codegen.cpp -- the generated C (include/twodof/codegen/c_codegen.hpp)
// compiled with the system C compiler and run sample for sample against runtime/: double and
// float identical (the same operations in the same order), Q31 bit-identical (issue 3 item 6):
// Pid2, Rst, the switching PI of 004 (both band-switch rules, every anti-windup, on inputs that
// cross all three bands, and on the closed loop of examples/004_pmsm_speed.toml) and the Smith
// predictor, 1DOF and 2DOF (hand-made taps, the designs of examples/001_smith.toml and
// examples/001_smith_rst.toml).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "codegen/generated_c.hpp"
#include "common/run_command.hpp"
#include "design_runner.hpp"
#include "twodof/codegen/c_codegen.hpp"
#include "twodof/control/switching_pi.hpp"
#include "twodof/control/to_rst.hpp"
#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/switching_pi.hpp"

namespace fs = std::filesystem;
using namespace twodof::runtime;
namespace codegen = twodof::codegen;
using twodof::testing::expect_same_lines;
using twodof::testing::run_command;

namespace {

struct Sample { double r, y, ua; int use_u; };

// Inputs for a run: r, y in (-0.9, 0.9) (inside the Q31 full scale), an applied value that
// is the controller's own output 3 times in 4 and an arbitrary one otherwise, and (floating
// point) one NaN measurement near the end to exercise the guard.
std::vector<Sample> inputs(int n, bool with_nan, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-0.9, 0.9);
  std::vector<Sample> s(n);
  for (int k = 0; k < n; ++k) {
    // a slowly switching reference so that the limits bind part of the time
    s[k].r = ((k / 200) % 2 ? 0.7 : -0.6) + 0.05 * uni(rng);
    s[k].y = 0.5 * uni(rng);
    s[k].ua = uni(rng);
    s[k].use_u = (rng() & 3) != 0;
  }
  if (with_nan) s[n - 50].y = std::nan("");
  return s;
}

template <class T> double to_d(T x) { return static_cast<double>(x); }
template <> double to_d(Q31 x) { return x.to_double(); }
template <class T> T from_d(double x) { return static_cast<T>(x); }
template <> Q31 from_d(double x) { return Q31::from_double(x); }

const char* c_type(codegen::CType t) { return twodof::testing::c_type_name(t); }

// Writes the files and a driver, compiles, runs; returns the C outputs (as text tokens).
std::vector<std::string> run_generated(const codegen::CFiles& f, const std::string& name,
                                       codegen::CType type, const std::vector<Sample>& in) {
  const bool q = type == codegen::CType::q31;
  std::ostringstream drv;
  drv << "#include <stdio.h>\n#include <stdint.h>\n#include \"" << name << ".h\"\n"
      << "int main(int argc, char** argv) {\n  (void)argc;\n"
      << "  FILE* in = fopen(argv[1], \"r\"); FILE* out = fopen(argv[2], \"w\");\n"
      << "  " << name << "_state s; " << c_type(type) << " u;\n"
      << (q ? "  long long r, y, ua; int use;\n  " : "  double r, y, ua; int use;\n  ")
      << "if (!in || !out) return 3;\n  " << name << "_init(&s);\n"
      << (q ? "  while (fscanf(in, \"%lld %lld %lld %d\", &r, &y, &ua, &use) == 4) {\n"
            : "  while (fscanf(in, \"%la %la %la %d\", &r, &y, &ua, &use) == 4) {\n")
      << "    u = " << name << "_compute(&s, (" << c_type(type) << ")r, (" << c_type(type) << ")y);\n"
      << "    " << name << "_update(&s, use ? u : (" << c_type(type) << ")ua);\n"
      << (q ? "    fprintf(out, \"%ld %d\\n\", (long)u, " : "    fprintf(out, \"%a %d\\n\", (double)u, ")
      << name << "_fault(&s));\n  }\n  fclose(out);\n  return 0;\n}\n";
  std::ostringstream fin;
  char b[128];
  for (const Sample& s : in) {
    if (q)
      std::snprintf(b, sizeof b, "%d %d %d %d\n", Q31::from_double(s.r).raw, Q31::from_double(s.y).raw,
                    Q31::from_double(s.ua).raw, s.use_u);
    else if (type == codegen::CType::f32)
      std::snprintf(b, sizeof b, "%a %a %a %d\n", double(float(s.r)), double(float(s.y)), double(float(s.ua)), s.use_u);
    else
      std::snprintf(b, sizeof b, "%a %a %a %d\n", s.r, s.y, s.ua, s.use_u);
    fin << b;
  }
  return twodof::testing::compile_and_run_c({{name, f}}, drv.str(), fin.str(),
                                            "-std=c99 -O2 -Wall -Wextra -pedantic -Werror");
}

// The runtime's outputs on the same inputs, formatted as the driver prints them.
template <class Ctl, class T>
std::vector<std::string> run_runtime(Ctl& C, const std::vector<Sample>& in) {
  std::vector<std::string> tok;
  char b[64];
  for (const Sample& s : in) {
    const T u = C.compute(from_d<T>(s.r), from_d<T>(s.y));
    C.update(s.use_u ? u : from_d<T>(s.ua));
    if constexpr (std::is_same_v<T, Q31>) std::snprintf(b, sizeof b, "%d %d", u.raw, C.fault() ? 1 : 0);
    else std::snprintf(b, sizeof b, "%a %d", static_cast<double>(u), C.fault() ? 1 : 0);
    tok.push_back(b);
  }
  return tok;
}

Pid2Params pid_params() {
  Pid2Params p;
  p.Kp = 1.3; p.Ki = 2.7; p.Kd = 0.11; p.Tf = 0.01; p.b = 0.7; p.c = 0.2; p.Ts = 0.001;
  p.u_min = -0.8; p.u_max = 0.85; p.rate_max = 300.0;
  return p;
}

template <class T>
void check_pid(const Pid2Params& p, codegen::CType type) {
  const auto f = codegen::generate_c(p, type, "pid", {"test", "none", ""});
  const bool q = type == codegen::CType::q31;
  const auto in = inputs(2000, !q, 17);
  Pid2<T> C(p);
  ASSERT_TRUE(C.status().ok());
  expect_same_lines(run_generated(f, "pid", type, in), run_runtime<Pid2<T>, T>(C, in));
}

RstParams<3> rst3() {
  RstParams<3> p;
  const double R[] = {1.0, -2.2, 1.57, -0.37}, S[] = {0.9, -1.5, 0.8, -0.1}, T[] = {0.3, -0.2, 0.05, 0.0},
               Ao[] = {1.0, -1.2, 0.48, -0.064};
  for (int i = 0; i < 4; ++i) { p.R[i] = R[i]; p.S[i] = S[i]; p.T[i] = T[i]; p.Ao[i] = Ao[i]; }
  p.Ts = 0.01; p.u_min = -0.7; p.u_max = 0.75;
  p.u_full_scale = 2.0;  // Q31 headroom rule (docs/runtime.md rule 4): |s_1| = 1.5 (coefficient form)
  return p;
}

codegen::RstRuntimeParams spec_of(const RstParams<3>& p, bool with_ao) {
  codegen::RstRuntimeParams s;
  s.R.assign(p.R, p.R + 4); s.S.assign(p.S, p.S + 4); s.T.assign(p.T, p.T + 4);
  if (with_ao) s.Ao.assign(p.Ao, p.Ao + 4);
  s.Ts = p.Ts; s.u_min = p.u_min; s.u_max = p.u_max;
  s.y_full_scale = p.y_full_scale; s.u_full_scale = p.u_full_scale;
  s.form = p.form;
  return s;
}

// Both realizations of runtime/rst.hpp, each forced (automatic picks one of them).
template <class T>
void check_rst(codegen::CType type, RstForm form) {
  RstParams<3> p = rst3();
  p.form = form;
  const auto f = codegen::generate_c(spec_of(p, true), type, "rst3", {"test", "none", ""});
  const bool q = type == codegen::CType::q31;
  const auto in = inputs(2000, !q, 23);
  Rst<T, 3> C(p);
  ASSERT_TRUE(C.status().ok());
  expect_same_lines(run_generated(f, "rst3", type, in), run_runtime<Rst<T, 3>, T>(C, in));
}

}  // namespace

TEST(CCodegen, Pid2DoubleIdenticalToRuntime) { check_pid<double>(pid_params(), codegen::CType::f64); }
TEST(CCodegen, Pid2FloatIdenticalToRuntime) { check_pid<float>(pid_params(), codegen::CType::f32); }
// Q31: u_full_scale 16 keeps the headroom rule (docs/runtime.md, Q31 rule 4) for y_full_scale 1:
// (|wr| + |wy|) = bd (c + 1) = 12.6 (tustin), 13.2 (zoh); the physical limits +-0.8 still bind.
TEST(CCodegen, Pid2Q31BitIdenticalToRuntime) {
  Pid2Params p = pid_params();
  p.y_full_scale = 1.0; p.u_full_scale = 16.0;
  check_pid<Q31>(p, codegen::CType::q31);
}
TEST(CCodegen, Pid2ClampingZohAndNoAntiWindup) {
  Pid2Params p = pid_params();
  p.method = Discretization::zoh; p.anti_windup = AntiWindup::clamping; p.rate_max = HUGE_VAL;
  check_pid<double>(p, codegen::CType::f64);
  p.u_full_scale = 16.0;
  check_pid<Q31>(p, codegen::CType::q31);
  p.method = Discretization::backward; p.anti_windup = AntiWindup::none;
  check_pid<float>(p, codegen::CType::f32);
}
TEST(CCodegen, RstDoubleIdenticalToRuntime) {
  for (RstForm f : {RstForm::coefficient, RstForm::delta, RstForm::automatic}) check_rst<double>(codegen::CType::f64, f);
}
TEST(CCodegen, RstFloatIdenticalToRuntime) {
  for (RstForm f : {RstForm::coefficient, RstForm::delta, RstForm::automatic}) check_rst<float>(codegen::CType::f32, f);
}
TEST(CCodegen, RstQ31BitIdenticalToRuntime) {
  for (RstForm f : {RstForm::coefficient, RstForm::delta, RstForm::automatic}) check_rst<Q31>(codegen::CType::q31, f);
}

// A control-layer Rst (to_rst of a Pid2, degree 2), default Ao = z^2.
TEST(CCodegen, RstFromToRst) {
  const twodof::Rst K = twodof::to_rst(twodof::pid2(1.3, 2.7, 0.11, 0.01, 0.7, 0.2), 0.001, twodof::Method::tustin);
  codegen::RstRuntimeParams s = codegen::rst_runtime_params(K);
  s.u_min = -0.8; s.u_max = 0.8;
  const auto f = codegen::generate_c(s, codegen::CType::f64, "pidrst", {"test", "none", ""});
  RstParams<2> p;
  for (int i = 0; i <= 2; ++i) { p.R[i] = K.R.coeff(2 - i); p.S[i] = K.S.coeff(2 - i); p.T[i] = K.T.coeff(2 - i); }
  p.Ts = K.Ts; p.u_min = -0.8; p.u_max = 0.8;
  Rst<double, 2> C(p);
  const auto in = inputs(1000, true, 5);
  expect_same_lines(run_generated(f, "pidrst", codegen::CType::f64, in), run_runtime<Rst<double, 2>, double>(C, in));
}

namespace {

// ---- switching PI (runtime::SwitchingPi) ----

SwitchingPiParams switching_params() {
  SwitchingPiParams p;
  p.delta = 1.1; p.mu = 3.0; p.delta1 = 0.9; p.mu1 = 2.0;
  p.gamma1 = 0.55; p.gamma2 = -0.45; p.Ts = 0.001;
  p.u_min = -0.8; p.u_max = 0.85; p.method = Discretization::tustin;
  p.u_full_scale = 2.0;  // Q31 headroom rule (docs/runtime.md rule 4): delta + mu Ts/2 = 1.1
  return p;
}

// The generated C against the runtime, and that the run visits every band and switches often.
template <class T>
void check_switching(const SwitchingPiParams& p, codegen::CType type, const std::vector<Sample>& in,
                     int min_switches = 100) {
  const auto f = codegen::generate_c(p, type, "spi", {"test", "none", ""});
  SwitchingPi<T> C(p), probe(p);
  ASSERT_TRUE(C.status().ok()) << C.status().field;
  int visits[3] = {0, 0, 0}, switches = 0, last = 0;
  for (const Sample& s : in) {
    const T u = probe.compute(from_d<T>(s.r), from_d<T>(s.y));
    probe.update(s.use_u ? u : from_d<T>(s.ua));
    if (probe.fault()) break;
    ++visits[probe.gamma() + 1];
    switches += probe.gamma() != last;
    last = probe.gamma();
  }
  EXPECT_GT(visits[0], 100);
  EXPECT_GT(visits[1], 100);
  EXPECT_GT(visits[2], 100);
  EXPECT_GE(switches, min_switches);
  expect_same_lines(run_generated(f, "spi", type, in), run_runtime<SwitchingPi<T>, T>(C, in));
}

template <class T>
void check_switching_all_rules(codegen::CType type) {
  const bool q = type == codegen::CType::q31;
  const auto in = inputs(3000, !q, 31);
  for (BandSwitch rule : {BandSwitch::restart, BandSwitch::bumpless})
    for (AntiWindup aw : {AntiWindup::back_calculation, AntiWindup::clamping, AntiWindup::none}) {
      SCOPED_TRACE(std::string(rule == BandSwitch::restart ? "restart" : "bumpless") + " aw " +
                   std::to_string(static_cast<int>(aw)));
      SwitchingPiParams p = switching_params();
      p.band_switch = rule;
      p.anti_windup = aw;
      p.method = aw == AntiWindup::clamping ? Discretization::backward : Discretization::tustin;
      check_switching<T>(p, type, in);
    }
}

TEST(CCodegen, SwitchingPiDoubleIdenticalToRuntime) { check_switching_all_rules<double>(codegen::CType::f64); }
TEST(CCodegen, SwitchingPiFloatIdenticalToRuntime) { check_switching_all_rules<float>(codegen::CType::f32); }
TEST(CCodegen, SwitchingPiQ31BitIdenticalToRuntime) {
  check_switching_all_rules<Q31>(codegen::CType::q31);
  // forward Euler (the runtime's default) and scaled signals
  SwitchingPiParams p = switching_params();
  p.method = Discretization::forward;
  p.y_full_scale = 2.0; p.u_full_scale = 4.0; p.gamma1 = 1.1; p.gamma2 = -0.9; p.u_min = -3.2; p.u_max = 3.4;
  check_switching<Q31>(p, codegen::CType::q31, inputs(3000, false, 37));
}

// The design of examples/004_pmsm_speed.toml in closed loop with the runtime (speed loop with
// an ideal current loop, J dw/dt = Kt i - B w - T_L, speed in rpm): the reference steps
// 0 -> 2000 -> 1000 rpm and the load step cross all three bands; the generated C replays it.
std::vector<Sample> pmsm_loop(const SwitchingPiParams& p, double y_scale, double u_scale) {
  SwitchingPi<double> C(p);
  const double Kt = 1.5 * 4 * 0.0105, J = 6.0e-5, B = 2.0e-5, rpm = 60.0 / (2.0 * M_PI);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  double w = 0.0;  // rad/s
  std::vector<Sample> in;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * p.Ts, r = t < 0.1 ? 2000.0 : 1000.0, TL = t < 0.2 ? 0.0 : 0.2;
    const double y = w * rpm + noise(rng);
    const double u = C.compute(r, y);
    C.update(u);
    in.push_back({r / y_scale, y / y_scale, u / u_scale, 1});
    w += p.Ts * (Kt * u - B * w - TL) / J;
  }
  return in;
}

SwitchingPiParams pmsm_params() {
  const auto d = twodof::cli::run_design_file(std::string(TWODOF_SOURCE_DIR) + "/examples/004_pmsm_speed.toml");
  SwitchingPiParams p = twodof::runtime_params(std::get<twodof::SwitchingPi>(*d.design.controller));
  p.u_min = -8.0; p.u_max = 8.0; p.method = Discretization::tustin;  // [simulation] of the example
  return p;
}

TEST(CCodegen, SwitchingPiPmsmDesignInClosedLoop) {
  const SwitchingPiParams p = pmsm_params();
  const auto in = pmsm_loop(p, 1.0, 1.0);
  check_switching<double>(p, codegen::CType::f64, in, 20);
  check_switching<float>(p, codegen::CType::f32, in, 20);
  SwitchingPiParams q = p;
  // Q31 headroom rule (docs/runtime.md rule 4): G1's direct term (delta + mu Ts/2) e reaches
  // 0.084 x 4096 A
  q.y_full_scale = 4096.0; q.u_full_scale = 512.0;
  check_switching<Q31>(q, codegen::CType::q31, pmsm_loop(p, 4096.0, 512.0), 20);
}

// What `twodof codegen examples/004_pmsm_speed.toml` writes, replayed on the same loop.
TEST(CCodegen, SwitchingPiPmsmFromTheCommandLine) {
  const SwitchingPiParams p = pmsm_params();
  const auto in = pmsm_loop(p, 1.0, 1.0);
  const fs::path dir = twodof::testing::fresh_temp_dir("twodof-codegen-cli");
  for (codegen::CType type : {codegen::CType::f64, codegen::CType::f32}) {
    const fs::path out = dir / codegen::to_string(type);
    const auto r = run_command(std::string(TWODOF_CLI) + " codegen " + TWODOF_SOURCE_DIR +
                               "/examples/004_pmsm_speed.toml --lang c --type " + codegen::to_string(type) +
                               " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const codegen::CFiles f{twodof::testing::read_text_file(out / "controller.h"),
                            twodof::testing::read_text_file(out / "controller.c")};
    if (type == codegen::CType::f64) {
      SwitchingPi<double> C(p);
      expect_same_lines(run_generated(f, "controller", type, in), run_runtime<SwitchingPi<double>, double>(C, in));
    } else {
      SwitchingPi<float> C(p);
      expect_same_lines(run_generated(f, "controller", type, in), run_runtime<SwitchingPi<float>, float>(C, in));
    }
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

// ---- 1DOF Smith predictor (runtime::Smith) ----

codegen::SmithRuntimeParams smith_taps_spec() {
  codegen::SmithRuntimeParams s;
  s.F = {{1, -1.3}, {2, 0.45}, {3, 0.0}};  // a zero tap: skipped, as the runtime does
  s.H = {{11, 0.08}, {12, 0.03}};
  s.G = {{0, 0.9}, {1, -0.7}, {2, 0.1}};
  s.Ts = 0.1; s.u_min = -0.8; s.u_max = 0.85;
  return s;
}

template <class T, int Cap>
void check_smith(const codegen::SmithRuntimeParams& s, codegen::CType type, const std::vector<Sample>& in) {
  Smith<T, 32, Cap> C(twodof::testing::smith_params<32>(s));  // another capacity than the generated ring's: the outputs do not depend on it
  ASSERT_TRUE(C.status().ok()) << C.status().field;
  const auto f = codegen::generate_c(s, type, "smith", {"test", "none", ""});
  expect_same_lines(run_generated(f, "smith", type, in), run_runtime<Smith<T, 32, Cap>, T>(C, in));
}

TEST(CCodegen, SmithIdenticalToRuntimeInEveryType) {
  const codegen::SmithRuntimeParams s = smith_taps_spec();
  check_smith<double, 40>(s, codegen::CType::f64, inputs(2000, true, 41));
  check_smith<float, 40>(s, codegen::CType::f32, inputs(2000, true, 43));
  check_smith<Q31, 40>(s, codegen::CType::q31, inputs(2000, false, 47));
}

// examples/001_smith.toml (bilinear inner design, d = 10): the taps of smith_taps() as they come
// (dense, with zeros) against smith_runtime_params()'s non-zero list.
TEST(CCodegen, SmithFromTheDesign) {
  const auto d = twodof::cli::run_design_file(std::string(TWODOF_SOURCE_DIR) + "/examples/001_smith.toml");
  const auto& P = std::get<twodof::SmithPredictor>(*d.design.controller);
  codegen::SmithRuntimeParams s = codegen::smith_runtime_params(P);
  const twodof::SmithTaps t = twodof::smith_taps(P);
  EXPECT_LE(s.F.size(), t.F.size());
  EXPECT_EQ(s.G.front().lag, t.G_lag);
  s.u_min = -10.0; s.u_max = 10.0;
  std::vector<Sample> in = inputs(2000, true, 53);
  for (Sample& x : in) { x.r *= 0.1; x.y *= 0.1; x.ua *= 10.0; }  // |e| small: u within the limits often
  check_smith<double, 64>(s, codegen::CType::f64, in);
  s.y_full_scale = 1.0; s.u_full_scale = 128.0;  // Q31 headroom rule: the G taps reach 68.5
  for (Sample& x : in) { x.ua /= 128.0; if (x.y != x.y) x.y = 0.0; }
  check_smith<Q31, 64>(s, codegen::CType::q31, in);
  s.F.clear();
  s.F.push_back({0, 1.0});  // lag 0 on u: refused with the runtime's field name
  EXPECT_THROW(codegen::generate_c(s, codegen::CType::f64, "sm", {}), std::invalid_argument);
  twodof::SmithPredictor two = P;
  two.T = P.S;  // T = S as a reference filter: the 2DOF tap form with GT = G
  const codegen::SmithRuntimeParams s2 = codegen::smith_runtime_params(two);
  ASSERT_EQ(s2.GT.size(), s2.G.size());
  for (std::size_t i = 0; i < s2.G.size(); ++i) EXPECT_EQ(s2.GT[i].coef, s2.G[i].coef);
}

// ---- 2DOF Smith predictor (runtime::Smith with r taps: u = -F.uF + H.uH + GT.r - G.y) ----

codegen::SmithRuntimeParams smith_2dof_spec() {
  codegen::SmithRuntimeParams s = smith_taps_spec();
  s.GT = {{0, 0.6}, {1, 0.0}, {2, -0.25}, {3, 0.05}};  // a zero tap: skipped; lags 0..3
  return s;
}

TEST(CCodegen, Smith2DofIdenticalToRuntimeInEveryType) {
  const codegen::SmithRuntimeParams s = smith_2dof_spec();
  std::vector<Sample> in = inputs(2000, true, 59);
  check_smith<double, 40>(s, codegen::CType::f64, in);
  in[1500].r = std::nan("");  // the guard on r (y's NaN at 1950 comes after: the first counts)
  check_smith<double, 40>(s, codegen::CType::f64, in);
  check_smith<float, 40>(s, codegen::CType::f32, inputs(2000, true, 61));
  check_smith<Q31, 40>(s, codegen::CType::q31, inputs(2000, false, 67));
  const codegen::CFiles f = codegen::generate_c(s, codegen::CType::f64, "sm", {});
  EXPECT_NE(f.source.find("GT.r - G.y"), std::string::npos);
  EXPECT_NE(f.header.find("rh["), std::string::npos);
}

// What `twodof codegen --type float` emits for examples/001_smith_rst.toml: the predictor's
// equivalent RST (with its observer Ao) in the delta form; the C against runtime::Rst bit for
// bit on a closed-loop-like input (a unit step in r, y from arbitrary samples), float and Q31.
template <class T, int N>
void check_equivalent_rst(const codegen::RstRuntimeParams& r, codegen::CType type, const std::vector<Sample>& in) {
  const auto f = codegen::generate_c(r, type, "smrst", {"test", "none", ""});
  EXPECT_NE(f.header.find("realization delta"), std::string::npos) << f.header.substr(0, 900);
  RstParams<N> p;
  for (int i = 0; i <= N; ++i) {
    const auto at = [&](const std::vector<double>& v) { const int off = N + 1 - static_cast<int>(v.size()); return i < off ? 0.0 : v[i - off]; };
    p.R[i] = at(r.R); p.S[i] = at(r.S); p.T[i] = at(r.T); p.Ao[i] = at(r.Ao);
  }
  p.Ts = r.Ts; p.y_full_scale = r.y_full_scale; p.u_full_scale = r.u_full_scale;
  Rst<T, N> C(p);
  ASSERT_TRUE(C.status().ok()) << C.status().field;
  EXPECT_EQ(C.coeffs().form, RstForm::delta);
  expect_same_lines(run_generated(f, "smrst", type, in), run_runtime<Rst<T, N>, T>(C, in));
}

TEST(CCodegen, Smith2DofEquivalentRstInDeltaFormIdenticalToRuntime) {
  const auto d = twodof::cli::run_design_file(std::string(TWODOF_SOURCE_DIR) + "/examples/001_smith_rst.toml");
  const auto& P = std::get<twodof::SmithPredictor>(*d.design.controller);
  codegen::RstRuntimeParams r = codegen::rst_runtime_params(P);
  constexpr int kDeg = 8;  // nA + nR + d = 3 + 3 + 2
  ASSERT_EQ(static_cast<int>(r.R.size()), kDeg + 1);
  std::vector<Sample> in = inputs(1500, true, 73);
  for (Sample& x : in) { x.r = 1.0; x.y = 1.0 + 1e-2 * x.y; }  // near the set point, as in the loop
  check_equivalent_rst<float, kDeg>(r, codegen::CType::f32, in);
  r.y_full_scale = 2.0; r.u_full_scale = 4096.0;
  for (Sample& x : in) { x.r /= 2.0; x.y /= 2.0; x.ua /= 4096.0; if (x.y != x.y) x.y = 0.0; }
  check_equivalent_rst<Q31, kDeg>(r, codegen::CType::q31, in);
}

// examples/001_smith_rst.toml (the part-1 RST design inside, d = 2): smith_runtime_params() now carries
// the r taps; the generated C against the runtime on arbitrary inputs and on the closed loop
// (the inputs a runtime::Smith<double> loop around z^-d B/A produces: a unit step, a load step).
TEST(CCodegen, Smith2DofFromTheDesign) {
  const auto d = twodof::cli::run_design_file(std::string(TWODOF_SOURCE_DIR) + "/examples/001_smith_rst.toml");
  const auto& P = std::get<twodof::SmithPredictor>(*d.design.controller);
  ASSERT_TRUE(P.two_dof());
  codegen::SmithRuntimeParams s = codegen::smith_runtime_params(P);
  const twodof::SmithTaps t = twodof::smith_taps(P);
  ASSERT_EQ(s.GT.size(), t.GT.size());  // A T has no zero coefficient here
  EXPECT_EQ(s.GT.front().lag, t.GT_lag);
  EXPECT_EQ(s.GT.front().coef, t.GT.front());
  std::vector<Sample> in = inputs(1500, true, 71);
  for (Sample& x : in) { x.r *= 1e-3; x.y *= 1e-3; }  // G taps up to ~2e3: keep u moderate
  check_smith<double, 64>(s, codegen::CType::f64, in);
  check_smith<float, 64>(s, codegen::CType::f32, in);
  // the closed loop in double: y_k of A y = z^-(nA - nB + d) B (u + load)
  {
    Smith<double, 32, 64> C(twodof::testing::smith_params<32>(s));
    const auto& a = P.A.coeffs();
    const auto& b = P.B.coeffs();
    const int lag = P.A.degree() - P.B.degree() + P.d;
    std::vector<double> y(500, 0.0), w(500, 0.0);
    std::vector<Sample> loop(500);
    for (int k = 0; k < 500; ++k) {
      for (std::size_t i = 0; i < b.size(); ++i)
        if (k - lag - static_cast<int>(i) >= 0) y[k] += b[i] * w[k - lag - i];
      for (std::size_t i = 1; i < a.size(); ++i)
        if (k - static_cast<int>(i) >= 0) y[k] -= a[i] * y[k - i];
      const double u = C.compute(1.0, y[k]);
      C.update(u);
      loop[k] = {1.0, y[k], 0.0, 1};
      w[k] = u + (k >= 250 ? 0.1 : 0.0);
    }
    EXPECT_NEAR(y.back(), 1.0, 1e-3);  // the load step of 0.1 at sample 250 is rejected
    check_smith<double, 64>(s, codegen::CType::f64, loop);
  }
  s.y_full_scale = 2.0; s.u_full_scale = 16384.0;  // Q31 headroom rule: the G taps (up to 4.8e3) times y_full_scale
  for (Sample& x : in) { x.ua /= 16384.0; if (x.y != x.y) x.y = 0.0; }
  check_smith<Q31, 64>(s, codegen::CType::q31, in);
}

}  // namespace

TEST(CCodegen, ErrorsNameTheField) {
  Pid2Params p = pid_params();
  p.Tt = -1.0;
  try {
    codegen::generate_c(p, codegen::CType::f64, "pid", {});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("Tt:", 0), 0u) << e.what();
  }
  EXPECT_THROW(codegen::generate_c(pid_params(), codegen::CType::f64, "9lives", {}), std::invalid_argument);
  codegen::RstRuntimeParams s = spec_of(rst3(), false);
  s.S.push_back(1.0);  // deg S > deg R
  EXPECT_THROW(codegen::generate_c(s, codegen::CType::f64, "r", {}), std::invalid_argument);
  EXPECT_THROW(codegen::ctype_from_string("int"), std::invalid_argument);
}
