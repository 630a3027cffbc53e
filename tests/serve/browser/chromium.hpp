#pragma once
// tests/serve/browser/chromium.hpp -- Debian's headless Chromium driven by the DevTools protocol
// over a pipe (--remote-debugging-pipe: JSON messages separated by NUL on file descriptors 3 and
// 4; https://chromedevtools.github.io/devtools-protocol/), for the browser test of `twodof tune`.
// No WebSocket, no npm: commands, replies and events are nlohmann::json.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace twodof::testing {

class Chromium {
 public:
  using json = nlohmann::json;

  /// Starts /usr/bin/chromium (TWODOF_CHROMIUM to override) headless with a fresh profile in
  /// `dir`; downloads go to dir/downloads.
  explicit Chromium(const std::filesystem::path& dir) : dir_(dir) {
    std::filesystem::create_directories(dir / "profile");
    std::filesystem::create_directories(dir / "downloads");
    const char* env = std::getenv("TWODOF_CHROMIUM");
    const std::string exe = env && *env ? env : "/usr/bin/chromium";
    int to_child[2], from_child[2];
    if (pipe2(to_child, O_CLOEXEC) != 0 || pipe2(from_child, O_CLOEXEC) != 0) throw std::runtime_error("pipe");
    std::vector<std::string> args = {exe, "--headless=new", "--remote-debugging-pipe", "--no-sandbox",
                                     "--disable-gpu", "--no-first-run", "--no-default-browser-check",
                                     "--disable-extensions", "--disable-background-networking",
                                     "--disable-component-update", "--disable-sync", "--mute-audio",
                                     "--disable-dev-shm-usage", "--window-size=1400,1100",
                                     "--user-data-dir=" + (dir / "profile").string(), "about:blank"};
    const std::string log = (dir / "chromium.log").string();
    pid_ = fork();
    if (pid_ == 0) {
      // fds 3 and 4 are the protocol: move the pipe ends above them first
      const int in = fcntl(to_child[0], F_DUPFD, 10), out = fcntl(from_child[1], F_DUPFD, 10);
      dup2(in, 3);
      dup2(out, 4);
      const int l = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(l, 1);
      dup2(l, 2);
      const int null = open("/dev/null", O_RDONLY);
      dup2(null, 0);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(to_child[0]);
    close(from_child[1]);
    write_fd_ = to_child[1];
    read_fd_ = from_child[0];
    call("Browser.setDownloadBehavior",
         {{"behavior", "allowAndName"}, {"downloadPath", (dir / "downloads").string()}, {"eventsEnabled", true}});
  }

  ~Chromium() {
    if (pid_ > 0) {
      try {
        send("Browser.close", json::object(), "");
      } catch (...) {
      }
      int st = 0;
      for (int i = 0; i < 300 && waitpid(pid_, &st, WNOHANG) == 0; ++i) usleep(10000);
      if (waitpid(pid_, &st, WNOHANG) == 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &st, 0);
      }
    }
    if (write_fd_ >= 0) close(write_fd_);
    if (read_fd_ >= 0) close(read_fd_);
  }

  Chromium(const Chromium&) = delete;
  Chromium& operator=(const Chromium&) = delete;

  /// Where downloads land, each named by its guid (Browser.setDownloadBehavior allowAndName).
  std::filesystem::path downloads() const { return dir_ / "downloads"; }

  /// Sends a command and waits for its reply; throws with the protocol's error.
  json call(const std::string& method, const json& params = json::object(), const std::string& session = "",
            double timeout_s = 60.0) {
    const int id = send(method, params, session);
    const json reply = wait([&](const json& m) { return m.contains("id") && m["id"] == id; }, timeout_s,
                            "the reply to " + method, false);
    if (reply.contains("error")) throw std::runtime_error(method + ": " + reply["error"].dump());
    return reply.value("result", json::object());
  }

  /// Waits for an event (a message without "id") that `match` accepts, looking first at the
  /// ones already received and not yet taken.
  json wait_event(const std::function<bool(const json&)>& match, double timeout_s, const std::string& what) {
    return wait(match, timeout_s, what, true);
  }

  /// Every event received so far (taken or not), in order.
  const std::vector<json>& events() const { return all_events_; }

  /// Opens a new tab at about:blank and attaches to it; returns its session id.
  std::string new_page() {
    const std::string target = call("Target.createTarget", {{"url", "about:blank"}})["targetId"];
    const std::string session = call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}})["sessionId"];
    for (const char* domain : {"Page.enable", "Runtime.enable", "Log.enable"}) call(domain, json::object(), session);
    return session;
  }

  /// Evaluates JavaScript in the page (promises awaited); returns its value; a thrown exception
  /// becomes std::runtime_error with its text.
  json eval(const std::string& session, const std::string& expression, double timeout_s = 60.0) {
    const json r = call("Runtime.evaluate",
                        {{"expression", expression}, {"awaitPromise", true}, {"returnByValue", true}},
                        session, timeout_s);
    if (r.contains("exceptionDetails"))
      throw std::runtime_error("page: " + r["exceptionDetails"].dump().substr(0, 2000));
    return r["result"].value("value", json());
  }

 private:
  int send(const std::string& method, const json& params, const std::string& session) {
    json m = {{"id", ++next_id_}, {"method", method}, {"params", params}};
    if (!session.empty()) m["sessionId"] = session;
    std::string text = m.dump();
    text.push_back('\0');
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(write_fd_, text.data() + done, text.size() - done);
      if (n <= 0) throw std::runtime_error("chromium: the protocol pipe closed (see chromium.log)");
      done += static_cast<std::size_t>(n);
    }
    return next_id_;
  }

  json wait(const std::function<bool(const json&)>& match, double timeout_s, const std::string& what,
            bool event) {
    if (event)
      for (auto it = pending_events_.begin(); it != pending_events_.end(); ++it)
        if (match(*it)) {
          json e = *it;
          pending_events_.erase(it);
          return e;
        }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      // the messages already read first: one read can bring several (a download's begin and
      // its completion), and the pipe has nothing more to say about those read before
      for (std::size_t nul; (nul = buffer_.find('\0')) != std::string::npos;) {
        json m = json::parse(buffer_.substr(0, nul));
        buffer_.erase(0, nul + 1);
        if (!m.contains("id")) all_events_.push_back(m);
        if (m.contains("id") == !event && match(m)) {
          return m;  // what else arrived stays in buffer_ for the next wait
        }
        if (!m.contains("id")) pending_events_.push_back(std::move(m));
      }
      const double left = std::chrono::duration<double, std::milli>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) throw std::runtime_error("chromium: timed out waiting for " + what);
      pollfd p{read_fd_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left) + 1) <= 0) continue;
      char buf[65536];
      const ssize_t n = ::read(read_fd_, buf, sizeof buf);
      if (n <= 0) throw std::runtime_error("chromium: exited while waiting for " + what + " (see chromium.log)");
      buffer_.append(buf, static_cast<std::size_t>(n));
    }
  }

  std::filesystem::path dir_;
  pid_t pid_ = -1;
  int write_fd_ = -1, read_fd_ = -1;
  int next_id_ = 0;
  std::string buffer_;
  std::deque<json> pending_events_;
  std::vector<json> all_events_;
};

}  // namespace twodof::testing
