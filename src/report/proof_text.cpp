#include "report/proof_text.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "calculus/demand.hpp"
#include "report/bound_text.hpp"

namespace iinv::report {

namespace {

std::string pad(int n) { return std::string(static_cast<std::size_t>(n), ' '); }

std::string braces(const calc::ResourceTable& r, const calc::ResourceCounts& c) {
  return "{" + calc::format_counts(r, c) + "}";
}

std::uint64_t get(const calc::ResourceCounts& c, calc::ResourceId id) {
  auto it = c.find(id);
  return it == c.end() ? 0 : it->second;
}

void print_unfolding(std::ostream& out, const calc::ResourceTable& r, const calc::SkillTable& skills,
                     const calc::Protocol& from, int indent) {
  out << pad(indent) << "demands of " << from.name << " (each agent on its own robot):\n";
  // Agents with the same robot and program have the same derivation: it is shown once, for the first.
  std::vector<std::pair<const calc::Agent*, std::vector<std::string>>> alike;
  for (const calc::Agent& a : from.agents) {
    const auto same = std::find_if(alike.begin(), alike.end(), [&](const auto& g) {
      return g.first->robot == a.robot && g.first->inventory == a.inventory &&
             calc::format_program(skills, g.first->program) == calc::format_program(skills, a.program);
    });
    if (same == alike.end()) alike.push_back({&a, {}});
    else same->second.push_back(a.is_array ? fmt::format("{}[{}]", a.name, a.count) : a.name);
  }
  for (const auto& [first, others] : alike) {
    const calc::Agent& a = *first;
    std::vector<calc::DemandStep> trace;
    const calc::Demand d = calc::peak_demand(r, skills, a.program, a.inventory, &trace);
    const std::string who = a.is_array ? fmt::format("{}[{}]", a.name, a.count) : a.name;
    out << pad(indent + 2)
        << fmt::format("{} on {} runs {}: D = {}\n", who, a.robot, calc::format_program(skills, a.program),
                       calc::format_demand(r, d));
    // The derivation top down: each step before the parts it comes from; the primitives are the deepest.
    const std::vector<calc::DemandStep> steps = calc::top_down(trace);
    std::size_t shown = 0;
    for (const calc::DemandStep& s : steps) {
      if (++shown > 24) {
        out << pad(indent + 6) << fmt::format("... {} more steps\n", steps.size() - 24);
        break;
      }
      out << pad(indent + 4 + 2 * std::min(s.depth, 8))
          << fmt::format("D({}) = {}   by {}\n", s.expression, calc::format_demand(r, s.demand), s.law);
    }
    if (!others.empty()) {
      out << pad(indent + 2) << fmt::format("{}: as {} (same robot, same program)\n", fmt::join(others, ", "), a.name);
    }
  }
  if (!from.offboard.empty()) out << pad(indent + 2) << "off-board: " << braces(r, from.offboard) << "\n";
}

void print_installation(std::ostream& out, const calc::ResourceTable& r, const prover::DirectionResult& d,
                        const calc::Assignment& x, int indent) {
  out << pad(indent) << "installation (instances moved between bodies freely; one instance on one agent):\n";
  for (std::size_t g = 0; g < d.problem.groups.size(); ++g) {
    const calc::DemandGroup& group = d.problem.groups[g];
    std::string agents;
    for (const std::string& a : group.agents) agents += (agents.empty() ? "" : ", ") + a;
    for (std::size_t c = 0; c < group.covers.size(); ++c) {
      if (x[g][c] == 0) continue;
      out << pad(indent + 2)
          << fmt::format("{} agent(s) of {} {}take {}\n", x[g][c], agents,
                         group.pool == calc::off_board ? "(off-board pool) " : "", braces(r, group.covers[c]));
    }
  }
  const auto used = calc::usage(d.problem, x);
  out << pad(indent + 2)
      << fmt::format("{:<20} {:>8} {:>12} {:>10}\n", "resource", "needed", "from " + d.to->name, "added");
  for (int pool : {calc::on_body, calc::off_board}) {
    for (const auto& [id, n] : used[pool]) {
      if (n == 0) continue;
      const std::uint64_t have = get(d.problem.available[pool], id);
      const std::uint64_t from_b = std::min(n, have);
      out << pad(indent + 2)
          << fmt::format("{:<20} {:>8} {:>12} {:>10}\n", r[id].name + (pool == calc::off_board ? " (off-board)" : ""),
                         n, from_b, n - from_b);
    }
  }
  std::set<calc::ResourceId> mechanics;
  for (const calc::DemandGroup& g : d.problem.groups)
    mechanics.insert(g.demand.mechanics.begin(), g.demand.mechanics.end());
  if (!mechanics.empty()) {
    std::string names;
    for (calc::ResourceId m : mechanics) names += (names.empty() ? "" : ", ") + r[m].name;
    out << pad(indent + 2) << "mechanics relied on (free): " << names << "\n";
  }
}

void print_channels(std::ostream& out, const prover::DirectionResult& d, std::optional<std::uint64_t> bits,
                    int indent) {
  const auto& a = d.from->channels;
  const auto& b = d.to->channels;
  std::uint64_t total = 0;
  for (const calc::Channel& c : a) total += c.multiplicity;
  out << pad(indent)
      << fmt::format(
             "channels: {} of {}'s {} channel(s) carried by {}'s\n",
             total -
                 [&] {
                   std::uint64_t left = 0;
                   for (const calc::Channel& c : a) left += c.multiplicity;
                   for (const auto& m : d.channels.assignments) left -= m.count;
                   return left;
                 }(),
             d.from->name, total, d.to->name);
  for (const calc::ChannelAssignment& m : d.channels.assignments) {
    const calc::Channel& ca = a[m.a];
    const calc::Channel& cb = b[m.b];
    out << pad(indent + 2)
        << fmt::format("{} x {} {} -> {} ({} bits) on {} {} ({} bits)\n", m.count,
                       ca.kind == calc::Channel::Kind::link ? "link" : "broadcast", ca.from, fmt::join(ca.to, ", "),
                       ca.bits, cb.label.empty() ? "channel" : cb.label, cb.from, cb.bits);
  }
  out << pad(indent + 2)
      << fmt::format("added communication: {} bits{}\n", d.channels.unmatched_bits,
                     bits ? fmt::format(" (allowed {})", *bits) : std::string(" (any allowed)"));
}

// How a lower-bound tree closed every case: a root leaf by its prices (the argument in full), a larger
// tree by its size and what closed its leaves.
void print_tree(std::ostream& out, const calc::ResourceTable& r, const calc::CoveringProblem& problem,
                const calc::Measure& measure, const calc::BoundNode& tree, int indent) {
  if (tree.leaf && !tree.prices.empty()) {
    print_price_argument(out, r, problem, measure, tree.prices, indent);
    return;
  }
  if (tree.leaf) {
    out << pad(indent) << "counting bound at the root: " << tree.bound << "\n";
    return;
  }
  const LeafCounts leaves = count_leaves(tree);
  out << pad(indent)
      << fmt::format(
             "case split over which covers the agents take: {} node(s); {} case(s) closed by counting, {} by prices\n",
             calc::tree_size(tree), leaves.by_counting, leaves.by_prices);
}

// Why nothing less works: the counting bound at the root when the tree is one leaf, else the search size.
void print_refutation(std::ostream& out, const calc::ResourceTable& r, const prover::DirectionResult& d, int indent) {
  const calc::BoundNode& tree = d.feasibility.tree;
  if (tree.leaf && tree.prices.empty()) {
    out << pad(indent) << "counting bound:";
    calc::ResourceCounts common_use[2];
    for (const calc::DemandGroup& g : d.problem.groups) {
      calc::ResourceCounts common = g.covers.front();
      for (const calc::Cover& c : g.covers) {
        for (auto it = common.begin(); it != common.end();) {
          const std::uint64_t m = std::min(it->second, get(c, it->first));
          if (m == 0) it = common.erase(it);
          else {
            it->second = m;
            ++it;
          }
        }
      }
      for (const auto& [id, n] : common) common_use[g.pool][id] += n * g.count;
    }
    bool any = false;
    for (int pool : {calc::on_body, calc::off_board}) {
      for (const auto& [id, n] : common_use[pool]) {
        const std::uint64_t have = get(d.problem.available[pool], id) + get(d.extra, id);
        if (n > have) {
          out << fmt::format("\n{}{} needs {} x {} at once{}, {} and the additions have {}", pad(indent + 2),
                             d.from->name, n, r[id].name, pool == calc::off_board ? " off-board" : "", d.to->name,
                             have);
          any = true;
        }
      }
    }
    if (!any) out << " the demands' common part already exceeds what is there";
    out << "\n";
  } else {
    print_tree(out, r, d.problem, calc::Measure{d.extra, true}, tree, indent);
  }
}

}  // namespace

std::string format_least(const calc::ResourceTable& r, const prover::Optimum& least) {
  if (!least.searched) return "not searched";
  std::string out;
  for (const calc::ResourceCounts& c : least.least_additions) out += (out.empty() ? "" : " | ") + braces(r, c);
  if (out.empty()) out = "{}";
  if (least.alternatives_capped) out += " | ... (list capped)";
  if (!least.complete) {
    // An incumbent, not the least: say what is proved below it.
    return fmt::format("best found {} (cost {}; the least costs at least {}, gap {}; search stopped)", out, least.value,
                       least.lower_bound, least.value - std::min(least.value, least.lower_bound));
  }
  return out + fmt::format(" (cost {})", least.value);
}

void print_direction(std::ostream& out, const calc::ResourceTable& r, const calc::SkillTable& skills,
                     const prover::DirectionResult& d, std::optional<std::uint64_t> bits, bool minimal,
                     const Style& style, int indent) {
  using S = prover::Feasibility::Status;
  const bool served = d.feasibility.status == S::feasible;
  const std::string rel = bits ? fmt::format("<={}", *bits) : "<=";
  const std::string head = fmt::format("{} {} {}{}", d.from->name, rel, d.to->name,
                                       d.extra.empty() ? "" : " + " + calc::format_counts(r, d.extra));
  // A reduction that holds with additions that are not minimal is not a failed reduction: say which part failed.
  const bool reduces = served && d.channels_ok;
  std::string verdict = d.unknown ? style.warn("unknown (budget: " + d.unknown_reason + ")")
                        : reduces && (!minimal || d.minimal_ok.value_or(false)) ? style.good("holds")
                        : reduces ? style.bad("holds, but the additions are not minimal")
                                  : style.bad("fails");
  out << pad(indent) << head << ": " << verdict << "\n";
  std::string least = format_least(r, d.least);
  if (!d.least.searched) {
    least += d.problem.covers_capped ? " (the list of covers is incomplete)"
                                     : " (the verdict does not need it; -v or `iinv reduce` searches it)";
  }
  out << pad(indent + 2)
      << fmt::format("least additions R* = {}, least added communication k* = {} bits\n", least,
                     d.channels.unmatched_bits);
  print_unfolding(out, r, skills, *d.from, indent + 2);
  out << pad(indent + 2)
      << fmt::format("{}'s signature: {}", d.to->name, braces(r, d.problem.available[calc::on_body]));
  if (!d.problem.available[calc::off_board].empty())
    out << ", off-board " << braces(r, d.problem.available[calc::off_board]);
  out << "\n";
  if (served) {
    print_installation(out, r, d, d.feasibility.witness, indent + 2);
  } else if (d.feasibility.status == S::infeasible) {
    out << pad(indent + 2) << "not served with " << (d.extra.empty() ? "nothing added" : braces(r, d.extra)) << ":\n";
    print_refutation(out, r, d, indent + 4);
  }
  print_channels(out, d, bits, indent + 2);
  if (minimal && served) {
    if (d.minimal_ok.value_or(false)) {
      out << pad(indent + 2)
          << fmt::format("minimal: no addition cheaper than cost {} serves {}, and nothing inside R does\n",
                         calc::total_cost(r, d.extra), d.from->name);
      print_tree(out, r, d.problem, calc::Measure{{}, false}, d.minimal_tree, indent + 4);
    } else if (d.better) {
      const auto better = calc::additions_needed(d.problem, *d.better);
      out << pad(indent + 2)
          << fmt::format("not minimal: {} (cost {}) serves too\n", braces(r, better), calc::total_cost(r, better));
    }
  }
}

void print_claim(std::ostream& out, const frontend::Program& program, const driver::CheckedClaim& claim,
                 const Style& style, bool verbose) {
  const prover::ClaimResult& r = claim.result;
  const std::string where = diag::location(*program.sources, claim.source->span);
  std::string outcome;
  if (!r.kernel.accepted()) {
    outcome = style.bad(fmt::format("kernel rejected the certificate ({}: {})",
                                    kernel::rejection_name(r.kernel.rejection), r.kernel.detail));
  } else if (r.verdict == prover::Verdict::unknown) {
    outcome = style.warn("unknown (budget)");
  } else {
    outcome = (r.verdict == prover::Verdict::holds ? "holds" : "refuted") +
              std::string(r.as_written ? ", as written" : ", NOT as written");
    outcome = r.as_written ? style.good(outcome) : style.bad(outcome);
  }
  out << style.bold(where) << "  claim " << claim.source->text << "\n  " << outcome;
  if (r.certificate && r.kernel.accepted()) out << style.dim("  [certificate checked by the kernel]");
  out << "\n";
  if (!verbose && r.as_written) return;
  for (const prover::DirectionResult& d : r.directions) {
    const bool minimal = r.claim.minimal && &d == &r.directions.front();
    print_direction(out, program.model.resources, program.model.skills, d, r.claim.bits, minimal, style, 4);
  }
}

}  // namespace iinv::report
