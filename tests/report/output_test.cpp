// report::write_atomically: the result appears whole or not at all, and a failure says what failed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "report/output.hpp"

namespace iinv::report {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("iinv-output-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(WriteAtomically, WritesTheWholeTextAndCreatesMissingFolders) {
  const fs::path target = scratch("a/b/result.json");
  ASSERT_EQ(write_atomically(target, "{}\n"), "");
  std::ifstream in(target);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{}\n");
  EXPECT_EQ(entries(target.parent_path()), 1u);  // no temporary file left beside it
  fs::remove_all(target.parent_path().parent_path().parent_path());
}

TEST(WriteAtomically, AFailedRenameReportsTheRenamesErrorAndLeavesNothingBehind) {
  // The target is a non-empty folder: the text is written to the temporary file, then the rename fails
  // (a file cannot replace a folder). The message must carry that error, not the cleanup's.
  const fs::path target = scratch("occupied");
  fs::create_directories(target / "inside");
  const std::string error = write_atomically(target, "text");
  EXPECT_NE(error.find("cannot move the result into"), std::string::npos) << error;
  const std::string rename_error = std::make_error_code(std::errc::is_a_directory).message();
  EXPECT_NE(error.find(rename_error), std::string::npos) << error;
  EXPECT_EQ(entries(target.parent_path()), 1u);  // only the folder: the temporary file was removed
  fs::remove_all(target.parent_path());
}

}  // namespace
}  // namespace iinv::report
