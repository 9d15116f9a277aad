#include "sim/commands/command_io.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>

#include <CLI/CLI.hpp>

#include "sim/runner/ranks.hpp"

namespace iinv::sim {

Shard parse_shard(const std::string& text) {
  Shard shard;
  if (std::sscanf(text.c_str(), "%lu/%lu", &shard.index, &shard.count) != 2 || shard.count == 0 ||
      shard.index >= shard.count)
    throw CLI::ValidationError("--shard", "expected k/N with 0 <= k < N, got '" + text + "'");
  return shard;
}

Shard trial_shard(const std::string& shard_option) {
  const Shard requested = parse_shard(shard_option);
  const Ranks& ranks = Ranks::world();
  if (!ranks.distributed()) return requested;
  if (requested.count != 1) {
    std::cerr << "error: --shard and mpirun both split the trials: give one of them\n";
    throw CLI::RuntimeError(2);
  }
  return {ranks.rank(), ranks.size()};
}

std::optional<MergedResults> results_to_write(const nlohmann::json& part, const std::string& shard_option) {
  if (parse_shard(shard_option).count != 1) {
    MergedResults shard_alone;
    shard_alone.json = part;
    return shard_alone;
  }
  auto merged = combine_ranks(part);
  if (merged && !merged->error.empty()) {
    std::cerr << "error: " << merged->error << "\n";
    throw CLI::RuntimeError(2);
  }
  return merged;
}

void finish(int code) {
  code = Ranks::world().broadcast(code);
  if (code != 0) throw CLI::RuntimeError(code);
}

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

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  const std::filesystem::path temporary = target.string() + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(temporary);
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      std::cerr << "error: cannot write " << path << "\n";
      throw CLI::RuntimeError(2);
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    std::cerr << "error: cannot write " << path << ": " << error.message() << "\n";
    throw CLI::RuntimeError(2);
  }
}

void emit_json(const nlohmann::json& json, const std::string& path) {
  if (path.empty()) std::cout << json.dump(2) << "\n";
  else write_text_atomically(path, json.dump(2) + "\n");
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << path << ": error: cannot open the results file\n";
    throw CLI::RuntimeError(2);
  }
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    std::cerr << path << ": error: not a JSON results file: " << error.what() << "\n";
    throw CLI::RuntimeError(2);
  }
}

}  // namespace iinv::sim
