// Every spec of the repository and of the external conformance suite (where it exists), formatted: the
// layout is a fixed point, and the formatted program has the same diagnostics, verdicts and certificates
// (the certificate states both sides' demands and the resource table, so equal certificates mean an equal
// model). The originals are the reference: nothing here is computed by the formatter alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "codec/certificate_json.hpp"
#include "conformance_suite.hpp"
#include "driver/check.hpp"
#include "format_fixture.hpp"

namespace iinv::format::testing {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool has_syntax_error(const driver::CheckedProgram& p, const fs::path& file) {
  for (const diag::Diagnostic& d : p.diags.items()) {
    if (d.code.starts_with("E000") && p.sources->file(d.span.file).name() == file.string()) return true;
  }
  return false;
}

// What a program comes to, with every span and source digest left out.
std::vector<std::string> outcome(const fs::path& file) {
  driver::CheckedProgram p = driver::load(file);
  driver::decide_all(p, prover::ProverOptions{});
  std::vector<std::string> out;
  // Codes only: a message may name the file, and the copy lives elsewhere.
  for (const diag::Diagnostic& d : p.diags.items()) out.push_back(d.code);
  for (const driver::CheckedClaim& c : p.claims) {
    out.push_back(std::to_string(static_cast<int>(c.result.verdict)) + (c.result.as_written ? " as written" : ""));
    if (c.result.certificate) out.push_back(codec::to_json(*c.result.certificate).dump());
  }
  return out;
}

// Copies `tree`, formats each copy in place, and compares every file's outcome with the original's.
// Returns how many claims were compared, so that a test can require that the comparison saw some.
std::size_t check_tree(const fs::path& tree) {
  // One folder per process and tree: ctest runs the cases of this file side by side, and two trees share
  // the name `specs`.
  static int trees = 0;
  const fs::path copy =
      fs::temp_directory_path() / ("iinv-fmt-" + std::to_string(::getpid()) + "-" + std::to_string(trees++));
  fs::remove_all(copy);
  fs::copy(tree, copy, fs::copy_options::recursive);
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(copy)) {
    if (e.path().extension() == ".iinv") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_FALSE(files.empty()) << tree;
  for (const fs::path& f : files) {
    const std::optional<std::string> once = fmt(slurp(f));
    const driver::CheckedProgram original = driver::load(tree / fs::relative(f, copy));
    EXPECT_EQ(once.has_value(), !has_syntax_error(original, tree / fs::relative(f, copy))) << f;
    if (!once) continue;
    EXPECT_EQ(fmt(*once), *once) << f << ": formatting the layout again changes it";
    std::ofstream(f, std::ios::binary) << *once;
  }
  std::size_t claims = 0;
  for (const fs::path& f : files) {
    const std::vector<std::string> original = outcome(tree / fs::relative(f, copy));
    EXPECT_EQ(outcome(f), original) << f;
    claims += static_cast<std::size_t>(
        std::count_if(original.begin(), original.end(), [](const std::string& s) { return s.starts_with("{"); }));
  }
  fs::remove_all(copy);
  return claims;
}

TEST(FormatCorpus, BundledSpecsKeepTheirModelsAndVerdicts) {
  EXPECT_GT(check_tree(fs::path(IINV_SOURCE_DIR) / "specs"), 20u);  // the bundled specs state 25+ claims
}

TEST(FormatCorpus, BundledSpecsAreInTheLayout) {
  for (const auto& e : fs::recursive_directory_iterator(fs::path(IINV_SOURCE_DIR) / "specs")) {
    if (e.path().extension() != ".iinv") continue;
    const std::string text = slurp(e.path());
    EXPECT_EQ(fmt(text), text) << e.path() << ": run `iinv fmt specs`";
  }
}

TEST(FormatCorpus, GoldenSpecsKeepTheirDiagnostics) { check_tree(fs::path(IINV_SOURCE_DIR) / "tests" / "specs"); }

TEST(FormatCorpus, ConformanceSuiteKeepsItsVerdictsAndErrors) {
  IINV_SKIP_WITHOUT_CONFORMANCE();
  const fs::path suite = conformance_suite::dir();
  EXPECT_GT(check_tree(suite / "calculus"), 24u);  // 24 cases, most with several claims
  check_tree(suite / "errors");
}

}  // namespace
}  // namespace iinv::format::testing
