// The editor's workspace: an edit re-parses only the file it changed, and every load says what a fresh load
// of the same texts says. The counts of files parsed follow from which texts each step changes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "frontend/workspace.hpp"

namespace iinv::frontend {
namespace {

namespace fs = std::filesystem;

/// "file:line:col code" per diagnostic: what a user is told, whichever way the program was loaded.
std::string told(const Program& p) {
  std::ostringstream out;
  for (const diag::Diagnostic& d : p.diags.items()) {
    const diag::SourceFile& file = p.sources->file(d.span.file);
    const diag::LineColumn lc = file.line_column(d.span.begin);
    out << fs::path(file.name()).filename().string() << ':' << lc.line << ':' << lc.column << ' ' << d.code << '\n';
  }
  return out.str();
}

struct Folder {
  fs::path dir = fs::temp_directory_path() /
                 ("iinv-workspace-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  Folder() { fs::create_directories(dir); }
  ~Folder() { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir / name) << text; }
};

const char* const lib = "resource m : effector;\nrobot r has m;\n";

TEST(Workspace, AnEditReparsesOnlyTheFileItChanged) {
  Folder f;
  f.write("lib.iinv", lib);
  const fs::path root = f.dir / "root.iinv";
  Workspace w;
  const Program first = w.load_text(root, "import \"lib.iinv\";\nskill a uses m;\n");
  ASSERT_FALSE(first.input_errors()) << told(first);
  EXPECT_EQ(w.files_parsed(), 2U);  // the root and lib.iinv, both new

  const Program second = w.load_text(root, "import \"lib.iinv\";\nskill a uses m;\nskill b uses m;\n");
  EXPECT_EQ(w.files_parsed(), 1U);  // the root only: lib.iinv's text is as before
  EXPECT_EQ(second.model.skills.size(), 2U);
  ASSERT_EQ(second.syntax.files.size(), 2U);
  EXPECT_EQ(second.syntax.files.front(), first.syntax.files.front());  // lib's very tree, shared

  const Program third = w.load_text(root, "import \"lib.iinv\";\nskill a uses m;\nskill b uses m;\n");
  EXPECT_EQ(w.files_parsed(), 0U);  // nothing changed

  f.write("lib.iinv", std::string(lib) + "resource n : sensor;\n");
  const Program fourth = w.load_text(root, "import \"lib.iinv\";\nskill a uses m;\nskill b uses m;\n");
  EXPECT_EQ(w.files_parsed(), 1U);  // lib.iinv only
  EXPECT_TRUE(fourth.model.resources.find("n").has_value());
}

TEST(Workspace, EveryLoadSaysWhatAFreshLoadSays) {
  Folder f;
  // lib.iinv has a syntax error (a missing ';'), and the root an unknown name: both must be told on every load,
  // the reused file's error included.
  f.write("lib.iinv", "resource m : effector\nrobot r has m;\n");
  const fs::path root = f.dir / "root.iinv";
  const std::string edits[] = {"import \"lib.iinv\";\nskill a uses mm;\n",
                               "import \"lib.iinv\";\nskill a uses mm;\nskill b uses m;\n",
                               "import \"lib.iinv\";\nskill a uses m;\n"};
  Workspace w;
  for (const std::string& text : edits) {
    const Program incremental = w.load_text(root, text);
    const Program fresh = load_text(root.string(), text, f.dir);
    EXPECT_EQ(told(incremental), told(fresh)) << text;
    EXPECT_TRUE(incremental.input_errors());
    EXPECT_EQ(incremental.model.skills.size(), fresh.model.skills.size());
  }
}

TEST(Workspace, AnEarlierProgramKeepsItsTextsAfterLaterEdits) {
  Folder f;
  const fs::path root = f.dir / "root.iinv";
  Workspace w;
  const Program before = w.load_text(root, "resource m : effector;\nskill a uses mm;\n");
  const Program after = w.load_text(root, "resource m : effector;\nskill a uses m;\n");
  EXPECT_FALSE(after.input_errors());
  ASSERT_TRUE(before.input_errors());
  // Its diagnostic still points into the text it was made from, though the workspace has moved on.
  const diag::Diagnostic& d = before.diags.items().front();
  EXPECT_EQ(before.sources->file(d.span.file).text().substr(d.span.begin, d.span.end - d.span.begin), "mm");
  EXPECT_NE(before.root_file, after.root_file);  // the edited root has a new id; the old one is released
  EXPECT_FALSE(after.sources->contains(before.root_file));
}

TEST(Workspace, UnsavedTextsStandInForTheDisk) {
  Folder f;
  f.write("lib.iinv", lib);
  const fs::path root = f.dir / "root.iinv";
  elab::UnsavedFiles unsaved{{fs::weakly_canonical(f.dir / "lib.iinv"), std::string(lib) + "resource n : sensor;\n"}};
  Workspace w;
  const Program p = w.load_text(root, "import \"lib.iinv\";\nskill a uses n;\n", &unsaved);
  EXPECT_FALSE(p.input_errors()) << told(p);
  EXPECT_FALSE(w.load_text(root, "import \"lib.iinv\";\nskill a uses n;\n").diags.items().empty());  // the disk: no n
}

}  // namespace
}  // namespace iinv::frontend
