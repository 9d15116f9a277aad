// A program as the front end loads it: its files in reading order, the root first; lookups by position when
// its syntax is kept. Offsets are counted by hand in each test's spec text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "frontend/program.hpp"

namespace iinv::frontend {
namespace {

namespace fs = std::filesystem;

const char* const spec = "resource m : effector;\nskill a uses m;\n";

TEST(FrontendProgram, NameAtAndDeclarationAtFollowTheIndex) {
  LoadOptions options;
  options.keep_syntax = true;
  const Program p = load_text("t.iinv", spec, ".", options);
  ASSERT_FALSE(p.input_errors());
  // "resource m : effector;\n" is 23 bytes; "skill a uses " 13 more: the use of m is at byte 36.
  const index::Occurrence* use = p.name_at(p.root_file, 36);
  ASSERT_NE(use, nullptr);
  EXPECT_EQ(use->name, "m");
  EXPECT_FALSE(use->definition);
  const index::Occurrence* declared = p.declaration_at(p.root_file, 36);
  ASSERT_NE(declared, nullptr);
  // "resource " is 9 bytes: m is declared at bytes 9..10.
  EXPECT_EQ(declared->span.begin, 9U);
  EXPECT_EQ(declared->span.end, 10U);
  // Byte 20 is inside "effector", a keyword, not a name.
  EXPECT_EQ(p.name_at(p.root_file, 20), nullptr);
}

TEST(FrontendProgram, ADeclarationBrokenAfterItsNameIsIndexedWithItsKind) {
  // The catalogue's body does not parse (`cost` needs a number), so it is kept as a broken declaration of
  // kind catalogue named lab: "catalogue " is 10 bytes, so lab is at bytes 10..13.
  LoadOptions options;
  options.keep_syntax = true;
  const Program p = load_text("t.iinv", "catalogue lab { robot r cost ; }\n", ".", options);
  ASSERT_TRUE(p.input_errors());
  const index::Occurrence* lab = p.name_at(p.root_file, 11);
  ASSERT_NE(lab, nullptr);
  EXPECT_EQ(lab->name, "lab");
  EXPECT_TRUE(lab->definition);
  ASSERT_TRUE(lab->kind.has_value());
  EXPECT_EQ(*lab->kind, index::SymbolKind::catalogue);
  EXPECT_EQ(lab->span.begin, 10U);
}

TEST(FrontendProgram, WithoutItsSyntaxAProgramAnswersNoLookups) {
  const Program p = load_text("t.iinv", spec, ".");
  ASSERT_FALSE(p.input_errors());
  EXPECT_TRUE(p.syntax.files.empty());
  EXPECT_EQ(p.name_at(p.root_file, 36), nullptr);
  EXPECT_EQ(p.model.skills.size(), 1U);
}

TEST(FrontendProgram, FilesAreInReadingOrderTheRootFirst) {
  const fs::path dir = fs::temp_directory_path() / "iinv-frontend-program";
  fs::create_directories(dir);
  std::ofstream(dir / "lib.iinv") << "resource m : effector;\n";
  std::ofstream(dir / "root.iinv") << "import \"lib.iinv\";\nskill a uses m;\n";
  const Program p = load(dir / "root.iinv");
  ASSERT_FALSE(p.input_errors());
  ASSERT_EQ(p.files.size(), 2U);
  EXPECT_EQ(p.root_file, p.files.front());
  EXPECT_EQ(p.sources->file(p.files[0]).name(), (dir / "root.iinv").string());
  EXPECT_EQ(fs::path(p.sources->file(p.files[1]).name()).filename(), "lib.iinv");
  fs::remove_all(dir);
}

TEST(FrontendProgram, AnUnreadableRootIsItsProgramsOneFile) {
  const Program p = load(fs::temp_directory_path() / "iinv-no-such-spec.iinv");
  ASSERT_TRUE(p.input_errors());
  EXPECT_EQ(p.diags.items().front().code, "E0100");
  ASSERT_EQ(p.files.size(), 1U);
  EXPECT_EQ(p.root_file, p.files.front());
}

}  // namespace
}  // namespace iinv::frontend
