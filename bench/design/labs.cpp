#include "labs.hpp"

#include <algorithm>
#include <random>
#include <sstream>

#include <fmt/format.h>

namespace iinv::bench {

namespace {

class Writer {
 public:
  explicit Writer(std::uint64_t seed) : rng_(seed) {}
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::ostringstream out;

 private:
  std::mt19937_64 rng_;
};

// The task: groups of 1-12 agents on a robot carrying everything, each running two of the skills in
// parallel or in sequence.
void task(Writer& w, const std::vector<std::string>& resources, int skills, int agents) {
  std::string everything;
  for (const std::string& r : resources) everything += fmt::format("{}4 {}", everything.empty() ? "" : ", ", r);
  w.out << "robot Base has " << everything << ";\nprotocol task {\n";
  for (int a = 0, g = 0; a < agents; ++g) {
    const int n = std::min(w.pick(1, 12), agents - a);
    w.out << fmt::format("  agent g{}[{}] : Base runs k{} {} k{};\n", g, n, w.pick(0, skills - 1),
                         w.pick(0, 1) ? "|" : ";", w.pick(0, skills - 1));
    a += n;
  }
  w.out << "}\n";
}

std::string limit_text(const LabSize& size, int shape_limit) {
  const int limit = size.limit > 0 ? size.limit : shape_limit;
  return limit > 0 ? fmt::format(" limit {}", limit) : "";
}

// Resources r0..: a third exclusive effectors, the rest sensors, every third providing the one before it.
std::vector<std::string> mixed_resources(Writer& w, int kinds) {
  std::vector<std::string> names;
  for (int k = 0; k < kinds; ++k) {
    if (k % 3 == 0) w.out << fmt::format("resource r{} : effector;\n", k);
    else if (k % 3 == 2) w.out << fmt::format("resource r{} : sensor provides r{};\n", k, k - 1);
    else w.out << fmt::format("resource r{} : sensor;\n", k);
    names.push_back(fmt::format("r{}", k));
  }
  return names;
}

std::vector<std::vector<std::pair<int, int>>> random_inventories(Writer& w, int types, int kinds) {
  std::vector<std::vector<std::pair<int, int>>> out(static_cast<std::size_t>(types));
  for (auto& inv : out) {
    const int n = w.pick(2, 5);
    for (int i = 0; i < n; ++i) inv.emplace_back(w.pick(1, 2), w.pick(0, kinds - 1));
  }
  return out;
}

void robots(Writer& w, const std::vector<std::vector<std::pair<int, int>>>& inventories,
            const std::vector<std::string>& names) {
  for (std::size_t t = 0; t < inventories.size(); ++t) {
    std::string inv;
    for (const auto& [n, k] : inventories[t]) {
      inv += fmt::format("{}{} {}", inv.empty() ? "" : ", ", n, names[static_cast<std::size_t>(k)]);
    }
    w.out << fmt::format("robot T{} has {};\n", t, inv);
  }
}

void random_skills(Writer& w, int kinds) {
  for (int k = 0; k < 8; ++k) {
    const int a = w.pick(0, kinds - 1);
    const int b = (a + w.pick(1, kinds - 1)) % kinds;
    w.out << fmt::format("skill k{} uses r{}, r{};\n", k, a, b);
  }
}

std::string random_lab(Writer& w, const LabSize& size, bool scarce, bool correlated) {
  const int kinds = std::max(6, size.types * 3 / 2);
  const std::vector<std::string> names = mixed_resources(w, kinds);
  const auto inventories = random_inventories(w, size.types, kinds);
  robots(w, inventories, names);
  random_skills(w, kinds);
  task(w, names, 8, size.agents);
  std::vector<int> price(static_cast<std::size_t>(kinds));
  for (int& p : price) p = w.pick(2, 30);
  w.out << "catalogue lab {\n";
  for (int t = 0; t < size.types; ++t) {
    int cost = w.pick(3, 20);
    if (correlated) {
      double at_part_prices = 0;
      for (const auto& [n, k] : inventories[static_cast<std::size_t>(t)]) {
        at_part_prices += n * price[static_cast<std::size_t>(k)];
      }
      cost = static_cast<int>(at_part_prices * w.uniform(0.7, 1.0)) + w.pick(1, 3);
    }
    int limit = 0;
    if (scarce) {
      const int share = std::max(1, size.agents / size.types);
      limit = w.pick(share, 2 * share);
    } else if (!correlated && t % 4 == 0) {
      limit = w.pick(1, size.agents);
    }
    w.out << fmt::format("  robot T{} cost {}{};\n", t, cost, limit_text(size, limit));
  }
  for (int k = 0; k < kinds; ++k) {
    w.out << fmt::format("  resource r{} cost {};\n", k, price[static_cast<std::size_t>(k)]);
  }
  w.out << "}\n";
  return w.out.str();
}

// Resources drive, arm (exclusive effectors) and sensors s0..: their names.
std::vector<std::string> drive_arm_sensors(Writer& w, int sensors) {
  std::vector<std::string> names = {"drive", "arm"};
  w.out << "resource drive : effector;\nresource arm : effector;\n";
  for (int s = 0; s < sensors; ++s) {
    w.out << fmt::format("resource s{} : sensor;\n", s);
    names.push_back(fmt::format("s{}", s));
  }
  return names;
}

// Eight skills over an arm (one in `arm_one_in`) or the drive, and `lo`-`hi` of the sensors s0...
void sensor_skills(Writer& w, int sensors, int arm_one_in, int lo, int hi) {
  for (int k = 0; k < 8; ++k) {
    std::string uses = w.pick(0, arm_one_in - 1) == 0 ? "arm" : "drive";
    const int n = w.pick(lo, hi);
    for (int i = 0; i < n; ++i) uses += fmt::format(", s{}", w.pick(0, sensors - 1));
    w.out << fmt::format("skill k{} uses {};\n", k, uses);
  }
}

std::string specialists_lab(Writer& w, const LabSize& size) {
  const int sensors = std::max(4, size.types / 2);
  const std::vector<std::string> names = drive_arm_sensors(w, sensors);
  std::vector<int> items(static_cast<std::size_t>(size.types));
  for (int t = 0; t < size.types; ++t) {
    std::string inv = "drive";
    const int n = w.pick(1, 2);
    for (int i = 0; i < n; ++i) inv += fmt::format(", s{}", w.pick(0, sensors - 1));
    const bool arm = w.pick(0, 2) == 0;
    if (arm) inv += ", arm";
    items[static_cast<std::size_t>(t)] = 1 + n + (arm ? 1 : 0);
    w.out << fmt::format("robot T{} has {};\n", t, inv);
  }
  sensor_skills(w, sensors, 3, 1, 2);
  task(w, names, 8, size.agents);
  w.out << "catalogue lab {\n";
  for (int t = 0; t < size.types; ++t) {
    w.out << fmt::format("  robot T{} cost {}{};\n", t, 4 + 3 * items[static_cast<std::size_t>(t)] + w.pick(0, 3),
                         limit_text(size, 0));
  }
  w.out << "  resource arm cost 25;\n";  // drives come only with bodies
  for (int s = 0; s < sensors; ++s) {
    if (w.pick(0, 1) == 0) w.out << fmt::format("  resource s{} cost {};\n", s, w.pick(3, 15));
  }
  w.out << "}\n";
  return w.out.str();
}

std::string substitutes_lab(Writer& w, const LabSize& size) {
  const int basics = std::max(3, size.types / 3);
  std::vector<std::string> names = {"drive"};
  std::vector<std::string> carried;  // what a robot may carry: a basic sensor or one of its providers
  w.out << "resource drive : effector;\n";
  for (int b = 0; b < basics; ++b) {
    w.out << fmt::format(
        "resource b{0} : sensor;\nresource pa{0} : sensor provides b{0};\nresource pb{0} : sensor "
        "provides b{0};\n",
        b);
    for (const char* prefix : {"b", "pa", "pb"}) {
      names.push_back(fmt::format("{}{}", prefix, b));
      carried.push_back(names.back());
    }
  }
  for (int t = 0; t < size.types; ++t) {
    std::string inv = "drive";
    const int n = w.pick(2, 4);
    for (int i = 0; i < n; ++i) {
      inv += ", " + carried[static_cast<std::size_t>(w.pick(0, static_cast<int>(carried.size()) - 1))];
    }
    w.out << fmt::format("robot T{} has {};\n", t, inv);
  }
  for (int k = 0; k < 8; ++k) {
    const int a = w.pick(0, basics - 1);
    const int b = (a + w.pick(1, basics - 1)) % basics;
    w.out << fmt::format("skill k{} uses drive, b{}, b{};\n", k, a, b);
  }
  task(w, names, 8, size.agents);
  w.out << "catalogue lab {\n";
  for (int t = 0; t < size.types; ++t) {
    w.out << fmt::format("  robot T{} cost {}{};\n", t, w.pick(3, 20), limit_text(size, 0));
  }
  for (int b = 0; b < basics; ++b) w.out << fmt::format("  resource b{} cost {};\n", b, w.pick(5, 20));
  w.out << "}\n";
  return w.out.str();
}

// Written after the other shapes, to check the search was not tuned to them: a quarter of the types carry
// a drive, an arm and most sensors at a price near their parts'; the rest are drones (a drive and one
// sensor) at 2-6. Tasks need two or three sensors per agent, so teams trade one all-rounder against
// drones plus parts, and parts cost more than a drone.
std::string fleet_lab(Writer& w, const LabSize& size) {
  const int sensors = std::max(4, size.types / 3);
  const std::vector<std::string> names = drive_arm_sensors(w, sensors);
  const int rounders = std::max(1, size.types / 4);
  std::vector<int> cost(static_cast<std::size_t>(size.types));
  for (int t = 0; t < size.types; ++t) {
    std::string inv = "drive";
    if (t < rounders) {
      inv += ", arm";
      int carried = 0;
      for (int s = 0; s < sensors; ++s) {
        if (w.pick(0, 3) > 0) inv += fmt::format(", s{}", s), ++carried;
      }
      cost[static_cast<std::size_t>(t)] = 10 + 5 * carried + w.pick(-3, 3);
    } else {
      inv += fmt::format(", s{}", w.pick(0, sensors - 1));
      cost[static_cast<std::size_t>(t)] = w.pick(2, 6);
    }
    w.out << fmt::format("robot T{} has {};\n", t, inv);
  }
  sensor_skills(w, sensors, 4, 2, 3);
  task(w, names, 8, size.agents);
  w.out << "catalogue lab {\n";
  for (int t = 0; t < size.types; ++t) {
    w.out << fmt::format("  robot T{} cost {}{};\n", t, cost[static_cast<std::size_t>(t)], limit_text(size, 0));
  }
  w.out << fmt::format("  resource arm cost {};\n", w.pick(20, 30));
  for (int s = 0; s < sensors; ++s) w.out << fmt::format("  resource s{} cost {};\n", s, w.pick(6, 12));
  w.out << "}\n";
  return w.out.str();
}

}  // namespace

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::random: return "random";
    case Shape::specialists: return "specialists";
    case Shape::correlated: return "correlated";
    case Shape::substitutes: return "substitutes";
    case Shape::scarce: return "scarce";
    case Shape::fleet: return "fleet";
  }
  return "?";
}

std::string lab_spec(Shape shape, std::uint64_t seed, const LabSize& size) {
  Writer w(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(shape));
  switch (shape) {
    case Shape::random: return random_lab(w, size, false, false);
    case Shape::specialists: return specialists_lab(w, size);
    case Shape::correlated: return random_lab(w, size, false, true);
    case Shape::substitutes: return substitutes_lab(w, size);
    case Shape::scarce: return random_lab(w, size, true, false);
    case Shape::fleet: return fleet_lab(w, size);
  }
  return {};
}

}  // namespace iinv::bench
