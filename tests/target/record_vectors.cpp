// tests/target/record_vectors.cpp -- the host side of the on-target check (issue 15 sec. 1):
// runs four controllers of the host runtime (include/twodof/runtime/) in closed loop, in float
// and in Q31, records every sample's inputs (r, y, the applied u) and the runtime's output,
// and writes, for the cross-compiled firmware of tests/target/target_main.cpp:
//   OUTDIR/target_cases.hpp       the controllers' parameters (hex-float literals: exact)
//   OUTDIR/vectors.hpp            the recorded samples, as float bit patterns / Q31 raw
//   OUTDIR/<ctl>_<type>.{h,c}     the generated C99 of each (codegen::generate_c; f64 too, for
//                                 the strict-flag test only)
// The loops:
//   pid2   Pid2 (tustin, back-calculation) on K/((s+1)(0.2 s+1)), limits +-1.5, an actuator
//          that clips at +-1.4 (so u_applied != u), a reference step and a load step;
//   rst    the RST design of examples/001_rst_worked_example.toml (001 part 1, order 3) on its
//          plant 5/((1+10s)(1+4s)(1+s)) (zoh at 0.2 s), limits +-0.5, step and load step;
//   swpi   the switching PI of examples/004_pmsm_speed.toml (both bands crossed) on the speed
//          loop J dw/dt = Kt i - B w - T_L of tests/codegen, 0 -> 2000 -> 1000 rpm, load step;
//   smith  the 2DOF Smith predictor (tap form) of tests/runtime/test_smith_2dof.cpp's hand
//          case, plant 0.5/(z - 0.5) with d = 2, limits +-1.2, step, reversal, load step;
//   smith1 the 1DOF Smith predictor `twodof codegen` emits for examples/001_smith.toml (bilinear
//          inner design, d = 10 at Ts = 0.6 s) on its model z^-d B/A, limits +-0.4, step, load.
// Compiled with -ffp-contract=off (tests/target/CMakeLists.txt), as the firmware is: the
// float operations are then the same on both sides, so the float outputs must agree bit for
// bit.  Usage: record_vectors SOURCE_DIR OUTDIR
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "design_runner.hpp"
#include "twodof/codegen/c_codegen.hpp"
#include "twodof/control/smith.hpp"
#include "twodof/control/switching_pi.hpp"
#include "twodof/lti/discretize.hpp"
#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/switching_pi.hpp"

using namespace twodof::runtime;
namespace codegen = twodof::codegen;

namespace {

constexpr int kSamples = 1200;   // per controller and type (the M0 image holds them in 256 KiB)
constexpr int kRstOrder = 3;     // deg R of the 001 part-1 design
constexpr int kSmithTaps = 8, kSmithCapacity = 8;
constexpr int kSmith1Capacity = 16;  // 001_smith: u lags up to 15 (the paper's table)

// ---- the samples ------------------------------------------------------------------------
template <class T> std::uint32_t bits(T x);
template <> std::uint32_t bits(float x) { std::uint32_t b; std::memcpy(&b, &x, 4); return b; }
template <> std::uint32_t bits(Q31 x) { return static_cast<std::uint32_t>(x.raw); }
template <class T> T from_d(double x);
template <> float from_d(double x) { return static_cast<float>(x); }
template <> Q31 from_d(double x) { return Q31::from_double(x); }
template <class T> double to_d(T x);
template <> double to_d(float x) { return x; }
template <> double to_d(Q31 x) { return x.to_double(); }

struct Record { std::uint32_t r, y, ua, u; };

/// One controller of type T in the loop: Q31's inputs scaled by y_fs, its output by u_fs; float
/// in physical units (the full scales are Q31's, runtime/pid2.hpp).
template <class T, class Ctl>
struct Recorder {
  Ctl& C;
  double y_fs, u_fs;
  std::vector<Record> rec;
  std::vector<double> r_phys, y_phys, u_phys;  ///< for the checks of what the loop exercises
  /// u (physical) for r, y (physical); `apply` maps it to the applied value (physical).
  template <class Apply>
  double step(double r, double y, Apply apply) {
    const double ys = scalar_traits<T>::is_fixed ? y_fs : 1.0, us = scalar_traits<T>::is_fixed ? u_fs : 1.0;
    const T rt = from_d<T>(r / ys), yt = from_d<T>(y / ys);
    const T u = C.compute(rt, yt);
    const T ua = from_d<T>(apply(to_d(u) * us) / us);
    C.update(ua);
    if (C.fault()) throw std::runtime_error("the host controller faulted: the loop is not a valid recording");
    rec.push_back({bits(rt), bits(yt), bits(ua), bits(u)});
    r_phys.push_back(r); y_phys.push_back(y); u_phys.push_back(to_d(u) * us);
    return to_d(ua) * us;
  }
  /// What the recording is claimed to exercise (the file comment), checked: the output at a
  /// limit in at least `min_saturated` samples, and |r - y| <= tol at the given samples (the
  /// loop has settled, the load step rejected).
  void check(const char* what, double u_limit, int min_saturated, std::initializer_list<int> settled,
             double tol) const {
    int sat = 0;
    for (double u : u_phys) sat += std::fabs(u) >= u_limit * (1.0 - 1e-6);
    if (sat < min_saturated)
      throw std::runtime_error(std::string(what) + ": the output reaches its limit in " + std::to_string(sat) +
                               " samples only");
    for (int k : settled)
      if (!(std::fabs(r_phys[k] - y_phys[k]) <= tol * std::fabs(r_phys[k])))
        throw std::runtime_error(std::string(what) + ": not settled at sample " + std::to_string(k) + " (r " +
                                 std::to_string(r_phys[k]) + ", y " + std::to_string(y_phys[k]) + ")");
  }
};

/// A discrete transfer function b(z)/a(z) (descending powers, deg b < deg a) as a difference
/// equation on its input history.
struct DiscretePlant {
  std::vector<double> b, a, u, y;
  explicit DiscretePlant(const twodof::TransferFunction& G)
      : b(G.num().coeffs()), a(G.den().coeffs()), u(a.size(), 0.0), y(a.size(), 0.0) {}
  double out() const { return y[0]; }
  void step(double uk) {  // y_{k+1} from u_k
    const std::size_t n = a.size() - 1, off = n + 1 - b.size();
    for (std::size_t i = n; i > 0; --i) { u[i] = u[i - 1]; }
    u[0] = uk;
    double s = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) s += b[i] * u[off + i - 1];  // b_i z^{deg b - i}
    for (std::size_t i = 1; i <= n; ++i) s -= a[i] * y[i - 1];
    for (std::size_t i = n; i > 0; --i) y[i] = y[i - 1];
    y[0] = s / a[0];
  }
};

// ---- the cases ----------------------------------------------------------------------------
Pid2Params pid2_case() {
  Pid2Params p;  // tests/runtime/test_pid2.cpp loop_params() with Ki = 3, b = 0.8, sampled at 20 ms
  p.Kp = 3.0; p.Ki = 3.0; p.Kd = 0.2; p.Tf = 0.02; p.b = 0.8; p.c = 0.0;
  p.Ts = 0.02; p.u_min = -1.5; p.u_max = 1.5;
  p.y_full_scale = 2.0; p.u_full_scale = 32.0;  // the Q31 headroom rule (docs/runtime.md rule 4)
  return p;
}

struct RstCase { RstParams<kRstOrder> p; twodof::TransferFunction plant; };
RstCase rst_case(const std::string& src) {
  const auto d = twodof::cli::run_design_file(src + "/examples/001_rst_worked_example.toml");
  const codegen::RstRuntimeParams s = codegen::rst_runtime_params(std::get<twodof::Rst>(*d.design.controller));
  if (s.R.size() != kRstOrder + 1) throw std::runtime_error("rst: the 001 design is not of order 3");
  RstCase c{RstParams<kRstOrder>{}, twodof::c2d(d.plant.G, s.Ts, twodof::Method::zoh)};
  for (int i = 0; i <= kRstOrder; ++i) { c.p.R[i] = s.R[i]; c.p.S[i] = s.S[i]; c.p.T[i] = s.T[i]; }
  c.p.Ts = s.Ts; c.p.u_min = -0.5; c.p.u_max = 0.5;
  // the headroom rule (docs/runtime.md rule 4): the products of r, y with T, S reach 317
  // y_full_scale in the delta form (S ~ 860 y in the coefficient form)
  c.p.y_full_scale = 2.0; c.p.u_full_scale = 1024.0;
  return c;
}

SwitchingPiParams swpi_case(const std::string& src) {
  const auto d = twodof::cli::run_design_file(src + "/examples/004_pmsm_speed.toml");
  SwitchingPiParams p = twodof::runtime_params(std::get<twodof::SwitchingPi>(*d.design.controller));
  p.u_min = -8.0; p.u_max = 8.0; p.method = Discretization::tustin;  // [simulation] of the example
  p.y_full_scale = 4096.0; p.u_full_scale = 512.0;  // the headroom rule: (delta + mu Ts/2) 4096 = 345 A
  return p;
}

SmithParams<kSmithTaps> smith_case() {
  // tests/runtime/test_smith_2dof.cpp hand_predictor(): 0.5/(z - 0.5), d = 2, R = z - 1,
  // S = 2 z - 1, T = 1.5 z - 0.5, in tap form (smith_taps), non-zero taps only
  const twodof::SmithPredictor P =
      twodof::smith_predictor({1.0, -0.5}, {0.5}, {2.0, -2.0}, {4.0, -2.0}, 2, 0.1, {3.0, -1.0});
  const codegen::SmithRuntimeParams s = codegen::smith_runtime_params(P);
  SmithParams<kSmithTaps> p;
  const auto put = [](const std::vector<SmithTap>& v, SmithTap* out, int& n) {
    if (v.size() > kSmithTaps) throw std::runtime_error("smith: more taps than kSmithTaps");
    for (const SmithTap& t : v) out[n++] = t;
  };
  put(s.F, p.F, p.nF); put(s.H, p.H, p.nH); put(s.G, p.G, p.nG); put(s.GT, p.GT, p.nGT);
  p.Ts = s.Ts; p.u_min = -1.2; p.u_max = 1.2;
  p.y_full_scale = 2.0; p.u_full_scale = 8.0;  // docs/runtime.md rule 5's 2DOF Smith scaling
  return p;
}

struct Smith1Case { SmithParams<kSmithTaps> p; twodof::SmithPredictor P; };
Smith1Case smith1_case(const std::string& src) {
  const auto d = twodof::cli::run_design_file(src + "/examples/001_smith.toml");
  const auto& P = std::get<twodof::SmithPredictor>(*d.design.controller);
  if (P.two_dof()) throw std::runtime_error("smith1: the 001_smith design is not the 1DOF predictor");
  const codegen::SmithRuntimeParams s = codegen::smith_runtime_params(P);  // what codegen emits
  Smith1Case c{SmithParams<kSmithTaps>{}, P};
  const auto put = [](const std::vector<SmithTap>& v, SmithTap* out, int& n) {
    if (v.size() > kSmithTaps) throw std::runtime_error("smith1: more taps than kSmithTaps");
    for (const SmithTap& t : v) {
      if (t.lag >= kSmith1Capacity) throw std::runtime_error("smith1: a lag beyond kSmith1Capacity");
      out[n++] = t;
    }
  };
  put(s.F, c.p.F, c.p.nF); put(s.H, c.p.H, c.p.nH); put(s.G, c.p.G, c.p.nG);
  c.p.Ts = s.Ts; c.p.u_min = -0.4; c.p.u_max = 0.4;  // the step needs 0.5 for a moment
  c.p.y_full_scale = 2.0; c.p.u_full_scale = 256.0;  // the G taps on e fit (64 saturated the Q31 loop)
  return c;
}

// ---- the loops ----------------------------------------------------------------------------
template <class T>
std::vector<Record> pid2_loop(const Pid2Params& p) {
  Pid2<T> C(p);
  Recorder<T, Pid2<T>> rec{C, p.y_full_scale, p.u_full_scale, {}};
  double x1 = 0.0, x2 = 0.0;  // K/((s+1)(0.2 s+1)), K = 1, two exact-zoh lags in series
  const double a1 = std::exp(-p.Ts / 1.0), a2 = std::exp(-p.Ts / 0.2);
  for (int k = 0; k < kSamples; ++k) {
    const double r = k < 20 ? 0.0 : 1.0, load = k >= kSamples / 2 ? -0.3 : 0.0;
    const double ua = rec.step(r, x2, [](double u) { return std::fmax(-1.4, std::fmin(1.4, u)); });
    const double x1n = a1 * x1 + (1.0 - a1) * (ua + load);
    x2 = a2 * x2 + (1.0 - a2) * x1;
    x1 = x1n;
  }
  rec.check("pid2", p.u_max, 10, {kSamples / 2 - 1, kSamples - 1}, 0.01);
  return rec.rec;
}

template <class T>
std::vector<Record> rst_loop(const RstCase& c) {
  Rst<T, kRstOrder> C(c.p);
  Recorder<T, Rst<T, kRstOrder>> rec{C, c.p.y_full_scale, c.p.u_full_scale, {}};
  DiscretePlant G(c.plant);
  for (int k = 0; k < kSamples; ++k) {  // 240 s at 0.2 s: step at 2 s, load 0.1 at 120 s
    const double r = k < 10 ? 0.0 : 1.0, load = k >= kSamples / 2 ? 0.1 : 0.0;
    const double ua = rec.step(r, G.out(), [](double u) { return u; });
    G.step(ua + load);
  }
  rec.check("rst", c.p.u_max, 1, {kSamples / 2 - 1, kSamples - 1}, 0.01);
  return rec.rec;
}

template <class T>
std::vector<Record> swpi_loop(const SwitchingPiParams& p) {
  SwitchingPi<T> C(p);
  Recorder<T, SwitchingPi<T>> rec{C, p.y_full_scale, p.u_full_scale, {}};
  const double Kt = 1.5 * 4 * 0.0105, J = 6.0e-5, B = 2.0e-5, rpm = 60.0 / (2.0 * M_PI);
  double w = 0.0;  // rad/s
  bool bands[3] = {false, false, false};
  for (int k = 0; k < kSamples; ++k) {
    const double r = k < kSamples / 3 ? 2000.0 : 1000.0;
    const double TL = k >= 2 * kSamples / 3 ? 0.2 : 0.0;
    const double u = rec.step(r, w * rpm, [](double x) { return x; });
    w += p.Ts * (Kt * u - B * w - TL) / J;
    bands[C.gamma() + 1] = true;
  }
  if (!(bands[0] && bands[1] && bands[2])) throw std::runtime_error("swpi: the loop does not visit all three bands");
  rec.check("swpi", p.u_max, 10, {kSamples / 3 - 1, 2 * kSamples / 3 - 1, kSamples - 1}, 0.01);
  return rec.rec;
}

template <class T>
std::vector<Record> smith_loop(const SmithParams<kSmithTaps>& p) {
  Smith<T, kSmithTaps, kSmithCapacity> C(p);
  Recorder<T, Smith<T, kSmithTaps, kSmithCapacity>> rec{C, p.y_full_scale, p.u_full_scale, {}};
  double y = 0.0, line[3] = {0.0, 0.0, 0.0};  // y_{k+1} = 0.5 y_k + 0.5 (u_{k-2} + load)
  for (int k = 0; k < kSamples; ++k) {
    const double r = k < 400 ? 1.0 : (k < 800 ? -0.5 : 0.8), load = k >= 1000 ? 0.3 : 0.0;
    const double ua = rec.step(r, y, [](double u) { return u; });
    line[2] = line[1]; line[1] = line[0]; line[0] = ua;
    y = 0.5 * y + 0.5 * (line[2] + load);
  }
  rec.check("smith", p.u_max, 1, {399, 799, 999, kSamples - 1}, 0.01);
  return rec.rec;
}

template <class T>
std::vector<Record> smith1_loop(const Smith1Case& c) {
  Smith<T, kSmithTaps, kSmith1Capacity> C(c.p);
  Recorder<T, Smith<T, kSmithTaps, kSmith1Capacity>> rec{C, c.p.y_full_scale, c.p.u_full_scale, {}};
  DiscretePlant G(twodof::TransferFunction(c.P.B, c.P.A));  // the model B/A, then d samples of delay
  std::vector<double> line(static_cast<std::size_t>(c.P.d) + 1, 0.0);
  for (int k = 0; k < kSamples; ++k) {  // 720 s at 0.6 s: step at 6 s, load 0.1 at 360 s
    const double r = k < 10 ? 0.0 : 1.0, load = k >= kSamples / 2 ? 0.1 : 0.0;
    const double ua = rec.step(r, G.out(), [](double u) { return u; });
    for (std::size_t i = line.size() - 1; i > 0; --i) line[i] = line[i - 1];
    line[0] = ua + load;
    G.step(line.back());
  }
  rec.check("smith1", c.p.u_max, 1, {kSamples / 2 - 1, kSamples - 1}, 0.01);
  return rec.rec;
}

// ---- the files ----------------------------------------------------------------------------
std::string hex(double x) {
  if (std::isinf(x)) return x > 0 ? "HUGE_VAL" : "-HUGE_VAL";
  char b[64];
  std::snprintf(b, sizeof b, "%a", x);
  return b;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path);
}

// Every field the cases set, in C++17 the target compiles (the others keep their defaults on
// both sides).
std::string smith_params_text(const char* fn, const SmithParams<kSmithTaps>& sm) {
  std::ostringstream o;
  o << "inline SmithParams<kSmithTaps> " << fn << "() {\n  SmithParams<kSmithTaps> p;\n";
  const auto taps = [&o](const char* list, const SmithTap* t, int n) {
    for (int i = 0; i < n; ++i)
      o << "  p." << list << "[" << i << "] = SmithTap{" << t[i].lag << ", " << hex(t[i].coef) << "};\n";
  };
  taps("F", sm.F, sm.nF); taps("H", sm.H, sm.nH); taps("G", sm.G, sm.nG); taps("GT", sm.GT, sm.nGT);
  o << "  p.nF = " << sm.nF << "; p.nH = " << sm.nH << "; p.nG = " << sm.nG << "; p.nGT = " << sm.nGT << ";\n"
    << "  p.Ts = " << hex(sm.Ts) << "; p.u_min = " << hex(sm.u_min) << "; p.u_max = " << hex(sm.u_max) << ";\n"
    << "  p.y_full_scale = " << hex(sm.y_full_scale) << "; p.u_full_scale = " << hex(sm.u_full_scale) << ";\n"
    << "  p.anti_windup = " << (sm.anti_windup ? "true" : "false") << ";\n  return p;\n}\n";
  return o.str();
}

std::string cases_header(const Pid2Params& pid, const RstParams<kRstOrder>& rst,
                         const SwitchingPiParams& sw, const SmithParams<kSmithTaps>& sm,
                         const SmithParams<kSmithTaps>& sm1) {
  std::ostringstream o;
  o << "// generated by tests/target/record_vectors.cpp: the parameters the host recorded with\n"
    << "#pragma once\n#include <cmath>\n#include \"twodof/runtime/pid2.hpp\"\n"
    << "#include \"twodof/runtime/rst.hpp\"\n#include \"twodof/runtime/smith.hpp\"\n"
    << "#include \"twodof/runtime/switching_pi.hpp\"\n"
    << "namespace target_cases {\nusing namespace twodof::runtime;\n"
    << "constexpr int kRstOrder = " << kRstOrder << ", kSmithTaps = " << kSmithTaps
    << ", kSmithCapacity = " << kSmithCapacity << ", kSmith1Capacity = " << kSmith1Capacity << ";\n";
  o << "inline Pid2Params pid2() {\n  Pid2Params p;\n"
    << "  p.Kp = " << hex(pid.Kp) << "; p.Ki = " << hex(pid.Ki) << "; p.Kd = " << hex(pid.Kd)
    << "; p.Tf = " << hex(pid.Tf) << "; p.b = " << hex(pid.b) << "; p.c = " << hex(pid.c) << ";\n"
    << "  p.Ts = " << hex(pid.Ts) << "; p.Tt = " << hex(pid.Tt) << "; p.u_min = " << hex(pid.u_min)
    << "; p.u_max = " << hex(pid.u_max) << "; p.rate_max = " << hex(pid.rate_max) << ";\n"
    << "  p.y_full_scale = " << hex(pid.y_full_scale) << "; p.u_full_scale = " << hex(pid.u_full_scale) << ";\n"
    << "  p.method = static_cast<Discretization>(" << int(pid.method) << ");\n"
    << "  p.anti_windup = static_cast<AntiWindup>(" << int(pid.anti_windup) << ");\n  return p;\n}\n";
  o << "inline RstParams<kRstOrder> rst() {\n  RstParams<kRstOrder> p;\n";
  for (int i = 0; i <= kRstOrder; ++i)
    o << "  p.R[" << i << "] = " << hex(rst.R[i]) << "; p.S[" << i << "] = " << hex(rst.S[i]) << "; p.T[" << i
      << "] = " << hex(rst.T[i]) << "; p.Ao[" << i << "] = " << hex(rst.Ao[i]) << ";\n";
  o << "  p.Ts = " << hex(rst.Ts) << "; p.u_min = " << hex(rst.u_min) << "; p.u_max = " << hex(rst.u_max) << ";\n"
    << "  p.y_full_scale = " << hex(rst.y_full_scale) << "; p.u_full_scale = " << hex(rst.u_full_scale) << ";\n"
    << "  p.anti_windup = " << (rst.anti_windup ? "true" : "false") << ";\n  return p;\n}\n";
  o << "inline SwitchingPiParams switching_pi() {\n  SwitchingPiParams p;\n"
    << "  p.delta = " << hex(sw.delta) << "; p.mu = " << hex(sw.mu) << "; p.delta1 = " << hex(sw.delta1)
    << "; p.mu1 = " << hex(sw.mu1) << ";\n  p.gamma1 = " << hex(sw.gamma1) << "; p.gamma2 = " << hex(sw.gamma2)
    << "; p.Ts = " << hex(sw.Ts) << "; p.Tt = " << hex(sw.Tt) << ";\n  p.u_min = " << hex(sw.u_min)
    << "; p.u_max = " << hex(sw.u_max) << "; p.y_full_scale = " << hex(sw.y_full_scale)
    << "; p.u_full_scale = " << hex(sw.u_full_scale) << ";\n"
    << "  p.method = static_cast<Discretization>(" << int(sw.method) << ");\n"
    << "  p.anti_windup = static_cast<AntiWindup>(" << int(sw.anti_windup) << ");\n"
    << "  p.band_switch = static_cast<BandSwitch>(" << int(sw.band_switch) << ");\n  return p;\n}\n";
  o << smith_params_text("smith", sm) << smith_params_text("smith1", sm1) << "}  // namespace target_cases\n";
  return o.str();
}

void vectors(std::ostringstream& o, const std::string& name, const std::vector<Record>& v) {
  o << "inline constexpr Sample " << name << "[" << v.size() << "] = {\n";
  char b[80];
  for (const Record& s : v) {
    std::snprintf(b, sizeof b, "{0x%08xu,0x%08xu,0x%08xu,0x%08xu},\n", s.r, s.y, s.ua, s.u);
    o << b;
  }
  o << "};\n";
}

codegen::RstRuntimeParams rst_spec_of(const RstParams<kRstOrder>& p) {
  codegen::RstRuntimeParams s;
  s.R.assign(p.R, p.R + kRstOrder + 1); s.S.assign(p.S, p.S + kRstOrder + 1); s.T.assign(p.T, p.T + kRstOrder + 1);
  s.Ts = p.Ts; s.u_min = p.u_min; s.u_max = p.u_max;
  s.y_full_scale = p.y_full_scale; s.u_full_scale = p.u_full_scale; s.anti_windup = p.anti_windup;
  return s;
}

codegen::SmithRuntimeParams smith_spec_of(const SmithParams<kSmithTaps>& p) {
  codegen::SmithRuntimeParams s;
  s.F.assign(p.F, p.F + p.nF); s.H.assign(p.H, p.H + p.nH); s.G.assign(p.G, p.G + p.nG); s.GT.assign(p.GT, p.GT + p.nGT);
  s.Ts = p.Ts; s.u_min = p.u_min; s.u_max = p.u_max;
  s.y_full_scale = p.y_full_scale; s.u_full_scale = p.u_full_scale; s.anti_windup = p.anti_windup;
  return s;
}

void write_c(const std::string& dir, const std::string& name, const codegen::CFiles& f) {
  write_file(dir + "/" + name + ".h", f.header);
  write_file(dir + "/" + name + ".c", f.source);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) { std::fprintf(stderr, "usage: record_vectors SOURCE_DIR OUTDIR\n"); return 2; }
  try {
    const std::string src = argv[1], out = argv[2];
    std::filesystem::create_directories(out);
    const Pid2Params pid = pid2_case();
    const RstCase rst = rst_case(src);
    const SwitchingPiParams sw = swpi_case(src);
    const SmithParams<kSmithTaps> sm = smith_case();
    const Smith1Case sm1 = smith1_case(src);
    write_file(out + "/target_cases.hpp", cases_header(pid, rst.p, sw, sm, sm1.p));
    std::ostringstream v;
    v << "// generated by tests/target/record_vectors.cpp: r, y, u_applied, u of the host runtime\n"
      << "// (float: IEEE bit patterns; Q31: the raw value), " << kSamples << " samples each\n"
      << "#pragma once\n#include <cstdint>\nnamespace target_vectors {\n"
      << "struct Sample { std::uint32_t r, y, ua, u; };\n";
    vectors(v, "pid2_f32", pid2_loop<float>(pid));
    vectors(v, "pid2_q31", pid2_loop<Q31>(pid));
    vectors(v, "rst_f32", rst_loop<float>(rst));
    vectors(v, "rst_q31", rst_loop<Q31>(rst));
    vectors(v, "swpi_f32", swpi_loop<float>(sw));
    vectors(v, "swpi_q31", swpi_loop<Q31>(sw));
    vectors(v, "smith_f32", smith_loop<float>(sm));
    vectors(v, "smith_q31", smith_loop<Q31>(sm));
    vectors(v, "smith1_f32", smith1_loop<float>(sm1));
    vectors(v, "smith1_q31", smith1_loop<Q31>(sm1));
    v << "}  // namespace target_vectors\n";
    write_file(out + "/vectors.hpp", v.str());
    const codegen::COrigin origin{"tests/target/record_vectors.cpp", "", "on-target check"};
    // double too: not run on the targets (no double FPU), but held to the strict flags
    for (const codegen::CType t : {codegen::CType::f64, codegen::CType::f32, codegen::CType::q31}) {
      const std::string ty = t == codegen::CType::f64 ? "f64" : (t == codegen::CType::f32 ? "f32" : "q31");
      write_c(out, "pid2_" + ty, codegen::generate_c(pid, t, "pid2_" + ty, origin));
      write_c(out, "rst_" + ty, codegen::generate_c(rst_spec_of(rst.p), t, "rst_" + ty, origin));
      write_c(out, "swpi_" + ty, codegen::generate_c(sw, t, "swpi_" + ty, origin));
      write_c(out, "smith_" + ty, codegen::generate_c(smith_spec_of(sm), t, "smith_" + ty, origin));
      write_c(out, "smith1_" + ty, codegen::generate_c(smith_spec_of(sm1.p), t, "smith1_" + ty, origin));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "record_vectors: %s\n", e.what());
    return 1;
  }
  return 0;
}
