#include "random_specs.hpp"

#include <random>
#include <regex>

#include <fmt/format.h>

namespace iinv::testing {

namespace {

class SpecWriter {
 public:
  explicit SpecWriter(std::uint64_t seed) : rng_(seed) {}

  std::string write(bool everyone_on_full) {
    everyone_on_full_ = everyone_on_full;
    resources();
    robots();
    skills();
    for (int p = 0; p < 3; ++p) protocol(p);
    return out_;
  }

 private:
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }

  void resources() {
    resource_count_ = pick(2, 6);
    for (int r = 0; r < resource_count_; ++r) {
      const bool effector = chance(0.35);
      exclusive_.push_back(effector);
      std::string line =
          fmt::format("resource r{} : {}", r, effector ? "effector" : (chance(0.5) ? "sensor" : "state"));
      line += fmt::format(" cost {}", pick(0, 3));
      if (!effector) {
        // Provides point at earlier shared resources (chains), and now and then at a later one (cycles).
        std::vector<std::string> provided;
        for (int q = 0; q < resource_count_; ++q) {
          if (q == r) continue;
          const double p = q < r ? 0.35 : 0.08;
          if (q < r && exclusive_[static_cast<std::size_t>(q)]) continue;
          if (q > r) pending_cycle_.push_back({r, q});
          else if (chance(p)) provided.push_back(fmt::format("r{}", q));
        }
        provides_[r] = provided;
      }
      lines_.push_back(line);
    }
    // A later resource may be exclusive: only shared targets may be provided.
    for (auto [r, q] : pending_cycle_) {
      if (!exclusive_[static_cast<std::size_t>(q)] && chance(0.08)) provides_[r].push_back(fmt::format("r{}", q));
    }
    for (int r = 0; r < resource_count_; ++r) {
      std::string line = lines_[static_cast<std::size_t>(r)];
      if (!provides_[r].empty()) line += " provides " + fmt::format("{}", fmt::join(provides_[r], ", "));
      out_ += line + ";\n";
    }
  }

  void robots() {
    for (int b = 0; b < 3; ++b) {
      std::vector<std::string> items;
      for (int r = 0; r < resource_count_; ++r) {
        if (!chance(0.6)) continue;
        const int n = exclusive_[static_cast<std::size_t>(r)] ? pick(1, 3) : 1;
        items.push_back(n == 1 ? fmt::format("r{}", r) : fmt::format("{} r{}", n, r));
      }
      if (items.empty()) items.push_back("r0");
      out_ += fmt::format("robot R{} has {};\n", b, fmt::join(items, ", "));
    }
    std::vector<std::string> all;
    for (int r = 0; r < resource_count_; ++r) {
      all.push_back(exclusive_[static_cast<std::size_t>(r)] ? fmt::format("16 r{}", r) : fmt::format("r{}", r));
    }
    out_ += fmt::format("robot Full has {};\n", fmt::join(all, ", "));
  }

  void skills() {
    primitive_count_ = pick(2, 4);
    for (int s = 0; s < primitive_count_; ++s) {
      std::vector<std::string> uses;
      for (int r = 0; r < resource_count_; ++r) {
        if (!chance(0.35)) continue;
        const int n = exclusive_[static_cast<std::size_t>(r)] ? pick(1, 2) : 1;
        uses.push_back(n == 1 ? fmt::format("r{}", r) : fmt::format("{} r{}", n, r));
      }
      if (uses.empty()) uses.push_back(fmt::format("r{}", pick(0, resource_count_ - 1)));
      out_ += fmt::format("skill s{} uses {};\n", s, fmt::join(uses, ", "));
    }
    out_ += fmt::format("skill c0 = {};\n", expression(2));
    has_c0_ = true;
  }

  // A primitive skill, or (inside protocols) the composite c0.
  std::string atom() {
    const int s = pick(0, primitive_count_ - 1 + (has_c0_ ? 1 : 0));
    return s >= primitive_count_ ? "c0" : fmt::format("s{}", s);
  }
  std::string predicate() { return fmt::format("s{}", pick(0, primitive_count_ - 1)); }

  std::string expression(int depth) {
    if (depth == 0 || chance(0.3)) return chance(0.1) ? "skip" : atom();
    switch (pick(0, 4)) {
      case 0: return "(" + expression(depth - 1) + " ; " + expression(depth - 1) + ")";
      case 1: return "(" + expression(depth - 1) + " | " + expression(depth - 1) + ")";
      case 2: return "(" + expression(depth - 1) + " until " + (chance(0.5) ? "not " : "") + predicate() + ")";
      case 3: return "(if " + predicate() + " then " + expression(depth - 1) + " else " + expression(depth - 1) + ")";
      default: return "(repeat " + expression(depth - 1) + ")";
    }
  }

  void protocol(int p) {
    out_ += fmt::format("protocol P{} {{\n", p);
    const int agents = pick(1, 3);
    std::vector<std::string> names;
    for (int a = 0; a < agents; ++a) {
      const std::string name = fmt::format("a{}", a);
      const std::string robot = everyone_on_full_ ? "Full" : (chance(0.25) ? "Full" : fmt::format("R{}", pick(0, 2)));
      const int size = chance(0.25) ? pick(2, 3) : 0;
      out_ += fmt::format("  agent {}{} : {} runs {};\n", name, size ? fmt::format("[{}]", size) : "", robot,
                          expression(2));
      if (!size) names.push_back(name);
      else arrays_.push_back(name);
    }
    if (chance(0.3)) out_ += fmt::format("  uses r{};\n", pick(0, resource_count_ - 1));
    if (names.size() >= 2 && chance(0.6))
      out_ += fmt::format("  link {} -> {} : m bits {};\n", names[0], names[1], pick(1, 8));
    if (!names.empty() && chance(0.3))
      out_ += fmt::format("  link {} -> {} : n bits {};\n", names.back(), names.front(), pick(1, 8));
    if (!names.empty() && !arrays_.empty() && chance(0.5)) {
      out_ += fmt::format("  broadcast {} -> {} : b bits {};\n", names[0], arrays_.back(), pick(1, 8));
    }
    arrays_.clear();
    out_ += "}\n";
  }

  std::mt19937_64 rng_;
  std::string out_;
  std::vector<std::string> lines_;
  std::vector<bool> exclusive_;
  std::map<int, std::vector<std::string>> provides_;
  std::vector<std::pair<int, int>> pending_cycle_;
  std::vector<std::string> arrays_;
  int resource_count_ = 0;
  int primitive_count_ = 0;
  bool has_c0_ = false;
  bool everyone_on_full_ = false;
};

}  // namespace

std::string random_spec(std::uint64_t seed) { return SpecWriter(seed).write(false); }

driver::CheckedProgram load_random_spec(std::uint64_t seed) {
  driver::CheckedProgram p = driver::load_text("random.iinv", random_spec(seed));
  if (!p.input_errors()) return p;
  return driver::load_text("random.iinv", SpecWriter(seed).write(true));
}

}  // namespace iinv::testing
