// The `mems` subcommands through CLI11 in process, with the exit codes of cli/mems/part_options.hpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/mems/part_options.hpp"

namespace {

int run(std::vector<std::string> arguments) {
  CLI::App app("mems");
  iinv::cli::CommonOptions options;
  const iinv::cli::Action action = iinv::cli::register_mems_commands(
      app, options, [](const std::string& name, std::string& error) -> std::optional<std::vector<Eigen::Vector2d>> {
        if (name == "bar") return std::vector<Eigen::Vector2d>{{0, 0}, {4e-3, 0}, {4e-3, 2e-3}, {0, 2e-3}};
        error = "no part named '" + name + "'";
        return std::nullopt;
      });
  std::vector<const char*> argv{"mems"};
  for (const auto& a : arguments) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }
  return action();
}

const std::string parts = std::string(IINV_SOURCE_DIR) + "/specs/parts/";

}  // namespace

TEST(Commands, PlanAndEquilibriaSucceed) {
  const auto picture = std::filesystem::temp_directory_path() / "iinv_mems_plan.svg";
  EXPECT_EQ(run({"plan", "--polygon", parts + "ratchet.json", "-o", picture.string()}), 0);
  EXPECT_TRUE(std::filesystem::exists(picture));
  EXPECT_EQ(run({"equilibria", "--part", "bar", "--device", "gripper", "--format", "json"}), 0);
  EXPECT_EQ(run({"simulate", "--polygon", parts + "ratchet.json", "--cells", "7000", "--trials", "3", "-o",
                 (std::filesystem::temp_directory_path() / "iinv_mems_sim.png").string()}),
            0);
  EXPECT_EQ(run({"sort", "--polygon", parts + "sorting-set.json"}), 0);
  EXPECT_EQ(run({"sort", "--polygon", parts + "sorting-set.json", "--grid", "36", "--format", "json"}), 0);
}

TEST(Commands, SimulateRunsGivenAngles) {
  EXPECT_EQ(run({"simulate", "--polygon", parts + "ratchet.json", "--trials", "2", "--angles", "0,3.0219"}), 0);
  EXPECT_EQ(run({"simulate", "--polygon", parts + "ratchet.json", "--trials", "2", "--angles", "0,nan"}), 2);
  EXPECT_NE(run({"simulate", "--polygon", parts + "ratchet.json", "--angles", "zero"}), 0);
}

TEST(Commands, SortGridOutOfRangeIsAnInputError) {
  EXPECT_NE(run({"sort", "--polygon", parts + "sorting-set.json", "--grid", "-3"}), 0);
  EXPECT_NE(run({"sort", "--polygon", parts + "sorting-set.json", "--grid", "many"}), 0);
}

TEST(Commands, InputErrorsExitWithTwo) {
  EXPECT_EQ(run({"plan", "--part", "nosuch"}), 2);
  EXPECT_EQ(run({"plan", "--polygon", "/nonexistent.json"}), 2);
  EXPECT_EQ(run({"plan"}), 2);
  const auto bad = std::filesystem::temp_directory_path() / "iinv_bad_part.json";
  { std::ofstream(bad) << R"({"polygon": [[0, 0], [1, 1], [1, 0], [0, 1]]})"; }  // self-intersecting
  EXPECT_EQ(run({"plan", "--polygon", bad.string()}), 2);
  { std::ofstream(bad) << R"({"polygon": [[0, 0], [1]]})"; }
  EXPECT_EQ(run({"plan", "--polygon", bad.string()}), 2);
}
