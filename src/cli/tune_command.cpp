// src/cli/tune_command.cpp -- `twodof tune SPEC [--port N] [--no-open] [--exit-after S]
// [--host H]`: the browser tuner (serve/tune_server.hpp).  The server is handed CliTuneBackend,
// which runs a SPEC (as JSON) through the same readers and functions as the other commands:
// run_design (the design and its verdict, exactly `twodof design --json`), load_simulation and
// simulated_controllers (the scenario's Ts and the 1DOF baseline of `twodof simulate`),
// codegen_files (`twodof codegen`).  Errors are worded by error_message(), as on the command
// line.
//
// Files: the SPEC named on the command line is the only file read.  A [plant] identify table
// (experiment data) is read once, at start; a request whose [plant] differs from the SPEC's and
// names a data file is refused, so that the page cannot make the server read any other file.
#include <fcntl.h>
#include <malloc.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "design_runner.hpp"
#include "error_message.hpp"
#include "method_registry.hpp"
#include "simulate_command.hpp"
#include "spec_fields.hpp"
#include "spec_json.hpp"
#include "twodof/serve/tune_server.hpp"

extern char** environ;

namespace twodof::cli {
namespace {

using nlohmann::json;

/// Runs f; any failure becomes a serve::RequestError worded as the command line words it
/// (an internal failure stays a std::runtime_error: HTTP 500).
template <class F>
auto as_request_error(F&& f) {
  try {
    return f();
  } catch (...) {
    const ErrorMessage e = error_message(std::current_exception());
    if (e.status == 2) throw serve::RequestError(e.text);
    throw std::runtime_error(e.text);
  }
}

class CliTuneBackend : public serve::TuneBackend {
 public:
  CliTuneBackend(const toml::table& spec, const std::string& path) : path_(path) {
    const toml::table* plant = optional_table(spec, "plant", "");
    if (!plant) throw SpecError("plant", "missing ([plant] table with num/den or model)");
    plant_ = load_plant(*plant);
    session_spec_ = spec_to_json(spec);
    // a data file of [plant] identify, named absolutely: the saved SPEC finds it from anywhere
    if (json& id = session_spec_["plant"]; id.contains("identify") && id["identify"].is_object() &&
                                            id["identify"].contains("file") && id["identify"]["file"].is_string()) {
      std::filesystem::path f = id["identify"]["file"].get<std::string>();
      if (f.is_relative()) f = std::filesystem::absolute(std::filesystem::path(path).parent_path() / f);
      id["identify"]["file"] = f.lexically_normal().string();
    }
  }

  const json& session_spec() const { return session_spec_; }

  serve::TuneDesign design(const json& spec) const override {
    return as_request_error([&] {
      const DesignedSpec d = designed(spec);
      const SimulationSpec s = load_simulation(optional_table(d.spec, "simulation", ""), d.design);
      serve::TuneDesign t;
      t.design = d.design.json;
      t.label = d.design.label.empty() ? "2DOF " + d.design.json.value("method", std::string()) : d.design.label;
      t.plant = d.plant.G.str();
      t.P = d.plant.G;
      t.run = {s.scenario.Ts, s.scenario.discretization};
      t.horizon = s.scenario.horizon;
      const sim::SignalUnits units = sim::signal_units(simulation_plant(d.plant));
      t.y_unit = units.y, t.u_unit = units.u;  // the load step is at the plant input: in u's unit
      // the controllers `twodof simulate` runs: the design, then its 1DOF baseline
      const auto ctrls = simulated_controllers(d, s, t.notes);
      t.controller = ctrls.front().second;
      if (ctrls.size() > 1) t.baseline = ctrls[1];
      return t;
    });
  }

  std::string spec_toml(const json& spec) const override {
    return as_request_error([&] {
      const DesignedSpec d = designed(spec);  // only a SPEC that designs is saved
      std::time_t now = std::time(nullptr);
      char date[32];
      std::strftime(date, sizeof date, "%Y-%m-%d %H:%M", std::localtime(&now));
      return spec_toml_text(d.spec, "Tuned with `twodof tune " + path_ + "` on " + std::string(date) +
                                        ".\n`twodof design` of this file gives the design the page showed.");
    });
  }

  std::vector<std::pair<std::string, std::string>> c_files(const json& spec,
                                                           const std::string& type) const override {
    return as_request_error([&] {
      const toml::table t = spec_table(spec);
      plant_table_allowed(spec);
      std::vector<std::pair<std::string, std::string>> files;
      for (auto& f : codegen_files(t, type, false)) files.emplace_back(f.name, f.content);  // warnings: the verdict's, on the page
      return files;
    });
  }

 private:
  std::string path_;
  PlantSpec plant_;    // the SPEC's [plant], loaded once
  json session_spec_;  // the SPEC as JSON, as the page gets it

  toml::table spec_table(const json& spec) const { return spec_from_json(spec); }

  /// True when the request's [plant] is the session's (then the loaded plant is reused).
  bool same_plant(const json& spec) const {
    return spec.contains("plant") && session_spec_.contains("plant") && spec["plant"] == session_spec_["plant"];
  }

  /// A [plant] other than the session's must not name a file.
  void plant_table_allowed(const json& spec) const {
    if (same_plant(spec)) return;
    if (spec.contains("plant") && spec["plant"].is_object() && spec["plant"].contains("identify"))
      throw SpecError("plant.identify", "the tuner reads no file but the SPEC it was started with: "
                                        "keep [plant] as that SPEC has it");
  }

  DesignedSpec designed(const json& spec) const {
    const toml::table t = spec_table(spec);
    plant_table_allowed(spec);
    if (same_plant(spec)) return run_design(t, plant_);
    return run_design(t);
  }
};

/// xdg-open URL, detached; a missing opener is a note, never a failure.
void open_browser(const std::string& url) {
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);  // this thread blocks SIGINT/SIGTERM; the child must not
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  std::string prog = "xdg-open", arg = url;
  char* argv[] = {prog.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "xdg-open", &fa, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    std::cerr << "twodof tune: no browser opener (xdg-open); open " << url << " yourself\n";
    return;
  }
  std::thread([pid] { int st = 0; waitpid(pid, &st, 0); }).detach();
}

bool loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

}  // namespace

int tune_command(const TuneArgs& a) {
  // One malloc arena: the server's designs run one at a time (its design mutex), so its worker
  // threads need no arenas of their own, and each would start with fresh pages to fault in (on
  // the 2-core VM of docs/benchmarks.md a page costs ~20 us: a thread's first design took
  // 5.2-7.4 ms CPU instead of 4.0-5.4 ms with the arena the start-up design warmed).
  mallopt(M_ARENA_MAX, 1);
  const toml::table spec = load_spec_file(a.spec);
  CliTuneBackend backend(spec, a.spec);
  serve::TuneSession session;
  session.spec_path = a.spec;
  session.spec = backend.session_spec();
  for (const std::string& name : method_names()) session.methods.emplace_back(name, find_method(name)->summary);
  serve::TuneServer server(backend, session, {a.host, a.port});  // designs the SPEC: errors exit 2
  try {
    server.bind();
  } catch (const std::runtime_error& e) {
    throw SpecError(a.port == 0 ? "--host" : "--port", e.what());
  }
  const std::string url = server.url();
  std::cout << url << std::endl;  // the first line: scripts and tests read it
  std::cerr << "twodof tune: serving " << a.spec << " at " << url
            << (a.exit_after ? "" : " (Ctrl-C stops)") << "\n";
  if (!loopback(a.host))
    std::cerr << "twodof tune: warning: listening on " << a.host
              << ", reachable from the network without authentication\n";
  // SIGINT/SIGTERM are taken by sigtimedwait below: blocked here, before the server's threads
  // start, so that every thread inherits the mask
  sigset_t stop_signals, old;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, &old);
  std::thread listener([&] { server.run(); });
  for (int i = 0; i < 5000 && !server.running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!a.no_open) open_browser(url);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(a.exit_after.value_or(0.0));
  for (;;) {
    double wait = 1.0;
    if (a.exit_after) {
      wait = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (wait <= 0.0) break;
      wait = std::min(wait, 1.0);
    }
    timespec ts{static_cast<time_t>(wait), static_cast<long>((wait - std::floor(wait)) * 1e9)};
    if (sigtimedwait(&stop_signals, nullptr, &ts) > 0) break;
  }
  server.stop();
  listener.join();
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return 0;
}

}  // namespace twodof::cli
