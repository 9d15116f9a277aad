// The calculus cases of the external conformance suite (IINV_CONFORMANCE_DIR). Expected numbers come from
// the suite itself: its claims and its R*/k* comments were decided by an independent brute-force reading of
// docs/language.md §5 and cross-checked with an integer-programming encoding.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "conformance_suite.hpp"
#include "driver/check.hpp"
#include "least_comments.hpp"

namespace iinv::conformance {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> calculus_cases() {
  std::vector<std::string> out;
  if (!conformance_suite::present()) return out;
  for (const auto& e : fs::directory_iterator(conformance_suite::dir() / "calculus")) {
    if (e.path().extension() == ".iinv") out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

NameCounts names_of(const calc::ResourceTable& resources, const calc::ResourceCounts& counts) {
  NameCounts out;
  for (const auto& [id, n] : counts) out[resources[id].name] = n;
  return out;
}

std::string show(const NameCounts& c) {
  std::string out = "{";
  for (const auto& [name, n] : c) out += (out.size() > 1 ? ", " : "") + std::to_string(n) + " x " + name;
  return out + "}";
}

std::uint64_t cost_of(const calc::ResourceTable& resources, const NameCounts& c) {
  std::uint64_t sum = 0;
  for (const auto& [name, n] : c) {
    const auto& r = resources[*resources.find(name)];
    if (r.kind != calc::Kind::mechanics) sum += r.cost * n;
  }
  return sum;
}

class CalculusCase : public ::testing::TestWithParam<std::string> {
 protected:
  fs::path path() const { return conformance_suite::dir() / "calculus" / GetParam(); }
};

TEST_P(CalculusCase, EveryClaimComesOutAsWrittenAndTheKernelAccepts) {
  std::vector<driver::CheckedProgram> programs;
  programs.push_back(driver::load(path()));
  driver::CheckedProgram& program = programs.back();
  ASSERT_FALSE(program.input_errors());
  driver::decide_all(program, prover::ProverOptions{});
  ASSERT_FALSE(program.claims.empty());
  for (const driver::CheckedClaim& c : program.claims) {
    EXPECT_TRUE(c.result.kernel.accepted())
        << c.source->text << ": " << kernel::rejection_name(c.result.kernel.rejection) << " " << c.result.kernel.detail;
    EXPECT_NE(c.result.verdict, prover::Verdict::unknown) << c.source->text;
    EXPECT_TRUE(c.result.as_written) << c.source->text << " came out " << prover::verdict_name(c.result.verdict);
  }
  EXPECT_EQ(driver::exit_code(programs), 0);
}

TEST_P(CalculusCase, LeastAdditionsMatchTheComments) {
  driver::CheckedProgram program = driver::load(path());
  ASSERT_FALSE(program.input_errors());
  const std::vector<LeastComment> comments = parse_least_comments(read_file(path()));
  ASSERT_FALSE(comments.empty()) << "no R* comments found";
  // Each pair is computed once; the comments repeat it above every claim on it.
  std::set<std::pair<std::string, std::string>> seen;
  for (const LeastComment& c : comments) {
    ASSERT_TRUE(c.readable) << "line " << c.line << ": comment not understood";
    if (!seen.insert({c.from, c.to}).second) continue;
    SCOPED_TRACE(c.from + " <= " + c.to + " (line " + std::to_string(c.line) + ")");
    auto from = program.model.side(c.from);
    auto to = program.model.side(c.to);
    ASSERT_TRUE(from && to);
    const prover::DirectionResult d =
        prover::least_reduction(program.model.resources, program.model.skills, *from, *to, prover::ProverOptions{});
    ASSERT_TRUE(d.least.complete);
    EXPECT_EQ(d.least.value, c.cost);
    EXPECT_EQ(d.channels.unmatched_bits, c.added_bits);
    std::set<NameCounts> found;
    for (const calc::ResourceCounts& a : d.least.least_additions) found.insert(names_of(program.model.resources, a));
    const std::size_t expected_total = c.total_count.value_or(c.alternatives.size());
    EXPECT_FALSE(d.least.alternatives_capped);
    EXPECT_EQ(found.size(), expected_total);
    for (const NameCounts& alt : c.alternatives) EXPECT_TRUE(found.count(alt)) << "missing alternative " << show(alt);
    // Every listed alternative must itself cost the least cost (a second reading of the same numbers).
    for (const NameCounts& a : found) EXPECT_EQ(cost_of(program.model.resources, a), c.cost) << show(a);
  }
}

// Without the suite there are no cases: the test below says so rather than passing in silence.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CalculusCase);
TEST(ConformanceSuite, IsPresent) { IINV_SKIP_WITHOUT_CONFORMANCE(); }

INSTANTIATE_TEST_SUITE_P(Shared, CalculusCase, ::testing::ValuesIn(calculus_cases()), [](const auto& param_info) {
  std::string n = fs::path(param_info.param).stem().string();
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
});

}  // namespace
}  // namespace iinv::conformance
