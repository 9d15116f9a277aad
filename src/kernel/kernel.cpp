#include "kernel/kernel.hpp"

#include <algorithm>
#include <functional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "calculus/signature.hpp"

namespace iinv::kernel {

using calc::Assignment;
using calc::BoundNode;
using calc::CountInterval;
using calc::PartialAssignment;

const char* rejection_name(Rejection r) {
  switch (r) {
    case Rejection::none: return "accepted";
    case Rejection::malformed: return "malformed certificate";
    case Rejection::unknown_name: return "unknown name";
    case Rejection::cyclic_skill: return "cyclic skill definition";
    case Rejection::demand_mismatch: return "demand differs from the recomputed one";
    case Rejection::installation_invalid: return "installation invalid";
    case Rejection::demand_unserved: return "a unit of demand is left unserved";
    case Rejection::channel_invalid: return "channel matching invalid";
    case Rejection::bound_false: return "a stated bound is more than counting and pricing give";
    case Rejection::bound_too_low: return "a bound does not exceed what the claim allows";
    case Rejection::tree_incomplete: return "a case split misses or overlaps cases";
    case Rejection::tree_too_large: return "lower-bound tree past its size cap";
    case Rejection::evidence_missing: return "evidence missing";
    case Rejection::verdict_wrong: return "the evidence proves another verdict";
    case Rejection::covers_incomplete: return "a lower-bound tree over an incomplete list of covers";
  }
  return "rejected";
}

const calc::Protocol* Certificate::protocol(const std::string& name) const {
  for (const calc::Protocol& p : protocols) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

namespace {

struct Failure {
  Rejection rejection;
  std::string detail;
};

class TreeChecker {
 public:
  TreeChecker(const calc::DenseCovering& dense, std::uint64_t threshold, std::size_t cap)
      : dense_(dense), threshold_(threshold), cap_(cap) {}

  void check(const BoundNode& node, PartialAssignment& partial, const std::string& path) {
    if (++visited_ > cap_) throw Failure{Rejection::tree_too_large, path};
    if (node.leaf) {
      // Any prices within the weights give a true bound, so the kernel only evaluates them.
      if (const std::string bad = dense_.price_error(node.prices); !bad.empty()) {
        throw Failure{Rejection::bound_false, fmt::format("{}: {}", path, bad)};
      }
      const std::uint64_t recomputed = dense_.lower_bound(partial, node.prices);
      if (node.bound > recomputed) {
        throw Failure{Rejection::bound_false,
                      fmt::format("{}: states {}, counting and pricing give {}", path, node.bound, recomputed)};
      }
      if (node.bound < threshold_) {
        throw Failure{Rejection::bound_too_low, fmt::format("{}: bound {} < {}", path, node.bound, threshold_)};
      }
      return;
    }
    const calc::CoveringProblem& p = dense_.problem();
    if (node.group >= p.groups.size() || node.cover + 1 >= p.groups[node.group].covers.size()) {
      throw Failure{Rejection::tree_incomplete, path + ": split on a count that is not a choice"};
    }
    auto& decided = partial[node.group];
    CountInterval range;
    bool refine = false;
    if (decided.size() == node.cover + 1 && decided.back().lo != decided.back().hi) {
      range = decided.back();
      refine = true;
    } else if (decided.size() == node.cover &&
               std::all_of(decided.begin(), decided.end(), [](CountInterval c) { return c.lo == c.hi; })) {
      std::uint64_t used = 0;
      for (CountInterval c : decided) used += c.lo;
      if (used > p.groups[node.group].count)
        throw Failure{Rejection::tree_incomplete, path + ": counts exceed the group"};
      range = {0, p.groups[node.group].count - used};
    } else {
      throw Failure{Rejection::tree_incomplete, path + ": split out of order"};
    }
    // The children must tile the range exactly, in order.
    std::uint64_t next = range.lo;
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      const CountInterval c = node.children[i].range;
      if (c.lo != next || c.hi < c.lo || c.hi > range.hi) {
        throw Failure{Rejection::tree_incomplete,
                      fmt::format("{}: child {} does not continue the cases at {}", path, i, next)};
      }
      next = c.hi + 1;
      if (refine) decided.back() = c;
      else decided.push_back(c);
      check(node.children[i].node, partial, fmt::format("{}/{}", path, i));
      if (refine) decided.back() = range;
      else decided.pop_back();
    }
    if (node.children.empty() || next != range.hi + 1) {
      throw Failure{Rejection::tree_incomplete,
                    fmt::format("{}: cases from {} to {} are missing", path, next, range.hi)};
    }
  }

 private:
  const calc::DenseCovering& dense_;
  std::uint64_t threshold_;
  std::size_t cap_;
  std::size_t visited_ = 0;
};

void require_acyclic(const calc::SkillTable& skills) {
  enum class Mark { none, active, done };
  std::vector<Mark> mark(skills.size(), Mark::none);
  std::function<void(const calc::Program&)> visit_program;
  std::function<void(calc::SkillId)> visit = [&](calc::SkillId id) {
    if (id >= skills.size()) throw Failure{Rejection::unknown_name, fmt::format("skill #{}", id)};
    if (mark[id] == Mark::done) return;
    if (mark[id] == Mark::active) throw Failure{Rejection::cyclic_skill, skills[id].name};
    mark[id] = Mark::active;
    if (skills[id].composite) visit_program(skills[id].body);
    mark[id] = Mark::done;
  };
  visit_program = [&](const calc::Program& p) {
    if (p.op == calc::Program::Op::skill) visit(p.skill);
    for (const auto& conj : p.condition.any_of_all) {
      for (const calc::Predicate& pr : conj) visit(pr.skill);
    }
    for (const calc::Program& c : p.children) visit_program(c);
  };
  for (calc::SkillId id = 0; id < skills.size(); ++id) visit(id);
}

bool contained_in(const calc::ResourceCounts& a, const calc::ResourceCounts& b) {
  for (const auto& [id, n] : a) {
    auto it = b.find(id);
    if (it == b.end() || it->second < n) return false;
  }
  return true;
}

bool same_measure(const calc::Measure& a, const calc::Measure& b) {
  return a.unit_weights == b.unit_weights && a.extra == b.extra;
}

void require_tree(const calc::ResourceTable& resources, const calc::CoveringProblem& problem, const TreeEvidence& t,
                  const calc::Measure& expected, std::uint64_t threshold, const std::string& what) {
  if (!same_measure(t.measure, expected) || t.threshold != threshold) {
    throw Failure{Rejection::evidence_missing, what + ": the tree bounds another quantity"};
  }
  // A tree over a cover list that the enumeration cut short speaks for the covers left out only with
  // prices under which none of them matters; the kernel lists the covers that would, and all must be there.
  if (problem.covers_capped) {
    if (const std::string bad = calc::left_out_error(resources, problem, t.measure, t.left_out); !bad.empty()) {
      throw Failure{Rejection::covers_incomplete, what + ": " + bad};
    }
    const calc::LeftOut left = calc::covers_left_out(resources, problem, t.measure, threshold, t.left_out);
    if (left.capped || !left.missing.empty()) {
      throw Failure{Rejection::covers_incomplete,
                    what + (left.capped ? ": the covers below the left-out prices are too many to list"
                                        : ": a cover cheap enough to matter is not listed: " +
                                              calc::format_counts(resources, left.missing.front().second))};
    }
  }
  calc::DenseCovering dense(resources, problem, t.measure);
  PartialAssignment partial(problem.groups.size());
  TreeChecker checker(dense, threshold, 1'000'000);
  checker.check(t.tree, partial, what);
}

// Truth of `from <= to + extra` (resources and bits), and of `minimal` when asked.
struct DirectionTruth {
  bool resources_ok = false;
  bool channels_ok = false;
  std::optional<bool> minimal_ok;
};

DirectionTruth check_direction(const Certificate& cert, const DirectionEvidence& d, bool want_minimal) {
  const calc::Protocol* from = cert.protocol(d.from);
  const calc::Protocol* to = cert.protocol(d.to);
  if (!from || !to) throw Failure{Rejection::unknown_name, d.from + " or " + d.to};
  const calc::Signature sig = calc::signature(cert.resources, cert.skills, *to);
  for (const calc::AgentSignature& a : sig.agents) {
    if (!a.missing.empty()) {
      throw Failure{Rejection::demand_unserved,
                    fmt::format("{}: robot {} cannot meet the demand of its program", a.agent->name, a.agent->robot)};
    }
  }
  calc::CoveringProblem problem = calc::make_covering_problem(cert.resources, cert.skills, *from, sig);
  if (d.groups.size() != problem.groups.size()) {
    throw Failure{Rejection::demand_mismatch,
                  fmt::format("{} groups stated, {} recomputed", d.groups.size(), problem.groups.size())};
  }
  for (std::size_t g = 0; g < problem.groups.size(); ++g) {
    calc::DemandGroup& mine = problem.groups[g];
    // A list other than every minimal cover (a demand with more than the enumeration lists, or a prover
    // that listed fewer): it stands if it is a sorted list of minimal covers, and trees over it then need
    // left-out evidence (require_tree).
    if (d.groups[g].covers != mine.covers && d.groups[g].count == mine.count &&
        d.groups[g].demand == mine.demand.units) {
      const auto& stated = d.groups[g].covers;
      const bool valid = !stated.empty() && std::is_sorted(stated.begin(), stated.end()) &&
                         std::adjacent_find(stated.begin(), stated.end()) == stated.end() &&
                         std::all_of(stated.begin(), stated.end(), [&](const calc::Cover& c) {
                           return calc::is_minimal_cover(cert.resources, c, mine.demand);
                         });
      if (!valid)
        throw Failure{Rejection::demand_mismatch, fmt::format("group {}: a stated cover is not a minimal cover", g)};
      mine.covers = stated;
      mine.all_listed = false;
      problem.covers_capped = true;
    }
    if (d.groups[g].count != mine.count || d.groups[g].demand != mine.demand.units ||
        d.groups[g].covers != mine.covers) {
      throw Failure{Rejection::demand_mismatch,
                    fmt::format("group {} ({}): recomputed demand {} x {}", g, fmt::join(mine.agents, ", "), mine.count,
                                calc::format_demand(cert.resources, mine.demand))};
    }
  }
  DirectionTruth truth;
  const calc::Measure feasibility{d.extra, true};
  if (d.installation) {
    if (!calc::assignment_shape_ok(problem, *d.installation)) {
      throw Failure{Rejection::installation_invalid, "counts per group do not add up to the recomputed groups"};
    }
    const auto needed = calc::without_mechanics(cert.resources, calc::additions_needed(problem, *d.installation));
    if (!contained_in(needed, d.extra)) {
      throw Failure{Rejection::demand_unserved,
                    "the installation needs " + calc::format_counts(cert.resources, needed) + " beyond the additions"};
    }
    truth.resources_ok = true;
  } else if (d.infeasible) {
    require_tree(cert.resources, problem, *d.infeasible, feasibility, 1, "infeasibility");
    truth.resources_ok = false;
  } else {
    throw Failure{Rejection::evidence_missing, "neither an installation nor a tree"};
  }

  const auto stated = calc::check_matching(from->channels, to->channels, d.channel_matching);
  if (!stated)
    throw Failure{Rejection::channel_invalid, "a channel is matched to one of another kind, fewer bits, or twice"};
  if (*stated != d.unmatched_bits) throw Failure{Rejection::channel_invalid, "the unmatched bits do not add up"};
  const std::uint64_t least = calc::match_channels(from->channels, to->channels).unmatched_bits;
  const std::uint64_t allowed = cert.claim.bits.value_or(UINT64_MAX);
  truth.channels_ok = least <= allowed;

  if (want_minimal && truth.resources_ok) {
    const std::uint64_t cost = calc::total_cost(cert.resources, d.extra);
    if (d.better) {
      if (!calc::assignment_shape_ok(problem, *d.better)) throw Failure{Rejection::installation_invalid, "better"};
      const auto needed = calc::without_mechanics(cert.resources, calc::additions_needed(problem, *d.better));
      const bool cheaper = calc::total_cost(cert.resources, needed) < cost;
      const bool smaller = contained_in(needed, d.extra) && needed != calc::without_mechanics(cert.resources, d.extra);
      if (!cheaper && !smaller) throw Failure{Rejection::verdict_wrong, "the better installation is not better"};
      truth.minimal_ok = false;
    } else if (d.no_cheaper) {
      require_tree(cert.resources, problem, *d.no_cheaper, calc::Measure{{}, false}, cost, "no-cheaper");
      std::size_t k = 0;
      for (const auto& [id, n] : d.extra) {
        if (cert.resources[id].kind == calc::Kind::mechanics || cert.resources[id].cost != 0) continue;
        if (k >= d.no_smaller.size())
          throw Failure{Rejection::evidence_missing, "no-smaller for " + cert.resources[id].name};
        calc::ResourceCounts less = d.extra;
        if (--less[id] == 0) less.erase(id);
        require_tree(cert.resources, problem, d.no_smaller[k++], calc::Measure{less, true}, 1, "no-smaller");
      }
      truth.minimal_ok = true;
    } else {
      throw Failure{Rejection::evidence_missing, "minimal needs a no-cheaper tree or a better installation"};
    }
  }
  return truth;
}

}  // namespace

KernelResult check_tree(const calc::DenseCovering& dense, const BoundNode& root, std::uint64_t threshold,
                        std::size_t node_cap) {
  try {
    PartialAssignment partial(dense.problem().groups.size());
    TreeChecker checker(dense, threshold, node_cap);
    checker.check(root, partial, "root");
  } catch (const Failure& f) {
    return {f.rejection, f.detail};
  }
  return {};
}

KernelResult check_certificate(const Certificate& cert) {
  try {
    require_acyclic(cert.skills);
    const calc::ClaimStatement& c = cert.claim;
    std::size_t expected_directions = c.relation == calc::Relation::equivalent ? 2 : 1;
    if (cert.directions.size() != expected_directions) {
      throw Failure{Rejection::evidence_missing, fmt::format("{} directions for this relation", expected_directions)};
    }
    const std::string first_from = c.relation == calc::Relation::reduced_by ? c.rhs : c.lhs;
    const std::string first_to = c.relation == calc::Relation::reduced_by ? c.lhs : c.rhs;
    if (cert.directions[0].from != first_from || cert.directions[0].to != first_to ||
        cert.directions[0].extra != c.additions) {
      throw Failure{Rejection::evidence_missing, "the first direction is not the claim's"};
    }
    if (expected_directions == 2 &&
        (cert.directions[1].from != c.rhs || cert.directions[1].to != c.lhs || !cert.directions[1].extra.empty())) {
      throw Failure{Rejection::evidence_missing, "the second direction is not the claim's converse"};
    }
    bool truth = true;
    for (std::size_t i = 0; i < cert.directions.size(); ++i) {
      const bool want_minimal = c.minimal && i == 0;
      const DirectionTruth t = check_direction(cert, cert.directions[i], want_minimal);
      truth = truth && t.resources_ok && t.channels_ok &&
              (!want_minimal || !t.resources_ok || t.minimal_ok.value_or(false));
    }
    const bool stated = cert.verdict == "holds";
    if (cert.verdict != "holds" && cert.verdict != "refuted") throw Failure{Rejection::malformed, "verdict"};
    if (truth != stated) {
      throw Failure{Rejection::verdict_wrong,
                    fmt::format("the evidence shows the claim {}", truth ? "holds" : "is refuted")};
    }
  } catch (const Failure& f) {
    return {f.rejection, f.detail};
  }
  return {};
}

}  // namespace iinv::kernel
