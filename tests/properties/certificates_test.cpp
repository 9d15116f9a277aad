// Properties of the prover and the kernel on random specs (random_specs.hpp): every certificate the
// prover emits is accepted, every mutated one is rejected, the least cost is what brute force over every
// agent's covers finds (tests/prover/brute_force.hpp, a second method), and the covering bound never
// exceeds the cheapest completion of a partial assignment.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdlib>

#include "codec/certificate_json.hpp"
#include "prover/brute_force.hpp"
#include "random_specs.hpp"

namespace iinv::testing {
namespace {

using nlohmann::json;

const bool seeded = [] { return setenv("RC_PARAMS", "seed=20240611 max_success=150", 0) == 0; }();

struct Pair {
  calc::Protocol from, to;
};

std::vector<Pair> pairs(const driver::CheckedProgram& p) {
  std::vector<Pair> out;
  for (const char* a : {"P0", "P1", "P2"}) {
    for (const char* b : {"P0", "P1", "P2"}) out.push_back({*p.model.side(a), *p.model.side(b)});
  }
  return out;
}

// Claims of every relation on a pair, some expected to hold and some to fail.
std::vector<calc::ClaimStatement> claims_on(const driver::CheckedProgram& p, const Pair& pair) {
  const prover::DirectionResult least =
      prover::least_reduction(p.model.resources, p.model.skills, pair.from, pair.to, prover::ProverOptions{});
  std::vector<calc::ClaimStatement> out;
  calc::ClaimStatement base;
  base.lhs = pair.from.name;
  base.rhs = pair.to.name;
  base.text = base.lhs + " <= " + base.rhs;
  out.push_back(base);
  if (!least.least.least_additions.empty()) {
    calc::ClaimStatement with_least = base;
    with_least.additions = least.least.least_additions.front();
    with_least.minimal = true;
    out.push_back(with_least);
    // One instance fewer than a least addition: refuted, or not minimal when that item was free.
    if (!with_least.additions.empty()) {
      calc::ClaimStatement fewer = with_least;
      auto it = fewer.additions.begin();
      if (--it->second == 0) fewer.additions.erase(it);
      out.push_back(fewer);
    }
    // More than least: holds but is not minimal (unless the extra item is free and already needed).
    calc::ClaimStatement more = with_least;
    more.additions[0] += 1;
    out.push_back(more);
  }
  calc::ClaimStatement eq = base;
  eq.relation = calc::Relation::equivalent;
  eq.bits = least.channels.unmatched_bits;
  out.push_back(eq);
  calc::ClaimStatement tight = base;
  tight.relation = calc::Relation::reduced_by;
  tight.bits = 0;
  out.push_back(tight);
  return out;
}

template <typename F>
void for_each_decided_claim(std::uint64_t seed, F f) {
  const driver::CheckedProgram p = load_random_spec(seed);
  RC_ASSERT(!p.input_errors());
  // Three of the nine ordered pairs per spec keep the suite quick; over all seeds every pair comes up.
  // Odd seeds force the LP relaxation as the price source (lp_from_counts = 0), even seeds keep the
  // default, which on these small problems is the subgradient ascent: both kinds of leaf prices come up.
  prover::ProverOptions options;
  if (seed % 2 == 1) options.lp_from_counts = 0;
  const std::vector<Pair> all = pairs(p);
  for (std::size_t k = 0; k < 3; ++k) {
    const Pair& pair = all[(seed / (k + 1) + k * 4) % all.size()];
    for (const calc::ClaimStatement& c : claims_on(p, pair)) {
      const auto lhs = *p.model.side(c.lhs);
      const auto rhs = *p.model.side(c.rhs);
      const prover::ClaimResult r = prover::decide_claim(p.model.resources, p.model.skills, c, lhs, rhs, options);
      if (r.verdict == prover::Verdict::unknown) continue;
      f(p, r);
    }
  }
}

kernel::KernelResult check_json(const json& j) {
  auto read = codec::certificate_from_json(j);
  if (std::holds_alternative<std::string>(read)) return {kernel::Rejection::malformed, std::get<std::string>(read)};
  return kernel::check_certificate(std::get<kernel::Certificate>(read));
}

json* first_leaf(json& node) {
  while (!node.contains("bound")) {
    if (!node.contains("children") || node["children"].empty()) return nullptr;
    return first_leaf(node["children"][0]["node"]);
  }
  return &node;
}

// The first leaf that carries prices, depth first.
json* priced_leaf(json& node) {
  if (node.contains("bound")) return node.contains("prices") ? &node : nullptr;
  if (!node.contains("children")) return nullptr;
  for (json& child : node["children"]) {
    if (json* leaf = priced_leaf(child["node"])) return leaf;
  }
  return nullptr;
}

json* first_tree(json& direction) {
  for (const char* key : {"infeasible", "no_cheaper"}) {
    if (direction.contains(key)) return &direction[key]["tree"];
  }
  return nullptr;
}

RC_GTEST_PROP(Certificates, EveryEmittedCertificateIsAccepted, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1'000'000);
  std::size_t decided = 0;
  for_each_decided_claim(seed, [&](const driver::CheckedProgram&, const prover::ClaimResult& r) {
    ++decided;
    RC_ASSERT(r.certificate != nullptr);
    RC_ASSERT(r.kernel.accepted());
    // The saved form (JSON) is accepted too: what `iinv verify` reads.
    RC_ASSERT(check_json(codec::to_json(*r.certificate)).accepted());
  });
  RC_TAG(decided > 0 ? "decided" : "none decided");
}

RC_GTEST_PROP(Certificates, EveryMutatedCertificateIsRejected, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1'000'000);
  using kernel::Rejection;
  for_each_decided_claim(seed, [&](const driver::CheckedProgram& p, const prover::ClaimResult& r) {
    const json original = codec::to_json(*r.certificate);
    {
      json m = original;
      m["verdict"] = m["verdict"] == "holds" ? "refuted" : "holds";
      RC_ASSERT(check_json(m).rejection == Rejection::verdict_wrong);
    }
    {
      json m = original;
      m["directions"][0]["channels"]["unmatched_bits"] =
          m["directions"][0]["channels"]["unmatched_bits"].get<std::uint64_t>() + 1;
      RC_ASSERT(check_json(m).rejection == Rejection::channel_invalid);
    }
    if (!original["directions"][0]["groups"].empty()) {
      json m = original;
      m["directions"][0]["groups"][0]["count"] = m["directions"][0]["groups"][0]["count"].get<std::uint64_t>() + 1;
      RC_ASSERT(check_json(m).rejection == Rejection::demand_mismatch);
    }
    if (original["directions"][0].contains("installation") && !original["directions"][0]["installation"].empty()) {
      json m = original;
      json& first = m["directions"][0]["installation"][0][0];
      first = first.get<std::uint64_t>() + 1;
      RC_ASSERT(check_json(m).rejection == Rejection::installation_invalid);
    }
    json with_tree = original;
    if (json* tree = first_tree(with_tree["directions"][0])) {
      json leafed = with_tree;
      json* leaf = first_leaf(*first_tree(leafed["directions"][0]));
      RC_ASSERT(leaf != nullptr);
      (*leaf)["bound"] = (*leaf)["bound"].get<std::uint64_t>() + 1;
      RC_ASSERT(check_json(leafed).rejection == Rejection::bound_false);
      // The prover keeps a leaf's prices only when counting alone falls short, so without them it fails.
      json unpriced = with_tree;
      if (json* priced = priced_leaf(*first_tree(unpriced["directions"][0]))) {
        priced->erase("prices");
        RC_ASSERT(check_json(unpriced).rejection == Rejection::bound_false);
      }
      if (tree->contains("children")) {
        json dropped = with_tree;
        (*first_tree(dropped["directions"][0]))["children"].erase((*tree)["children"].size() - 1);
        RC_ASSERT(check_json(dropped).rejection == Rejection::tree_incomplete);
      }
    }
    // An agent of the first side whose demand is not empty now runs `skip`: its demand changed.
    const kernel::Certificate& cert = *r.certificate;
    const calc::Protocol* from = cert.protocol(cert.directions[0].from);
    for (std::size_t i = 0; i < from->agents.size(); ++i) {
      const calc::Agent& a = from->agents[i];
      if (calc::peak_demand(cert.resources, cert.skills, a.program, a.inventory).units.empty()) continue;
      json m = original;
      for (json& proto : m["protocols"]) {
        if (proto["name"] == from->name) proto["agents"][i]["program"] = json{{"op", "skip"}};
      }
      RC_ASSERT(!check_json(m).accepted());
      break;
    }
    (void)p;
  });
}

// Both price sources: the subgradient ascent the random specs' small problems get by default, and the
// LP relaxation, forced on with lp_from_counts = 0.
RC_GTEST_PROP(Prover, LeastCostIsWhatBruteForceFinds, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1'000'000);
  const driver::CheckedProgram p = load_random_spec(seed);
  RC_ASSERT(!p.input_errors());
  prover::ProverOptions options;
  options.lp_from_counts = *rc::gen::element<std::size_t>(0, prover::default_lp_from_counts);
  for (const Pair& pair : pairs(p)) {
    const prover::DirectionResult d =
        prover::least_reduction(p.model.resources, p.model.skills, pair.from, pair.to, options);
    RC_ASSERT(d.least.complete);
    const BruteResult brute = brute_least(p.model.resources, d.problem);
    RC_ASSERT(d.least.value == brute.least_cost);
    if (!d.least.alternatives_capped) {
      const std::set<calc::ResourceCounts> found(d.least.least_additions.begin(), d.least.least_additions.end());
      RC_ASSERT(found == brute.least_additions);
    }
  }
}

RC_GTEST_PROP(Covering, BoundNeverExceedsTheCheapestCompletion, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1'000'000);
  const driver::CheckedProgram p = load_random_spec(seed);
  RC_ASSERT(!p.input_errors());
  const auto all = pairs(p);
  const Pair& pair = all[*rc::gen::inRange<std::size_t>(0, all.size())];
  const calc::Signature sig = calc::signature(p.model.resources, p.model.skills, pair.to);
  const calc::CoveringProblem problem = calc::make_covering_problem(p.model.resources, p.model.skills, pair.from, sig);
  calc::Measure measure;
  measure.unit_weights = *rc::gen::arbitrary<bool>();
  if (*rc::gen::arbitrary<bool>() && p.model.resources.size() > 0)
    measure.extra[0] = *rc::gen::inRange<std::uint64_t>(1, 3);
  const calc::DenseCovering dense(p.model.resources, problem, measure);
  std::vector<calc::Assignment> every;
  for_each_assignment(problem, [&](const calc::Assignment& x) { every.push_back(x); });
  RC_PRE(!every.empty() && every.size() < 20'000);
  // Exact on complete assignments.
  for (const calc::Assignment& x : every) {
    calc::PartialAssignment exact(x.size());
    for (std::size_t g = 0; g < x.size(); ++g) {
      for (std::size_t c = 0; c + 1 < x[g].size(); ++c) exact[g].push_back({x[g][c], x[g][c]});
    }
    RC_ASSERT(dense.lower_bound(exact) == dense.value(x));
  }
  // A random partial in the search's shape: some exact prefixes, the last decided count an interval.
  calc::PartialAssignment partial(problem.groups.size());
  for (std::size_t g = 0; g < problem.groups.size(); ++g) {
    const std::size_t choices = problem.groups[g].covers.size() - 1;
    const std::size_t decided = *rc::gen::inRange<std::size_t>(0, choices + 1);
    std::uint64_t left = problem.groups[g].count;
    for (std::size_t c = 0; c < decided; ++c) {
      const std::uint64_t lo = *rc::gen::inRange<std::uint64_t>(0, left + 1);
      const std::uint64_t hi = c + 1 == decided ? *rc::gen::inRange<std::uint64_t>(lo, left + 1) : lo;
      partial[g].push_back({lo, hi});
      left -= lo;
    }
  }
  std::uint64_t cheapest = UINT64_MAX;
  for (const calc::Assignment& x : every) {
    bool agrees = true;
    for (std::size_t g = 0; g < x.size() && agrees; ++g) {
      for (std::size_t c = 0; c < partial[g].size(); ++c)
        agrees = agrees && x[g][c] >= partial[g][c].lo && x[g][c] <= partial[g][c].hi;
    }
    if (agrees) cheapest = std::min(cheapest, dense.value(x));
  }
  if (cheapest != UINT64_MAX) RC_ASSERT(dense.lower_bound(partial) <= cheapest);
}

}  // namespace
}  // namespace iinv::testing
