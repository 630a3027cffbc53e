// tests/codegen/test_c_codegen_api.cpp -- issue 14 (section 4, generated C) and issue 10 (full
// scales): the generated API beyond compute/update, sample for sample with the runtime (Pid2:
// initialised reset, manual mode, retune, set_limits; Rst: the bumpless retune and set_limits);
// the switching PI and the Smith predictor: the initialised reset, the bumpless retune and
// set_limits, through saturation, sample for sample; the C compiles clean under gcc and clang with -Wall -Wextra -Wpedantic -Wdouble-promotion
// -Werror; the cppcheck MISRA C:2012 addon finds only the rules docs/runtime.md justifies;
// numbers are printed in the shortest form that reads back exactly; double and float take
// physical units whatever the full scales; with FMA available, -ffp-contract=off on both
// sides keeps the C++ runtime and the C equal.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "codegen/generated_c.hpp"
#include "common/run_command.hpp"
#include "twodof/codegen/c_codegen.hpp"
#include "twodof/control/smith.hpp"
#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/smith_rst.hpp"
#include "twodof/runtime/switching_pi.hpp"

namespace fs = std::filesystem;
using namespace twodof::runtime;
namespace codegen = twodof::codegen;
using twodof::testing::c_type_name;
using twodof::testing::compile_and_run_c;
using twodof::testing::expect_same_lines;
using twodof::testing::run_command;

namespace {

// One sample of a scripted run: an API call `op` with arguments a, b, c before compute(r, y),
// then update(use ? u : ua).
struct Step {
  int op = 0;  // 0 none, 1 reset_to(a, b, c), 2 set_manual(a), 3 set_auto, 4 retune, 5 set_limits(a, b), 6 reset(a)
  double a = 0.0, b = 0.0, c = 0.0, r = 0.0, y = 0.0, ua = 0.0;
  int use = 1;
};

template <class T> T from_d(double x) { return static_cast<T>(x); }
template <> Q31 from_d(double x) { return Q31::from_double(x); }

std::string format_u(double u) { char b[48]; std::snprintf(b, sizeof b, "%a", u); return b; }
std::string format_u(float u) { return format_u(static_cast<double>(u)); }
std::string format_u(Q31 u) { return std::to_string(u.raw); }

// The initializer of NAME_COEFFS in a generated source: what a user copies from a second
// design's files to retune at run time.
std::string coeffs_initializer(const codegen::CFiles& f, const std::string& name) {
  const std::string key = name + "_COEFFS = ";
  const std::size_t at = f.source.find(key);
  EXPECT_NE(at, std::string::npos);
  const std::size_t end = f.source.find(";\n", at);
  return f.source.substr(at + key.size(), end - at - key.size());
}

// Which generated API a driver calls: Pid2's (reset(u0), reset_to, the mode, retune(k)), Rst's
// (reset(), retune(k, u_a)), or the switching PI's and the Smith predictor's (reset(), reset_to,
// retune(k)); set_limits for all.
enum class CApi { pid2, rst, reset_to };

// The driver: the script on stdin-like input, each line "op a b c r y ua use".
std::string ops_driver(const std::string& name, codegen::CType type, CApi api, const std::string& k2) {
  const bool q = type == codegen::CType::q31;
  const std::string T = c_type_name(type), N = name;
  const std::string cast = "(" + T + ")";
  std::ostringstream d;
  d << "#include <stdio.h>\n#include <stdint.h>\n#include \"" << N << ".h\"\n"
    << "static const " << N << "_coeffs K2 = " << k2 << ";\n"
    << "int main(int argc, char** argv) {\n  FILE* in;\n  FILE* out;\n  " << N << "_state s;\n  " << T
    << " u;\n  int op, use, st = 0;\n  " << (q ? "long long" : "double") << " a, b, c, r, y, ua;\n"
    << "  (void)argc;\n  in = fopen(argv[1], \"r\");\n  out = fopen(argv[2], \"w\");\n  if (!in || !out) return 3;\n"
    << "  " << N << "_init(&s);\n"
    << "  while (fscanf(in, \"%d " << (q ? "%lld %lld %lld %lld %lld %lld" : "%la %la %la %la %la %la")
    << " %d\", &op, &a, &b, &c, &r, &y, &ua, &use) == 8) {\n"
    << "    switch (op) {\n";
  if (api != CApi::rst) d << "      case 1: " << N << "_reset_to(&s, " << cast << "a, " << cast << "b, " << cast << "c); break;\n";
  if (api == CApi::pid2)
    d << "      case 2: " << N << "_set_manual(&s, " << cast << "a); break;\n"
      << "      case 3: " << N << "_set_auto(&s); break;\n"
      << "      case 4: st = " << N << "_retune(&s, &K2); break;\n"
      << "      case 6: " << N << "_reset(&s, " << cast << "a); break;\n";
  else if (api == CApi::rst)
    d << "      case 4: st = " << N << "_retune(&s, &K2, " << cast << "a); break;\n"
      << "      case 6: " << N << "_reset(&s); break;\n";
  else
    d << "      case 4: st = " << N << "_retune(&s, &K2); break;\n"
      << "      case 6: " << N << "_reset(&s); break;\n";
  d << "      case 5: st = " << N << "_set_limits(&s, " << cast << "a, " << cast << "b); break;\n"
    << "      default: break;\n    }\n"
    << "    u = " << N << "_compute(&s, " << cast << "r, " << cast << "y);\n"
    << "    " << N << "_update(&s, use ? u : " << cast << "ua);\n"
    << (q ? "    fprintf(out, \"%ld %d %d\\n\", (long)u, " : "    fprintf(out, \"%a %d %d\\n\", (double)u, ")
    << N << "_fault(&s), st);\n  }\n  fclose(out);\n  return 0;\n}\n";
  return d.str();
}

std::string ops_input(const std::vector<Step>& steps, codegen::CType type) {
  std::ostringstream in;
  char b[256];
  for (const Step& s : steps) {
    if (type == codegen::CType::q31) {
      const auto raw = [](double x) { return static_cast<long long>(Q31::from_double(x).raw); };
      std::snprintf(b, sizeof b, "%d %lld %lld %lld %lld %lld %lld %d\n", s.op, raw(s.a), raw(s.b), raw(s.c), raw(s.r),
                    raw(s.y), raw(s.ua), s.use);
    } else {
      const bool f = type == codegen::CType::f32;
      const auto v = [f](double x) { return f ? static_cast<double>(static_cast<float>(x)) : x; };
      std::snprintf(b, sizeof b, "%d %a %a %a %a %a %a %d\n", s.op, v(s.a), v(s.b), v(s.c), v(s.r), v(s.y), v(s.ua), s.use);
    }
    in << b;
  }
  return in.str();
}

// A script over the whole API: random inputs inside +-0.4 (every full scale), the calls at
// fixed samples, and (floating point) a NaN near the end.
std::vector<Step> script(CApi api, bool with_nan) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> uni(-0.4, 0.4);
  std::vector<Step> s(3000);
  for (int k = 0; k < 3000; ++k) {
    s[k].r = ((k / 150) % 2 ? 0.3 : -0.25) + 0.05 * uni(rng);
    s[k].y = 0.5 * uni(rng);
    s[k].ua = uni(rng);
    s[k].use = (rng() & 3) != 0;
  }
  const auto at = [&](int k, int op, double a = 0.0, double b = 0.0, double c = 0.0) {
    s[k].op = op; s[k].a = a; s[k].b = b; s[k].c = c;
  };
  if (api == CApi::pid2) {
    at(300, 1, 0.3, 0.25, 0.2);   // reset_to
    at(600, 2, 0.2);              // manual
    at(700, 4);                   // retune in manual
    at(900, 3);                   // auto
    at(1200, 4);                  // retune
    at(1500, 5, -0.35, 0.37);     // new limits
    at(1700, 5, 0.1, 0.1);        // refused
    at(2000, 6, 0.15);            // reset(u0)
    at(2300, 2, 0.9);             // manual beyond the limits: clamped
    at(2500, 3);
  } else if (api == CApi::reset_to) {
    at(300, 1, 0.3, 0.25, 0.2);   // reset_to
    at(600, 4);                   // retune
    at(1500, 5, -0.35, 0.37);     // new limits
    at(1700, 5, 0.1, 0.1);        // refused
    at(2000, 6);                  // reset
    at(2300, 1, -0.9, 0.1, 0.12); // reset_to beyond the limits: the output clamped
    at(2400, 4);                  // the same set again
  } else {
    at(600, 4, 0.1);              // retune, u_a given
    at(1500, 5, -0.35, 0.37);
    at(1700, 5, 0.1, 0.1);
    at(2000, 6);
    at(2400, 4, 0.05);
  }
  if (with_nan) s[2800].y = std::nan("");
  return s;
}

// refused: the generated C refuses the retune (a Q31 set of other shifts), so the runtime is
// not retuned and the status is -1.
template <class T>
std::vector<std::string> pid_runtime(const Pid2Params& p, const Pid2Params& q, const std::vector<Step>& steps,
                                     bool refused = false) {
  Pid2<T> C(p);
  Pid2Coeffs<T> k2;
  EXPECT_TRUE(derive<T>(q, k2).ok());
  std::vector<std::string> out;
  int st = 0;
  for (const Step& s : steps) {
    switch (s.op) {
      case 1: C.reset(from_d<T>(s.a), from_d<T>(s.b), from_d<T>(s.c)); break;
      case 2: C.set_manual(from_d<T>(s.a)); break;
      case 3: C.set_auto(); break;
      case 4: st = !refused && C.retune(k2).ok() ? 0 : -1; break;
      case 5: st = C.set_limits(from_d<T>(s.a), from_d<T>(s.b)).ok() ? 0 : -1; break;
      case 6: C.reset(from_d<T>(s.a)); break;
      default: break;
    }
    const T u = C.compute(from_d<T>(s.r), from_d<T>(s.y));
    C.update(s.use ? u : from_d<T>(s.ua));
    out.push_back(format_u(u) + " " + (C.fault() ? "1" : "0") + " " + std::to_string(st));
  }
  return out;
}

template <class T, int N>
std::vector<std::string> rst_runtime(const RstParams<N>& p, const RstParams<N>& q, const std::vector<Step>& steps,
                                     bool refused = false) {
  Rst<T, N> C(p);
  RstCoeffs<T, N> k2;
  EXPECT_TRUE((derive<T, N>(q, k2).ok()));
  std::vector<std::string> out;
  int st = 0;
  for (const Step& s : steps) {
    switch (s.op) {
      case 4: st = !refused && C.stage(k2).ok() && C.apply_staged(from_d<T>(s.a)) ? 0 : -1; break;
      case 5: st = C.set_limits(from_d<T>(s.a), from_d<T>(s.b)).ok() ? 0 : -1; break;
      case 6: C.reset(); break;
      default: break;
    }
    const T u = C.compute(from_d<T>(s.r), from_d<T>(s.y));
    C.update(s.use ? u : from_d<T>(s.ua));
    out.push_back(format_u(u) + " " + (C.fault() ? "1" : "0") + " " + std::to_string(st));
  }
  return out;
}

Pid2Params pid_params() {
  Pid2Params p;
  p.Kp = 1.3; p.Ki = 2.7; p.Kd = 0.11; p.Tf = 0.01; p.b = 0.7; p.c = 0.2; p.Ts = 0.001;
  p.u_min = -0.8; p.u_max = 0.85;
  return p;
}

Pid2Params pid_retuned() {
  Pid2Params q = pid_params();
  q.Kp = 0.9; q.Ki = 4.0; q.Kd = 0.05; q.b = 1.0; q.c = 0.0;
  return q;
}

// A retuned set whose Q31 gains keep every shift of pid_params()'s (the generated Q31 code has
// them as constants and refuses others): the gains moved by a few per cent inside their binades.
Pid2Params pid_retuned_same_shifts() {
  Pid2Params q = pid_params();
  q.Kp = 1.33; q.Ki = 2.6; q.Kd = 0.108; q.b = 0.69; q.c = 0.21;
  return q;
}

// Two lists of Q31 gains in the same binades (a zero gain fits any).
bool same_shifts(const std::vector<Q31Gain>& a, const std::vector<Q31Gain>& b) {
  EXPECT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (a[i].shift != b[i].shift && a[i].mant != 0 && b[i].mant != 0) return false;
  return true;
}

bool same_q31_shifts(const Pid2Params& p, const Pid2Params& q) {
  Pid2Coeffs<Q31> a, b;
  EXPECT_TRUE(derive<Q31>(p, a).ok());
  EXPECT_TRUE(derive<Q31>(q, b).ok());
  return same_shifts({a.c0, a.c1, a.c1s, a.ad, a.gr, a.gy, a.bi, a.ar, a.wr, a.wy},
                     {b.c0, b.c1, b.c1s, b.ad, b.gr, b.gy, b.bi, b.ar, b.wr, b.wy});
}

template <class T>
void check_pid_api(Pid2Params p, codegen::CType type, Pid2Params q = pid_retuned(), bool refused = false) {
  if (type == codegen::CType::q31) {  // every term of v inside u_full_scale (docs/runtime.md rule 4)
    p.u_full_scale = q.u_full_scale = 16.0;
    p.u_min = q.u_min = -0.8 * 16.0; p.u_max = q.u_max = 0.85 * 16.0;
    EXPECT_EQ(same_q31_shifts(p, q), !refused);  // the premise of the case
  }
  const auto f = codegen::generate_c(p, type, "pid", {"test", "none", ""});
  const auto f2 = codegen::generate_c(q, type, "pid", {"test", "none", ""});
  const std::vector<Step> steps = script(CApi::pid2, type != codegen::CType::q31);
  const auto c = compile_and_run_c({{"pid", f}}, ops_driver("pid", type, CApi::pid2, coeffs_initializer(f2, "pid")),
                                   ops_input(steps, type), "-std=c99 -O2 -Wall -Wextra -pedantic -Werror");
  expect_same_lines(c, pid_runtime<T>(p, q, steps, refused));
}

RstParams<3> rst_params(double scale) {
  RstParams<3> p;
  const double R[] = {1.0, -2.2, 1.57, -0.37}, S[] = {0.9, -1.5, 0.8, -0.1}, T[] = {0.3, -0.2, 0.05, 0.0},
               Ao[] = {1.0, -1.2, 0.48, -0.064};
  for (int i = 0; i < 4; ++i) { p.R[i] = R[i]; p.S[i] = scale * S[i]; p.T[i] = scale * T[i]; p.Ao[i] = Ao[i]; }
  p.Ts = 0.01; p.u_min = -0.7; p.u_max = 0.75;
  p.u_full_scale = 2.0;  // Q31 headroom rule (docs/runtime.md rule 4): |s_1| = 1.5; a power of two keeps the binades
  return p;
}

codegen::RstRuntimeParams runtime_params_of(const RstParams<3>& p) {
  codegen::RstRuntimeParams s;
  s.R.assign(p.R, p.R + 4); s.S.assign(p.S, p.S + 4); s.T.assign(p.T, p.T + 4); s.Ao.assign(p.Ao, p.Ao + 4);
  s.Ts = p.Ts; s.u_min = p.u_min; s.u_max = p.u_max;
  s.y_full_scale = p.y_full_scale; s.u_full_scale = p.u_full_scale;
  s.form = p.form;
  return s;
}

// scale: S and T of the retuned set; Q31 keeps every shift at 1.02 and refuses 1.2's.
template <class T>
void check_rst_api(codegen::CType type, RstForm form = RstForm::coefficient, double scale = 1.2,
                   bool refused = false) {
  RstParams<3> p = rst_params(1.0), q = rst_params(scale);
  p.form = q.form = form;
  const auto f = codegen::generate_c(runtime_params_of(p), type, "rst3", {"test", "none", ""});
  const auto f2 = codegen::generate_c(runtime_params_of(q), type, "rst3", {"test", "none", ""});
  const std::vector<Step> steps = script(CApi::rst, type != codegen::CType::q31);
  const auto c = compile_and_run_c({{"rst3", f}}, ops_driver("rst3", type, CApi::rst, coeffs_initializer(f2, "rst3")),
                                   ops_input(steps, type), "-std=c99 -O2 -Wall -Wextra -pedantic -Werror");
  expect_same_lines(c, rst_runtime<T, 3>(p, q, steps, refused));
}

// The runtime's run of a script over the API of the switching PI and the Smith predictor
// (reset_to, retune(k2), set_limits, reset); refused: the generated C refuses the retune (a Q31
// set of other shifts), so the runtime is not retuned.  saturated counts the samples whose
// output is at a limit in force [lo, hi] (the premise: the script saturates).
template <class T, class C, class K>
std::vector<std::string> reset_to_runtime(C& ctl, const K& k2, const std::vector<Step>& steps, T lo, T hi,
                                          bool refused, int& saturated) {
  std::vector<std::string> out;
  int st = 0;
  saturated = 0;
  for (const Step& s : steps) {
    switch (s.op) {
      case 1: ctl.reset(from_d<T>(s.a), from_d<T>(s.b), from_d<T>(s.c)); break;
      case 4: st = !refused && ctl.retune(k2).ok() ? 0 : -1; break;
      case 5:
        st = ctl.set_limits(from_d<T>(s.a), from_d<T>(s.b)).ok() ? 0 : -1;
        if (st == 0) { lo = from_d<T>(s.a); hi = from_d<T>(s.b); }
        break;
      case 6: ctl.reset(); break;
      default: break;
    }
    const T u = ctl.compute(from_d<T>(s.r), from_d<T>(s.y));
    saturated += (u == lo || u == hi) ? 1 : 0;
    ctl.update(s.use ? u : from_d<T>(s.ua));
    out.push_back(format_u(u) + " " + (ctl.fault() ? "1" : "0") + " " + std::to_string(st));
  }
  return out;
}

// The generated C (f, retuned to f2's NAME_COEFFS) under the script: its output lines.
std::vector<std::string> reset_to_c(const codegen::CFiles& f, const codegen::CFiles& f2, const std::string& name,
                                    codegen::CType type, const std::vector<Step>& steps) {
  return compile_and_run_c({{name, f}}, ops_driver(name, type, CApi::reset_to, coeffs_initializer(f2, name)),
                           ops_input(steps, type), "-std=c99 -O2 -Wall -Wextra -pedantic -Werror");
}

SwitchingPiParams spi_params() {
  SwitchingPiParams p;
  p.delta = 1.1; p.mu = 3.0; p.delta1 = 0.9; p.mu1 = 2.0; p.gamma1 = 0.3; p.gamma2 = -0.25; p.Ts = 0.01;
  p.u_min = -0.8; p.u_max = 0.85;
  p.u_full_scale = 4.0;  // Q31 headroom rule (docs/runtime.md rule 4): delta up to 2.5 (spi_retuned); a power of two keeps the binades
  return p;
}

// Retuned: gains and bands moved by a few per cent (every Q31 gain in its binade), or (other
// shifts) G1's proportional gain doubled, which the generated Q31 code refuses.
SwitchingPiParams spi_retuned(bool other_shifts) {
  SwitchingPiParams q = spi_params();
  q.delta = other_shifts ? 2.5 : 1.15; q.mu = 2.9; q.delta1 = 0.92; q.mu1 = 2.1; q.gamma1 = 0.32; q.gamma2 = -0.27;
  return q;
}

const char* anti_windup_label(AntiWindup a) {
  return a == AntiWindup::back_calculation ? "back-calculation" : (a == AntiWindup::clamping ? "clamping" : "none");
}

template <class T>
void check_spi_api(SwitchingPiParams p, codegen::CType type, bool other_shifts = false) {
  SwitchingPiParams q = spi_retuned(other_shifts);
  q.band_switch = p.band_switch; q.anti_windup = p.anti_windup;
  const bool refused = type == codegen::CType::q31 && other_shifts;
  if (type == codegen::CType::q31) {
    SwitchingPiCoeffs<Q31> a, b;
    ASSERT_TRUE(derive<Q31>(p, a).ok());
    ASSERT_TRUE(derive<Q31>(q, b).ok());
    EXPECT_EQ(same_shifts({a.k1, a.b1, a.k2, a.b2, a.ar}, {b.k1, b.b1, b.k2, b.b2, b.ar}), !refused);  // the premise
  }
  const auto f = codegen::generate_c(p, type, "spi", {"test", "none", ""});
  const auto f2 = codegen::generate_c(q, type, "spi", {"test", "none", ""});
  const std::vector<Step> steps = script(CApi::reset_to, type != codegen::CType::q31);
  SwitchingPi<T> C(p);
  SwitchingPiCoeffs<T> k2;
  ASSERT_TRUE(derive<T>(q, k2).ok());
  int saturated = 0;
  const auto rt = reset_to_runtime<T>(C, k2, steps, C.coeffs().u_min, C.coeffs().u_max, refused, saturated);
  EXPECT_GT(saturated, 100) << "the script should saturate the loop";
  std::printf("switching PI %s: %d of %zu samples at a limit\n", codegen::to_string(type), saturated, steps.size());
  expect_same_lines(reset_to_c(f, f2, "spi", type, steps), rt);
}

// The 2DOF Smith predictor of every_generated_file (plant 0.5/(z - 0.5), d = 2, Ts = 0.1), or
// its taps as a 1DOF predictor on e (no r taps); with or without the anti-windup.
codegen::SmithRuntimeParams smith_spec(bool two_dof, bool anti_windup) {
  const twodof::SmithPredictor P = twodof::smith_predictor({1.0, -0.5}, {0.5}, {2.0, -2.0}, {4.0, -2.0}, 2, 0.1, {3.0, -1.0});
  codegen::SmithRuntimeParams s = codegen::smith_runtime_params(P);
  if (!two_dof) s.GT.clear();
  s.anti_windup = anti_windup;
  s.u_min = -0.8; s.u_max = 0.85;
  return s;
}

// The non-zero taps' Q31 gains in the runtime's order (runtime::Smith::derive's scaling).
std::vector<Q31Gain> smith_q31_gains(const codegen::SmithRuntimeParams& s) {
  const double ks = s.y_full_scale / s.u_full_scale;
  std::vector<Q31Gain> g;
  bool ok = true;
  const auto add = [&](const std::vector<SmithTap>& v, double k) {
    for (const SmithTap& t : v)
      if (t.coef != 0.0) g.push_back(scalar_traits<Q31>::gain_from_double(k * t.coef, ok));
  };
  add(s.F, -1.0); add(s.H, 1.0); add(s.GT, ks); add(s.G, s.GT.empty() ? ks : -ks);
  EXPECT_TRUE(ok);
  return g;
}

// scale: the G and GT taps of the retuned set (the same lags); Q31 keeps every shift at 1.02
// and refuses 1.6's.
template <class T>
void check_smith_api(codegen::SmithRuntimeParams p, codegen::CType type, double scale, bool refused = false) {
  const bool q = type == codegen::CType::q31;
  if (q) {  // every term of v inside u_full_scale (docs/runtime.md rule 4)
    p.u_full_scale = 8.0; p.u_min *= 8.0; p.u_max *= 8.0;
  }
  codegen::SmithRuntimeParams r = p;
  for (SmithTap& t : r.G) t.coef *= scale;
  for (SmithTap& t : r.GT) t.coef *= scale;
  if (q) EXPECT_EQ(same_shifts(smith_q31_gains(p), smith_q31_gains(r)), !refused);  // the premise
  const auto f = codegen::generate_c(p, type, "smith", {"test", "none", ""});
  const auto f2 = codegen::generate_c(r, type, "smith", {"test", "none", ""});
  const std::vector<Step> steps = script(CApi::reset_to, !q);
  Smith<T, 16, 64> C(twodof::testing::smith_params<16>(p));
  ASSERT_TRUE(C.status().ok());
  const double us = q ? p.u_full_scale : 1.0;
  int saturated = 0;
  const auto rt = reset_to_runtime<T>(C, twodof::testing::smith_params<16>(r), steps, from_d<T>(p.u_min / us),
                                      from_d<T>(p.u_max / us), refused, saturated);
  EXPECT_GT(saturated, 100) << "the script should saturate the loop";
  std::printf("Smith %s: %d of %zu samples at a limit\n", codegen::to_string(type), saturated, steps.size());
  expect_same_lines(reset_to_c(f, f2, "smith", type, steps), rt);
}

// A 2DOF Smith predictor in its own structure (runtime::SmithRst): model 0.4/(z - 0.5), d = 2,
// the law R = z - 1, S = 1.5 z - 0.7, T = z - 0.2; Q31 y_full_scale 1 and u_full_scale 2, inside
// both headroom rules with every gain away from a binade's edge (the law's s0 y 0.75, the model's
// b u 0.8), so that a retune by 1.02 keeps the Q31 shifts.
codegen::SmithRstRuntimeParams smith_rst_spec(codegen::CType type) {
  codegen::SmithRstRuntimeParams s;
  s.A = {1.0, -0.5}; s.B = {0.0, 0.4}; s.d = 2;
  s.R = {1.0, -1.0}; s.S = {1.5, -0.7}; s.T = {1.0, -0.2}; s.Ts = 0.1;
  const double us = type == codegen::CType::q31 ? 2.0 : 1.0;
  s.u_min = -0.8 * us; s.u_max = 0.85 * us; s.u_full_scale = us;
  return s;
}

// The runtime's parameters of a SmithRstRuntimeParams of degrees 1, 1.
SmithRstParams<1, 1> smith_rst_runtime(const codegen::SmithRstRuntimeParams& s) {
  SmithRstParams<1, 1> p;
  for (int i = 0; i < 2; ++i) { p.A[i] = s.A[i]; p.B[i] = s.B[i]; p.R[i] = s.R[i]; p.S[i] = s.S[i]; p.T[i] = s.T[i]; }
  p.d = s.d; p.Ts = s.Ts; p.u_min = s.u_min; p.u_max = s.u_max;
  p.y_full_scale = s.y_full_scale; p.u_full_scale = s.u_full_scale;
  p.anti_windup = s.anti_windup; p.form = s.form; p.model_form = s.model_form;
  return p;
}

// The generated structure against runtime::SmithRst under the script (reset_to, retune, new
// limits, reset, NaN), sample for sample: scale multiplies the retuned set's S and T, model_gain
// its B (a changed model: restarted at rest); Q31 refuses 0.6 (other shifts).
template <class T>
void check_smith_rst_api(codegen::CType type, double scale, double model_gain, bool refused = false,
                         RstForm form = RstForm::automatic) {
  codegen::SmithRstRuntimeParams p = smith_rst_spec(type), q = p;
  p.form = q.form = p.model_form = q.model_form = form;
  for (double& c : q.S) c *= scale;
  for (double& c : q.T) c *= scale;
  for (double& c : q.B) c *= model_gain;
  const auto f = codegen::generate_c(p, type, "smrs", {"test", "none", ""});
  const auto f2 = codegen::generate_c(q, type, "smrs", {"test", "none", ""});
  const std::vector<Step> steps = script(CApi::reset_to, type != codegen::CType::q31);
  SmithRst<T, 1, 1, 4> C(smith_rst_runtime(p));
  ASSERT_TRUE(C.status().ok()) << C.status().field;
  const double us = type == codegen::CType::q31 ? p.u_full_scale : 1.0;
  int saturated = 0;
  const auto rt = reset_to_runtime<T>(C, smith_rst_runtime(q), steps, from_d<T>(p.u_min / us), from_d<T>(p.u_max / us),
                                      refused, saturated);
  EXPECT_GT(saturated, 100) << "the script should saturate the loop";
  std::printf("SmithRst %s (%s): %d of %zu samples at a limit\n", codegen::to_string(type), to_string(C.coeffs().law.form),
              saturated, steps.size());
  expect_same_lines(reset_to_c(f, f2, "smrs", type, steps), rt);
}

// Every kind of generated file, in every type (name: kind_type).
std::vector<std::pair<std::string, codegen::CFiles>> every_generated_file() {
  std::vector<std::pair<std::string, codegen::CFiles>> v;
  const twodof::SmithPredictor two = twodof::smith_predictor({1.0, -0.5}, {0.5}, {2.0, -2.0}, {4.0, -2.0}, 2, 0.1, {3.0, -1.0});
  for (codegen::CType t : {codegen::CType::f64, codegen::CType::f32, codegen::CType::q31}) {
    const std::string ts = codegen::to_string(t);
    Pid2Params p = pid_params();
    p.u_full_scale = 16.0;
    v.push_back({"pid_" + ts, codegen::generate_c(p, t, "pid_" + ts, {})});
    p.rate_max = 100.0; p.anti_windup = AntiWindup::clamping; p.method = Discretization::zoh;
    v.push_back({"pidc_" + ts, codegen::generate_c(p, t, "pidc_" + ts, {})});
    v.push_back({"rst_" + ts, codegen::generate_c(runtime_params_of(rst_params(1.0)), t, "rst_" + ts, {})});
    RstParams<3> pd = rst_params(1.0);
    pd.form = RstForm::delta;
    v.push_back({"rstd_" + ts, codegen::generate_c(runtime_params_of(pd), t, "rstd_" + ts, {})});
    codegen::RstRuntimeParams r0;
    r0.R = {1.0}; r0.S = {0.5}; r0.T = {0.5}; r0.Ts = 0.1;
    v.push_back({"rst0_" + ts, codegen::generate_c(r0, t, "rst0_" + ts, {})});
    SwitchingPiParams sp;
    sp.delta = 1.1; sp.mu = 3.0; sp.delta1 = 0.9; sp.mu1 = 2.0; sp.gamma1 = 0.55; sp.gamma2 = -0.45; sp.Ts = 0.001;
    sp.u_min = -0.8; sp.u_max = 0.85; sp.u_full_scale = 2.0;  // Q31 headroom: delta + mu Ts/2 = 1.1
    v.push_back({"spi_" + ts, codegen::generate_c(sp, t, "spi_" + ts, {})});
    sp.band_switch = BandSwitch::bumpless; sp.anti_windup = AntiWindup::none;
    v.push_back({"spib_" + ts, codegen::generate_c(sp, t, "spib_" + ts, {})});
    codegen::SmithRuntimeParams sm = codegen::smith_runtime_params(two);
    sm.u_min = -1.0; sm.u_max = 1.0; sm.u_full_scale = 8.0;
    v.push_back({"smith2_" + ts, codegen::generate_c(sm, t, "smith2_" + ts, {})});
    sm.GT.clear(); sm.anti_windup = false;
    v.push_back({"smith1_" + ts, codegen::generate_c(sm, t, "smith1_" + ts, {})});
    codegen::SmithRstRuntimeParams sr = smith_rst_spec(t);
    v.push_back({"smrs_" + ts, codegen::generate_c(sr, t, "smrs_" + ts, {})});
    sr.form = sr.model_form = RstForm::delta;
    if (t != codegen::CType::q31) v.push_back({"smrsd_" + ts, codegen::generate_c(sr, t, "smrsd_" + ts, {})});
  }
  return v;
}

}  // namespace

TEST(CCodegenApi, Pid2DoubleEveryCallIdenticalToRuntime) { check_pid_api<double>(pid_params(), codegen::CType::f64); }
TEST(CCodegenApi, Pid2FloatEveryCallIdenticalToRuntime) { check_pid_api<float>(pid_params(), codegen::CType::f32); }
TEST(CCodegenApi, Pid2Q31EveryCallBitIdenticalToRuntime) {
  check_pid_api<Q31>(pid_params(), codegen::CType::q31, pid_retuned_same_shifts());
}
// The generated Q31 code has each gain's shift as a constant (the Cortex-M4 cost of a run-time
// shift: 338 instructions per sample against 118, docs/benchmarks.md): a retune to gains of
// other binades is refused (-1) and changes nothing; the runtime is general.
TEST(CCodegenApi, Pid2Q31RetuneToOtherShiftsIsRefused) {
  check_pid_api<Q31>(pid_params(), codegen::CType::q31, pid_retuned(), true);
}
TEST(CCodegenApi, Pid2WithRateLimitAndClamping) {
  Pid2Params p = pid_params();
  p.rate_max = 60.0; p.anti_windup = AntiWindup::clamping;
  check_pid_api<double>(p, codegen::CType::f64);
  Pid2Params q = pid_retuned_same_shifts();
  q.rate_max = 60.0; q.anti_windup = AntiWindup::clamping;
  check_pid_api<Q31>(p, codegen::CType::q31, q);
}
TEST(CCodegenApi, RstRetuneAndLimitsIdenticalToRuntime) {
  for (RstForm f : {RstForm::coefficient, RstForm::delta}) {
    check_rst_api<double>(codegen::CType::f64, f);
    check_rst_api<float>(codegen::CType::f32, f);
    check_rst_api<Q31>(codegen::CType::q31, f, 1.02);
  }
}
TEST(CCodegenApi, RstQ31RetuneToOtherShiftsIsRefused) {
  check_rst_api<Q31>(codegen::CType::q31, RstForm::coefficient, 1.2, true);
}

// Issue 14: the generated switching PI had init, compute and update only.  Now reset, the
// initialised reset, the bumpless retune and set_limits, each the runtime's: both band-switch
// rules and every anti-windup mode, through saturation, a limit change, two retunes and two
// initialised resets (one beyond the limits), sample for sample (float bit for bit, Q31 exactly).
void check_spi_every_type(BandSwitch b) {
  for (AntiWindup a : {AntiWindup::back_calculation, AntiWindup::clamping, AntiWindup::none}) {
    SCOPED_TRACE(anti_windup_label(a));
    SwitchingPiParams p = spi_params();
    p.band_switch = b; p.anti_windup = a;
    check_spi_api<double>(p, codegen::CType::f64);
    check_spi_api<float>(p, codegen::CType::f32);
    check_spi_api<Q31>(p, codegen::CType::q31);
  }
}
TEST(CCodegenApi, SwitchingPiRestartEveryCallIdenticalToRuntime) { check_spi_every_type(BandSwitch::restart); }
TEST(CCodegenApi, SwitchingPiBumplessEveryCallIdenticalToRuntime) { check_spi_every_type(BandSwitch::bumpless); }
// The generated Q31 code has each gain's shift as a constant: a retune to gains of other
// binades is refused (-1) and changes nothing (float and double take it).
TEST(CCodegenApi, SwitchingPiQ31RetuneToOtherShiftsIsRefused) {
  check_spi_api<Q31>(spi_params(), codegen::CType::q31, true);
  check_spi_api<float>(spi_params(), codegen::CType::f32, true);
}

// Issue 14: the generated Smith predictor had init, compute and update only, its taps static
// constants of compute().  Now the taps live in the state (NAME_COEFFS), with reset, the
// initialised reset, retune and set_limits, each the runtime's: 1DOF and 2DOF, with and without
// the anti-windup, through saturation, a limit change, two retunes and two initialised resets,
// sample for sample (float bit for bit, Q31 exactly).
void check_smith_every_type(bool two) {
  for (bool aw : {true, false}) {
    SCOPED_TRACE(aw ? "anti-windup" : "no anti-windup");
    check_smith_api<double>(smith_spec(two, aw), codegen::CType::f64, 1.2);
    check_smith_api<float>(smith_spec(two, aw), codegen::CType::f32, 1.2);
    check_smith_api<Q31>(smith_spec(two, aw), codegen::CType::q31, 1.02);
  }
}
TEST(CCodegenApi, Smith1DofEveryCallIdenticalToRuntime) { check_smith_every_type(false); }
TEST(CCodegenApi, Smith2DofEveryCallIdenticalToRuntime) { check_smith_every_type(true); }
TEST(CCodegenApi, SmithQ31RetuneToOtherShiftsIsRefused) {
  check_smith_api<Q31>(smith_spec(true, true), codegen::CType::q31, 1.6, true);
}

// Issue 15 sec. 2: the 2DOF Smith predictor in its own structure (the model, a ring of its
// output, the law on y_c: two runtime::Rst blocks) in C, with the API of the others, sample for
// sample with runtime::SmithRst through saturation, limits, retunes (law and model), initialised
// resets and (floating point) a NaN: double and float bit for bit, Q31 exactly; both
// realizations of the blocks.
TEST(CCodegenApi, SmithStructureEveryCallIdenticalToRuntime) {
  for (const RstForm form : {RstForm::coefficient, RstForm::delta}) {
    SCOPED_TRACE(to_string(form));
    check_smith_rst_api<double>(codegen::CType::f64, 1.2, 1.1, false, form);
    check_smith_rst_api<float>(codegen::CType::f32, 1.2, 1.1, false, form);
  }
  check_smith_rst_api<Q31>(codegen::CType::q31, 1.02, 1.02, false, RstForm::coefficient);
  check_smith_rst_api<Q31>(codegen::CType::q31, 1.02, 1.02);  // automatic: the law's choice
}
TEST(CCodegenApi, SmithStructureQ31RetuneToOtherShiftsIsRefused) {
  check_smith_rst_api<Q31>(codegen::CType::q31, 0.6, 1.0, true, RstForm::coefficient);
}

// The generated files written into dir; their .c paths, space-separated.
std::string write_all(const fs::path& dir, const std::vector<std::pair<std::string, codegen::CFiles>>& files) {
  std::string sources;
  for (const auto& [name, f] : files) {
    std::ofstream(dir / (name + ".h")) << f.header;
    std::ofstream(dir / (name + ".c")) << f.source;
    sources += " " + (dir / (name + ".c")).string();
  }
  return sources;
}

// Issue 14: every Q31 file had an unused static inline q31_neg (clang -Wunused-function) and
// NAN tripped -Wdouble-promotion.  Every kind in every type compiles clean under both
// compilers, with the flags of a strict product build (one compiler run over all files).
TEST(CCodegenApi, CompilesCleanUnderGccAndClang) {
  const fs::path dir = twodof::testing::fresh_temp_dir("twodof-cg-warn");
  const std::string sources = write_all(dir, every_generated_file());
  for (const char* cc : {TWODOF_C_COMPILER, "clang"}) {
    const auto have = run_command(std::string(cc) + " --version");
    ASSERT_EQ(have.status, 0) << cc << " is missing (scripts/setup.sh installs clang)";
    const auto r = run_command(std::string(cc) + " -std=c99 -Wall -Wextra -Wpedantic -Wdouble-promotion -Wshadow "
                               "-Wconversion -Werror -fsyntax-only" + sources);
    EXPECT_EQ(r.status, 0) << cc << ":\n" << r.err;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

// The cppcheck MISRA C:2012 addon on every kind and type (cppcheck --dump, then the addon once
// over all dumps, as `cppcheck --addon=misra` does file by file): the findings are only those
// that docs/runtime.md ("MISRA C:2012") justifies -- 8.7 (the API's functions and NAME_COEFFS
// have external linkage for the application, which cppcheck does not see) and 10.1 (the
// arithmetic right shift of a signed int64_t in q31_gain, the runtime's rounding).
TEST(CCodegenApi, MisraFindingsAreTheJustifiedOnes) {
  const auto have = run_command("cppcheck --version");
  ASSERT_EQ(have.status, 0) << "cppcheck is missing (scripts/setup.sh installs it)";
  std::string addon;
  for (const char* root : {"/usr/lib/x86_64-linux-gnu", "/usr/lib/aarch64-linux-gnu", "/usr/lib", "/usr/share"})
    if (fs::exists(fs::path(root) / "cppcheck/addons/misra.py")) addon = (fs::path(root) / "cppcheck/addons/misra.py").string();
  ASSERT_FALSE(addon.empty()) << "cppcheck's misra.py addon not found";
  const std::set<std::string> justified = {"misra-c2012-8.7", "misra-c2012-10.1"};
  const fs::path dir = twodof::testing::fresh_temp_dir("twodof-cg-misra");
  const std::string sources = write_all(dir, every_generated_file());
  const auto dumped = run_command("cppcheck --dump --std=c99 -q" + sources);
  ASSERT_EQ(dumped.status, 0) << dumped.err;
  std::string dumps;
  for (std::size_t at = 0; (at = sources.find(".c", at)) != std::string::npos; at += 2) {
    const std::size_t from = sources.rfind(' ', at) + 1;
    dumps += " " + sources.substr(from, at + 2 - from) + ".dump";
  }
  const auto r = run_command("python3 " + addon + dumps);
  std::set<std::string> seen;
  std::istringstream lines(r.out + r.err);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t at = line.find("[misra-c2012-");
    if (at == std::string::npos) continue;
    const std::string id = line.substr(at + 1, line.find(']', at) - at - 1);
    seen.insert(id);
    EXPECT_TRUE(justified.count(id)) << line;
  }
  EXPECT_TRUE(seen.count("misra-c2012-10.1")) << "the addon did not run:\n" << r.out << r.err;
  std::printf("MISRA rules reported:");
  for (const auto& id : seen) std::printf(" %s", id.c_str());
  std::printf("\n");
  std::error_code ec;
  fs::remove_all(dir, ec);
}

// Issue 14: numbers were printed with 17 digits (Ts = 0.00020000000000000001).  Now the
// shortest decimal that reads back to the same value; checked on a million random doubles
// and floats, and on the header.
TEST(CCodegenApi, NumbersInShortestRoundTripForm) {
  EXPECT_EQ(codegen::c_double_literal(0.0002), "2e-04");
  EXPECT_EQ(codegen::c_double_literal(0.1), "0.1");
  EXPECT_EQ(codegen::c_double_literal(3.0), "3.0");
  EXPECT_EQ(codegen::c_double_literal(-2.5), "(-2.5)");
  EXPECT_EQ(codegen::c_float_literal(0.1f), "0.1f");
  std::mt19937_64 rng(12);
  for (int i = 0; i < 1000000; ++i) {
    double x;
    const std::uint64_t bits = rng();
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    std::string s = codegen::c_double_literal(x);
    if (s.front() == '(') s = s.substr(1, s.size() - 2);
    ASSERT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
    const float f = static_cast<float>(x * 1e-300 * 1e290);
    if (!std::isfinite(f)) continue;
    std::string t = codegen::c_float_literal(f);
    if (t.front() == '(') t = t.substr(1, t.size() - 2);
    t.pop_back();  // the f suffix
    ASSERT_EQ(std::strtof(t.c_str(), nullptr), f) << t;
  }
  Pid2Params p = pid_params();
  p.Ts = 2e-4;
  const codegen::CFiles f = codegen::generate_c(p, codegen::CType::f64, "pid", {});
  EXPECT_NE(f.header.find("Ts = 2e-04 s"), std::string::npos) << f.header.substr(0, 300);
  EXPECT_EQ(f.header.find("0.00020000000000000001"), std::string::npos);
}

// Issue 10: double and float C applied the Q31 full scales to gains and limits, so code fed in
// engineering units stalled far from the setpoint.  They take physical units: the files with
// y_full_scale = 4096, u_full_scale = 16 are the files without, and the header says so; Q31's
// header states its full scales.
TEST(CCodegenApi, DoubleAndFloatIgnoreTheFullScales) {
  for (codegen::CType t : {codegen::CType::f64, codegen::CType::f32}) {
    Pid2Params p = pid_params();
    const codegen::CFiles plain = codegen::generate_c(p, t, "pid", {});
    p.y_full_scale = 4096.0; p.u_full_scale = 16.0;
    const codegen::CFiles scaled = codegen::generate_c(p, t, "pid", {});
    EXPECT_EQ(plain.source, scaled.source) << codegen::to_string(t);
    EXPECT_NE(plain.header.find("r, y and u are physical"), std::string::npos);
    SwitchingPiParams s;
    s.delta = 0.08; s.mu = 23.0; s.delta1 = 0.04; s.mu1 = 14.0; s.gamma1 = 10.0; s.gamma2 = -10.0; s.Ts = 1e-4;
    s.u_min = -8.0; s.u_max = 8.0;
    const std::string a = codegen::generate_c(s, t, "spi", {}).source;
    s.y_full_scale = 4096.0; s.u_full_scale = 16.0;
    EXPECT_EQ(a, codegen::generate_c(s, t, "spi", {}).source);
  }
  Pid2Params p = pid_params();
  p.y_full_scale = 0.5; p.u_full_scale = 16.0;  // Q31: within the headroom rule, 12.6 x 0.5 <= 16
  const codegen::CFiles q = codegen::generate_c(p, codegen::CType::q31, "pid", {});
  EXPECT_NE(q.header.find("y_full_scale = 0.5 and u_full_scale = 16.0"), std::string::npos) << q.header.substr(0, 900);
  // the runtime likewise: Pid2<float> with and without the full scales, on physical inputs
  Pid2Params a = pid_params(), b = pid_params();
  b.y_full_scale = 4096.0; b.u_full_scale = 16.0;
  Pid2<float> Fa(a), Fb(b);
  for (int k = 0; k < 100; ++k) {
    const float ua = Fa.compute(0.3f, 0.01f * k), ub = Fb.compute(0.3f, 0.01f * k);
    ASSERT_EQ(ua, ub);
    Fa.update(ua); Fb.update(ub);
  }
}

// FMA contraction: arm-none-eabi-g++ (and g++ -mfma) fuse a*b + c in Pid2::compute, so the C++
// runtime and the generated C differed (15,429 of 20,000 samples on x86 with -mfma).  The
// stated flag, -ffp-contract=off for both (docs/runtime.md), makes them equal; the default
// contraction of g++ is shown to change the outputs, so the comparison is not vacuous.
TEST(CCodegenApi, FmaContractionOffKeepsRuntimeAndCEqual) {
  const auto probe = run_command("grep -qw fma /proc/cpuinfo");
  if (probe.status != 0) GTEST_SKIP() << "this CPU has no FMA instructions";
  const Pid2Params p = pid_params();
  const codegen::CFiles f = codegen::generate_c(p, codegen::CType::f32, "pid", {});
  // the same inputs for both programs: the C driver of the script, and a C++ driver of the runtime
  const std::vector<Step> steps = script(CApi::rst, false);
  const std::string input = ops_input(steps, codegen::CType::f32);
  const std::string c_driver =
      "#include <stdio.h>\n#include \"pid.h\"\nint main(int argc, char** argv) {\n  FILE* in; FILE* out; pid_state s;\n"
      "  float u; int op, use; double a, b, c, r, y, ua;\n  (void)argc;\n  in = fopen(argv[1], \"r\"); out = fopen(argv[2], \"w\");\n"
      "  if (!in || !out) return 3;\n  pid_init(&s);\n"
      "  while (fscanf(in, \"%d %la %la %la %la %la %la %d\", &op, &a, &b, &c, &r, &y, &ua, &use) == 8) {\n"
      "    u = pid_compute(&s, (float)r, (float)y);\n    pid_update(&s, use ? u : (float)ua);\n"
      "    fprintf(out, \"%a\\n\", (double)u);\n  }\n  fclose(out);\n  return 0;\n}\n";
  std::ostringstream cxx;
  cxx << "#include <cstdio>\n#include \"twodof/runtime/pid2.hpp\"\nusing namespace twodof::runtime;\n"
      << "int main(int, char** argv) {\n  Pid2Params p;\n  p.Kp = " << p.Kp << "; p.Ki = " << p.Ki << "; p.Kd = " << p.Kd
      << "; p.Tf = " << p.Tf << "; p.b = " << p.b << "; p.c = " << p.c << "; p.Ts = " << p.Ts << "; p.u_min = " << p.u_min
      << "; p.u_max = " << p.u_max << ";\n  Pid2<float> C(p);\n"
      << "  std::FILE* in = std::fopen(argv[1], \"r\"); std::FILE* out = std::fopen(argv[2], \"w\");\n"
      << "  int op, use; double a, b, c, r, y, ua;\n"
      << "  while (std::fscanf(in, \"%d %la %la %la %la %la %la %d\", &op, &a, &b, &c, &r, &y, &ua, &use) == 8) {\n"
      << "    const float u = C.compute((float)r, (float)y);\n    C.update(use ? u : (float)ua);\n"
      << "    std::fprintf(out, \"%a\\n\", (double)u);\n  }\n  std::fclose(out);\n}\n";
  // a C++ "driver.c" compiled as C++ (-x c++), against the runtime headers
  const std::string cxx_flags = std::string("-x c++ -std=c++17 -O2 -I") + TWODOF_SOURCE_DIR + "/include -mfma ";
  const auto runtime_off = compile_and_run_c({}, cxx.str(), input, cxx_flags + "-ffp-contract=off", TWODOF_CXX_COMPILER);
  const auto runtime_fast = compile_and_run_c({}, cxx.str(), input, cxx_flags + "-ffp-contract=fast", TWODOF_CXX_COMPILER);
  const auto generated = compile_and_run_c({{"pid", f}}, c_driver, input, "-std=c99 -O2 -mfma -ffp-contract=off");
  ASSERT_EQ(generated.size(), steps.size());
  expect_same_lines(generated, runtime_off);
  int differ = 0;
  for (std::size_t k = 0; k < generated.size() && k < runtime_fast.size(); ++k) differ += generated[k] != runtime_fast[k];
  std::printf("with g++'s default contraction (-ffp-contract=fast -mfma) %d of %zu samples differ\n", differ,
              generated.size());
  EXPECT_GT(differ, 0);
}
