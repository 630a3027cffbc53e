// tests/codegen/test_codegen_command.cpp -- `twodof codegen` (src/cli/codegen_command.cpp): the
// files it writes compile as C99 (Pid2, Rst, the switching PI of examples/004_pmsm_speed.toml,
// the Smith predictors of examples/001_smith*.toml); errors are one line naming the field, exit
// status 2, and nothing is written.  (tests/codegen/test_c_codegen.cpp runs the 004 files
// sample for sample against the runtime.)
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "commands.hpp"
#include "common/run_command.hpp"
#include "twodof/control/to_rst.hpp"
#include "twodof/design/linear_motor.hpp"

namespace fs = std::filesystem;
using twodof::testing::run_command;

namespace {

fs::path write_spec(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "spec.toml";
  std::ofstream(p) << text;
  return p;
}

std::string cli() { return TWODOF_CLI; }

// A fresh folder, removed with everything in it at the end of the test.
struct TempDir {
  fs::path path = twodof::testing::fresh_temp_dir("twodof-cg-cli");
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

void expect_compiles(const fs::path& c_file) {
  const auto r = run_command(std::string(TWODOF_C_COMPILER) + " -std=c99 -pedantic -Wall -Wextra -Werror -c " +
                             c_file.string() + " -o " + (c_file.parent_path() / "x.o").string());
  EXPECT_EQ(r.status, 0) << r.err;
}

std::string example(const char* file) { return std::string(TWODOF_SOURCE_DIR) + "/examples/" + file; }

// Runs `twodof codegen SPEC --lang c --type TYPE --out OUT`, expects success and returns NAME.c.
std::string codegen_ok(const std::string& spec, const std::string& type, const fs::path& out,
                       const std::string& name = "controller") {
  const auto r = run_command(cli() + " codegen " + spec + " --lang c --type " + type + " --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / (name + ".h")));
  expect_compiles(out / (name + ".c"));
  return fs::exists(out / (name + ".c")) ? twodof::testing::read_text_file(out / (name + ".c")) : "";
}

}  // namespace

// A switching PI given by its gains (the PMSM speed loop of 004 in rpm and A, Q31-scaled).
const char* const kSwitchingPiSpec = R"(
[controller]
form = "switching-pi"
name = "spi"
delta = 0.08
mu = 23.0
delta1 = 0.04
mu1 = 14.0
gamma1 = 10.0
gamma2 = -10.0
band_switch = "restart"
Ts = 1.0e-4
discretization = "forward"
anti_windup = "clamping"
u_min = -8.0
u_max = 8.0
y_full_scale = 4096.0
u_full_scale = 512.0
)";

TEST(CodegenCommand, SwitchingPiOfThePmsmExample) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  for (const char* type : {"double", "float"}) {
    const std::string c = codegen_ok(example("004_pmsm_speed.toml"), type, dir / type);
    EXPECT_NE(c.find("Design method: pmsm-cascade"), std::string::npos) << c.substr(0, 600);
    EXPECT_NE(c.find("runtime::SwitchingPi"), std::string::npos);
    EXPECT_NE(c.find("band switch restart"), std::string::npos);
    EXPECT_NE(c.find("u in [-8, 8]"), std::string::npos);  // the limits of [simulation]
    EXPECT_NE(c.find("controller_band("), std::string::npos);
  }
  // Q31: y_full_scale given in [codegen] (rpm), u_full_scale computed from the loop (the
  // bumpless shift keeps k2 gamma y + x2 near 635 A: 1024), and bumpless from [design]
  std::string text = twodof::testing::read_text_file(example("004_pmsm_speed.toml"));
  text.replace(text.find("gamma2 = -10.0"), 14, "gamma2 = -10.0\nband_switch = \"bumpless\"");
  text += "\n[codegen]\nname = \"speed_pi\"\ny_full_scale = 4096.0\n";
  const std::string c = codegen_ok(write_spec(dir, text).string(), "q31", dir / "q31", "speed_pi");
  EXPECT_NE(c.find("band switch bumpless"), std::string::npos);
  EXPECT_NE(c.find("q31_neg"), std::string::npos);
}

namespace {
void expect_compiles_strict(const fs::path& c_file);  // below
}  // namespace

TEST(CodegenCommand, SwitchingPiFromControllerTableAndSmithFromDesign) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const fs::path spec = write_spec(dir, kSwitchingPiSpec);
  for (const char* type : {"double", "float", "q31"})
    EXPECT_NE(codegen_ok(spec.string(), type, dir / type, "spi").find("anti-windup clamping"), std::string::npos);
  // the 1DOF Smith predictor (bilinear inner design) in tap form; the 2DOF one in its own
  // structure (runtime::SmithRst: the model, a ring of its output and the law on y_c) in every
  // type.  Q31 was refused before (its equivalent RST deviated by 1.5e-2 on the model loop); now
  // the full scales are computed from the loop (y 4: the model's a_2 ym needs more than 2) and
  // the code is written; given full scales that cannot hold the model's products are refused.
  EXPECT_NE(codegen_ok(example("001_smith.toml"), "double", dir / "smith").find("runtime::Smith"), std::string::npos);
  for (const char* type : {"double", "float", "q31"}) {
    const fs::path out = dir / (std::string("smith_rst_") + type);
    const auto r = run_command(cli() + " codegen " + example("001_smith_rst.toml") + " --lang c --type " + type +
                               " --out " + out.string());
    ASSERT_EQ(r.status, 0) << type << ": " << r.err;
    const std::string h = twodof::testing::read_text_file(out / "controller.h");
    EXPECT_NE(h.find("(runtime::SmithRst)"), std::string::npos) << h.substr(0, 900);
    EXPECT_NE(h.find("controller_law_compute"), std::string::npos);
    EXPECT_NE(h.find("controller_model_compute"), std::string::npos);
    EXPECT_NE(r.out.find("realization: the law "), std::string::npos) << r.out;
    if (std::string(type) == "q31") {
      EXPECT_NE(h.find("y_full_scale = 4.0 and u_full_scale = 2048.0"), std::string::npos) << h.substr(0, 2000);
      EXPECT_NE(h.find("State scaling (Q31): r, y, y_c, the model's output ym"), std::string::npos);
    }
    expect_compiles_strict(out / "controller.c");
  }
  {
    // y_full_scale 2 cannot hold the model's products a_j ym (2.6): refused in one line
    const std::string text = twodof::testing::read_text_file(example("001_smith_rst.toml")) +
                             "\n[codegen]\ny_full_scale = 2.0\nu_full_scale = 4096.0\n";
    const fs::path out = dir / "smith_rst_q31_scaled";
    const auto r = run_command(cli() + " codegen " + write_spec(dir, text).string() + " --lang c --type q31 --out " +
                               out.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("twodof: error: codegen.y_full_scale: the loop's peak", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("the model's"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(CodegenCommand, Pid2FromControllerTableInEveryType) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const fs::path spec = write_spec(dir, R"(
[plant]
num = [1.0]
den = [5.0, 6.0, 1.0]
[controller]
form = "pid2"
name = "speed_pid"
Kp = 3.0
Ki = 1.0
Kd = 0.2
Tf = 0.02
b = 0.8
c = 0.0
Ts = 0.001
discretization = "tustin"
u_min = -1.5
u_max = 1.5
y_full_scale = 2.0
u_full_scale = 32.0
)");
  for (const char* type : {"double", "float", "q31"}) {
    const fs::path out = dir / (std::string("gen_") + type);
    const auto r = run_command(cli() + " codegen " + spec.string() + " --lang c --type " + type + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_TRUE(fs::exists(out / "speed_pid.h"));
    ASSERT_TRUE(fs::exists(out / "speed_pid.c"));
    const std::string h = twodof::testing::read_text_file(out / "speed_pid.h");
    EXPECT_NE(h.find("speed_pid_state"), std::string::npos);
    EXPECT_NE(h.find("Ts = 0.001"), std::string::npos);  // the origin comment
    expect_compiles(out / "speed_pid.c");
  }
}

TEST(CodegenCommand, RstFromControllerTableAndFromDesign) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const fs::path spec = write_spec(dir, R"(
[controller]
form = "rst"
R = [1.0, -1.5, 0.5]
S = [0.8, -0.6]
T = [0.2]
Ts = 0.1
u_min = -1.0
u_max = 1.0
)");
  const auto r = run_command(cli() + " codegen " + spec.string() + " --lang c --type q31 --out " + (dir / "g").string());
  ASSERT_EQ(r.status, 0) << r.err;
  expect_compiles(dir / "g" / "controller.c");
  // a [design] SPEC of the examples (001 part 1, RST pole placement)
  const std::string ex = std::string(TWODOF_SOURCE_DIR) + "/examples/001_rst_worked_example.toml";
  if (fs::exists(ex)) {
    const auto d = run_command(cli() + " codegen " + ex + " --lang c --type double --out " + (dir / "d").string());
    ASSERT_EQ(d.status, 0) << d.err;
    const std::string c = twodof::testing::read_text_file(dir / "d" / "controller.c");
    EXPECT_NE(c.find("Design method: rst"), std::string::npos) << c.substr(0, 400);
    expect_compiles(dir / "d" / "controller.c");
  }
}

// issue 15 sec. 2: the RST of the linear-motor design of examples/000_linear_motor_wc78.toml
// at Ts = 5e-5 s (to_rst, tustin) in float is emitted in the delta form (its coefficient form
// settles 0.32 % off, tests/runtime/test_rst_fast_sampling.cpp), in double in the coefficient
// form; the header and stdout say which and why (kappa).
TEST(CodegenCommand, RstRealizationChosenByConditioningAndReported) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const twodof::Rst K = twodof::to_rst(twodof::linear_motor_design(78.0, 16.7, 33.0, 20.0).pid, 5e-5);
  std::string spec = "[controller]\nform = \"rst\"\nTs = 5e-5\n";
  for (const auto& [key, P] : {std::pair{"R", &K.R}, std::pair{"S", &K.S}, std::pair{"T", &K.T}}) {
    spec += std::string(key) + " = [";
    for (int i = P->degree(); i >= 0; --i) {
      char b[40];
      std::snprintf(b, sizeof b, "%.17g", P->coeff(i));
      spec += std::string(b) + (i > 0 ? ", " : "]\n");
    }
  }
  const fs::path file = write_spec(dir, spec);
  for (const char* type : {"float", "double"}) {
    const fs::path out = dir / type;
    const auto r = run_command(cli() + " codegen " + file.string() + " --lang c --type " + type + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string h = twodof::testing::read_text_file(out / "controller.h");
    const bool delta = std::string(type) == "float";
    const std::string chosen = delta ? "realization delta (kappa = 1.55e+05" : "realization coefficient (kappa = 1.55e+05";
    EXPECT_NE(h.find(chosen), std::string::npos) << h.substr(0, 900);
    EXPECT_NE(r.out.find(delta ? "realization: delta (kappa" : "realization: coefficient (kappa"), std::string::npos) << r.out;
    EXPECT_EQ(h.find(" dl;") != std::string::npos, delta) << "the delta step is a coefficient of the delta form only";
    expect_compiles(out / "controller.c");
  }
}

TEST(CodegenCommand, ErrorsNameTheFieldAndWriteNothing) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  struct Case { const char* spec; const char* field; };
  const Case cases[] = {
      {"[controller]\nform = \"pid2\"\nKp = 1.0\nTs = 0.01\ndiscretization = \"euler\"\n", "controller.discretization"},
      {"[controller]\nform = \"pid2\"\nKp = 1.0\n", "controller.Ts"},
      {"[controller]\nform = \"lqr\"\nTs = 0.01\n", "controller.form"},
      {"[controller]\nform = \"pid2\"\nKp = 1.0\nTs = 0.01\nname = \"9x\"\n", "controller.name"},
      {"[controller]\nform = \"rst\"\nR = [1.0, -1.0]\nS = [1.0, 2.0, 3.0]\nT = [1.0]\nTs = 0.01\n", "controller"},
      {"[controller]\nform = \"pid2\"\nKp = 1.0\nKd = 1.0\nTs = 0.01\n", "Tf"},
      // the switching PI
      {"[controller]\nform = \"switching-pi\"\ndelta = 1.0\nmu = 1.0\nmu1 = 1.0\ngamma1 = 1.0\ngamma2 = -1.0\nTs = 0.01\n",
       "controller.delta1"},
      {"[controller]\nform = \"switching-pi\"\ndelta = 1.0\nmu = 1.0\ndelta1 = 1.0\nmu1 = 1.0\ngamma1 = 1.0\ngamma2 = 1.0\nTs = 0.01\n",
       "gamma2"},
      {"[controller]\nform = \"switching-pi\"\ndelta = 1.0\nmu = 1.0\ndelta1 = 1.0\nmu1 = 1.0\ngamma1 = 1.0\ngamma2 = -1.0\nTs = 0.01\n"
       "band_switch = \"sometimes\"\n", "controller.band_switch"},
      {"[controller]\nform = \"switching-pi\"\nKp = 1.0\ndelta = 1.0\nmu = 1.0\ndelta1 = 1.0\nmu1 = 1.0\ngamma1 = 1.0\ngamma2 = -1.0\n"
       "Ts = 0.01\n", "controller.Kp"},
      // no [controller] form for the Smith tap form (it comes from [design] method smith)
      {"[controller]\nform = \"smith\"\nTs = 0.01\n", "controller.form"},
      // [codegen] is checked like every table
      {"[plant]\nnum = [1.0]\nden = [1.0, 1.0]\n[design]\nmethod = \"simc\"\ncontroller = \"pi\"\ntau_c = 1.0\n"
       "[simulation]\nTs = 0.01\n[codegen]\nname = \"x\"\nscale = 2.0\n", "codegen: unknown key \"scale\""},
      {"[plant]\nnum = [1.0]\nden = [1.0, 1.0]\n[design]\nmethod = \"simc\"\ncontroller = \"pi\"\ntau_c = 1.0\n"
       "[simulation]\nTs = 0.01\n[codegen]\nname = \"9x\"\n", "codegen.name"},
  };
  for (const Case& c : cases) {
    const fs::path spec = write_spec(dir, c.spec);
    const fs::path out = dir / "never";
    const auto r = run_command(cli() + " codegen " + spec.string() + " --lang c --type double --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.spec;
    EXPECT_NE(r.err.find(c.field), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.spec;
  }
  const fs::path spec = write_spec(dir, "[controller]\nform = \"pid2\"\nKp = 1.0\nTs = 0.01\n");
  EXPECT_EQ(run_command(cli() + " codegen " + spec.string() + " --lang rust --type double --out " + (dir / "o").string()).status, 2);
  EXPECT_EQ(run_command(cli() + " codegen " + spec.string() + " --lang c --type int8 --out " + (dir / "o").string()).status, 2);
  EXPECT_FALSE(fs::exists(dir / "o"));
}

// Issue 15 sec. 3: `codegen --type q31` of a designed Pid2 computes the full scales from the
// loop (examples/000_linear_motor_wc78.toml: y 2, u 2^22 by the headroom rule) and states them
// in the header; given ones that cannot hold a peak are refused in one line naming the key
// (exit 2, nothing written), ones without the margin draw a warning.
TEST(CodegenCommand, Pid2Q31FullScalesComputedRefusedOrWarned) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const std::string motor = twodof::testing::read_text_file(example("000_linear_motor_wc78.toml"));
  {
    codegen_ok(example("000_linear_motor_wc78.toml"), "q31", dir / "computed");
    const std::string h = twodof::testing::read_text_file(dir / "computed" / "controller.h");
    EXPECT_NE(h.find("y_full_scale = 2.0 and u_full_scale = 4194304.0"), std::string::npos) << h.substr(0, 1200);
    EXPECT_NE(h.find("u_full_scale computed from the headroom rule"), std::string::npos) << h.substr(0, 1200);
    EXPECT_NE(h.find("State scaling (Q31)"), std::string::npos);
  }
  {
    // the issue's u_full_scale = 8192: the terms of v reach 1.1e6 A
    const fs::path out = dir / "refused";
    const auto r = run_command(cli() + " codegen " +
                               write_spec(dir, motor + "\n[codegen]\ny_full_scale = 2.0\nu_full_scale = 8192.0\n").string() +
                               " --lang c --type q31 --out " + out.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("twodof: error: codegen.u_full_scale: the loop's peak", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("needs >= 4.194e+06"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  {
    // y_full_scale 1.1 holds the 1 m step without the margin of 1.25: written, with a warning
    const fs::path out = dir / "warned";
    const auto r = run_command(cli() + " codegen " + write_spec(dir, motor + "\n[codegen]\ny_full_scale = 1.1\n").string() +
                               " --lang c --type q31 --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("twodof: warning: codegen.y_full_scale: 1.1 holds the loop's peak 1 (|r|, |y|) without the "
                         "margin of 1.25 (codegen would use 2)"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out / "controller.c"));
  }
}

// The [controller] path: given full scales are kept; on a [plant] the loop (the table's Ts and
// limits, [simulation]'s signals) refuses those that cannot hold a peak and warns without the
// margin, as for a design; without a plant the runtime's rules refuse what cannot work.
TEST(CodegenCommand, Pid2Q31GivenFullScalesOfAControllerTable) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const std::string plant = "[plant]\nmodel = \"linear-motor\"\nM = 16.7\nk = 33.0\nB = 0.0\n\n"
                            "[simulation]\nhorizon = 0.103\nreference = { type = \"step\", amplitude = 1.0, at = 0.0 }\n\n";
  const std::string table = "[controller]\nform = \"pid2\"\nKp = 73892.9\nKi = 3.84243e6\nKd = 355.255\n"
                            "Tf = 0.000240385\nb = 0.333333\nc = 0.111111\nTs = 0.0002\ny_full_scale = 2.0\n";
  const auto run = [&](const std::string& text, const char* out) {
    return run_command(cli() + " codegen " + write_spec(dir, text).string() + " --lang c --type q31 --out " +
                       (dir / out).string());
  };
  {
    const auto r = run(plant + table + "u_full_scale = 8192.0\n", "refused");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("twodof: error: controller.u_full_scale: the loop's peak", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(dir / "refused"));
  }
  {
    const auto r = run(plant + table + "u_full_scale = 4194304.0\n", "kept");
    EXPECT_EQ(r.status, 0) << r.err;
    const std::string h = twodof::testing::read_text_file(dir / "kept" / "controller.h");
    EXPECT_NE(h.find("y_full_scale = 2.0 and u_full_scale = 4194304.0"), std::string::npos) << h.substr(0, 1200);
    EXPECT_NE(h.find("y_full_scale given; u_full_scale given"), std::string::npos) << h.substr(0, 1200);
  }
  {
    std::string t = table;
    t.replace(t.find("y_full_scale = 2.0"), 18, "y_full_scale = 1.1");
    const auto r = run(plant + t + "u_full_scale = 4194304.0\n", "warned");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("twodof: warning: controller.y_full_scale: 1.1 holds the loop's peak"), std::string::npos) << r.err;
  }
  {
    const auto r = run(table + "u_full_scale = 8192.0\n", "no_plant");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("twodof: error: controller.u_full_scale: breaks the headroom rule", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(dir / "no_plant"));
  }
}

// Issue 15 sec. 3 for every designed controller: `codegen --type q31` of 001's RST designs
// (the worked example and the dead-beat observer: delta form; the bilinear Dc(z): coefficient
// form), 001's 1DOF Smith predictor (tap form) and 004's switching PI computes the full scales
// from the loop of [simulation] (before: [codegen]'s default of 1, refused), states the scaling
// of every input, output and state in the header, and the C compiles under the strict flags.
// Given full scales below a peak are refused (one line naming [codegen]'s key, exit 2, nothing
// written), ones without the margin warned about; a limit beyond a given u_full_scale names
// both fields.
namespace {

void expect_compiles_strict(const fs::path& c_file) {
  const auto r = run_command(std::string(TWODOF_C_COMPILER) +
                             " -std=c99 -Wall -Wextra -Wconversion -Wdouble-promotion -pedantic -Werror -c " +
                             c_file.string() + " -o " + (c_file.parent_path() / "strict.o").string());
  EXPECT_EQ(r.status, 0) << r.err;
}

}  // namespace

TEST(CodegenCommand, Q31FullScalesOfEveryDesignedController) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  EXPECT_NE(run_command(cli() + " codegen --help").out.find("Q31: the full scales [codegen]"), std::string::npos);
  const std::pair<const char*, const char*> cases[] = {
      {"001_rst_worked_example.toml", "runtime::Rst"}, {"001_rst_deadbeat_observer.toml", "runtime::Rst"},
      {"001_bilinear.toml", "runtime::Rst"}, {"001_smith.toml", "runtime::Smith"},
      {"004_pmsm_speed.toml", "runtime::SwitchingPi"}};
  for (const auto& [file, form] : cases) {
    const fs::path out = dir / file;
    const std::string c = codegen_ok(example(file), "q31", out);
    EXPECT_NE(c.find(form), std::string::npos) << file;
    expect_compiles_strict(out / "controller.c");
    const std::string h = twodof::testing::read_text_file(out / "controller.h");
    EXPECT_NE(h.find("Q31 full scales: y_full_scale computed from the loop's peak"), std::string::npos) << h.substr(0, 1500);
    EXPECT_NE(h.find("u_full_scale computed from the"), std::string::npos) << h.substr(0, 1500);
    EXPECT_NE(h.find("Units (Q31): r = raw 2^-31 y_full_scale, likewise y, and u = raw 2^-31 u_full_scale"),
              std::string::npos) << h.substr(0, 1500);
    EXPECT_NE(h.find("State scaling (Q31):"), std::string::npos) << file;
  }
  {
    // the numbers of docs/runtime.md: 004 takes y 4096 rpm (the 2000 rpm reference) and u 1024 A
    // (its v reaches 455 A in the outer band's kick); 001's RST u 1024 by the headroom rule
    const std::string h = twodof::testing::read_text_file(dir / "004_pmsm_speed.toml" / "controller.h");
    EXPECT_NE(h.find("y_full_scale = 4096.0 and u_full_scale = 1024.0"), std::string::npos) << h.substr(0, 1500);
    const std::string r = twodof::testing::read_text_file(dir / "001_rst_worked_example.toml" / "controller.h");
    EXPECT_NE(r.find("y_full_scale = 2.0 and u_full_scale = 1024.0"), std::string::npos) << r.substr(0, 1500);
  }
  const auto run = [&](const char* file, const std::string& codegen_table, const char* out) {
    const std::string text = twodof::testing::read_text_file(example(file)) + "\n[codegen]\n" + codegen_table;
    return run_command(cli() + " codegen " + write_spec(dir, text).string() + " --lang c --type q31 --out " +
                       (dir / out).string());
  };
  for (const auto& [file, table] : {std::pair{"001_rst_worked_example.toml", "u_full_scale = 256.0\n"},
                                    std::pair{"001_smith.toml", "u_full_scale = 32.0\n"},
                                    std::pair{"004_pmsm_speed.toml", "u_full_scale = 256.0\n"},
                                    std::pair{"004_pmsm_speed.toml", "y_full_scale = 1024.0\n"}}) {
    const auto r = run(file, table, "refused");
    EXPECT_EQ(r.status, 2) << file << " " << table;
    const std::string field = std::string(table).substr(0, 12);
    EXPECT_EQ(r.err.rfind("twodof: error: codegen." + field + ": the loop's peak", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("the Q31 code would saturate; needs >= "), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(dir / "refused"));
  }
  {
    // 004's v peaks at 455 A: 512 holds it without the margin (written, with a warning)
    const auto r = run("004_pmsm_speed.toml", "u_full_scale = 512.0\n", "warned");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("twodof: warning: codegen.u_full_scale: 512 holds the loop's peak 454.9 (v) without the margin "
                         "of 1.25 (codegen would use 1024)"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(dir / "warned" / "controller.c"));
  }
}

// A limit beyond the full scale names the field where each is set: a designed controller's
// limits are [simulation]'s, its full scales [codegen]'s (before: "design: u_max: beyond
// u_full_scale ... (raise u_full_scale)").
TEST(CodegenCommand, Q31LimitBeyondTheFullScaleNamesBothFields) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  // 2/((s+1)(s+2)) with RST, limits -500, 1000 never reached: the limit is the loop's peak
  const std::string spec = "[plant]\nnum = [2.0]\nden = [1.0, 3.0, 2.0]\n[design]\nmethod = \"rst\"\nTs = 0.1\nxi = 0.8\n"
                           "w0 = 1.5\nfast_pole = -3.0\nobserver_pole = -6.0\nintegrators = 1\n[simulation]\nhorizon = 20.0\n"
                           "Ts = 0.1\nreference = { type = \"step\", amplitude = 5.0, at = 0.0 }\nu_min = -500.0\n"
                           "u_max = 1000.0\n[codegen]\nu_full_scale = 512.0\n";
  const auto r = run_command(cli() + " codegen " + write_spec(dir, spec).string() + " --lang c --type q31 --out " +
                             (dir / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("twodof: error: codegen.u_full_scale: the loop's peak 1000 (u_max) exceeds it (512)", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("or bring simulation.u_max inside it"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // runtime::derive's own refusal of a designed controller, named where the user sets each field
  const twodof::cli::SpecError e = twodof::cli::codegen_design_error(
      "u_max: beyond u_full_scale: Q31 would clip the limit to the full scale (raise u_full_scale)");
  EXPECT_STREQ(e.what(), "simulation.u_max: beyond codegen.u_full_scale: Q31 would clip the limit to the full scale "
                         "(raise codegen.u_full_scale)");
  EXPECT_STREQ(twodof::cli::codegen_design_error("u_full_scale: breaks the headroom rule").what(),
               "codegen.u_full_scale: breaks the headroom rule");
  EXPECT_STREQ(twodof::cli::codegen_design_error("Ts: must be positive").what(), "design: Ts: must be positive");
}

// A [controller] table of any form on a [plant] is scaled on its loop as a design is (before:
// pid2 only): the switching PI of 004 given by its gains, and an RST given by R, S, T (the RST
// design of 2/((s+1)(s+2)) at Ts 0.1, from `twodof design --json`).
TEST(CodegenCommand, Q31FullScalesOfControllerTablesOnAPlant) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const std::string motor = twodof::testing::read_text_file(example("004_pmsm_speed.toml"));
  const std::string plant_and_sim = motor.substr(motor.find("[plant]"), motor.find("[design]") - motor.find("[plant]")) +
                                    motor.substr(motor.find("[simulation]"));
  const std::string spi = "\n[controller]\nform = \"switching-pi\"\ndelta = 0.08\nmu = 23.0\ndelta1 = 0.04\nmu1 = 14.0\n"
                          "gamma1 = 10.0\ngamma2 = -10.0\nTs = 1.0e-4\nu_min = -8.0\nu_max = 8.0\n";
  const auto run = [&](const std::string& text, const char* out) {
    return run_command(cli() + " codegen " + write_spec(dir, text).string() + " --lang c --type q31 --out " +
                       (dir / out).string());
  };
  {
    const auto r = run(plant_and_sim + spi, "spi");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string h = twodof::testing::read_text_file(dir / "spi" / "controller.h");
    EXPECT_NE(h.find("y_full_scale = 4096.0 and u_full_scale = 1024.0"), std::string::npos) << h.substr(0, 1500);
    EXPECT_NE(h.find("u_full_scale computed from the loop's peak 451 in v"), std::string::npos) << h.substr(0, 1500);
    expect_compiles_strict(dir / "spi" / "controller.c");
  }
  {
    const auto r = run(plant_and_sim + spi + "u_full_scale = 256.0\n", "spi_refused");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("twodof: error: controller.u_full_scale: the loop's peak 451 (v) exceeds it (256)", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(dir / "spi_refused"));
  }
  {
    const std::string rst = "[plant]\nnum = [2.0]\nden = [1.0, 3.0, 2.0]\n[simulation]\nhorizon = 20.0\n"
                            "reference = { type = \"step\", amplitude = 5.0, at = 0.0 }\n[controller]\nform = \"rst\"\n"
                            "R = [1.0, -1.2346543506516152, 0.23465435065161516]\n"
                            "S = [10.373061467913873, -17.83703644848487, 7.699599644257332]\n"
                            "T = [1.1574572677496406, -1.2704520336452036, 0.3486194295819036]\nTs = 0.1\n";
    const auto r = run(rst, "rst");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string h = twodof::testing::read_text_file(dir / "rst" / "controller.h");
    EXPECT_NE(h.find("Q31 full scales: y_full_scale computed from the loop's peak |r|, |y| = 5"), std::string::npos)
        << h.substr(0, 1500);
    EXPECT_NE(h.find("y_full_scale = 8.0 and u_full_scale = 256.0"), std::string::npos) << h.substr(0, 1500);
    expect_compiles_strict(dir / "rst" / "controller.c");
  }
}
