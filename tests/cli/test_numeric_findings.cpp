// tests/cli/test_numeric_findings.cpp -- a numerical wrong result of the new-user trial of the
// verdict (/work/wt/trial, tests/cli/test_trial_findings.cpp at b2f245a): the half-rule model
// of a repeated pole.  Copied with its oracle; it failed on main as of 707dbfb.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "common/cli_spec.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using twodof::testing::shell_quote;
using twodof::testing::twodof_run;

namespace {

fs::path write_spec(const std::string& text) { return twodof::testing::write_spec(text, "twodof-numeric-spec"); }

// (s + 1)^8 in descending powers (binomial coefficients).
const char* kEighthOrderLag = "[1.0, 8.0, 28.0, 56.0, 70.0, 56.0, 28.0, 8.0, 1.0]";

// Finding 4. The half-rule FOPDT model of (s + 1)^8 (AMIGO, SIMC, ZN step) comes out as
// T = 1.5283, L = 6.4717 instead of Skogestad's half rule T = tau1 + tau2/2 = 1.5,
// L = tau2/2 + tau3 + ... + tau8 = 6.5 (Skogestad 2003, eq 10): the eightfold pole is taken from
// the companion-matrix roots, which scatter by eps^(1/8) ~ 2e-2 (numpy.roots gives the same
// scatter and T = 1.5299). SIMC's Kp is then 0.1181 instead of 1.5/(6.5 + 6.5) = 0.11538 (+2.3 %).
TEST(NumericFindings, HalfRuleModelOfARepeatedLagIsExact) {
  const fs::path spec = write_spec(std::string(R"(
[plant]
num = [1.0]
den = )") + kEighthOrderLag + R"(
[design]
method = "simc"
)");
  const auto r = twodof_run("design " + shell_quote(spec.string()) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_NEAR(j["model"]["T"].get<double>(), 1.5, 1e-6);
  EXPECT_NEAR(j["model"]["L"].get<double>(), 6.5, 1e-6);
  EXPECT_NEAR(j["pid2"]["Kp"].get<double>(), 1.5 / 13.0, 1e-6);
}

}  // namespace

namespace {

// A SPEC with method "h2hinf-pi" on num/den; `extra` goes into [design].
fs::path h2hinf_spec(const std::string& num, const std::string& den, const std::string& extra = "") {
  return write_spec("[plant]\nnum = " + num + "\nden = " + den +
                    "\n[design]\nmethod = \"h2hinf-pi\"\nk1 = 1.0\nk2 = 1.0\n" + extra);
}

}  // namespace

// Finding 3 of the trial (tests/cli/test_trial_findings.cpp at b2f245a), taken over: h2hinf-pi
// cannot design for the ordinary plant 1/(s + 1)^8 at any resolution: at 0.1 (the default) it
// says "gives 1.59521e+08 grid points over the stability region", at 0.35 1.3e7, and from 0.4
// on "no grid point stabilizes the loop". The PI stability region of 1/(s + 1)^8 is
// -1 < Kp < 1.884 (Ku = 1/cos(pi/8)^8), 0 < Ki < 0.31: area 0.60 (Routh on a 401 x 1001
// grid, numpy.roots), i.e. about 60 points at step 0.1, not 1.6e8.
TEST(NumericFindings, H2HinfPiDesignsForAnEighthOrderLag) {
  const fs::path spec = h2hinf_spec("[1.0]", kEighthOrderLag);
  const auto r = twodof_run("design " + shell_quote(spec.string()) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["verdict"]["stable"].get<bool>());
  EXPECT_FALSE(j["region"]["limited"].get<bool>());
  EXPECT_NEAR(j["region"]["Kwp_max"].get<double>(), 1.883984, 1e-5);
}

// Issue 10: "empty Routh-Hurwitz region" for 1/(s + 1) and 1/(s - 1) (regions Kwp > -1 and
// Kwp > 1, Ki > 0 by Routh on s^2 + (Kwp -+ 1) s + Ki) and "8e+18 grid points" for
// 1/(s (0.5 s + 1)) (0 < Ki < 2 Kwp): unbounded regions.  They are designed within the
// bandwidth limit |P(j w_max) (Kwp + Ki/(j w_max))| <= 1, w_max = 4 x the plant's fastest
// pole (1, 1 and 2 rad/s), and the output says so, as text and as JSON.
TEST(NumericFindings, H2HinfPiDesignsForUnboundedRegionsWithinTheBandwidthLimit) {
  struct Case {
    const char* num;
    const char* den;
    double w_max;
  };
  for (const Case& c : {Case{"[1.0]", "[1.0, 1.0]", 4.0}, Case{"[1.0]", "[1.0, -1.0]", 4.0},
                        Case{"[1.0]", "[0.5, 1.0, 0.0]", 8.0}}) {
    const fs::path spec = h2hinf_spec(c.num, c.den);
    const auto r = twodof_run("design " + shell_quote(spec.string()) + " --json");
    ASSERT_EQ(r.status, 0) << c.den << ": " << r.err;
    const json j = json::parse(r.out);
    EXPECT_TRUE(j["verdict"]["stable"].get<bool>()) << c.den;
    EXPECT_TRUE(j["region"]["limited"].get<bool>()) << c.den;
    EXPECT_DOUBLE_EQ(j["region"]["w_max"].get<double>(), c.w_max) << c.den;
    // The loop crosses over at or below w_max (the verdict's own crossover).
    EXPECT_LE(j["verdict"]["wc"].get<double>(), c.w_max * (1.0 + 1e-6)) << c.den;
    ASSERT_FALSE(j["warnings"].empty()) << c.den;
    EXPECT_NE(j["warnings"][0].get<std::string>().find("bandwidth limit"), std::string::npos);
  }
  // The text output says it too; max_bandwidth sets the limit.
  const fs::path spec = h2hinf_spec("[1.0]", "[1.0, 1.0]", "max_bandwidth = 2.0\n");
  const auto t = twodof_run("design " + shell_quote(spec.string()));
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("warning: h2hinf-pi: the stabilizing gains reach beyond the bandwidth "
                       "limit"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("at w_max = 2 rad/s (max_bandwidth)"), std::string::npos) << t.out;
}

// Where no PI stabilizes the plant, or none within the limit, one error line naming the field.
TEST(NumericFindings, H2HinfPiWithoutAStabilizingPiIsAnError) {
  struct Case {
    const char* den;
    const char* extra;
    const char* message;
  };
  // 1/(s - 1)^3 and 1/(s^2 - 1): dc = s (s - 1)^3 + Kwp s + Ki and s^3 - s + Kwp s + Ki miss
  // coefficient signs (Routh) for every gain.  1/((s - 1)(s + 10)) needs Kwp > 10
  // (dc = s^3 + 9 s^2 + (Kwp - 10) s + Ki), which a 0.1 rad/s limit (Kwp < 10.05) leaves no
  // grid point of.
  for (const Case& c :
       {Case{"[1.0, -3.0, 3.0, -1.0]", "", "twodof: error: plant: no PI gains (Kwp, Ki) stabilize"},
        Case{"[1.0, 0.0, -1.0]", "", "twodof: error: plant: no PI gains (Kwp, Ki) stabilize"},
        Case{"[1.0, 9.0, -10.0]", "max_bandwidth = 0.1\n",
             "twodof: error: design.max_bandwidth: no grid point"},
        Case{"[1.0, 1.0]", "max_bandwidth = -1.0\n", "twodof: error: design.max_bandwidth: must be"}}) {
    const auto r = twodof_run("design " + shell_quote(h2hinf_spec("[1.0]", c.den, c.extra).string()));
    EXPECT_EQ(r.status, 2) << c.den;
    EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << c.den << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}
