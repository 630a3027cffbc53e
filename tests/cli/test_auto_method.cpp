// tests/cli/test_auto_method.cpp -- SPEC method "auto" (src/cli/methods/auto.cpp): the JSON
// keys of issue 11 (pid2, targets, binding, achieved, setpoint criterion, reference_filter,
// tradeoff rows Ms, Kp, Ki, Kd, b, c, iae_load, overshoot, max_abs_u), the SPEC errors naming
// the field, and `simulate` showing the reference-filter form and the trade-off.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "common/run_command.hpp"
#include "design_runner.hpp"

using namespace twodof;
using namespace twodof::cli;
namespace fs = std::filesystem;

namespace {

const char* kThirdOrder = "[plant]\nnum = [1.0]\nden = [1.0, 3.0, 3.0, 1.0]\n";

nlohmann::json design_json(const std::string& plant, const std::string& design) {
  return run_design(toml::parse(plant + "[design]\nmethod = \"auto\"\n" + design)).design.json;
}

/// The SpecError of a [design] table, as "where: what".
std::string spec_error(const std::string& plant, const std::string& design) {
  try {
    design_json(plant, design);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(AutoMethod, DesignJson) {
  const nlohmann::json j = design_json(kThirdOrder, "controller = \"pi\"\ntradeoff = false\n");
  EXPECT_EQ(j["method"], "auto");
  EXPECT_EQ(j["controller"], "pi");
  for (const char* k : {"Kp", "Ki", "Kd", "Tf", "b", "c"}) EXPECT_TRUE(j["pid2"].contains(k)) << k;
  EXPECT_EQ(j["targets"]["Ms"], 1.4);
  EXPECT_EQ(j["targets"]["Mt"], 1.4);
  EXPECT_TRUE(j["targets"]["pm"].is_null());
  EXPECT_EQ(j["binding"], nlohmann::json::array({"Ms"}));
  EXPECT_NEAR(j["achieved"]["Ms"].get<double>(), 1.4, 1e-3);
  for (const char* k : {"Mt", "pm", "gm", "wc", "iae_load", "overshoot", "max_abs_u"})
    EXPECT_TRUE(j["achieved"].contains(k)) << k;
  EXPECT_NE(j["setpoint"]["criterion"].get<std::string>().find("overshoot <= 2 %"), std::string::npos);
  EXPECT_FALSE(j.contains("tradeoff"));
  EXPECT_FALSE(j.contains("reference_filter"));  // a PI on 1/(s+1)^3 reaches 2 % with b
}

TEST(AutoMethod, TradeoffAndReferenceFilter) {
  const nlohmann::json j = design_json(kThirdOrder, "Ts = 0.05\n");
  ASSERT_EQ(j["tradeoff"].size(), 9u);
  for (const auto& row : j["tradeoff"])
    for (const char* k : {"Ms", "Kp", "Ki", "Kd", "b", "c", "iae_load", "overshoot", "max_abs_u"})
      EXPECT_TRUE(row.contains(k)) << k;
  EXPECT_EQ(j["tradeoff"][0]["Ms"], 1.2);
  // MIGO's PID here has complex zeros: b, c in [0, 1] miss 2 % and the reference-filter form
  // (with Ts, as an RST when it needs the extra lag) is offered.
  ASSERT_TRUE(j.contains("reference_filter"));
  const auto& f = j["reference_filter"];
  EXPECT_TRUE(f["reaches_target"].get<bool>());
  EXPECT_LE(f["overshoot"].get<double>(), 2.0 + 1e-3);
  if (f["form"] == "rst") {
    EXPECT_TRUE(f.contains("rst"));
    EXPECT_EQ(f["rst"]["Ts"], 0.05);
  }
  EXPECT_FALSE(j["warnings"].empty());
}

TEST(AutoMethod, SpecErrorsNameTheField) {
  EXPECT_EQ(spec_error(kThirdOrder, "Ms = 0.9\n").rfind("design.Ms:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "Mt = 1.0\n").rfind("design.Mt:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "pm = 120\n").rfind("design.pm:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "focus = \"speed\"\n").rfind("design.focus:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "N = 5\nTf = 0.1\n").rfind("design.Tf:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "controller = \"pd\"\n").rfind("design.controller:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "wcc = 1\n").rfind("design:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "Ts = 0.1\nwc = 50\n").rfind("design.wc:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "tradeoff = 1\n").rfind("design.tradeoff:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "b = 4\n").rfind("design.b:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "c = \"one\"\n").rfind("design.c:", 0), 0u);
  EXPECT_EQ(spec_error(kThirdOrder, "controller = \"pi\"\nc = 0.5\n").rfind("design.c:", 0), 0u);
  // Problems of the design itself name the knob that fixes them.
  const std::string unbounded =
      spec_error("[plant]\nnum = [1.0]\nden = [1.0, 0.5, 0.1]\n", "tradeoff = false\n");
  EXPECT_EQ(unbounded.rfind("design.Ms:", 0), 0u) << unbounded;
  EXPECT_NE(unbounded.find("noise_gain"), std::string::npos) << unbounded;
  const std::string infeasible = spec_error(
      "[plant]\nnum = [1.0]\nden = [1.0, -1.0]\ndelay = 0.5\n", "tradeoff = false\n");
  EXPECT_EQ(infeasible.rfind("design.Ms:", 0), 0u) << infeasible;
  EXPECT_NE(infeasible.find("best reachable Ms"), std::string::npos) << infeasible;
  const std::string no_pi = spec_error("[plant]\nnum = [1.0]\nden = [1.0, -1.0]\ndelay = 1.2\n",
                                       "controller = \"pi\"\ntradeoff = false\n");
  EXPECT_EQ(no_pi.rfind("plant:", 0), 0u) << no_pi;
}

TEST(AutoMethod, CommandLineErrorIsOneLine) {
  const fs::path dir = twodof::testing::fresh_temp_dir("twodof-auto");
  std::ofstream(dir / "spec.toml") << kThirdOrder << "[design]\nmethod = \"auto\"\nMs = 1.0\n";
  const auto r = twodof::testing::run_command(twodof::testing::shell_quote(TWODOF_CLI) +
                                              " design " + (dir / "spec.toml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("twodof: error: design.Ms: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  fs::remove_all(dir);
}

TEST(AutoMethod, SimulateShowsTheReferenceFilterAndTheTradeoff) {
  const fs::path dir = twodof::testing::fresh_temp_dir("twodof-auto");
  std::ofstream(dir / "spec.toml")
      << kThirdOrder << "[design]\nmethod = \"auto\"\nTs = 0.05\n"
      << "[simulation]\nhorizon = 30.0\nTs = 0.05\nbaseline = \"none\"\n";
  const auto r = twodof::testing::run_command(twodof::testing::shell_quote(TWODOF_CLI) +
                                              " simulate " + (dir / "spec.toml").string() +
                                              " --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json res =
      nlohmann::json::parse(twodof::testing::read_text_file(dir / "out" / "result.json"));
  ASSERT_EQ(res["controllers"].size(), 2u);  // the design and its reference-filter form
  EXPECT_NE(res["controllers"][1]["name"].get<std::string>().find("reference filter"),
            std::string::npos);
  EXPECT_LE(res["controllers"][1]["reference"]["overshoot"].get<double>(), 2.0 + 0.1);
  EXPECT_GT(res["controllers"][0]["reference"]["overshoot"].get<double>(), 5.0);
  const std::string html = twodof::testing::read_text_file(dir / "out" / "report.html");
  EXPECT_NE(html.find("Trade-off over the robustness target Ms"), std::string::npos);
  EXPECT_NE(html.find("Ms target (max |S|, dimensionless)"), std::string::npos);
  fs::remove_all(dir);
}
