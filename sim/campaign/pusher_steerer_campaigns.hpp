#pragma once
/// The Pusher/Steerer campaigns of the paper (`iinv sim arc`, `iinv sim scurve`) as JSON results: every
/// trial's record, in the format `iinv sim merge` puts back together from shards.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/campaign/campaign.hpp"
#include "sim/experiments/pusher_steerer.hpp"

namespace iinv::sim {

struct PusherSteererRuns {
  std::string protocol;    ///< the two-agent protocol's name, for the results
  std::uint64_t seed = 1;  ///< base seed: trial i runs on trial_seed(seed, i)
  int runs = 5;            ///< runs per case
  unsigned threads = 1;
  Shard shard;  ///< the trials this process runs
  ProgressFactory progress;
};

/// 3 boxes x 4 radii (paper_arc_boxes, paper_arc_radii), `runs` each: degrees before control is lost.
nlohmann::json arc_campaign(const ProtocolBinding& binding, const PusherSteererSettings& settings,
                            const PusherSteererRuns& runs);

/// The S-curve of `radius` with the contact modes restricted to 3-13, 4-12 and 5-11, `runs` each.
nlohmann::json scurve_campaign(const ProtocolBinding& binding, const PusherSteererSettings& settings,
                               const PusherSteererRuns& runs, const ArcBox& box, double radius);

}  // namespace iinv::sim
