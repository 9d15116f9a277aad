// `iinv sim` as a campaign uses it: a run split with --shard k/N and put back with `iinv sim merge` is the
// single run, byte for byte (trial i depends only on (seed, i); summaries and the equivalence verdict
// are recomputed from the merged trial records), and a merge of parts that are not one run is refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

using iinv::test_support::Cli;
using iinv::test_support::slurp;

// The bundled couch scenario, cut short: 4 trials of 12 s simulated are enough to exercise merging.
const std::string spec = "-f '" IINV_SOURCE_DIR "/specs/sim/reorientation-sim.iinv'";
const std::string equiv = "sim equiv " + spec + " local-offline local-offline --scenario couch --trials 4";

TEST_F(Cli, ShardsOfAnEquivalenceMergeIntoTheSingleRunByteForByte) {
  ASSERT_EQ(iinv(equiv + " -j2 -o single.json").exit_code, 0);
  ASSERT_EQ(iinv(equiv + " --shard 0/3 -o s0.json").exit_code, 0);
  ASSERT_EQ(iinv(equiv + " --shard 1/3 -o s1.json").exit_code, 0);
  ASSERT_EQ(iinv(equiv + " --shard 2/3 -o s2.json").exit_code, 0);
  // Shards name no verdict: each saw a part of the trials only.
  EXPECT_FALSE(nlohmann::json::parse(slurp(dir_ / "s0.json")).contains("equivalence"));
  const auto merged = iinv("sim merge s2.json s0.json s1.json -o merged.json");
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(slurp(dir_ / "merged.json"), slurp(dir_ / "single.json"));
  EXPECT_NE(merged.err.find("equivalent"), std::string::npos) << merged.err;
}

TEST_F(Cli, ShardsOfARunMergeIntoTheSingleRun) {
  const std::string run = "sim run " + spec + " local-offline --scenario couch --trials 3";
  ASSERT_EQ(iinv(run + " -o single.json").exit_code, 0);
  ASSERT_EQ(iinv(run + " --shard 0/2 -o s0.json").exit_code, 0);
  ASSERT_EQ(iinv(run + " --shard 1/2 -o s1.json").exit_code, 0);
  ASSERT_EQ(iinv("sim merge s0.json s1.json -o merged.json").exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "merged.json"), slurp(dir_ / "single.json"));
}

TEST_F(Cli, MergeRefusesAMissingShardADuplicateAndAnotherRun) {
  ASSERT_EQ(iinv(equiv + " --shard 0/2 -o s0.json").exit_code, 0);
  ASSERT_EQ(iinv(equiv + " --seed 9 --shard 1/2 -o other.json").exit_code, 0);
  const auto missing = iinv("sim merge s0.json -o merged.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("2 of 4 trials present, missing trial 1, 3"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "merged.json"));
  EXPECT_NE(iinv("sim merge s0.json s0.json").err.find("trial 0 is also in another part"), std::string::npos);
  EXPECT_NE(iinv("sim merge s0.json other.json").err.find("'seed' differs"), std::string::npos);
  write("broken.json", "{ not json");
  const auto broken = iinv("sim merge broken.json");
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("broken.json: error: not a JSON results file"), std::string::npos) << broken.err;
}

}  // namespace
