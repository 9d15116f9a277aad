#pragma once
// Runs the built `iinv lsp` (IINV_BINARY) as a child process and talks JSON-RPC to it over pipes, as an
// editor does. Every read has a deadline, so a server that hangs fails the test instead of stalling it.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace iinv::test_support {

using nlohmann::json;
using namespace std::chrono_literals;

class LspClient {
 public:
  explicit LspClient(const std::filesystem::path& cwd, std::vector<std::string> args = {"lsp"}) {
    int to_child[2], from_child[2];
    if (pipe(to_child) != 0 || pipe(from_child) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork");
    if (pid_ == 0) {
      dup2(to_child[0], 0);
      dup2(from_child[1], 1);
      close(to_child[1]);
      close(from_child[0]);
      if (chdir(cwd.c_str()) != 0) _exit(127);
      std::vector<char*> argv{const_cast<char*>(IINV_BINARY)};
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(IINV_BINARY, argv.data());
      _exit(127);
    }
    close(to_child[0]);
    close(from_child[1]);
    in_ = to_child[1];
    out_ = from_child[0];
    signal(SIGPIPE, SIG_IGN);  // a test that writes to a server that has exited must see an error, not die
  }

  ~LspClient() {
    close_input();
    if (out_ >= 0) close(out_);
    if (!exited_) {
      if (wait_exit(5s) < 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
      }
    }
  }

  LspClient(const LspClient&) = delete;
  LspClient& operator=(const LspClient&) = delete;

  void send_raw(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = write(in_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }
  void send(const json& message) {
    const std::string body = message.dump();
    send_raw("Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body);
  }
  void notify(const std::string& method, json params) {
    send({{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
  }
  /// Sends a request and waits for its reply; notifications that come first are kept for wait_for().
  json request(const std::string& method, json params, std::chrono::milliseconds timeout = 20s) {
    const int id = next_id_++;
    send({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}});
    return reply(id, timeout);
  }
  json reply(const json& id, std::chrono::milliseconds timeout = 20s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      auto m = next(deadline);
      if (!m) throw std::runtime_error("no reply to request " + id.dump());
      if (m->contains("id") && (*m)["id"] == id && !m->contains("method")) return *m;
      pending_.push_back(std::move(*m));
    }
  }
  /// The next message with this method (a notification, or a request from the server).
  json wait_for(const std::string& method, std::chrono::milliseconds timeout = 20s) {
    for (auto it = pending_.begin(); it != pending_.end(); ++it) {
      if (it->value("method", "") == method) {
        json m = std::move(*it);
        pending_.erase(it);
        return m;
      }
    }
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      auto m = next(deadline);
      if (!m) throw std::runtime_error("no '" + method + "' message");
      if (m->value("method", "") == method) return *m;
      pending_.push_back(std::move(*m));
    }
  }
  /// Any next message, or nullopt when none comes before the deadline or the server closed its output.
  std::optional<json> next(std::chrono::steady_clock::time_point deadline) {
    while (true) {
      if (auto m = take_frame()) return m;
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0 || out_ < 0) return std::nullopt;
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return std::nullopt;
      char buffer[65536];
      const ssize_t n = read(out_, buffer, sizeof buffer);
      if (n <= 0) {
        close(out_);
        out_ = -1;
        return take_frame();
      }
      buffer_.append(buffer, static_cast<std::size_t>(n));
    }
  }

  void initialize(const std::filesystem::path& root, json capabilities = json::object()) {
    json params = {{"processId", nullptr}, {"rootUri", uri(root)}, {"capabilities", std::move(capabilities)}};
    const json r = request("initialize", params);
    if (!r.contains("result")) throw std::runtime_error("initialize failed: " + r.dump());
    notify("initialized", json::object());
  }
  void open(const std::filesystem::path& file, const std::string& text) {
    notify("textDocument/didOpen",
           {{"textDocument", {{"uri", uri(file)}, {"languageId", "iinv"}, {"version", 1}, {"text", text}}}});
  }
  /// Waits for the diagnostics of one document (skipping those of others).
  json diagnostics(const std::filesystem::path& file, std::chrono::milliseconds timeout = 20s) {
    while (true) {
      json m = wait_for("textDocument/publishDiagnostics", timeout);
      if (m["params"]["uri"] == uri(file)) return m["params"]["diagnostics"];
    }
  }

  /// Stops reading the server's output: its next writes find a closed pipe.
  void close_output() {
    if (out_ >= 0) close(out_);
    out_ = -1;
  }
  void close_input() {
    if (in_ >= 0) close(in_);
    in_ = -1;
  }
  /// The server's exit code, or -1 if it is still running at the deadline.
  int wait_exit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      usleep(10000);
    }
    return -1;
  }

  static std::string uri(const std::filesystem::path& p) { return "file://" + p.string(); }

 private:
  std::optional<json> take_frame() {
    const auto header_end = buffer_.find("\r\n\r\n");
    if (header_end == std::string::npos) return std::nullopt;
    const auto at = buffer_.find("Content-Length: ");
    if (at == std::string::npos || at > header_end) throw std::runtime_error("reply without Content-Length");
    const std::size_t length = std::stoul(buffer_.substr(at + 16, header_end - at - 16));
    if (buffer_.size() < header_end + 4 + length) return std::nullopt;
    json m = json::parse(buffer_.substr(header_end + 4, length));
    buffer_.erase(0, header_end + 4 + length);
    return m;
  }

  pid_t pid_ = -1;
  int in_ = -1;
  int out_ = -1;
  bool exited_ = false;
  int next_id_ = 1;
  std::string buffer_;
  std::deque<json> pending_;
};

}  // namespace iinv::test_support
