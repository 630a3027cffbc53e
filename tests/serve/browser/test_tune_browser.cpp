// tests/serve/browser/test_tune_browser.cpp -- `twodof tune` in a real browser: Debian's headless
// Chromium, driven by the DevTools protocol (chromium.hpp), opens the page of a running
// `twodof tune SPEC`, moves sliders with the mouse, types into the number boxes, switches the
// method, saves the SPEC and exports C, and checks against the command line:
//  * the plotted curves and the numbers change with a slider, and equal `twodof design --json`
//    of the saved SPEC for the same knob values (the whole design JSON, and the verdict's cells);
//  * the saved SPEC round-trips (its tables are the page's SPEC) and the exported C is byte for
//    byte what `twodof codegen` writes;
//  * a bad value shows the command line's error and keeps the last good design drawn;
//  * every axis carries its unit; no console error appears (but the 400s the test provokes);
//  * the latency from a slider move to redrawn plots, and the server's share, are measured and
//    written to TWODOF_BINARY_DIR/tune_latency.json (docs/benchmarks.md; not asserted: a loaded
//    machine is not a benchmark).
// One Chromium serves every test of this program, which ctest runs as one test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "common/run_command.hpp"
#include "serve/browser/chromium.hpp"
#include "serve/tune_process.hpp"
#include "serve/twodof_cli.hpp"
#include "spec_json.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using twodof::testing::Chromium;
using twodof::testing::run_command;
using twodof::testing::shell_quote;
using twodof::testing::Cli;
using twodof::testing::cli_error;
using twodof::testing::run_twodof;
using twodof::testing::TuneProcess;

namespace {

const std::string kExamples = std::string(TWODOF_SOURCE_DIR) + "/examples/";

Chromium& browser() {
  static Chromium c(twodof::testing::fresh_temp_dir("twodof-chromium"));
  return c;
}

json& latency_log() {
  static json log = json::object();
  return log;
}

/// One tab on a tune server's page.
class Page {
 public:
  explicit Page(const std::string& url) : c_(browser()), session_(c_.new_page()) {
    c_.call("Page.navigate", {{"url", url}}, session_);
    c_.wait_event([&](const json& e) { return e["method"] == "Page.loadEventFired" && e["sessionId"] == session_; },
                  60, "the page's load event");
    eval("window.twodofTune.ready.then(() => true)");
  }
  ~Page() {
    try {
      c_.call("Page.close", json::object(), session_);
    } catch (...) {
    }
  }

  json eval(const std::string& js) { return c_.eval(session_, js); }
  json state(const std::string& path) { return eval("JSON.parse(JSON.stringify(window.twodofTune.state." + path + "))"); }
  void idle() { eval("window.twodofTune.idle().then(() => true)"); }

  /// The element's box in CSS pixels, scrolled into view.
  json box(const std::string& selector) {
    return eval("(() => { const e = document.querySelector(" + json(selector).dump() +
                "); e.scrollIntoView({block: 'center'}); const r = e.getBoundingClientRect();"
                " return {x: r.left, y: r.top, w: r.width, h: r.height}; })()");
  }

  void mouse(const std::string& type, double x, double y, int buttons) {
    c_.call("Input.dispatchMouseEvent", {{"type", type}, {"x", x}, {"y", y}, {"button", "left"},
                                         {"buttons", buttons}, {"clickCount", 1}}, session_);
  }

  void click(const std::string& selector, double fx = 0.5) {
    const json b = box(selector);
    const double x = b["x"].get<double>() + fx * b["w"].get<double>(), y = b["y"].get<double>() + 0.5 * b["h"].get<double>();
    mouse("mousePressed", x, y, 1);
    mouse("mouseReleased", x, y, 0);
  }

  /// A person moving the slider of knob `key`: press on the thumb, drag to fraction `to` of the
  /// track in a few steps, release.
  void drag_slider(const std::string& key, double to) {
    const std::string sel = "#knob-" + key;
    const json b = box(sel);
    const double from = eval("Number(document.querySelector('" + sel + "').value) / 1000").get<double>();
    const double left = b["x"].get<double>() + 8, width = b["w"].get<double>() - 16;  // the thumb's travel
    const double y = b["y"].get<double>() + 0.5 * b["h"].get<double>();
    mouse("mousePressed", left + from * width, y, 1);
    for (int i = 1; i <= 5; ++i) mouse("mouseMoved", left + (from + (to - from) * i / 5.0) * width, y, 1);
    mouse("mouseReleased", left + to * width, y, 0);
    idle();
  }

  /// Types into knob `key`'s number box and presses Enter (the change a person commits).
  void type_number(const std::string& key, const std::string& text) {
    eval("(() => { const e = document.querySelector('#knobs [data-key=\"" + key +
         "\"] input[type=number]'); e.focus(); e.select(); return true; })()");
    c_.call("Input.insertText", {{"text", text}}, session_);
    for (const char* type : {"keyDown", "keyUp"})
      c_.call("Input.dispatchKeyEvent", {{"type", type}, {"key", "Enter"}, {"code", "Enter"},
                                         {"windowsVirtualKeyCode", 13}, {"text", std::string(type) == "keyDown" ? "\r" : ""}},
              session_);
    idle();
  }

  /// A <select>'s choice (a native drop-down cannot be clicked in headless mode: set and announced
  /// as the browser does on a choice).
  void choose(const std::string& id, const std::string& value) {
    eval("(() => { const s = document.getElementById('" + id + "'); s.value = " + json(value).dump() +
         "; s.dispatchEvent(new Event('change')); return true; })()");
    idle();
  }

  /// Clicks a button and returns the text of the file it downloads (suggested name `name`).
  std::string download(const std::string& button, const std::string& name) {
    click(button);
    return wait_download(name);
  }

  std::string wait_download(const std::string& name) {
    const json begin = c_.wait_event([&](const json& e) {
      return e["method"] == "Browser.downloadWillBegin" && e["params"]["suggestedFilename"] == name;
    }, 60, "the download of " + name);
    const std::string guid = begin["params"]["guid"];
    c_.wait_event([&](const json& e) {
      return e["method"] == "Browser.downloadProgress" && e["params"]["guid"] == guid &&
             e["params"]["state"] == "completed";
    }, 60, "the end of the download of " + name);
    return twodof::testing::read_text_file(c_.downloads() / guid);
  }

  std::string path_of(const std::string& figure, const std::string& series) {
    return eval("(() => { const p = document.querySelector('#" + figure + " path[data-series=\"" + series +
                "\"]'); return p ? p.getAttribute('d') : ''; })()");
  }

  /// The full-precision number of a verdict cell (data-value), or null.
  json verdict_cell(const std::string& key) {
    return eval("(() => { const c = document.querySelector('#verdict tr[data-key=\"" + key +
                "\"] td[data-col=\"0\"]'); return c && c.dataset.value !== undefined ? Number(c.dataset.value) : null; })()");
  }

  /// Errors the page's console received (exceptions, console.error, error log entries).
  std::vector<std::string> console_errors() {
    std::vector<std::string> out;
    for (const json& e : c_.events()) {
      if (e.value("sessionId", std::string()) != session_) continue;
      const std::string m = e["method"];
      if (m == "Runtime.exceptionThrown") out.push_back(e["params"]["exceptionDetails"].dump());
      if (m == "Runtime.consoleAPICalled" && (e["params"]["type"] == "error" || e["params"]["type"] == "assert"))
        out.push_back(e["params"]["args"].dump());
      if (m == "Log.entryAdded" && e["params"]["entry"]["level"] == "error")
        out.push_back(e["params"]["entry"].value("text", std::string()) + " " + e["params"]["entry"].value("url", std::string()));
    }
    return out;
  }

 private:
  Chromium& c_;
  std::string session_;
};

/// The files of a ZIP archive whose entries are stored (method 0), each CRC-32 checked
/// (PKWARE APPNOTE.TXT 4.3.7: the local file header).
std::vector<std::pair<std::string, std::string>> unzip_stored(const std::string& z) {
  const auto u16 = [&](std::size_t at) { return static_cast<unsigned>(static_cast<unsigned char>(z.at(at))) |
                                                static_cast<unsigned>(static_cast<unsigned char>(z.at(at + 1))) << 8; };
  const auto u32 = [&](std::size_t at) { return u16(at) | u16(at + 2) << 16; };
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t at = 0; at + 30 <= z.size() && u32(at) == 0x04034b50u;) {
    EXPECT_EQ(u16(at + 8), 0u) << "stored";
    const std::size_t size = u32(at + 18), name = u16(at + 26), extra = u16(at + 28);
    std::string data = z.substr(at + 30 + name + extra, size);
    unsigned crc = 0xffffffffu;  // CRC-32 (IEEE 802.3, reflected 0xedb88320)
    for (unsigned char b : data) {
      crc ^= b;
      for (int k = 0; k < 8; ++k) crc = crc & 1 ? 0xedb88320u ^ (crc >> 1) : crc >> 1;
    }
    EXPECT_EQ(crc ^ 0xffffffffu, u32(at + 14)) << "CRC-32";
    out.emplace_back(z.substr(at + 30, name), std::move(data));
    at += 30 + name + extra + size;
  }
  return out;
}

fs::path write_file(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

/// `twodof design FILE --json` must equal the page's design, exactly.
void expect_cli_design_equals(const fs::path& spec, const json& page_design) {
  const Cli d = run_twodof("design " + shell_quote(spec.string()) + " --json");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(json::parse(d.out), page_design);
}

/// Saves the page's SPEC, checks the round trip and the design, returns the saved file.
fs::path save_and_check(Page& page, const fs::path& dir, const std::string& file) {
  const std::string toml_text = page.download("#save-spec", file);
  const fs::path saved = write_file(dir, file, toml_text);
  EXPECT_EQ(twodof::cli::spec_to_json(toml::parse_file(saved.string())), page.state("good"));
  expect_cli_design_equals(saved, page.state("last.design"));
  // the verdict the page shows is the command line's
  const Cli d = run_twodof("design " + shell_quote(saved.string()) + " --json");
  const json v = json::parse(d.out)["verdict"];
  for (const char* key : {"Ms", "Mt", "phase_margin_deg", "bandwidth"})
    if (v[key].is_number()) EXPECT_EQ(page.verdict_cell(key), v[key]) << key;
  return saved;
}

/// Console errors other than the `expected_400` refusals of /api/design the test provoked.
void expect_no_console_errors(Page& page, int expected_400) {
  int seen_400 = 0;
  for (const std::string& e : page.console_errors()) {
    if (e.find("status of 400") != std::string::npos && e.find("/api/design") != std::string::npos) {
      ++seen_400;
      continue;
    }
    ADD_FAILURE() << "console error: " << e;
  }
  EXPECT_LE(seen_400, expected_400);
}

/// Clicks the slider track of `key` at `positions` (fractions of the track: one move, one input
/// event each), waiting for each redraw; checks each move changed the design; logs the
/// latencies under `name`, with the machine's load average.
void measure(Page& page, const std::string& name, const std::string& key, const std::vector<double>& positions) {
  const std::size_t before = page.state("moves").size();
  for (double f : positions) {
    const std::string old = page.path_of("plot-setpoint-y", "design");
    const json old_design = page.state("last.design");
    page.click("#knob-" + key, f);
    page.idle();
    if (page.state("last.design") == old_design) continue;  // the slider landed on the same value
    EXPECT_NE(page.path_of("plot-setpoint-y", "design"), old) << name << " " << key << " at " << f;
  }
  json moves = page.state("moves");
  json kept = json::array();
  for (std::size_t i = before; i < moves.size(); ++i) kept.push_back(moves[i]);
  EXPECT_GE(kept.size(), positions.size() / 2) << name;
  latency_log()[name] = {{"knob", key}, {"moves", kept},
                         {"loadavg", twodof::testing::read_text_file("/proc/loadavg")}};
}

TEST(TuneBrowser, LinearMotorSlidersPlotsSaveExportErrorsAndMethodSwitch) {
  const std::string spec = kExamples + "000_linear_motor_wc12.toml";
  TuneProcess server(spec);
  Page page(server.url());
  const fs::path dir = twodof::testing::fresh_temp_dir("twodof-tune-browser");

  // every plot is drawn, with its units
  EXPECT_EQ(page.eval("document.querySelectorAll('#plots figure').length"), 8);
  EXPECT_EQ(page.eval("document.querySelectorAll('#plots path[data-series=design]').length"), 8);
  EXPECT_EQ(page.eval("document.querySelectorAll('#plots path[data-series=\"design T_db\"]').length"), 1);
  EXPECT_EQ(page.eval("document.querySelectorAll('#plots path[data-series=opened]').length"), 8);
  EXPECT_EQ(page.eval("document.querySelectorAll('#plots path[data-series=baseline]').length"), 8);
  EXPECT_EQ(page.eval("document.querySelectorAll('#plot-nyquist circle.ms').length"), 1);
  const json labels = page.eval("[...document.querySelectorAll('#plots text.xlabel, #plots text.ylabel')].map(t => t.textContent)");
  for (const char* l : {"time [s]", "y [m]", "u [A]", "frequency [rad/s]", "|L| [dB]", "phase of L [deg]",
                        "magnitude [dB]", "Re L [-]", "Im L [-]"})
    EXPECT_NE(std::find(labels.begin(), labels.end(), json(l)), labels.end()) << l;
  for (const auto& l : labels) EXPECT_NE(l.get<std::string>().find('['), std::string::npos) << l;
  EXPECT_EQ(page.eval("document.querySelector('#knob-wc').closest('.knob').querySelector('label').textContent.startsWith('wc [rad/s]')"), true);
  expect_cli_design_equals(spec, page.state("last.design"));  // as opened

  // a slider move changes the curves and the numbers, and equals the command line
  const std::string y0 = page.path_of("plot-setpoint-y", "design");
  const json Ms0 = page.verdict_cell("Ms");
  page.drag_slider("wc", 0.8);
  const double wc = page.state("good.design.wc").get<double>();
  EXPECT_GT(wc, 12.0);
  EXPECT_EQ(page.eval("Number(document.querySelector('#knobs [data-key=wc] input[type=number]').value)"), wc);
  EXPECT_NE(page.path_of("plot-setpoint-y", "design"), y0);
  EXPECT_NE(page.verdict_cell("Ms"), Ms0);
  // each plotted curve is one path with a point per sample the server sent (the curves of
  // /api/design, thinned to what the plot shows: tests/serve/test_tune_curves.cpp)
  for (const auto& [figure, curve] : {std::pair<std::string, std::string>{"plot-setpoint-y", "setpoint.t"},
                                      {"plot-load-u", "load.t"}, {"plot-S_db-T_db", "frequency.w"},
                                      {"plot-L_deg", "frequency.w"}}) {
    const std::string d = page.path_of(figure, "design");
    EXPECT_EQ(static_cast<std::size_t>(std::count_if(d.begin(), d.end(), [](char ch) { return ch == 'M' || ch == 'L'; })),
              page.state("last.curves." + curve).size()) << figure;
    EXPECT_EQ(page.eval("document.querySelectorAll('#" + figure + " path[data-series=design]').length"), 1) << figure;
  }
  EXPECT_EQ(page.state("initial.design"), page.state("session.initial.design"));
  EXPECT_NE(page.state("initial.design"), page.state("last.design"));  // the ghost stays the opened design
  const fs::path saved = save_and_check(page, dir, "000_linear_motor_wc12_tuned.toml");

  // Export C (q31): both files, byte for byte `twodof codegen` of the saved SPEC
  page.choose("c-type", "q31");
  const auto files = unzip_stored(page.download("#export-c", "controller_q31.zip"));
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].first, "controller.h");
  EXPECT_EQ(files[1].first, "controller.c");
  const std::string& h = files[0].second;
  const std::string& c = files[1].second;
  const fs::path gen = dir / "gen";
  const Cli cg = run_twodof("codegen " + shell_quote(saved.string()) + " --type q31 --out " + shell_quote(gen.string()));
  ASSERT_EQ(cg.status, 0) << cg.err;
  EXPECT_EQ(h, twodof::testing::read_text_file(gen / "controller.h"));
  EXPECT_EQ(c, twodof::testing::read_text_file(gen / "controller.c"));
  EXPECT_NE(c.find("q31"), std::string::npos);

  // a bad value: the command line's error, the last good design kept on the page
  const std::string good_path = page.path_of("plot-setpoint-y", "design");
  const json good = page.state("good");
  page.type_number("wc", "-3");
  std::string bad_text = twodof::testing::read_text_file(spec);
  bad_text.replace(bad_text.find("wc = 12.0"), 9, "wc = -3");
  const fs::path bad = write_file(dir, "bad.toml", bad_text);
  const std::string message = cli_error(run_twodof("design " + shell_quote(bad.string())));
  EXPECT_EQ(message, "design.wc: must be positive, got -3");
  const std::string status = page.eval("document.getElementById('status').textContent");
  EXPECT_EQ(status.rfind(message, 0), 0u) << status;
  EXPECT_EQ(page.eval("document.getElementById('status').className"), "status error");
  EXPECT_EQ(page.path_of("plot-setpoint-y", "design"), good_path);
  EXPECT_EQ(page.state("good"), good);
  // ... and the next good value recovers
  page.type_number("wc", "18");
  EXPECT_EQ(page.state("good.design.wc"), 18);
  EXPECT_EQ(page.eval("document.getElementById('status').textContent"), "");

  // the method switched on the page: manual, seeded with the gains shown, is the same loop
  const json pid = page.state("last.design.pid2");
  const json Ms = page.state("last.design.verdict.Ms");
  page.choose("method", "manual");
  EXPECT_EQ(page.state("good.design.method"), "manual");
  EXPECT_EQ(page.state("last.design.pid2"), pid);
  EXPECT_EQ(page.state("last.design.verdict.Ms"), Ms);
  EXPECT_EQ(page.eval("document.querySelectorAll('#knobs .knob').length"), 6);  // Kp Ki Kd Tf b c
  page.drag_slider("Kp", 0.3);
  EXPECT_LT(page.state("good.design.Kp").get<double>(), pid["Kp"].get<double>());
  save_and_check(page, dir, "000_linear_motor_wc12_tuned.toml");

  measure(page, "000_linear_motor_wc12 (manual)", "Kp", {0.35, 0.45, 0.55, 0.4, 0.6, 0.5});
  expect_no_console_errors(page, 1);
}

TEST(TuneBrowser, EveryTunableMethodsKnobsDesignAsTheCommandLine) {
  struct Example {
    std::string file, method, knob;
    std::vector<double> positions;
  };
  const std::vector<Example> examples = {
      {"000_linear_motor_wc12.toml", "linear-motor", "wc", {0.3, 0.4, 0.6, 0.7, 0.55, 0.45}},
      {"001_rst_worked_example.toml", "rst", "w0", {0.45, 0.55, 0.4, 0.6, 0.5, 0.52}},
      {"002_example_table_pid.toml", "taguchi-araki", "alpha", {0.2, 0.4, 0.6, 0.8, 0.5, 0.3}},
      {"003_h2hinf_table1.toml", "h2hinf-pi", "alphas", {0.1, 0.2, 0.3}},  // its design: ~0.1 s CPU
      {"011_auto_third_order_pid.toml", "auto", "Ms", {0.3, 0.5, 0.7}},
  };
  const fs::path dir = twodof::testing::fresh_temp_dir("twodof-tune-browser");
  for (const Example& e : examples) {
    SCOPED_TRACE(e.file);
    TuneProcess server(kExamples + e.file);
    Page page(server.url());
    EXPECT_EQ(page.state("good.design.method"), e.method);
    const json before = page.state("last.design");
    measure(page, e.file.substr(0, e.file.size() - 5), e.knob, e.positions);
    EXPECT_NE(page.state("last.design"), before);
    EXPECT_TRUE(page.state("good.design").contains(e.knob));  // the knob is in the SPEC now
    if (e.method == "auto") {
      // a wc move redesigns the trade-off's nine rows: the page draws the design asked for
      // without them, then takes the whole SPEC's answer (tune.js, withoutTradeoff)
      measure(page, "011_auto_third_order_pid (wc)", "wc", {0.45, 0.55, 0.5});
      std::map<std::string, int> parts;
      for (const json& m : latency_log()["011_auto_third_order_pid (wc)"]["moves"]) ++parts[m.value("part", "")];
      EXPECT_GE(parts["design"], 2);
      EXPECT_EQ(parts["rest"], parts["design"]);  // each drawn design completed (one move at a time)
      EXPECT_TRUE(page.state("last.design").contains("tradeoff"));
      EXPECT_FALSE(page.state("good.design").contains("tradeoff"));  // the SPEC is the person's
      expect_cli_design_equals(write_file(dir, "011_wc.toml", page.download("#save-spec", "011_auto_third_order_pid_tuned.toml")),
                               page.state("last.design"));
    }
    if (e.method == "auto") {  // the setpoint weight knob: given instead of chosen
      page.type_number("b", "0.8");
      EXPECT_EQ(page.state("good.design.b"), 0.8);
      EXPECT_EQ(page.state("last.design.pid2.b"), 0.8);
      EXPECT_EQ(page.eval("document.getElementById('status').textContent"), "");
    }
    save_and_check(page, dir, e.file.substr(0, e.file.size() - 5) + "_tuned.toml");
    expect_no_console_errors(page, 0);
  }
}

class LatencyReport : public ::testing::Environment {
 public:
  void TearDown() override {
    json& log = latency_log();
    if (log.empty()) return;
    const std::string path = std::string(TWODOF_BINARY_DIR) + "/tune_latency.json";
    std::ofstream(path) << log.dump(2) << "\n";
    std::printf("tune latency (ms; slider move -> redrawn plots, server-side design + verdict + curves):\n");
    std::printf("%-34s %6s %14s %14s %14s %8s\n", "example", "moves", "redraw med/max", "server med/max",
                "server CPU", "KB med");
    for (const auto& [name, entry] : log.items()) {
      std::vector<double> redraw, server, cpu, kb, rest_cpu;
      for (const auto& m : entry["moves"]) {
        if (m.value("part", "") == "rest") {  // auto's trade-off rows, after the drawn design
          if (!m.value("cached", false)) rest_cpu.push_back(m["server_cpu_ms"]);
          continue;
        }
        if (!m.value("cached", false))
          redraw.push_back(m["redraw_ms"]), server.push_back(m["server_ms"]), cpu.push_back(m["server_cpu_ms"]),
              kb.push_back(m.value("bytes", 0.0) / 1000.0);
      }
      if (redraw.empty()) continue;
      for (auto* v : {&redraw, &server, &cpu, &kb}) std::sort(v->begin(), v->end());
      std::printf("%-34s %6zu %7.1f/%6.1f %7.1f/%6.1f %7.1f/%6.1f %8.1f\n", name.c_str(), redraw.size(),
                  redraw[redraw.size() / 2], redraw.back(), server[server.size() / 2], server.back(),
                  cpu[cpu.size() / 2], cpu.back(), kb[kb.size() / 2]);
      std::sort(rest_cpu.begin(), rest_cpu.end());
      if (!rest_cpu.empty())
        std::printf("%-34s %6zu then the whole SPEC (its trade-off rows), server CPU %7.1f/%6.1f\n", "",
                    rest_cpu.size(), rest_cpu[rest_cpu.size() / 2], rest_cpu.back());
    }
    std::printf("(cached answers left out) load average: %s", twodof::testing::read_text_file("/proc/loadavg").c_str());
    std::printf("written to %s\n", path.c_str());
  }
};

const auto* const kLatencyReport = ::testing::AddGlobalTestEnvironment(new LatencyReport);

}  // namespace
