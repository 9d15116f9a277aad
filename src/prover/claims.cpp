#include "prover/claims.hpp"

#include <algorithm>

#include "prover/certificate_trim.hpp"
#include "prover/cover_generation.hpp"

namespace iinv::prover {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::holds: return "holds";
    case Verdict::refuted: return "refuted";
    case Verdict::unknown: return "unknown (budget)";
  }
  return "unknown";
}

namespace {

void mark_unknown(DirectionResult& d, const std::string& why) {
  d.unknown = true;
  if (d.unknown_reason.empty()) d.unknown_reason = why;
}

// One budget for the whole claim: every search below draws on it, in the order the verdict needs them.
Budget claim_budget(const ProverOptions& options) {
  Budget b{options.budget};
  if (options.time_limit) {
    b.deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                        std::chrono::duration<double>(*options.time_limit));
  }
  b.observer = options.observer;
  b.cancel = options.cancel;
  return b;
}

DirectionResult prepare_direction(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                                  const calc::Protocol& from, const calc::Protocol& to,
                                  const calc::ResourceCounts& extra, std::optional<std::uint64_t> bits,
                                  std::size_t cover_cap, calc::CoverMemo* memo) {
  DirectionResult d;
  d.from = &from;
  d.to = &to;
  d.extra = extra;
  d.to_signature = calc::signature(resources, skills, to, memo);
  d.problem = calc::make_covering_problem(resources, skills, from, d.to_signature, cover_cap, memo);
  start_incomplete_lists(resources, d.problem);
  d.channels = calc::match_channels(from.channels, to.channels);
  d.channels_ok = !bits || d.channels.unmatched_bits <= *bits;
  return d;
}

constexpr const char* too_many_covers = "too many covers of one demand to list them all";

// Over incomplete cover lists a tree speaks for every assignment only with left-out prices
// (cover_generation.hpp). Finding them may lengthen the lists: then the direction's searches start over,
// since a tree's splits name covers by their place in the list.
enum class Fit { fits, grew, too_many };
Fit fit_lists(const calc::ResourceTable& resources, DirectionResult& d, const calc::Measure& measure,
              std::uint64_t threshold, calc::LeftOutEvidence& left_out) {
  if (!d.problem.covers_capped) return Fit::fits;
  LeftOutPrices p = list_enough_covers(resources, d.problem, measure, threshold);
  if (p.capped) return Fit::too_many;
  if (p.grew) return Fit::grew;
  left_out = std::move(p.evidence);
  return Fit::fits;
}

void reset_searches(DirectionResult& d) {
  d.feasibility = {};
  d.minimal_ok.reset();
  d.better.reset();
  d.minimal_tree = {};
  d.no_smaller.clear();
  d.infeasible_left_out = {};
  d.minimal_left_out = {};
  d.no_smaller_left_out.clear();
  d.unknown = false;
  d.unknown_reason.clear();
}

// A given assignment is an installation when its counts add up and `extra` holds what `to` lacks for it.
bool serves(const calc::ResourceTable& resources, const DirectionResult& d, const calc::Assignment& x) {
  if (!calc::assignment_shape_ok(d.problem, x)) return false;
  return calc::measure_value(resources, calc::Measure{d.extra, true}, calc::additions_needed(d.problem, x)) == 0;
}

// Does `to + extra` serve `from`, and (for `minimal`) is no cheaper addition enough? What the verdict needs.
// False when the cover lists grew and the searches must run again.
bool search_direction(const calc::ResourceTable& resources, DirectionResult& d, bool want_minimal,
                      const calc::Assignment* hint, const ProverOptions& options, Budget& budget) {
  budget.progress = {"installation", std::nullopt, 0};
  if (hint && serves(resources, d, *hint)) {
    d.feasibility.status = Feasibility::Status::feasible;
    d.feasibility.witness = *hint;
  } else {
    d.feasibility = find_installation(resources, d.problem, d.extra, budget, options.lp_from_counts);
  }
  if (d.feasibility.status == Feasibility::Status::budget)
    mark_unknown(d, std::string("installation search: ") + budget.why());
  if (d.feasibility.status == Feasibility::Status::infeasible) {
    // An installation over listed covers is an installation; a refutation must speak for the covers left out.
    switch (fit_lists(resources, d, calc::Measure{d.extra, true}, 1, d.infeasible_left_out)) {
      case Fit::fits: break;
      case Fit::grew: return false;
      case Fit::too_many:
        d.feasibility.status = Feasibility::Status::budget;
        mark_unknown(d, too_many_covers);
        break;
    }
  }
  if (!want_minimal || d.feasibility.status != Feasibility::Status::feasible) return true;
  const std::uint64_t cost = calc::total_cost(resources, d.extra);
  const calc::Measure by_cost{{}, false};
  LowerBoundProof proof;
  {
    calc::DenseCovering dense(resources, d.problem, by_cost);
    budget.progress = {"no cheaper addition", std::nullopt, 0};
    proof = prove_lower_bound(dense, cost, budget, default_tree_cap, options.lp_from_counts);
  }
  if (proof.status == LowerBoundProof::Status::budget) {
    mark_unknown(d, std::string("minimality search: ") + budget.why());
    return true;
  }
  if (proof.status == LowerBoundProof::Status::counterexample) {
    d.better = proof.counterexample;
    d.minimal_ok = false;
    return true;
  }
  switch (fit_lists(resources, d, by_cost, cost, d.minimal_left_out)) {
    case Fit::fits: break;
    case Fit::grew: return false;
    case Fit::too_many: mark_unknown(d, too_many_covers); return true;
  }
  d.minimal_tree = std::move(proof.tree);
  d.minimal_ok = true;
  // A zero-cost item of R may be dropped at no cost: R is minimal only if nothing works without it.
  for (const auto& [id, n] : calc::without_mechanics(resources, d.extra)) {
    if (resources[id].cost != 0) continue;
    calc::ResourceCounts less = d.extra;
    if (--less[id] == 0) less.erase(id);
    Feasibility f = find_installation(resources, d.problem, less, budget, options.lp_from_counts);
    if (f.status == Feasibility::Status::feasible) {
      d.better = f.witness;
      d.minimal_ok = false;
      d.no_smaller.clear();
      d.no_smaller_left_out.clear();
      return true;
    }
    if (f.status == Feasibility::Status::budget) {
      d.minimal_ok.reset();
      mark_unknown(d, std::string("minimality search: ") + budget.why());
      return true;
    }
    calc::LeftOutEvidence left_out;
    switch (fit_lists(resources, d, calc::Measure{less, true}, 1, left_out)) {
      case Fit::fits: break;
      case Fit::grew: return false;
      case Fit::too_many:
        d.minimal_ok.reset();
        mark_unknown(d, too_many_covers);
        return true;
    }
    d.no_smaller.emplace_back(std::move(less), std::move(f.tree));
    d.no_smaller_left_out.push_back(std::move(left_out));
  }
  return true;
}

// Times the searches of a direction may start over on longer cover lists before it is unknown.
constexpr int most_restarts = 64;

void decide_direction(const calc::ResourceTable& resources, DirectionResult& d, bool want_minimal,
                      const calc::Assignment* hint, const ProverOptions& options, Budget& budget) {
  const std::uint64_t before = budget.nodes_used;
  bool settled = false;
  for (int restart = 0; restart < most_restarts && !settled; ++restart) {
    reset_searches(d);
    settled = search_direction(resources, d, want_minimal, hint, options, budget);
  }
  if (!settled) {
    reset_searches(d);
    mark_unknown(d, too_many_covers);
  }
  d.nodes += budget.nodes_used - before;
}

// R* and its cost, with what is left of the budget. Explains a verdict; never changes one. Over incomplete
// cover lists the least over the lists is the least only when no left-out cover could come in at or below
// it: the lists (a copy: the trees above are over the direction's own) grow until none can.
void find_least(const calc::ResourceTable& resources, DirectionResult& d, const ProverOptions& options,
                Budget& budget) {
  const std::uint64_t before = budget.nodes_used;
  const calc::Measure by_cost{{}, false};
  if (!d.problem.covers_capped) {
    d.least = minimize(resources, d.problem, by_cost, budget, options.alternative_cap, options.lp_from_counts);
  } else {
    calc::CoveringProblem lists = d.problem;
    for (int restart = 0;; ++restart) {
      d.least = minimize(resources, lists, by_cost, budget, options.alternative_cap, options.lp_from_counts);
      if (!d.least.complete) break;
      const LeftOutPrices p = list_enough_covers(resources, lists, by_cost, d.least.value + 1);
      if (p.capped || (p.grew && restart + 1 == most_restarts)) {
        d.least.complete = false;  // the least over the lists, no more: a best found
        d.least.lower_bound = 0;
        break;
      }
      if (!p.grew) break;
    }
  }
  d.nodes += budget.nodes_used - before;
}

// The evidence the searches kept: installations, refutation trees, the no-cheaper and no-smaller trees.
kernel::DirectionEvidence evidence_of(const calc::ResourceTable& resources, const DirectionResult& d,
                                      bool want_minimal) {
  kernel::DirectionEvidence e;
  e.from = d.from->name;
  e.to = d.to->name;
  e.extra = d.extra;
  for (const calc::DemandGroup& g : d.problem.groups) e.groups.push_back({g.count, g.demand.units, g.covers});
  if (d.feasibility.status == Feasibility::Status::feasible) e.installation = d.feasibility.witness;
  if (d.feasibility.status == Feasibility::Status::infeasible) {
    e.infeasible = kernel::TreeEvidence{calc::Measure{d.extra, true}, 1, d.feasibility.tree, d.infeasible_left_out};
  }
  e.channel_matching = d.channels.assignments;
  e.unmatched_bits = d.channels.unmatched_bits;
  if (want_minimal && d.better) {
    e.better = d.better;
  } else if (want_minimal && d.minimal_ok) {
    e.no_cheaper = kernel::TreeEvidence{calc::Measure{{}, false}, calc::total_cost(resources, d.extra), d.minimal_tree,
                                        d.minimal_left_out};
    for (std::size_t i = 0; i < d.no_smaller.size(); ++i) {
      const auto& [less, tree] = d.no_smaller[i];
      e.no_smaller.push_back({calc::Measure{less, true}, 1, tree, d.no_smaller_left_out[i]});
    }
  }
  return e;
}

kernel::Certificate make_certificate(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                                     const ClaimResult& r) {
  kernel::Certificate cert;
  cert.claim = r.claim;
  cert.protocols.push_back(*r.lhs);
  if (r.rhs->name != r.lhs->name) cert.protocols.push_back(*r.rhs);
  cert.verdict = r.verdict == Verdict::holds ? "holds" : "refuted";
  for (std::size_t i = 0; i < r.directions.size(); ++i) {
    cert.directions.push_back(evidence_of(resources, r.directions[i], r.claim.minimal && i == 0));
  }
  trim_to_reach(cert, resources, skills);
  return cert;
}

// The relation holds when every direction is served, within the bits, and (for `minimal`) R is least. A
// direction that fails refutes it even if another is unknown (but then no certificate can be built).
struct Outcome {
  bool truth = true;
  bool unknown = false;
};
Outcome outcome_of(const ClaimResult& r) {
  Outcome o;
  for (std::size_t i = 0; i < r.directions.size(); ++i) {
    const DirectionResult& d = r.directions[i];
    const bool minimal = r.claim.minimal && i == 0;
    const auto status = d.feasibility.status;
    if (status == Feasibility::Status::budget ||
        (minimal && status == Feasibility::Status::feasible && !d.minimal_ok.has_value())) {
      o.unknown = true;
      continue;
    }
    const bool ok = status == Feasibility::Status::feasible && d.channels_ok && (!minimal || *d.minimal_ok);
    o.truth = o.truth && ok;
  }
  return o;
}

}  // namespace

ClaimResult decide_claim(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                         const calc::ClaimStatement& claim, calc::Protocol lhs, calc::Protocol rhs,
                         const ProverOptions& options) {
  ClaimResult r;
  r.claim = claim;
  r.lhs = std::make_unique<calc::Protocol>(std::move(lhs));
  r.rhs = std::make_unique<calc::Protocol>(std::move(rhs));
  using calc::Relation;
  const calc::Protocol& a = claim.relation == Relation::reduced_by ? *r.rhs : *r.lhs;
  const calc::Protocol& b = claim.relation == Relation::reduced_by ? *r.lhs : *r.rhs;
  r.directions.push_back(
      prepare_direction(resources, skills, a, b, claim.additions, claim.bits, options.cover_cap, options.covers));
  if (claim.relation == Relation::equivalent) {
    r.directions.push_back(
        prepare_direction(resources, skills, *r.rhs, *r.lhs, {}, claim.bits, options.cover_cap, options.covers));
  }
  Budget budget = claim_budget(options);
  for (std::size_t i = 0; i < r.directions.size(); ++i) {
    decide_direction(resources, r.directions[i], claim.minimal && i == 0, i == 0 ? options.installation_hint : nullptr,
                     options, budget);
  }
  const Outcome o = outcome_of(r);
  r.verdict = !o.truth ? Verdict::refuted : o.unknown ? Verdict::unknown : Verdict::holds;
  if (r.verdict == Verdict::refuted && o.unknown)
    r.verdict = Verdict::unknown;  // no certificate without every direction
  r.as_written = r.verdict != Verdict::unknown && ((r.verdict == Verdict::holds) != claim.negated);
  if (options.least == LeastAdditions::always || !r.as_written) {
    for (DirectionResult& d : r.directions) find_least(resources, d, options, budget);
  }
  if (r.verdict != Verdict::unknown) {
    r.certificate = std::make_unique<kernel::Certificate>(make_certificate(resources, skills, r));
    r.kernel = kernel::check_certificate(*r.certificate);
  }
  r.nodes = budget.nodes_used;
  return r;
}

DirectionResult least_reduction(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                                const calc::Protocol& from, const calc::Protocol& to, const ProverOptions& options) {
  DirectionResult d =
      prepare_direction(resources, skills, from, to, {}, std::nullopt, options.cover_cap, options.covers);
  Budget budget = claim_budget(options);
  decide_direction(resources, d, false, nullptr, options, budget);
  find_least(resources, d, options, budget);
  if (!d.least.complete) {
    mark_unknown(d, budget.exhausted ? std::string("least additions: ") + budget.why() : too_many_covers);
  }
  return d;
}

}  // namespace iinv::prover
