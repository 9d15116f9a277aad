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

/// The shape of a generated instance. Shared kinds stand in `levels` levels; each kind above the first
/// provides one or two kinds of the level below, so a demand for a bottom kind can be served by itself or by
/// any of the kinds above it (chains `levels` long), and costlier providers serve more at once.
struct InstanceShape {
  std::size_t agents = 8;
  std::size_t kinds = 8;       // shared kinds
  std::size_t levels = 2;      // length of the longest `provides` chain
  std::size_t group_size = 2;  // identical agents per group, at most (drawn from 1 to it when `mixed_groups`)
  bool mixed_groups = false;
  std::size_t demanded = 3;           // shared kinds demanded per agent, at most
  std::size_t offered_per_agent = 1;  // B's instances per agent of A, spread over the kinds
  /// Demands are drawn again (up to 64 times) until they have this many minimal covers: keeps the number of
  /// choices per agent, and so the brute force's work, in a known band.
  std::size_t min_covers = 1;
  std::size_t max_covers = 4096;
};

/// A random instance of `shape`, with a few exclusive effectors besides the shared kinds. Same seed, same
/// instance.
CoveringInstance covering_instance(std::uint64_t seed, const InstanceShape& shape);

}  // namespace iinv::bench
