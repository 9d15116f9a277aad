// Deciding a program's claims on several threads (src/driver/decide_in_parallel.cpp): the reference for every
// assertion is each claim decided by the prover alone, one after the other, the path every other test of the
// prover exercises; what may differ is only when the work is done.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "codec/certificate_json.hpp"
#include "driver/check.hpp"
#include "driver/decide_in_parallel.hpp"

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

using Results = std::vector<prover::ClaimResult>;

std::vector<const elab::Claim*> claims_of(const CheckedProgram& p) {
  std::vector<const elab::Claim*> out;
  for (const elab::Claim& c : p.model.claims) out.push_back(&c);
  return out;
}

// The reference: each claim decided by the prover alone, one after the other, nothing shared.
Results one_by_one(const CheckedProgram& p, const prover::ProverOptions& options) {
  Results out;
  for (const elab::Claim& c : p.model.claims) {
    out.push_back(prover::decide_claim(p.model.resources, p.model.skills, c, *p.model.side(c.lhs), *p.model.side(c.rhs),
                                       options));
  }
  return out;
}

// On threads from the first claim, whatever the machine's speed.
constexpr ThreadPolicy always_threads{std::chrono::milliseconds(0), std::chrono::microseconds(0)};

Results on_threads(const CheckedProgram& p, const prover::ProverOptions& options, std::size_t jobs) {
  Results out;
  decide_in_parallel(
      p.model, claims_of(p), options, jobs,
      [&](const elab::Claim& c, prover::ClaimResult r) {
        EXPECT_EQ(&c, &p.model.claims[out.size()]);  // in the order written
        out.push_back(std::move(r));
      },
      always_threads);
  return out;
}

void expect_same(const Results& one, const Results& many) {
  ASSERT_EQ(one.size(), many.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    const prover::ClaimResult& a = one[i];
    const prover::ClaimResult& b = many[i];
    SCOPED_TRACE(a.claim.text);
    EXPECT_EQ(a.claim.text, b.claim.text);
    EXPECT_EQ(a.verdict, b.verdict);
    EXPECT_EQ(a.as_written, b.as_written);
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_TRUE(b.kernel.accepted());
    ASSERT_EQ(a.certificate != nullptr, b.certificate != nullptr);
    if (a.certificate) {
      EXPECT_EQ(codec::to_json(*a.certificate), codec::to_json(*b.certificate));
    }
  }
}

CheckedProgram loaded() {
  CheckedProgram p = load_text("parallel.iinv", spec());
  EXPECT_FALSE(p.input_errors());
  EXPECT_EQ(p.model.claims.size(), 40u);  // 4 claims for each of the 10 needs, as written in spec()
  return p;
}

TEST(DecideInParallel, GivesWhatEachClaimAloneGivesInTheirOrder) {
  const CheckedProgram p = loaded();
  const Results reference = one_by_one(p, {});
  expect_same(reference, on_threads(p, {}, 4));
  expect_same(reference, on_threads(p, {}, 2));
}

TEST(DecideInParallel, BudgetsRunOutAlikeOnEveryThread) {
  // The budget is per claim, so a claim runs out after the same nodes whichever thread decides it.
  const CheckedProgram p = loaded();
  prover::ProverOptions small;
  small.budget = 3;
  const Results reference = one_by_one(p, small);
  std::size_t unknown = 0;
  for (const prover::ClaimResult& r : reference) unknown += r.verdict == prover::Verdict::unknown ? 1 : 0;
  EXPECT_GT(unknown, 0u);  // the bound exercises the flagged path, not only the decided one
  expect_same(reference, on_threads(p, small, 3));
}

TEST(DecideInParallel, ReportsOnTheCallingThread) {
  const CheckedProgram p = loaded();
  const std::thread::id caller = std::this_thread::get_id();
  std::size_t reported = 0;
  decide_in_parallel(
      p.model, claims_of(p), {}, 4,
      [&](const elab::Claim&, prover::ClaimResult) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        ++reported;
      },
      always_threads);
  EXPECT_EQ(reported, 40u);
}

TEST(DecideInParallel, AFailingReportStopsTheWorkersAndPropagates) {
  const CheckedProgram p = loaded();
  std::size_t reported = 0;
  EXPECT_THROW(decide_in_parallel(
                   p.model, claims_of(p), {}, 4,
                   [&](const elab::Claim&, prover::ClaimResult) {
                     if (++reported == 3) throw std::runtime_error("the report's disk is full");
                   },
                   always_threads),
               std::runtime_error);
  EXPECT_EQ(reported, 3u);  // no claim is reported after the failure
}

TEST(DecideInParallel, DecideAllWithJobsKeepsItsOneThreadReport) {
  // Through the driver, as `iinv check -j` runs it: the claims so far, this one last, on this thread.
  CheckedProgram one = loaded();
  decide_all(one, {});
  CheckedProgram many = loaded();
  std::size_t reported = 0;
  decide_all(
      many, {},
      [&](const CheckedProgram& program, CheckedClaim& c) {
        EXPECT_EQ(&c, &program.claims.back());
        ++reported;
      },
      4);
  EXPECT_EQ(reported, 40u);
  ASSERT_EQ(one.claims.size(), many.claims.size());
  for (std::size_t i = 0; i < one.claims.size(); ++i) {
    EXPECT_EQ(codec::to_json_with_digests(*one.claims[i].result.certificate),
              codec::to_json_with_digests(*many.claims[i].result.certificate));
  }
}

}  // namespace
}  // namespace iinv::driver
