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
  // Whatever the verdict on 4 trials, the merge must reach the same one (and exit with its code).
  const auto single = iinv(equiv + " -j2 -o single.json");
  ASSERT_EQ(iinv(equiv + " --shard 0/3 -o s0.json").exit_code, 0);
  ASSERT_EQ(iinv(equiv + " --shard 1/3 -o s1.json").exit_code, 0);
  ASSERT_EQ(iinv(equiv + " --shard 2/3 -o s2.json").exit_code, 0);
  // Shards name no verdict: each saw a part of the trials only.
  EXPECT_FALSE(nlohmann::json::parse(slurp(dir_ / "s0.json")).contains("equivalence"));
  const auto merged = iinv("sim merge s2.json s0.json s1.json -o merged.json");
  EXPECT_EQ(merged.exit_code, single.exit_code) << merged.err;
  EXPECT_EQ(slurp(dir_ / "merged.json"), slurp(dir_ / "single.json"));
  const std::string verdict = nlohmann::json::parse(slurp(dir_ / "single.json")).at("equivalence").at("verdict");
  EXPECT_NE(merged.err.find(": " + verdict), std::string::npos) << merged.err;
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

// One trial per side: before, a zero-width bootstrap interval and "equivalent", exit 0. Now below the
// minimum of 36 (docs/simulator.md, "Equivalence verdicts"): inconclusive, exit 3, saying how many.
TEST_F(Cli, TooFewTrialsAreInconclusiveAndSayHowManyAreNeeded) {
  const auto one = iinv("sim equiv " + spec + " local-offline local-offline --scenario couch --trials 1");
  EXPECT_EQ(one.exit_code, 3) << one.err;
  EXPECT_NE(one.err.find("fewer than the 36"), std::string::npos) << one.err;
  EXPECT_NE(one.err.find("--trials 36"), std::string::npos) << one.err;
  EXPECT_EQ(iinv("sim equiv " + spec + " local-offline local-offline --scenario couch --trials x").exit_code, 2);
}

// An offset off the 0.51 m face (|0.3| >= 0.255) is refused before any push runs: no table rows on stdout,
// no results file, exit 2, and the message says which values would do.
TEST_F(Cli, PushOffsetOffTheFaceIsRefusedBeforeAnyPush) {
  const auto off = iinv("sim push --offset 0 0.3 -o push.json");
  EXPECT_EQ(off.exit_code, 2);
  EXPECT_NE(off.err.find("--offset 0.3 is not on the pushed face"), std::string::npos) << off.err;
  EXPECT_NE(off.err.find("|offset| < width / 2 = 0.255 m"), std::string::npos) << off.err;
  EXPECT_EQ(off.out.find("0.000"), std::string::npos) << off.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "push.json"));
}

// Names given on the command line are located there, with "did you mean"; nothing runs.
TEST_F(Cli, UnknownSimNamesAreLocatedWithASuggestion) {
  const auto protocol = iinv("sim run " + spec + " asynch-onlin --scenario couch");
  EXPECT_EQ(protocol.exit_code, 2);
  EXPECT_NE(protocol.err.find("command line:1:"), std::string::npos) << protocol.err;
  EXPECT_NE(protocol.err.find("no protocol named 'asynch-onlin' [E0910]"), std::string::npos) << protocol.err;
  EXPECT_NE(protocol.err.find("did you mean 'asynch-online'?"), std::string::npos) << protocol.err;
  const auto scenario = iinv("sim equiv " + spec + " local-offline synch-online --scenario cuoch");
  EXPECT_EQ(scenario.exit_code, 2);
  EXPECT_NE(scenario.err.find("did you mean 'couch'?"), std::string::npos) << scenario.err;
}

// A skill without behaviour is reported at its declaration (line 2 here), not at 1:1, with a suggestion
// from the simulated skills, for a spec protocol and for the Pusher/Steerer pair alike.
TEST_F(Cli, SkillWithoutBehaviourPointsAtItsDeclaration) {
  write("wiggle.iinv", "import \"" IINV_SOURCE_DIR
                       "/specs/cornell.iinv\";\n"
                       "skill spinn uses translate-motor, rotate-motor;\n"
                       "protocol wobbly { agent r : Lily runs repeat spinn; agent s : Tommy runs repeat steer; "
                       "couple r, s through object; }\n"
                       "scenario quick { trials 1; }\n");
  for (const std::string command :
       {"sim run -f wiggle.iinv wobbly --scenario quick", "sim arc -f wiggle.iinv wobbly"}) {
    const auto run = iinv(command);
    EXPECT_EQ(run.exit_code, 2) << command;
    EXPECT_NE(run.err.find("wiggle.iinv:2:"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("[E0912]"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("did you mean 'spin'?"), std::string::npos) << run.err;
  }
}

#ifdef IINV_MPIEXEC
// Two ranks split the trials (rank k runs shard k/2) and rank 0 merges: the single run's bytes, its exit code.
// Open MPI refuses root unless told twice (containers run CI as root).
TEST_F(Cli, TwoMpiRanksGiveTheSingleRunByteForByte) {
  const auto single = iinv(equiv + " -o single.json");
  const std::string mpiexec =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 '" IINV_MPIEXEC "' -n 2 --oversubscribe";
  const auto ranks = iinv(equiv + " -o mpi.json", mpiexec);
  EXPECT_EQ(ranks.exit_code, single.exit_code) << ranks.err;
  EXPECT_EQ(slurp(dir_ / "mpi.json"), slurp(dir_ / "single.json"));
  // A --shard split and mpirun at once is refused on every rank.
  EXPECT_EQ(iinv(equiv + " --shard 0/2", mpiexec).exit_code, 2);
}
#endif

}  // namespace
