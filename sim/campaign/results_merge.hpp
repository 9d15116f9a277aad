#pragma once
/// `iinv sim merge`: the results of shards (`--shard k/N`, or MPI ranks) put back together into exactly
/// what a single run writes: trials by index, summaries recomputed from the trial records, and for an
/// equivalence the statistic, interval and verdict recomputed from the merged configurations.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/stats/equivalence.hpp"

namespace iinv::sim {

struct ResultsPart {
  std::string path;  ///< for messages: the shard file, or "rank k"
  nlohmann::json json;
};

struct MergedResults {
  nlohmann::json json;
  std::string error;               ///< non-empty: the parts do not form one run (what is wrong and how to fix it)
  int exit_code = 0;               ///< an equivalence's verdict code (0 equivalent, 1 different, 3 inconclusive)
  std::string summary;             ///< an equivalence's line for people, empty otherwise
  std::optional<Verdict> verdict;  ///< an equivalence's verdict
};

/// Merges parts of one format (iinv-sim-run, -equiv, -arc, -scurve) that share every setting.
MergedResults merge_results(const std::vector<ResultsPart>& parts);

/// This process's results made the whole run's: every rank's `part` merged on rank 0 under mpirun (nullopt
/// on the other ranks), or `part` alone merged (summaries and verdict computed the one way a merge does).
std::optional<MergedResults> combine_ranks(const nlohmann::json& part);

}  // namespace iinv::sim
