// The error cases of the shared conformance suite: errors/expected.txt lists, per file, the line (and
// column) of a diagnostic and a word its message must contain. Those expectations are the suite's own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <sstream>

#include "conformance_suite.hpp"
#include "driver/check.hpp"

namespace iinv::conformance {
namespace {

namespace fs = std::filesystem;

struct ExpectedError {
  std::string file;
  unsigned line = 0;
  std::optional<unsigned> column;
  std::string word;
};

// Readable test listings: `errors/misspelt_skill.iinv:3:16 "did you mean"` instead of raw bytes.
void PrintTo(const ExpectedError& e, std::ostream* os) {
  *os << e.file << ':' << e.line;
  if (e.column) *os << ':' << *e.column;
  *os << " \"" << e.word << '"';
}

std::vector<ExpectedError> expected_errors() {
  std::ifstream in(conformance_suite::dir() / "errors" / "expected.txt");
  std::vector<ExpectedError> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    ExpectedError e;
    std::string position;
    fields >> e.file >> position;
    std::getline(fields, e.word);
    e.word.erase(0, e.word.find_first_not_of(' '));
    e.word.erase(e.word.find_last_not_of(' ') + 1);
    const auto colon = position.find(':');
    e.line = static_cast<unsigned>(std::stoul(position.substr(0, colon)));
    if (colon != std::string::npos) e.column = static_cast<unsigned>(std::stoul(position.substr(colon + 1)));
    out.push_back(e);
  }
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

class ErrorCase : public ::testing::TestWithParam<ExpectedError> {};

TEST_P(ErrorCase, DiagnosticAtTheListedPlaceNamesTheWord) {
  const ExpectedError& e = GetParam();
  std::vector<driver::CheckedProgram> programs;
  programs.push_back(driver::load(fs::path(IINV_CONFORMANCE_DIR) / "errors" / e.file));
  const driver::CheckedProgram& p = programs.back();
  ASSERT_TRUE(p.input_errors());
  EXPECT_EQ(driver::exit_code(programs), 2);
  bool found = false;
  std::string seen;
  for (const diag::Diagnostic& d : p.diags.items()) {
    if (d.severity != diag::Severity::error || d.span.file >= p.sources->size()) continue;
    const diag::SourceFile& f = p.sources->file(d.span.file);
    const diag::LineColumn lc = f.line_column(d.span.begin);
    seen += fs::path(f.name()).filename().string() + ":" + std::to_string(lc.line) + ":" + std::to_string(lc.column) +
            ": " + d.message + "\n";
    if (fs::path(f.name()).filename() != e.file || lc.line != e.line) continue;
    if (e.column && lc.column != *e.column) continue;
    if (lower(d.message).find(lower(e.word)) != std::string::npos) found = true;
  }
  EXPECT_TRUE(found) << "expected " << e.file << ":" << e.line << " with \"" << e.word << "\"; got\n" << seen;
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ErrorCase);
INSTANTIATE_TEST_SUITE_P(Shared, ErrorCase, ::testing::ValuesIn(expected_errors()), [](const auto& param_info) {
  std::string n = fs::path(param_info.param.file).stem().string() + "_line" + std::to_string(param_info.param.line);
  std::replace_if(
      n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return n + "_" + std::to_string(param_info.index);
});

}  // namespace
}  // namespace iinv::conformance
