#pragma once
/// Generated covering problems with `provides` chains for bench/core.
#include <cstdint>
#include <string>

#include "calculus/covering.hpp"

namespace iinv::bench {

/// A covering problem (A's demand groups against B's pools) and the resources it names.
struct CoveringInstance {
  calc::ResourceTable resources;
  calc::CoveringProblem problem;
  std::size_t agents = 0;
};

/// `agents` agents in groups of `group_size` (the last may be smaller) over `kinds` shared kinds chained by
/// `provides`, plus a few effectors; B offers a random part of what A needs. Same seed, same instance.
CoveringInstance covering_instance(std::uint64_t seed, std::size_t agents, std::size_t kinds, std::size_t group_size);

}  // namespace iinv::bench
