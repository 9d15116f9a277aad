#pragma once
/// Role swapping (back-and-fill, `iinv sim swap`): runs of a two-agent spec protocol carrying a box forward
/// and back on its clocks, as JSON results, and their table for people.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/campaign/box_carriers.hpp"

namespace iinv::sim {

struct SwapRuns {
  std::string protocol;    ///< for the results
  std::uint64_t seed = 1;  ///< base seed: run i on trial_seed(seed, i)
  int runs = 5;
  int legs = 4;           ///< legs per run
  double leg_time = 6.0;  ///< seconds per leg (the programs' leg-over? schedule)
  unsigned threads = 1;
  Shard shard;  ///< the runs this process does
  ProgressFactory progress;
};

/// Every run's legs, control, messages, resources used and signature violations (by run index).
nlohmann::json swap_campaign(const BoxCarriers& carriers, const SwapRuns& runs);

/// One row per run: how far each leg moved the box along the travel axis (+ forward, - back).
std::string swap_table(const nlohmann::json& results);

}  // namespace iinv::sim
