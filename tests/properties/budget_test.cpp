// Exact or flagged: every prover entry point, run with budgets from 1 node upward on random specs
// (random_specs.hpp), either says that it ran out (unknown, best found, capped) or gives exactly the answer
// of brute force over every agent's covers (tests/prover/brute_force.hpp, a second method).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "prover/brute_force.hpp"
#include "random_specs.hpp"

namespace iinv::testing {
namespace {

// Covers listed per demand: all of them, or so few that the lists are grown by pricing (cover_generation.hpp).
rc::Gen<std::size_t> cover_caps() { return rc::gen::element<std::size_t>(1, 2, 4096); }

// Budgets from a single node to more than any of these problems needs, about evenly in log scale.
rc::Gen<std::uint64_t> budgets() {
  return rc::gen::map(rc::gen::inRange<int>(0, 18), [](int k) { return std::uint64_t{1} << k; });
}

// Does `to`'s signature plus `extra` serve `from`? By trying every complete assignment.
bool brute_serves(const calc::ResourceTable& r, const calc::CoveringProblem& p, const calc::ResourceCounts& extra) {
  bool served = false;
  for_each_assignment(p, [&](const calc::Assignment& x) {
    if (!served) served = contains(extra, calc::without_mechanics(r, calc::additions_needed(p, x)));
  });
  return served;
}

struct Sides {
  calc::Protocol from, to;
};

RC_GTEST_PROP(Budgets, LeastAdditionsAreExactOrSayTheyAreNot, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1'000'000);
  const driver::CheckedProgram p = load_random_spec(seed);
  RC_ASSERT(!p.input_errors());
  prover::ProverOptions options;
  options.budget = *budgets();
  options.lp_from_counts = *rc::gen::element<std::size_t>(0, prover::default_lp_from_counts);
  options.cover_cap = *cover_caps();
  const char* names[] = {"P0", "P1", "P2"};
  const calc::Protocol from = *p.model.side(names[seed % 3]);
  const calc::Protocol to = *p.model.side(names[(seed / 3) % 3]);
  const prover::DirectionResult d = prover::least_reduction(p.model.resources, p.model.skills, from, to, options);
  // Over every minimal cover, whatever the prover listed.
  const calc::CoveringProblem full = calc::make_covering_problem(
      p.model.resources, p.model.skills, from, calc::signature(p.model.resources, p.model.skills, to));
  const BruteResult brute = brute_least(p.model.resources, full);
  RC_ASSERT(d.least.searched);
  if (!d.least.complete) {
    RC_ASSERT(d.unknown);  // flagged: exit 3, "best found"
    RC_ASSERT(d.least.lower_bound <= brute.least_cost);
    RC_ASSERT(brute.least_cost <= d.least.value);
    RC_TAG("best found");
    return;
  }
  RC_ASSERT(d.least.value == brute.least_cost);
  RC_ASSERT(d.least.lower_bound == brute.least_cost);
  const std::set<calc::ResourceCounts> found(d.least.least_additions.begin(), d.least.least_additions.end());
  if (d.least.alternatives_capped) {
    RC_ASSERT(std::includes(brute.least_additions.begin(), brute.least_additions.end(), found.begin(), found.end()));
    RC_TAG("capped");
  } else {
    RC_ASSERT(found == brute.least_additions);
    RC_TAG("least");
  }
}

RC_GTEST_PROP(Budgets, VerdictsAreExactOrUnknown, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1'000'000);
  const driver::CheckedProgram p = load_random_spec(seed);
  RC_ASSERT(!p.input_errors());
  const calc::ResourceTable& r = p.model.resources;
  const char* names[] = {"P0", "P1", "P2"};
  const calc::Protocol from = *p.model.side(names[seed % 3]);
  const calc::Protocol to = *p.model.side(names[(seed / 3) % 3]);
  const calc::CoveringProblem problem =
      calc::make_covering_problem(r, p.model.skills, from, calc::signature(r, p.model.skills, to));
  const BruteResult brute = brute_least(r, problem);
  RC_PRE(!brute.least_additions.empty());
  // A claim with one of the least additions, as `minimal`, or with one instance more or fewer.
  const std::vector<calc::ResourceCounts> least(brute.least_additions.begin(), brute.least_additions.end());
  calc::ClaimStatement c;
  c.lhs = from.name;
  c.rhs = to.name;
  c.text = c.lhs + " <= " + c.rhs;
  c.additions = least[*rc::gen::inRange<std::size_t>(0, least.size())];
  c.minimal = *rc::gen::arbitrary<bool>();
  const int change = *rc::gen::inRange(-1, 2);
  if (change < 0 && !c.additions.empty()) {
    const calc::ResourceId id = c.additions.begin()->first;
    if (--c.additions[id] == 0) c.additions.erase(id);
  } else if (change > 0 && r.size() > 0) {
    c.additions[*rc::gen::inRange<calc::ResourceId>(0, static_cast<calc::ResourceId>(r.size()))] += 1;
    c.additions = calc::without_mechanics(r, c.additions);
  }
  const bool bits_ok = calc::match_channels(from.channels, to.channels).unmatched_bits == 0;
  c.bits = 0;
  const bool truth =
      brute_serves(r, problem, c.additions) && bits_ok && (!c.minimal || brute.least_additions.count(c.additions) > 0);
  prover::ProverOptions options;
  options.budget = *budgets();
  options.lp_from_counts = *rc::gen::element<std::size_t>(0, prover::default_lp_from_counts);
  options.cover_cap = *cover_caps();
  const prover::ClaimResult res = prover::decide_claim(r, p.model.skills, c, from, to, options);
  if (res.verdict == prover::Verdict::unknown) {
    RC_ASSERT(res.certificate == nullptr);
    RC_TAG("unknown");
    return;
  }
  RC_ASSERT(res.verdict == (truth ? prover::Verdict::holds : prover::Verdict::refuted));
  RC_ASSERT(res.kernel.accepted());
  RC_ASSERT(res.nodes <= options.budget);
  // R* explains a claim; when it was searched and did not finish, it says so.
  for (const prover::DirectionResult& d : res.directions) {
    if (!d.least.searched || !d.least.complete) continue;
    const calc::CoveringProblem full =
        calc::make_covering_problem(r, p.model.skills, *d.from, calc::signature(r, p.model.skills, *d.to));
    RC_ASSERT(d.least.value == brute_least(r, full).least_cost);
  }
  RC_TAG(truth ? "holds" : "refuted");
}

}  // namespace
// An editor cancels a claim by setting a flag another thread reads at every budget tick: a search then
// gets exactly one tick's nodes (Budget::tick_every) out of its million, and says why it stopped.
TEST(Budgets, ACancelledSearchStopsAtItsNextTick) {
  const std::atomic<bool> cancelled{true};
  prover::Budget budget{1'000'000};
  budget.cancel = &cancelled;
  std::uint64_t spent = 0;
  while (budget.spend()) ++spent;
  EXPECT_EQ(spent, prover::Budget::tick_every);
  EXPECT_TRUE(budget.cancelled);
  EXPECT_STREQ(budget.why(), "cancelled");
  // Without the flag set the same budget runs to its end.
  const std::atomic<bool> running{false};
  prover::Budget full{5000};
  full.cancel = &running;
  spent = 0;
  while (full.spend()) ++spent;
  EXPECT_EQ(spent, 5000u);
  EXPECT_FALSE(full.cancelled);
}

}  // namespace iinv::testing
