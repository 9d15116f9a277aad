#include "cli/sim/sim_io.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>

#include "report/output.hpp"
#include "sim/campaign/shards.hpp"
#include "sim/runner/ranks.hpp"

namespace iinv::cli {

void add_shard_option(CLI::App& command, std::string& shard, const std::string& help) {
  command.add_option("--shard", shard, help)
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            return sim::parse_shard(text) ? std::string() : "expected k/N with 0 <= k < N, got '" + text + "'";
          },
          "", ""));
}

sim::Shard requested_shard(const std::string& shard) { return sim::parse_shard(shard).value_or(sim::Shard{}); }

std::optional<sim::Shard> trial_shard(const std::string& shard) {
  std::string error;
  auto trials = sim::trial_shard(requested_shard(shard), error);
  if (!trials) input_error(error);
  return trials;
}

int input_error(const std::string& message) {
  std::cerr << "error: " << message << "\n";
  return 2;
}

void print_diagnostics(const sim::LoadedSpec& spec, const diag::Diagnostics& diags) {
  diag::print_all(std::cerr, *spec.sources, diags, isatty(STDERR_FILENO) != 0);
}

int finish(int code) { return sim::Ranks::world().broadcast(code); }

std::function<void(std::uint64_t)> progress_line(std::uint64_t total, const std::string& what) {
  if (!isatty(STDERR_FILENO)) return {};
  auto start = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  auto lock = std::make_shared<std::mutex>();
  return [start, lock, total, what](std::uint64_t done) {
    std::lock_guard guard(*lock);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - *start).count();
    const double rate = static_cast<double>(done) / std::max(elapsed, 1e-9);
    std::fprintf(stderr, "\r%s: %lu/%lu trials, %.2f/s, %.0f s left   ", what.c_str(), done, total, rate,
                 static_cast<double>(total - done) / rate);
    if (done == total) std::fprintf(stderr, "\n");
  };
}

sim::ProgressFactory progress_lines() {
  return [](std::uint64_t total, const std::string& what) { return progress_line(total, what); };
}

bool write_text_atomically(const std::string& path, const std::string& text) {
  const std::string error = report::write_atomically(path, text);
  if (!error.empty()) std::cerr << "error: " << error << "\n";
  return error.empty();
}

bool emit_json(const nlohmann::json& json, const std::string& path) {
  if (!path.empty()) return write_text_atomically(path, json.dump(2) + "\n");
  std::cout << json.dump(2) << "\n";
  return true;
}

std::optional<nlohmann::json> read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << path << ": error: cannot open the results file\n";
    return std::nullopt;
  }
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    std::cerr << path << ": error: not a JSON results file: " << error.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace iinv::cli
