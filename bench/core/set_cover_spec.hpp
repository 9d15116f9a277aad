#pragma once
/// Generated set-cover specs for bench/core: base kinds, resources that each provide a few of them, and a
/// protocol whose agent needs every base kind, so that its demand has more minimal covers than can be listed.
#include <cstdint>
#include <string>
#include <vector>

namespace iinv::bench {

struct SetCoverShape {
  std::size_t kinds = 40;           // base kinds b0.. (sensors, each serving itself)
  std::size_t providers = 60;       // resources p0.., each `provides` some base kinds
  std::size_t per_provider_lo = 3;  // base kinds per provider, drawn in [lo, hi]
  std::size_t per_provider_hi = 3;
  std::size_t supplied = 0;   // providers B's agent carries and uses (its signature: free instances)
  bool second_agent = false;  // a second agent of `need` demands a random half of the kinds
};

/// The spec text, and the sets the integer program of the bench is built from.
struct SetCoverSpec {
  std::string text;
  std::vector<std::uint64_t> kind_cost;
  std::vector<std::uint64_t> provider_cost;
  std::vector<std::vector<std::size_t>> provides;  // provider -> base kinds
  std::vector<std::vector<std::size_t>> demands;   // agent of `need` -> base kinds
  std::vector<std::size_t> supplied;               // providers in B's signature
};

/// Protocols `need` (its agents demand base kinds) and `base` (one agent whose signature holds the supplied
/// providers); claims are the bench's to add. Same seed, same spec.
SetCoverSpec set_cover_spec(std::uint64_t seed, const SetCoverShape& shape);

}  // namespace iinv::bench
