// tests/serve/test_tune_api.cpp -- the JSON API of `twodof tune` (serve/tune_server.hpp) through
// the real binary and HTTP: it answers what `twodof design --json` and `twodof codegen` print,
// bad input gets HTTP 400 worded as the command line words it, a foreign Host or Origin 403, a
// body over 64 KiB 413, and none of it stops the server or changes what it answers next.
#include <gtest/gtest.h>

#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "common/run_command.hpp"
#include "serve/tune_process.hpp"
#include "serve/twodof_cli.hpp"
#include "spec_json.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using twodof::testing::run_command;
using twodof::testing::shell_quote;
using twodof::testing::Cli;
using twodof::testing::cli_error;
using twodof::testing::run_twodof;
using twodof::testing::TuneProcess;

namespace {

const std::string kExamples = std::string(TWODOF_SOURCE_DIR) + "/examples/";
const std::string kMotor = kExamples + "000_linear_motor_wc12.toml";

// examples/000_linear_motor_wc12.toml, as the API takes it (written out by hand, not converted)
json motor_spec(double wc) {
  return {{"plant", {{"model", "linear-motor"}, {"M", 16.7}, {"k", 33.0}, {"B", 0.0}}},
          {"design", {{"method", "linear-motor"}, {"wc", wc}, {"N", 20.0}}},
          {"simulation", {{"horizon", 0.667}, {"Ts", 0.0002},
                          {"reference", {{"type", "step"}, {"amplitude", 1.0}, {"at", 0.0}}}}}};
}

std::string read(const fs::path& p) { return twodof::testing::read_text_file(p); }

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = twodof::testing::fresh_temp_dir("twodof-tune-api") / name;
  std::ofstream(p) << text;
  return p;
}

/// The example with one line replaced (the TOML a person would write for those knob values).
fs::path motor_toml_with(const std::string& from, const std::string& to) {
  std::string text = read(kMotor);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return write_file("spec.toml", text);
}

class TuneApi : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<TuneProcess>(kMotor);
    client_ = std::make_unique<httplib::Client>(server_->host(), server_->port());
    client_->set_read_timeout(60, 0);
  }
  httplib::Result post(const std::string& path, const std::string& body,
                       httplib::Headers headers = {}, const std::string& type = "application/json") {
    return client_->Post(path.c_str(), headers, body, type.c_str());
  }
  httplib::Result post(const std::string& path, const json& body) { return post(path, body.dump()); }
  /// A valid design still answers (the session survived whatever came before).
  void expect_still_designs() {
    const auto r = post("/api/design", motor_spec(15.0));
    ASSERT_TRUE(r) << "server gone";
    EXPECT_EQ(r->status, 200) << r->body;
    EXPECT_TRUE(server_->alive());
  }
  std::unique_ptr<TuneProcess> server_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(TuneApi, ServesThePageAndTheSessionOfTheSpec) {
  EXPECT_EQ(server_->host(), "127.0.0.1");
  const auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  EXPECT_EQ(page->body, read(fs::path(TWODOF_SOURCE_DIR) / "web/tune.html"));  // compiled in
  EXPECT_NE(page->get_header_value("Content-Security-Policy").find("default-src 'none'"), std::string::npos);
  for (const char* f : {"tune.js", "tune.css"}) {
    const auto a = client_->Get((std::string("/") + f).c_str());
    ASSERT_TRUE(a);
    EXPECT_EQ(a->status, 200);
    EXPECT_EQ(a->body, read(fs::path(TWODOF_SOURCE_DIR) / "web" / f));
  }
  const auto s = client_->Get("/api/session");
  ASSERT_TRUE(s);
  ASSERT_EQ(s->status, 200);
  const json session = json::parse(s->body);
  EXPECT_EQ(session["spec_path"], kMotor);
  EXPECT_EQ(session["spec"], motor_spec(12.0));
  bool has_manual = false;
  for (const auto& m : session["methods"]) has_manual = has_manual || m["name"] == "manual";
  EXPECT_TRUE(has_manual);
  const Cli d = run_twodof("design " + shell_quote(kMotor) + " --json");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(session["initial"]["design"], json::parse(d.out));
}

TEST_F(TuneApi, DesignAnswersWhatTheCommandLinePrints) {
  const auto r = post("/api/design", motor_spec(20.0));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_NE(r->get_header_value("Content-Type").find("application/json"), std::string::npos);
  EXPECT_NE(r->get_header_value("Server-Timing").find("design;dur="), std::string::npos);
  const json j = json::parse(r->body);
  const Cli d = run_twodof("design " + shell_quote(motor_toml_with("wc = 12.0", "wc = 20.0").string()) + " --json");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(j["design"], json::parse(d.out));
  EXPECT_EQ(j["units"], json({{"y", "m"}, {"u", "A"}}));
  EXPECT_EQ(j["label"], "2DOF PID (linear-motor, wc = 20)");
  // curves: the setpoint step settles at 1 m (closed loop wc/(s + wc)); the load step starts at 0
  const json& sp = j["curves"]["setpoint"];
  ASSERT_GT(sp["t"].size(), 10u);
  EXPECT_LE(sp["t"].size(), 2 * 368u);  // at most a few samples per pixel column (tune_curves.hpp)
  EXPECT_NEAR(sp["y"].back().get<double>(), 1.0, 1e-3);
  EXPECT_DOUBLE_EQ(sp["t"].back().get<double>(), 0.667);
  EXPECT_EQ(j["curves"]["load"]["y"].front().get<double>(), 0.0);
  // Nyquist: the closest approach to -1 is 1/Ms of the verdict (rounded to 6 digits)
  EXPECT_NEAR(1.0 / j["curves"]["nyquist"]["min_distance"].get<double>(),
              j["design"]["verdict"]["Ms"].get<double>(), 1e-4);
  EXPECT_EQ(j["curves"]["frequency"]["w"].size(), j["curves"]["frequency"]["S_db"].size());
  EXPECT_EQ(j["baseline"]["label"], "1DOF PID (same gains, b = c = 1)");
  EXPECT_GT(j["server_ms"].get<double>(), 0.0);
}

// The last answers are kept by their SPEC (a slider dragged back asks again), the opened
// SPEC's from the start: a kept answer is the computed one but for its timing and "cached".
TEST_F(TuneApi, KeptAnswersAreTheComputedOnes) {
  const auto without_timing = [](json j) {
    for (const char* k : {"server_ms", "server_cpu_ms", "cached"}) j.erase(k);
    return j;
  };
  const auto session = client_->Get("/api/session");
  ASSERT_TRUE(session);
  const json s = json::parse(session->body);
  const auto opened = post("/api/design", s["spec"]);
  ASSERT_TRUE(opened);
  ASSERT_EQ(opened->status, 200) << opened->body;
  const json o = json::parse(opened->body);
  EXPECT_EQ(o["cached"], true);  // the opened SPEC's, kept since the start
  EXPECT_EQ(without_timing(o), without_timing(s["initial"]));
  const json first = json::parse(post("/api/design", motor_spec(17.0))->body);
  EXPECT_EQ(first["cached"], false);
  const json other = json::parse(post("/api/design", motor_spec(18.0))->body);
  EXPECT_EQ(other["cached"], false);
  EXPECT_NE(other["design"], first["design"]);
  const json again = json::parse(post("/api/design", motor_spec(17.0))->body);
  EXPECT_EQ(again["cached"], true);
  EXPECT_EQ(without_timing(again), without_timing(first));
  // any change of the SPEC is another answer
  json changed = motor_spec(17.0);
  changed["simulation"]["horizon"] = 0.5;
  const json c = json::parse(post("/api/design", changed)->body);
  EXPECT_EQ(c["cached"], false);
  EXPECT_EQ(c["design"], first["design"]);
  EXPECT_NE(c["curves"], first["curves"]);
}

TEST_F(TuneApi, BadSpecIs400WordedAsTheCommandLine) {
  struct Case {
    json spec;
    fs::path toml;
  };
  json unknown = motor_spec(12.0);
  unknown["design"]["wcc"] = 3.0;
  json method = motor_spec(12.0);
  method["design"]["method"] = "nope";
  const std::vector<Case> cases = {
      {motor_spec(-1.0), motor_toml_with("wc = 12.0", "wc = -1.0")},
      {unknown, motor_toml_with("wc = 12.0", "wc = 12.0\nwcc = 3.0")},
      {method, motor_toml_with("method = \"linear-motor\"", "method = \"nope\"")},
  };
  for (const auto& c : cases) {
    const auto r = post("/api/design", c.spec);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400);
    const std::string expected = cli_error(run_twodof("design " + shell_quote(c.toml.string())));
    EXPECT_EQ(json::parse(r->body), json({{"error", expected}}));
  }
  expect_still_designs();
}

TEST_F(TuneApi, MalformedRequestsAre400AndTheSessionSurvives) {
  const auto expect_400 = [&](const std::string& body, const std::string& starts) {
    const auto r = post("/api/design", body);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << body.substr(0, 80);
    const std::string e = json::parse(r->body)["error"];
    EXPECT_EQ(e.rfind(starts, 0), 0u) << e;
  };
  expect_400("{\"plant\": ", "request body: not JSON: parse error at line 1, column 11");
  expect_400("[1, 2]", "request body: must be a JSON object (the SPEC's tables), got an array");
  json nul = motor_spec(12.0);
  nul["design"]["wc"] = nullptr;
  expect_400(nul.dump(), "design.wc: null is not a SPEC value");
  json text = motor_spec(12.0);
  text["design"]["wc"] = "fast";
  expect_400(text.dump(), "design.wc: must be a number, got string");
  std::string deep = "{\"plant\": ";
  for (int i = 0; i < 5000; ++i) deep += "[";
  for (int i = 0; i < 5000; ++i) deep += "]";
  deep += "}";
  expect_400(deep, "plant");
  expect_still_designs();
}

TEST_F(TuneApi, ReadsNoFileButTheSpec) {
  json spec = motor_spec(12.0);
  spec["plant"] = {{"identify", {{"file", "/etc/passwd"}, {"model", "fopdt"}}}};
  const auto r = post("/api/design", spec);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(json::parse(r->body)["error"],
            "plant.identify: the tuner reads no file but the SPEC it was started with: keep [plant] "
            "as that SPEC has it");
  for (const char* path : {"/../../etc/passwd", "/web/tune.js", "/tune.html", "/api/../tune.js"}) {
    const auto g = client_->Get(path);
    ASSERT_TRUE(g);
    if (std::string(path) == "/api/../tune.js") continue;  // the client may normalize it
    EXPECT_EQ(g->status, 404) << path;
    EXPECT_NE(json::parse(g->body)["error"].get<std::string>().find("not found"), std::string::npos);
  }
  expect_still_designs();
}

TEST_F(TuneApi, ForeignHostOrOriginIs403) {
  const std::string own = "http://127.0.0.1:" + std::to_string(server_->port());
  const auto with = [&](httplib::Headers h) { return post("/api/design", motor_spec(12.0).dump(), h); };
  for (const char* origin : {"http://evil.example", "null", "http://127.0.0.1:1", "https://127.0.0.1"}) {
    const auto r = with({{"Origin", origin}});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 403) << origin;
    const std::string e = json::parse(r->body)["error"];
    EXPECT_EQ(e.rfind("Origin: \"" + std::string(origin) + "\" is not this server's page", 0), 0u) << e;
  }
  const auto rebind = client_->Get("/api/session", {{"Host", "evil.example:" + std::to_string(server_->port())}});
  ASSERT_TRUE(rebind);
  EXPECT_EQ(rebind->status, 403);
  EXPECT_EQ(json::parse(rebind->body)["error"].get<std::string>().rfind("Host: \"evil.example:", 0), 0u);
  const auto page = client_->Get("/", {{"Host", "attacker.example"}});
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 403);  // the page too: a rebound name gets nothing
  for (const std::string& o : {own, "http://localhost:" + std::to_string(server_->port())}) {
    const auto ok = with({{"Origin", o}});
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->status, 200) << o;
  }
  const auto localhost = client_->Get("/api/session", {{"Host", "localhost:" + std::to_string(server_->port())}});
  ASSERT_TRUE(localhost);
  EXPECT_EQ(localhost->status, 200);
  expect_still_designs();
}

TEST_F(TuneApi, BodyOver64KiBIs413) {
  json big = motor_spec(12.0);
  big["design"]["note"] = std::string(70 * 1024, 'x');
  const auto r = post("/api/design", big);
  if (r) {  // the server may close the connection before the client has sent it all
    EXPECT_EQ(r->status, 413);
    EXPECT_EQ(json::parse(r->body)["error"], "request body: larger than 64 KiB");
  }
  json fits = motor_spec(12.0);
  fits["design"]["note"] = std::string(60 * 1024, 'x');
  const auto f = post("/api/design", fits);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->status, 400);  // read, and refused by the SPEC reader, not by size
  EXPECT_EQ(json::parse(f->body)["error"].get<std::string>().rfind("design: unknown key \"note\"", 0), 0u);
  expect_still_designs();
}

TEST_F(TuneApi, OtherContentTypesAndPathsAreRefused) {
  const auto form = post("/api/design", "a=1", {}, "application/x-www-form-urlencoded");
  ASSERT_TRUE(form);
  EXPECT_EQ(form->status, 415);
  EXPECT_EQ(json::parse(form->body)["error"],
            "Content-Type: must be application/json, got \"application/x-www-form-urlencoded\"");
  const auto type = post("/api/codegen?type=int8", motor_spec(12.0));
  ASSERT_TRUE(type);
  EXPECT_EQ(type->status, 400);
  EXPECT_EQ(json::parse(type->body)["error"], "type: must be double, float or q31, got \"int8\"");
  const auto none = client_->Get("/api/nothing");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 404);
  expect_still_designs();
}

TEST_F(TuneApi, SavedSpecDesignsAsThePageShowedIt) {
  json spec = motor_spec(31.5);
  const auto saved = post("/api/spec", spec);
  ASSERT_TRUE(saved);
  ASSERT_EQ(saved->status, 200) << saved->body;
  const json s = json::parse(saved->body);
  EXPECT_EQ(s["file"], "000_linear_motor_wc12_tuned.toml");
  const fs::path file = write_file("tuned.toml", s["toml"]);
  EXPECT_EQ(twodof::cli::spec_to_json(toml::parse_file(file.string())), spec);  // the round trip
  const Cli d = run_twodof("design " + shell_quote(file.string()) + " --json");
  ASSERT_EQ(d.status, 0) << d.err;
  const auto r = post("/api/design", spec);
  ASSERT_TRUE(r);
  EXPECT_EQ(json::parse(r->body)["design"], json::parse(d.out));
  // a SPEC that does not design is not saved
  const auto bad = post("/api/spec", motor_spec(-2.0));
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(json::parse(bad->body)["error"], "design.wc: must be positive, got -2");
}

TEST_F(TuneApi, ExportedCIsWhatCodegenWrites) {
  const fs::path toml = motor_toml_with("wc = 12.0", "wc = 25.0");
  for (const char* type : {"double", "float", "q31"}) {
    const auto r = post(std::string("/api/codegen?type=") + type, motor_spec(25.0));
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    const json j = json::parse(r->body);
    const fs::path out = twodof::testing::fresh_temp_dir("twodof-tune-cg");
    const Cli c = run_twodof("codegen " + shell_quote(toml.string()) + " --type " + type + " --out " +
                         shell_quote(out.string()));
    ASSERT_EQ(c.status, 0) << c.err;
    ASSERT_EQ(j["files"].size(), 2u);
    for (const auto& f : j["files"]) EXPECT_EQ(f["text"], read(out / f["name"].get<std::string>())) << type;
  }
}

TEST(TuneCommand, ListensOnLoopbackOnlyUnlessAskedAndStopsCleanly) {
  TuneProcess local(kMotor);
  EXPECT_EQ(local.url().rfind("http://127.0.0.1:", 0), 0u);
  httplib::Client other("127.0.0.2", local.port());
  other.set_connection_timeout(2, 0);
  EXPECT_FALSE(other.Get("/api/session"));  // nothing listens on another address
  // --host: that address, and its name in Host headers
  TuneProcess hosted(kMotor, {"--host", "127.0.0.2"});
  EXPECT_EQ(hosted.url(), "http://127.0.0.2:" + std::to_string(hosted.port()) + "/");
  httplib::Client at("127.0.0.2", hosted.port());
  const auto r = at.Get("/api/session");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  httplib::Client loop("127.0.0.1", hosted.port());
  loop.set_connection_timeout(2, 0);
  EXPECT_FALSE(loop.Get("/api/session"));
  EXPECT_EQ(hosted.stderr_text().find("warning"), std::string::npos)
      << "127.0.0.2 is loopback: no warning expected";
  EXPECT_EQ(local.stop(), 0);  // SIGTERM: a clean stop
  EXPECT_EQ(hosted.stop(), 0);
}

TEST(TuneCommand, HelpShowsAnExample) {
  const Cli h = run_twodof("tune --help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("twodof tune examples/"), std::string::npos) << h.out;
  for (const char* o : {"--port", "--no-open", "--exit-after", "--host"}) EXPECT_NE(h.out.find(o), std::string::npos) << o;
}

TEST(TuneCommand, ExitAfterStopsTheServer) {
  const auto t0 = std::chrono::steady_clock::now();
  TuneProcess p(kMotor, {}, 0.5);
  for (int i = 0; i < 1000 && p.alive(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(p.alive());
  EXPECT_EQ(p.stop(), 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
}

TEST(TuneCommand, BadSpecOrPortIsOneErrorLine) {
  const fs::path bad = motor_toml_with("wc = 12.0", "wc = 0.0");
  const Cli b = run_twodof("tune " + shell_quote(bad.string()) + " --no-open --port 0 --exit-after 5");
  EXPECT_EQ(cli_error(b), "design.wc: must be positive, got 0");
  EXPECT_EQ(b.out, "");  // no URL: nothing listens
  const Cli missing = run_twodof("tune /nonexistent.toml --no-open --port 0");
  EXPECT_EQ(cli_error(missing), "/nonexistent.toml: cannot read SPEC file");
  TuneProcess first(kMotor);
  const Cli taken = run_twodof("tune " + shell_quote(kMotor) + " --no-open --exit-after 5 --port " +
                           std::to_string(first.port()));
  EXPECT_EQ(cli_error(taken).rfind("--port: cannot listen on 127.0.0.1:" + std::to_string(first.port()), 0), 0u)
      << taken.err;
  EXPECT_EQ(taken.out, "");
}

}  // namespace
