#pragma once
/// Generated large reductions for bench/core, shaped like the ones of issue 9: protocols `mission` (A) and
/// `depot` (B) with many agent declarations, some of them arrays of hundreds to thousands of elements,
/// shared resource kinds with `provides`, and skills whose demands have tens to hundreds of minimal covers.
#include <cstdint>
#include <string>

namespace iinv::bench {

struct ReductionShape {
  std::size_t declarations = 30;  // agent declarations of `mission`
  std::size_t arrays = 6;         // of them arrays
  std::size_t elements = 2000;    // array elements of `mission` in all
  std::size_t kinds = 20;         // shared kinds: base kinds and the providers of several of them
  std::size_t skills = 8;         // distinct skills the agents run (so at most this many agent classes)
  std::size_t demanded_lo = 3;    // base kinds a skill demands, drawn in [lo, hi]
  std::size_t demanded_hi = 5;
  std::size_t provided_lo = 2;  // base kinds a provider provides, drawn in [lo, hi]
  std::size_t provided_hi = 3;
  std::size_t depot_declarations = 12;  // agent declarations of `depot`, a third of them arrays
  double supply = 0.6;                  // depot's bodies, as a share of mission's
};

/// A spec with protocols `mission` and `depot` (no claims). Same seed and shape, same text.
std::string reduction_spec(std::uint64_t seed, const ReductionShape& shape);

}  // namespace iinv::bench
