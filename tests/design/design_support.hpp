#pragma once
// Shared by the design tests: random small design instances (seeded) and brute force over team multisets.
#include <random>
#include <string>

#include <fmt/format.h>

#include "design/front.hpp"
#include "design/team_search.hpp"
#include "driver/check.hpp"

namespace iinv::test_support {

/// A random spec: five resources (two exclusive effectors, three sensors, one providing another), three
/// robots with random inventories, a protocol of two or three agents, and a catalogue `lab` of the three
/// robots (random prices and limits) with two parts.
inline std::string random_design_spec(std::mt19937& rng) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::string s =
      "resource m0 : effector;\nresource m1 : effector;\nresource s0 : sensor;\nresource s1 : sensor;\n"
      "resource s2 : sensor provides s1;\n";
  const char* names[] = {"m0", "m1", "s0", "s1", "s2"};
  for (int r = 0; r < 3; ++r) {
    std::string inv;
    for (int k = 0; k < 5; ++k) {
      const int n = pick(0, k < 2 ? 2 : 1);
      if (n > 0) inv += fmt::format("{}{} {}", inv.empty() ? "" : ", ", n, names[k]);
    }
    if (inv.empty()) inv = "m0";
    s += fmt::format("robot R{} has {};\n", r, inv);
  }
  s += "robot Any has 2 m0, 2 m1, s0, s2;\n";
  for (int k = 0; k < 4; ++k) {
    std::string uses;
    for (int j = 0; j < 5; ++j) {
      if (pick(0, 2) == 0) uses += fmt::format("{}{}", uses.empty() ? "" : ", ", names[j]);
    }
    if (uses.empty()) uses = names[k];
    s += fmt::format("skill k{} uses {};\n", k, uses);
  }
  s += "protocol task {\n";
  const int agents = pick(2, 3);
  for (int a = 0; a < agents; ++a) {
    s += fmt::format("  agent a{} : Any runs k{} {} k{};\n", a, pick(0, 3), pick(0, 1) ? "|" : ";", pick(0, 3));
  }
  s += "}\ncatalogue lab {\n";
  for (int r = 0; r < 3; ++r) s += fmt::format("  robot R{} cost {} limit {};\n", r, pick(1, 9), pick(1, 3));
  s += fmt::format("  resource {} cost {};\n  resource {} cost {};\n", names[pick(0, 1)], pick(1, 6), names[pick(2, 4)],
                   pick(1, 6));
  s += "}\n";
  return s;
}

/// Every serving team within the limits and body bounds as (cost, bits, bodies), its least additions by
/// the prover, in enumeration order (one entry per team, so equal entries are ties).
inline std::vector<elab::FrontPoint> brute_force_teams(const design::TeamProblem& p) {
  std::vector<elab::FrontPoint> all;
  design::Team t(p.types.size(), 0);
  prover::Budget budget;
  budget.nodes_left = 100'000'000;
  std::function<void(std::size_t)> visit = [&](std::size_t r) {
    if (r == t.size()) {
      const std::uint64_t b = design::TeamProblem::bodies(t);
      if (b < p.min_bodies || b > p.max_bodies) return;
      const design::TeamEvaluation e = design::evaluate_team(p, t, budget);
      if (e.cost < p.no_team_cost) all.push_back({e.cost, p.task_bits, b});
      return;
    }
    for (std::uint64_t n = 0; n <= p.types[r].limit; ++n) {
      t[r] = n;
      visit(r + 1);
    }
    t[r] = 0;
  };
  visit(0);
  return all;
}

/// The front by brute force: every team within the limits and body bounds, its least additions by the
/// prover, then the points no other beats. (cost, bits, bodies) sorted.
inline std::vector<elab::FrontPoint> brute_force_front(const design::TeamProblem& p) {
  const std::vector<elab::FrontPoint> all = brute_force_teams(p);
  std::vector<elab::FrontPoint> front;
  for (const elab::FrontPoint& a : all) {
    bool beaten = false;
    for (const elab::FrontPoint& b : all) {
      const bool weakly = b.cost <= a.cost && b.bits <= a.bits && b.bodies <= a.bodies;
      if (weakly && !(b == a)) beaten = true;
    }
    if (!beaten && std::find(front.begin(), front.end(), a) == front.end()) front.push_back(a);
  }
  std::sort(front.begin(), front.end(), [](const elab::FrontPoint& a, const elab::FrontPoint& b) {
    return std::tie(a.cost, a.bits, a.bodies) < std::tie(b.cost, b.bits, b.bodies);
  });
  return front;
}

}  // namespace iinv::test_support
