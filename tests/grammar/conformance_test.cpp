// Every file of the shared conformance suite is valid syntax: calculus/ must check, errors/ carries only
// meaning errors (elab's), so neither may produce a syntax diagnostic.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "conformance_suite.hpp"
#include "test_support.hpp"

namespace iinv::grammar::testing {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> iinv_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".iinv") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Conformance, CalculusFilesParseWithoutDiagnostics) {
  IINV_SKIP_WITHOUT_CONFORMANCE();
  const auto files = iinv_files(conformance_suite::dir() / "calculus");
  ASSERT_EQ(files.size(), 24u);  // case-501 ... case-524
  for (const auto& file : files) {
    const std::string text = read(file);
    auto p = parse_text(text, file.filename().string());
    EXPECT_EQ(p->messages(), "") << file;
    // Every statement of these files starts a line with its keyword and none spans lines, so counting
    // such lines is an independent count of the declarations.
    std::size_t statements = 0;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      for (const char* kw : {"resource ", "robot ", "skill ", "protocol ", "claim "}) {
        if (line.rfind(kw, 0) == 0) ++statements;
      }
    }
    EXPECT_EQ(p->file.declarations.size(), statements) << file;
  }
}

TEST(Conformance, ErrorFilesHaveNoSyntaxErrors) {
  IINV_SKIP_WITHOUT_CONFORMANCE();
  const auto files = iinv_files(conformance_suite::dir() / "errors");
  ASSERT_GE(files.size(), 10u);
  for (const auto& file : files) {
    auto p = parse_text(read(file), file.filename().string());
    EXPECT_EQ(p->messages(), "") << file;
    EXPECT_FALSE(p->file.declarations.empty()) << file;
  }
}

TEST(Conformance, UnknownKindIsKeptWithItsColumn) {
  IINV_SKIP_WITHOUT_CONFORMANCE();
  // errors/expected.txt: unknown_kind.iinv 1:18 — the kind's span must start there for elab's caret.
  auto p = parse_text(read(conformance_suite::dir() / "errors" / "unknown_kind.iinv"));
  const auto& r = p->get<ast::ResourceDecl>(0);
  EXPECT_EQ(r.kind.span.begin, 17u);  // 0-based offset of column 18
  EXPECT_EQ(p->text(r.kind.span), "effecter");
}

TEST(Conformance, MisspeltSkillSpanForDidYouMean) {
  IINV_SKIP_WITHOUT_CONFORMANCE();
  // errors/expected.txt: misspelt_skill.iinv 3:16 — the skill name inside the program.
  auto p = parse_text(read(conformance_suite::dir() / "errors" / "misspelt_skill.iinv"));
  const auto& pusher = p->get<ast::SkillDecl>(2);
  const auto lc = p->sources.file(p->id).line_column(pusher.body->children[0].name.span.begin);
  EXPECT_EQ(lc.line, 3u);
  EXPECT_EQ(lc.column, 16u);
  EXPECT_EQ(p->text(pusher.body->children[0].name.span), "prim-psuh");
}

}  // namespace
}  // namespace iinv::grammar::testing
