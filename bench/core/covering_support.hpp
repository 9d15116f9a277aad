#pragma once
/// What the covering benchmarks share: a clock, the prover's least cost on an instance, and the abort
/// that stops a run whose methods disagree.
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "instances.hpp"
#include "prover/search.hpp"

namespace iinv::bench {

using Clock = std::chrono::steady_clock;

inline double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

inline prover::Optimum least_of(const CoveringInstance& in, std::uint64_t nodes = 20'000'000,
                                std::size_t alternatives = 16, std::uint64_t* nodes_used = nullptr) {
  prover::Budget budget{nodes};
  prover::Optimum o = prover::minimize(in.resources, in.problem, calc::Measure{{}, false}, budget, alternatives);
  if (nodes_used) *nodes_used = budget.nodes_used;
  return o;
}

[[noreturn]] inline void disagree(const std::string& what) {
  std::cerr << "DIFFERENT ANSWERS: " << what << "\n";
  std::abort();
}

}  // namespace iinv::bench
