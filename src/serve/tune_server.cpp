// The `twodof tune` server; conventions in twodof/serve/tune_server.hpp.  The only file that
// includes cpp-httplib (Debian's split build: declarations here, the implementation in
// libcpp-httplib.so).
#include "twodof/serve/tune_server.hpp"

#include <httplib.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <list>
#include <mutex>

#include "twodof/control/verdict.hpp"
#include "twodof/report/verdict_report.hpp"
#include "twodof/serve/web_assets.hpp"

namespace twodof::serve {
namespace {

using nlohmann::json;

// "application/json" with a charset: cpp-httplib compresses exactly "application/json"
// (brotli at its slowest quality for a browser), which would cost more than the design.
constexpr const char* kJson = "application/json; charset=utf-8";

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(), kJson);
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, status, {{"error", message}});
}

/// "[json.exception.parse_error.101] parse error at ..." -> "parse error at ..."
std::string json_error_text(const std::string& what) {
  const auto close = what.find("] ");
  return what.rfind("[json.exception", 0) == 0 && close != std::string::npos ? what.substr(close + 2) : what;
}

const char* json_type_name(const json& j) {
  if (j.is_array()) return "an array";
  if (j.is_string()) return "a string";
  if (j.is_number()) return "a number";
  if (j.is_boolean()) return "a boolean";
  if (j.is_null()) return "null";
  return "an object";
}

/// CPU time of the calling thread [ms]: on a loaded machine the wall time (server_ms) includes
/// the waits for a core, this does not.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

std::string stem_of(const std::string& path) {
  const std::string s = std::filesystem::path(path).stem().string();
  return s.empty() ? std::string("spec") : s;
}

}  // namespace

std::vector<std::string> allowed_hosts(const std::string& host, int port) {
  std::string p = ":";  // appended, not "a" + b: GCC 12 warns falsely (-Wrestrict) on the latter
  p += std::to_string(port);
  std::vector<std::string> out = {"127.0.0.1" + p, "localhost" + p, "[::1]" + p};
  const bool wildcard = host == "0.0.0.0" || host == "::" || host.empty();
  const std::string h = host.find(':') != std::string::npos ? "[" + host + "]" : host;
  if (!wildcard && std::find(out.begin(), out.end(), lower(h) + p) == out.end()) out.push_back(lower(h) + p);
  return out;
}

std::string foreign_request(const std::string& host_header, const std::string& origin_header,
                            const std::vector<std::string>& allowed) {
  if (host_header.empty()) return "Host: missing (this server answers only to " + allowed.front() + ")";
  const auto known = [&](const std::string& h) {
    return std::find(allowed.begin(), allowed.end(), lower(h)) != allowed.end();
  };
  if (!known(host_header))
    return "Host: \"" + host_header + "\" is not this server (" + allowed.front() +
           "); refused against DNS rebinding";
  if (!origin_header.empty() &&
      !(lower(origin_header).rfind("http://", 0) == 0 && known(origin_header.substr(7))))
    return "Origin: \"" + origin_header + "\" is not this server's page (http://" + allowed.front() +
           "); cross-site requests are refused";
  return "";
}

struct TuneServer::Impl {
  const TuneBackend& backend;
  TuneSession session;
  ServerOptions options;
  httplib::Server http;
  int port = -1;
  std::vector<std::string> allowed;
  json initial;              // the design response of the SPEC as opened (the ghost curves)
  mutable std::mutex design_mutex;  // one design at a time: backends need not be thread-safe
  // The last responses by their SPEC (a slider dragged back and forth asks for the same
  // designs again; the answer is the same, as everything is deterministic).
  static constexpr std::size_t kCacheSize = 32;
  mutable std::list<std::pair<std::string, json>> cache;
  json cached_design_response(const json& spec) const;

  Impl(const TuneBackend& b, TuneSession s, ServerOptions o)
      : backend(b), session(std::move(s)), options(std::move(o)) {}

  json design_response(const json& spec) const;
  void routes(TuneServer& owner);
  /// A POST whose body is a SPEC: checks it, runs f under the design mutex, maps the errors.
  void post_spec(httplib::Response& res, const httplib::Request& req,
                 const std::function<json(const json&)>& f) const;
};

json TuneServer::Impl::design_response(const json& spec) const {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_ms();
  const TuneDesign d = backend.design(spec);
  json r;
  r["design"] = d.design;
  r["label"] = d.label;
  r["plant"] = d.plant;
  r["units"] = {{"y", d.y_unit}, {"u", d.u_unit}};
  json notes = d.notes;
  try {
    const CurveAxes axes = session_axes(d.horizon, d.run.Ts);
    const TuneCurves c = tune_curves(d.controller, d.P, d.run, axes);
    r["curves"] = curves_json(c, axes);
    r["metrics"] = curve_metrics_json(c);
    r["baseline"] = nullptr;
    if (d.baseline) {
      const auto& [name, ctrl] = *d.baseline;
      // the baseline's verdict as `twodof simulate` judges it (the scenario's Ts and method)
      VerdictOptions o;
      o.Ts = sample_time(ctrl) > 0.0 ? 0.0 : d.run.Ts;
      o.discretization = d.run.discretization;
      const Verdict v = verdict(ctrl, d.P, o);
      const TuneCurves b = tune_curves(ctrl, d.P, d.run, axes);
      r["baseline"] = {{"label", name},
                       {"verdict", report::verdict_json(v)},
                       {"curves", curves_json(b, axes)},
                       {"metrics", curve_metrics_json(b)}};
      for (const std::string& w : v.warnings) notes.push_back(name + ": " + w);
    }
  } catch (const std::invalid_argument& e) {
    throw RequestError(std::string("curves: ") + e.what());
  } catch (const std::domain_error& e) {
    throw RequestError(std::string("curves: ") + e.what());
  }
  r["notes"] = notes;
  r["server_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r["server_cpu_ms"] = thread_cpu_ms() - cpu0;
  return r;
}

json TuneServer::Impl::cached_design_response(const json& spec) const {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_ms();
  const std::string key = spec.dump();
  for (auto it = cache.begin(); it != cache.end(); ++it)
    if (it->first == key) {
      cache.splice(cache.begin(), cache, it);
      json r = it->second;
      r["cached"] = true;
      r["server_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      r["server_cpu_ms"] = thread_cpu_ms() - cpu0;
      return r;
    }
  json r = design_response(spec);
  cache.emplace_front(key, r);
  if (cache.size() > kCacheSize) cache.pop_back();
  r["cached"] = false;
  return r;
}

void TuneServer::Impl::post_spec(httplib::Response& res, const httplib::Request& req,
                                 const std::function<json(const json&)>& f) const {
  const std::string type = lower(req.get_header_value("Content-Type"));
  if (type.rfind("application/json", 0) != 0)
    return send_error(res, 415, "Content-Type: must be application/json, got \"" +
                                    req.get_header_value("Content-Type") + "\"");
  json spec;
  try {
    spec = json::parse(req.body);
  } catch (const json::exception& e) {
    return send_error(res, 400, "request body: not JSON: " + json_error_text(e.what()));
  }
  if (!spec.is_object())
    return send_error(res, 400, std::string("request body: must be a JSON object (the SPEC's "
                                            "tables), got ") + json_type_name(spec));
  try {
    const std::lock_guard<std::mutex> lock(design_mutex);
    const json out = f(spec);
    send_json(res, 200, out);
    if (out.contains("server_ms"))
      res.set_header("Server-Timing", "design;dur=" + std::to_string(out["server_ms"].get<double>()));
  } catch (const RequestError& e) {
    send_error(res, 400, e.what());
  } catch (const std::exception& e) {
    send_error(res, 500, std::string("internal: ") + e.what());
  } catch (...) {
    send_error(res, 500, "internal: unknown failure");
  }
}

void TuneServer::Impl::routes(TuneServer&) {
  // SO_REUSEADDR only: cpp-httplib's default SO_REUSEPORT lets a second server bind the same
  // port, and the kernel would then split the page's requests between the two
  http.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  // no Nagle: an answer is written as headers then body, and the body's last segment would
  // otherwise wait for the page's delayed ACK (up to 40 ms on Linux) on a kept-alive connection
  http.set_tcp_nodelay(true);
  http.set_payload_max_length(options.max_body);
  http.set_read_timeout(5, 0);
  http.set_write_timeout(5, 0);
  http.set_keep_alive_timeout(5);
  http.set_default_headers({{"Cache-Control", "no-store"},
                            {"X-Content-Type-Options", "nosniff"},
                            {"Referrer-Policy", "no-referrer"},
                            {"X-Frame-Options", "DENY"}});
  http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const std::string why = foreign_request(req.get_header_value("Host"), req.get_header_value("Origin"), allowed);
    if (why.empty()) return httplib::Server::HandlerResponse::Unhandled;
    send_error(res, 403, why);
    return httplib::Server::HandlerResponse::Handled;
  });
  http.set_error_handler(httplib::Server::HandlerWithResponse([this](const httplib::Request& req,
                                                                     httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    if (res.status == 413)
      send_error(res, 413, "request body: larger than " + std::to_string(options.max_body / 1024) + " KiB");
    else if (res.status == 404)
      send_error(res, 404, req.path + ": not found (GET /, /api/session; POST /api/design, /api/spec, /api/codegen)");
    else
      send_json(res, res.status, {{"error", "HTTP " + std::to_string(res.status)}});
    return httplib::Server::HandlerResponse::Handled;
  }));
  http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    send_error(res, 500, "internal: unexpected failure");
  });
  const auto asset = [](const httplib::Request& req, httplib::Response& res) {
    const WebAsset* a = find_web_asset(req.path);
    if (!a) return send_error(res, 404, req.path + ": not found");
    res.set_content(std::string(a->body), std::string(a->content_type));
    if (req.path == "/")
      res.set_header("Content-Security-Policy",
                     "default-src 'none'; script-src 'self'; style-src 'self'; connect-src 'self'; "
                     "img-src 'self' data: blob:; base-uri 'none'; form-action 'none'; "
                     "frame-ancestors 'none'");
  };
  http.Get("/", asset);
  http.Get("/tune.js", asset);
  http.Get("/tune.css", asset);
  http.Get("/api/session", [this](const httplib::Request&, httplib::Response& res) {
    json methods = json::array();
    for (const auto& [name, summary] : session.methods) methods.push_back({{"name", name}, {"summary", summary}});
    send_json(res, 200, {{"spec_path", session.spec_path}, {"spec", session.spec},
                         {"methods", methods}, {"initial", initial}});
  });
  http.Post("/api/design", [this](const httplib::Request& req, httplib::Response& res) {
    post_spec(res, req, [this](const json& spec) { return cached_design_response(spec); });
  });
  http.Post("/api/spec", [this](const httplib::Request& req, httplib::Response& res) {
    post_spec(res, req, [this](const json& spec) {
      return json{{"toml", backend.spec_toml(spec)}, {"file", stem_of(session.spec_path) + "_tuned.toml"}};
    });
  });
  http.Post("/api/codegen", [this](const httplib::Request& req, httplib::Response& res) {
    const std::string type = req.has_param("type") ? req.get_param_value("type") : "double";
    if (type != "double" && type != "float" && type != "q31")
      return send_error(res, 400, "type: must be double, float or q31, got \"" + type + "\"");
    post_spec(res, req, [this, &type](const json& spec) {
      json files = json::array();
      for (const auto& [name, text] : backend.c_files(spec, type)) files.push_back({{"name", name}, {"text", text}});
      return json{{"files", files}, {"type", type}};
    });
  });
}

TuneServer::TuneServer(const TuneBackend& backend, TuneSession session, ServerOptions options)
    : impl_(std::make_unique<Impl>(backend, std::move(session), std::move(options))) {
  impl_->initial = impl_->design_response(impl_->session.spec);
  // the opened SPEC's answer is the first one kept: the page asks for it at start (to warm its
  // request path, tune.js) and whenever a knob is dragged back to where it opened
  impl_->cache.emplace_front(impl_->session.spec.dump(), impl_->initial);
  impl_->routes(*this);
}

TuneServer::~TuneServer() { stop(); }

int TuneServer::bind() {
  Impl& m = *impl_;
  if (m.options.port == 0) {
    m.port = m.http.bind_to_any_port(m.options.host);
  } else {
    m.port = m.http.bind_to_port(m.options.host, m.options.port) ? m.options.port : -1;
  }
  if (m.port <= 0)
    throw std::runtime_error("cannot listen on " + m.options.host + ":" + std::to_string(m.options.port) +
                             " (in use, or not an address of this machine; --port 0 picks a free port)");
  m.allowed = allowed_hosts(m.options.host, m.port);
  return m.port;
}

std::string TuneServer::url() const {
  const std::string& h = impl_->options.host;
  const bool wildcard = h == "0.0.0.0" || h == "::" || h.empty();
  const std::string shown = wildcard ? "127.0.0.1" : h.find(':') != std::string::npos ? "[" + h + "]" : h;
  return "http://" + shown + ":" + std::to_string(impl_->port) + "/";
}

bool TuneServer::running() const { return impl_->http.is_running(); }

void TuneServer::run() { impl_->http.listen_after_bind(); }

void TuneServer::stop() {
  if (impl_->http.is_running()) impl_->http.stop();
}

json TuneServer::design_response(const json& spec) const {
  const std::lock_guard<std::mutex> lock(impl_->design_mutex);
  return impl_->design_response(spec);
}

}  // namespace twodof::serve
