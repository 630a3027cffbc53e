#pragma once
// twodof/serve/tune_server.hpp -- the `twodof tune` web app: a local HTTP server (cpp-httplib)
// with the page compiled in (web_assets.hpp) and a JSON API over the same design, verdict and
// simulation calls as the command line.
//
// Who does what: the SPEC's readers and the design methods live in the command line's layer
// (toml++, the method registry, SpecError), so the server is handed a TuneBackend that turns a
// SPEC (as JSON: the TOML's tables and keys) into a designed controller; the server computes
// the curves (tune_curves.hpp), speaks HTTP and enforces the rules below.
//
// API (docs/tune.md):
//   GET  /                 the page (/tune.js, /tune.css beside it)
//   GET  /api/session      {"spec_path", "spec", "methods": [{"name", "summary"}],
//                           "initial": <the design response of the SPEC as opened>}
//   POST /api/design       body: a SPEC as JSON -> the design response:
//                           {"design": <`twodof design --json`, verdict included>, "label",
//                            "plant", "units": {"y", "u"}, "curves", "metrics",
//                            "baseline": {"label", "verdict", "curves", "metrics"} | null,
//                            "notes": [...], "server_ms", "server_cpu_ms", "cached"}: the
//                           wall and CPU time of this answer; the last 32 responses
//                           are kept by their SPEC (a slider dragged back), the opened
//                           SPEC's from the start, "cached" says so
//   POST /api/spec         body: a SPEC -> {"toml": <a TOML that `twodof design` reproduces>,
//                           "file": <a file name>}
//   POST /api/codegen?type=double|float|q31  body: a SPEC -> {"files": [{"name", "text"}]},
//                           exactly what `twodof codegen SPEC --type T` writes
// Errors: HTTP 400 {"error": "<where>: <what>"} worded as the command line words them
// (RequestError from the backend); 403 for a foreign Host or Origin header (DNS rebinding and
// cross-site requests); 404 for any other path; 413 for a body over 64 KiB; 415 for a POST
// that is not application/json.  Every handler catches everything: bad input never stops the
// server.  Design requests run one at a time (a mutex), so backends need not be thread-safe.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "twodof/control/any_controller.hpp"
#include "twodof/lti/transfer_function.hpp"
#include "twodof/serve/tune_curves.hpp"

namespace twodof::serve {

/// A bad request: its message is "<where>: <what>" (HTTP 400).
struct RequestError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One SPEC, designed: what the backend gives the server.
struct TuneDesign {
  nlohmann::json design;           ///< exactly `twodof design SPEC --json`
  std::string label;               ///< legend label of the design
  std::string plant;               ///< the linear plant, as text
  AnyController controller;
  TransferFunction P;              ///< the linear plant (its dead time exact)
  LoopRun run;                     ///< [simulation] Ts and discretization
  double horizon = 1.0;            ///< [simulation] horizon [s]
  /// The 1DOF baseline `twodof simulate` would run beside the design, when there is one.
  std::optional<std::pair<std::string, AnyController>> baseline;
  std::vector<std::string> notes;  ///< e.g. why there is no baseline
  std::string y_unit, u_unit;      ///< units of the plant output and input ("" when unknown)
};

/// The SPEC-dependent steps, supplied by the command line (src/cli/tune_command.cpp).  Each
/// throws RequestError for a bad SPEC.
class TuneBackend {
 public:
  virtual ~TuneBackend() = default;
  virtual TuneDesign design(const nlohmann::json& spec) const = 0;
  /// The SPEC as TOML text (after checking that it designs).
  virtual std::string spec_toml(const nlohmann::json& spec) const = 0;
  /// The generated C files (name, text) for arithmetic "double", "float" or "q31".
  virtual std::vector<std::pair<std::string, std::string>> c_files(const nlohmann::json& spec,
                                                                   const std::string& type) const = 0;
};

/// What the page opens with.
struct TuneSession {
  std::string spec_path;                                    ///< as named on the command line
  nlohmann::json spec;                                      ///< that SPEC as JSON
  std::vector<std::pair<std::string, std::string>> methods; ///< name, one-line summary
};

struct ServerOptions {
  std::string host = "127.0.0.1";  ///< the address to listen on
  int port = 0;                    ///< 0: a free port
  std::size_t max_body = 64 * 1024;
};

class TuneServer {
 public:
  /// Designs the session's SPEC once (its curves are the page's ghost curves): a bad SPEC
  /// throws RequestError here, before anything listens.
  TuneServer(const TuneBackend& backend, TuneSession session, ServerOptions options);
  ~TuneServer();
  TuneServer(const TuneServer&) = delete;
  TuneServer& operator=(const TuneServer&) = delete;

  /// Binds the socket; returns the port.  Throws std::runtime_error when it cannot.
  int bind();
  /// "http://HOST:PORT/" (IPv6 hosts in brackets).
  std::string url() const;
  /// Serves until stop() (from any thread).
  void run();
  /// True once run() listens (stop() before that has no effect).
  bool running() const;
  void stop();

  /// The design response for a SPEC (what POST /api/design answers); throws RequestError.
  nlohmann::json design_response(const nlohmann::json& spec) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The Host header values this server answers to ("127.0.0.1:PORT", "localhost:PORT",
/// "[::1]:PORT" and, for another listening address, "HOST:PORT").
std::vector<std::string> allowed_hosts(const std::string& host, int port);
/// Why a request with these Host and Origin headers (empty: absent) is refused, or "" when it
/// is not: the Host must be one of `allowed`; an Origin, when present, must be "http://" + one
/// of them.
std::string foreign_request(const std::string& host_header, const std::string& origin_header,
                            const std::vector<std::string>& allowed);

}  // namespace twodof::serve
