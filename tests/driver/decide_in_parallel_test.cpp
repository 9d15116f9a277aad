// Deciding a program's claims on several threads (driver::decide_all with jobs, src/driver/decide_in_parallel.cpp):
// the reference for every assertion is the same program decided on one thread, the path every other test
// of the prover exercises; what may differ between the two is only when the work is done.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "codec/certificate_json.hpp"
#include "driver/check.hpp"

namespace iinv::driver {
namespace {

// Claims of every kind of outcome: reductions that hold with and without additions, refutations, `minimal`
// claims (a lower-bound tree each), a skill as a side, a `not`, and one claim whose side is unknown (an
// input error, so the program is not decided) kept out. A set cover of 24 kinds by 36 providers of 2-4 each,
// the covering shape whose searches take LP prices and trees, so every thread runs the LP code.
std::string spec() {
  std::string t;
  std::uint64_t x = 7;
  const auto next = [&](std::uint64_t n) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    return (x >> 33) % n;
  };
  const int kinds = 24;
  for (int k = 0; k < kinds; ++k) t += fmt::format("resource b{} : sensor cost {};\n", k, 3 + next(7));
  for (int p = 0; p < 36; ++p) {
    std::string list;
    const int n = 2 + static_cast<int>(next(3));
    for (int i = 0; i < n; ++i) list += fmt::format("{}b{}", i ? ", " : "", (p * 5 + i * 7) % kinds);
    t += fmt::format("resource p{} : sensor cost {} provides {};\n", p, 2 * n - 1 + next(2 * n + 3), list);
  }
  t += "resource motor : effector;\nskill look uses motor;\nrobot spare has motor;\n";
  t += "protocol base { agent z : spare runs look; }\n";
  for (int c = 0; c < 10; ++c) {
    std::string need;
    for (int k = 0; k < kinds; ++k) {
      if ((k + c) % 3 != 0) need += fmt::format("{}b{}", need.empty() ? "" : ", ", k);
    }
    t += fmt::format("skill s{} uses {};\nrobot kit{} has {};\n", c, need, c, need);
    t += fmt::format("protocol need{} {{ agent a : kit{} runs s{}; }}\n", c, c, c);
    t += fmt::format("claim need{} <= base;\n", c);
    t += fmt::format("claim not need{} <= base + p{}, p{};\n", c, c, c + 1);
    t += fmt::format("claim s{} <= need{};\n", c, c);
    t += fmt::format("claim need{} =0 need{};\n", c, (c + 1) % 10);
  }
  return t;
}

CheckedProgram decided(std::size_t jobs, std::uint64_t budget) {
  CheckedProgram p = load_text("parallel.iinv", spec());
  EXPECT_FALSE(p.input_errors());
  prover::ProverOptions options;
  options.budget = budget;
  decide_all(p, options, {}, jobs);
  return p;
}

void expect_same(const CheckedProgram& one, const CheckedProgram& many) {
  ASSERT_EQ(one.claims.size(), many.claims.size());
  for (std::size_t i = 0; i < one.claims.size(); ++i) {
    const CheckedClaim& a = one.claims[i];
    const CheckedClaim& b = many.claims[i];
    SCOPED_TRACE(a.source->text);
    EXPECT_EQ(a.source->span.begin, b.source->span.begin);  // the order they were written in
    EXPECT_EQ(a.result.verdict, b.result.verdict);
    EXPECT_EQ(a.result.as_written, b.result.as_written);
    EXPECT_EQ(a.result.nodes, b.result.nodes);
    EXPECT_TRUE(b.result.kernel.accepted());
    ASSERT_EQ(a.result.certificate != nullptr, b.result.certificate != nullptr);
    if (a.result.certificate) {
      EXPECT_EQ(codec::to_json_with_digests(*a.result.certificate), codec::to_json_with_digests(*b.result.certificate));
    }
  }
}

TEST(DecideInParallel, GivesTheOneThreadResultsInTheirOrder) {
  const CheckedProgram one = decided(1, prover::default_budget);
  ASSERT_EQ(one.claims.size(), 40u);  // 4 claims for each of the 10 needs, as written in spec()
  expect_same(one, decided(4, prover::default_budget));
  expect_same(one, decided(2, prover::default_budget));
}

TEST(DecideInParallel, BudgetsRunOutAlikeOnEveryThread) {
  // The budget is per claim, so a claim runs out after the same nodes whichever thread decides it.
  const CheckedProgram one = decided(1, 3);
  std::size_t unknown = 0;
  for (const CheckedClaim& c : one.claims) unknown += c.result.verdict == prover::Verdict::unknown ? 1 : 0;
  EXPECT_GT(unknown, 0u);  // the bound exercises the flagged path, not only the decided one
  expect_same(one, decided(3, 3));
}

TEST(DecideInParallel, ReportsOnTheCallingThread) {
  CheckedProgram p = load_text("parallel.iinv", spec());
  const std::thread::id caller = std::this_thread::get_id();
  std::size_t reported = 0;
  decide_all(
      p, {},
      [&](const CheckedProgram& program, CheckedClaim& c) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        EXPECT_EQ(&c, &program.claims.back());  // as on one thread: the claims so far, this one last
        ++reported;
      },
      4);
  EXPECT_EQ(reported, 40u);
}

TEST(DecideInParallel, AFailingReportStopsTheWorkersAndPropagates) {
  CheckedProgram p = load_text("parallel.iinv", spec());
  std::size_t reported = 0;
  EXPECT_THROW(decide_all(
                   p, {},
                   [&](const CheckedProgram&, CheckedClaim&) {
                     if (++reported == 3) throw std::runtime_error("the report's disk is full");
                   },
                   4),
               std::runtime_error);
  EXPECT_EQ(reported, 3u);  // no claim is reported after the failure
}

}  // namespace
}  // namespace iinv::driver
