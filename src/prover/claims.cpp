#include "prover/claims.hpp"

#include <algorithm>

#include "prover/certificate_trim.hpp"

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

DirectionResult search_direction(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                                 const calc::Protocol& from, const calc::Protocol& to, const calc::ResourceCounts& extra,
                                 std::optional<std::uint64_t> bits, bool want_minimal, const ProverOptions& options,
                                 std::uint64_t& nodes) {
  DirectionResult d;
  d.from = &from;
  d.to = &to;
  d.extra = extra;
  d.to_signature = calc::signature(resources, skills, to);
  d.problem = calc::make_covering_problem(resources, skills, from, d.to_signature);
  if (d.problem.covers_capped) mark_unknown(d, "too many covers of one demand");

  Budget budget{options.budget};
  d.feasibility = find_installation(resources, d.problem, extra, budget, options.lp_from_counts);
  if (d.feasibility.status == Feasibility::Status::budget) mark_unknown(d, "installation search");
  Budget least_budget{options.budget};
  d.least = minimize(resources, d.problem, calc::Measure{{}, false}, least_budget, options.alternative_cap,
                     options.lp_from_counts);
  d.channels = calc::match_channels(from.channels, to.channels);
  d.channels_ok = !bits || d.channels.unmatched_bits <= *bits;

  if (want_minimal && d.feasibility.status == Feasibility::Status::feasible) {
    const std::uint64_t cost = calc::total_cost(resources, extra);
    calc::DenseCovering dense(resources, d.problem, calc::Measure{{}, false});
    LowerBoundProof proof = prove_lower_bound(dense, cost, budget, default_tree_cap, options.lp_from_counts);
    if (proof.status == LowerBoundProof::Status::budget) {
      mark_unknown(d, "minimality search");
    } else if (proof.status == LowerBoundProof::Status::counterexample) {
      d.better = proof.counterexample;
      d.minimal_ok = false;
    } else {
      d.minimal_tree = std::move(proof.tree);
      d.minimal_ok = true;
      // A zero-cost item of R may be dropped at no cost: R is minimal only if nothing works without it.
      for (const auto& [id, n] : calc::without_mechanics(resources, extra)) {
        if (resources[id].cost != 0) continue;
        calc::ResourceCounts less = extra;
        if (--less[id] == 0) less.erase(id);
        Feasibility f = find_installation(resources, d.problem, less, budget, options.lp_from_counts);
        if (f.status == Feasibility::Status::feasible) {
          d.better = f.witness;
          d.minimal_ok = false;
          break;
        }
        if (f.status == Feasibility::Status::budget) mark_unknown(d, "minimality search");
      }
    }
  }
  d.nodes = budget.nodes_used + least_budget.nodes_used;
  nodes += d.nodes;
  return d;
}

// Re-runs the searches that produced trees, to put the trees (not just the verdicts) in the certificate.
kernel::DirectionEvidence evidence_of(const calc::ResourceTable& resources, const DirectionResult& d,
                                      bool want_minimal, const ProverOptions& options) {
  kernel::DirectionEvidence e;
  e.from = d.from->name;
  e.to = d.to->name;
  e.extra = d.extra;
  for (const calc::DemandGroup& g : d.problem.groups) e.groups.push_back({g.count, g.demand.units, g.covers});
  if (d.feasibility.status == Feasibility::Status::feasible) e.installation = d.feasibility.witness;
  if (d.feasibility.status == Feasibility::Status::infeasible) {
    e.infeasible = kernel::TreeEvidence{calc::Measure{d.extra, true}, 1, d.feasibility.tree};
  }
  e.channel_matching = d.channels.assignments;
  e.unmatched_bits = d.channels.unmatched_bits;
  if (want_minimal && d.minimal_ok) {
    if (d.better) {
      e.better = d.better;
    } else {
      Budget budget{options.budget};
      const std::uint64_t cost = calc::total_cost(resources, d.extra);
      e.no_cheaper = kernel::TreeEvidence{calc::Measure{{}, false}, cost, d.minimal_tree};
      for (const auto& [id, n] : calc::without_mechanics(resources, d.extra)) {
        if (resources[id].cost != 0) continue;
        calc::ResourceCounts less = d.extra;
        if (--less[id] == 0) less.erase(id);
        Feasibility f = find_installation(resources, d.problem, less, budget, options.lp_from_counts);
        e.no_smaller.push_back({calc::Measure{less, true}, 1, f.tree});
      }
    }
  } else if (want_minimal && d.better) {
    e.better = d.better;
  }
  return e;
}

kernel::Certificate make_certificate(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                                     const ClaimResult& r, const ProverOptions& options) {
  kernel::Certificate cert;
  cert.claim = r.claim;
  cert.protocols.push_back(*r.lhs);
  if (r.rhs->name != r.lhs->name) cert.protocols.push_back(*r.rhs);
  cert.verdict = r.verdict == Verdict::holds ? "holds" : "refuted";
  for (std::size_t i = 0; i < r.directions.size(); ++i) {
    cert.directions.push_back(evidence_of(resources, r.directions[i], r.claim.minimal && i == 0, options));
  }
  trim_to_reach(cert, resources, skills);
  return cert;
}

}  // namespace

ClaimResult decide_claim(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                         const kernel::ClaimStatement& claim, calc::Protocol lhs, calc::Protocol rhs,
                         const ProverOptions& options) {
  ClaimResult r;
  r.claim = claim;
  r.lhs = std::make_unique<calc::Protocol>(std::move(lhs));
  r.rhs = std::make_unique<calc::Protocol>(std::move(rhs));
  using kernel::Relation;
  const calc::Protocol& a = claim.relation == Relation::reduced_by ? *r.rhs : *r.lhs;
  const calc::Protocol& b = claim.relation == Relation::reduced_by ? *r.lhs : *r.rhs;
  r.directions.push_back(search_direction(resources, skills, a, b, claim.additions, claim.bits, claim.minimal, options, r.nodes));
  if (claim.relation == Relation::equivalent) {
    r.directions.push_back(search_direction(resources, skills, *r.rhs, *r.lhs, {}, claim.bits, false, options, r.nodes));
  }
  // The relation holds when every direction is served, within the bits, and (for `minimal`) R is least.
  bool truth = true, unknown = false;
  for (std::size_t i = 0; i < r.directions.size(); ++i) {
    const DirectionResult& d = r.directions[i];
    const auto status = d.feasibility.status;
    if (status == Feasibility::Status::budget || (claim.minimal && i == 0 && status == Feasibility::Status::feasible &&
                                                  !d.minimal_ok.has_value())) {
      unknown = true;
      continue;
    }
    const bool ok = status == Feasibility::Status::feasible && d.channels_ok &&
                    (!(claim.minimal && i == 0) || d.minimal_ok.value_or(false));
    truth = truth && ok;
  }
  // A direction that fails refutes the claim even if another ran out of budget.
  r.verdict = !truth ? Verdict::refuted : unknown ? Verdict::unknown : Verdict::holds;
  r.as_written = r.verdict != Verdict::unknown && ((r.verdict == Verdict::holds) != claim.negated);
  if (r.verdict != Verdict::unknown && !unknown) {
    r.certificate = make_certificate(resources, skills, r, options);
    r.kernel = kernel::check_certificate(*r.certificate);
  } else if (r.verdict == Verdict::refuted) {
    // Refuted with a direction unknown: the certificate would lack that direction's evidence.
    r.verdict = Verdict::unknown;
    r.as_written = false;
  }
  return r;
}

DirectionResult least_reduction(const calc::ResourceTable& resources, const calc::SkillTable& skills,
                                const calc::Protocol& from, const calc::Protocol& to, const ProverOptions& options) {
  std::uint64_t nodes = 0;
  return search_direction(resources, skills, from, to, {}, std::nullopt, false, options, nodes);
}

}  // namespace iinv::prover
