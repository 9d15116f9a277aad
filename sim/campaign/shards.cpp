#include "sim/campaign/shards.hpp"

#include <cstdio>

#include "sim/runner/ranks.hpp"

namespace iinv::sim {

std::optional<Shard> parse_shard(const std::string& text) {
  Shard shard;
  if (std::sscanf(text.c_str(), "%lu/%lu", &shard.index, &shard.count) != 2 || shard.count == 0 ||
      shard.index >= shard.count)
    return std::nullopt;
  return shard;
}

std::optional<Shard> trial_shard(const Shard& requested, std::string& error) {
  const Ranks& ranks = Ranks::world();
  if (!ranks.distributed()) return requested;
  if (requested.count != 1) {
    error = "--shard and mpirun both split the trials: give one of them";
    return std::nullopt;
  }
  return Shard{ranks.rank(), ranks.size()};
}

std::optional<MergedResults> results_to_write(const nlohmann::json& part, const Shard& requested) {
  if (requested.count != 1) {
    MergedResults shard_alone;
    shard_alone.json = part;
    return shard_alone;
  }
  return combine_ranks(part);
}

}  // namespace iinv::sim
