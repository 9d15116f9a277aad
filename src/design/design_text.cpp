#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "design/design_output.hpp"
#include "report/proof_text.hpp"

namespace iinv::design {

namespace {

std::string additions_text(const elab::Model& model, const calc::ResourceCounts& a) {
  return a.empty() ? "-" : calc::format_counts(model.resources, a);
}

// The team's bodies, then any channels it buys.
std::string team_text(const TeamProblem& p, const Team& team, std::size_t plan) {
  const std::string channels = channels_text(p.plans[plan].bought);
  return team_name(p, team) + (channels.empty() ? "" : " + " + channels);
}

struct TreeCounts {
  std::size_t nodes = 0, priced = 0, fixed = 0, kernel_nodes = 0;
};
void count(const TeamNode& n, TreeCounts& c) {
  ++c.nodes;
  if (n.kind == TeamNode::Kind::priced) ++c.priced;
  if (n.kind == TeamNode::Kind::fixed) ++c.fixed, c.kernel_nodes += calc::tree_size(n.additions);
  for (const TeamChild& ch : n.children) count(ch.node, c);
}

std::string teams_here_text(const FrontPoint& p) {
  if (!p.proved) return "-";
  return p.ties_complete ? std::to_string(p.teams_here) : fmt::format(">= {}", p.teams_here);
}

// The other teams at each point, as many as were listed, and how many there are in all.
std::string ties_text(const elab::Model& model, const DesignResult& r) {
  std::string out;
  for (const FrontPoint& p : r.front) {
    if (p.ties.empty()) continue;
    out += fmt::format("  also at ({}, {}, {}):", p.cost, p.bits, p.bodies);
    for (const TiedPoint& t : p.ties) {
      const TeamProblem& tp = *r.tasks[t.task].problem;
      out += fmt::format(" {}{}{};", r.tasks.size() > 1 ? r.tasks[t.task].task + ": " : "", team_name(tp, t.team),
                         t.additions.empty() ? "" : " + " + calc::format_counts(model.resources, t.additions));
    }
    out.pop_back();
    const std::uint64_t listed = p.ties.size() + 1;
    if (!p.ties_complete) {
      out += fmt::format(" (at least {} teams here; the tie search ran out of its budget)", p.teams_here);
    } else if (p.teams_here > listed) {
      out += fmt::format(" ({} teams here; {} of the others are listed)", p.teams_here, p.ties.size());
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::string front_table(const elab::Model& model, const DesignResult& r) {
  std::vector<std::vector<std::string>> rows = {
      {"cost", "bits", "bodies", "task", "team", "additions", "least", "teams here"}};
  for (const FrontPoint& p : r.front) {
    const TeamProblem& tp = *r.tasks[p.task].problem;
    rows.push_back({std::to_string(p.cost), std::to_string(p.bits), std::to_string(p.bodies), r.tasks[p.task].task,
                    team_text(tp, p.team, p.plan), additions_text(model, p.additions),
                    p.proved ? "proved" : fmt::format("not proved (>= {})", p.lower_bound), teams_here_text(p)});
  }
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) line += fmt::format("{:<{}}  ", row[i], width[i]);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += "  " + line + "\n";
  }
  return out;
}

void print_design(std::ostream& out, const elab::Model& model, const DesignResult& r, const report::Style& style,
                  bool verbose) {
  out << style.bold("design " + r.query.text) << "\n";
  if (r.input_error) {
    out << "  " << style.bad("error") << ": " << r.error << "\n";
    return;
  }
  std::string verdict;
  if (r.budget_exhausted) verdict = style.warn("unknown (budget)");
  else if (!r.certificates_ok) verdict = style.bad("rejected");
  else if (r.as_written) verdict = *r.as_written ? style.good("as written") : style.bad("not as written");
  else verdict = r.front.empty() ? style.bad("no team serves") : style.good("front found");
  out << "  " << verdict;
  if (!r.verdict_detail.empty()) out << ": " << r.verdict_detail;
  out << (r.certificates_ok ? "  [certificates checked]" : "") << "\n";
  for (const TaskDesign& t : r.tasks) {
    const TeamProblem& p = *t.problem;
    out << fmt::format("  task {}: {} agent{}, k* = {} bits ({}), bodies {}..{}{}\n", t.task, p.min_bodies,
                       p.min_bodies == 1 ? "" : "s", p.task_bits,
                       p.plans.size() > 1 ? "with no channels bought" : "a team brings no channels", p.min_bodies,
                       p.max_bodies, t.excluded_by_bits ? "; not searched: k* is above max-bits" : "");
    for (std::size_t i = 1; i < p.plans.size(); ++i) {
      out << fmt::format("    channels: k* = {} for {} ({})\n", p.plans[i].bits, p.plans[i].cost,
                         channels_text(p.plans[i].bought));
    }
    for (const TaskSolve& s : t.solves) {
      TreeCounts c;
      count(s.least.tree, c);
      std::string what;
      switch (s.least.status) {
        case LeastTeam::Status::found:
          what = fmt::format("least cost {} ({})", s.least.cost, team_name(p, s.least.team));
          break;
        case LeastTeam::Status::none: what = "no team serves"; break;
        case LeastTeam::Status::budget:
          what =
              s.least.team.empty()
                  ? fmt::format("budget ran out: no team found yet, every team costs at least {}", s.least.lower_bound)
                  : fmt::format("budget ran out: best {} ({}), every team costs at least {} (gap {})", s.least.cost,
                                team_name(p, s.least.team), s.least.lower_bound,
                                s.least.cost - std::min(s.least.cost, s.least.lower_bound));
          break;
      }
      out << fmt::format(
          "    at most {} bodies: {}; team tree {} nodes ({} priced leaves, {} fixed teams with {} "
          "kernel-tree nodes), {}\n",
          s.least.max_bodies, what, c.nodes, c.priced, c.fixed, c.kernel_nodes,
          s.check_error.empty() ? "checked" : "NOT accepted: " + s.check_error);
    }
  }
  if (r.front.empty()) return;
  out << "  front (total cost, added bits k*, bodies):\n" << front_table(model, r) << ties_text(model, r);
  if (!verbose) return;
  for (std::size_t i = 0; i < r.front.size(); ++i) {
    const FrontPoint& p = r.front[i];
    const TaskDesign& t = r.tasks[p.task];
    out << fmt::format("  point {}: {}  {}  [kernel: {}]\n", i + 1, p.serving.claim.text,
                       prover::verdict_name(p.serving.verdict),
                       p.serving.kernel.accepted() ? "accepted" : kernel::rejection_name(p.serving.kernel.rejection));
    for (const prover::DirectionResult& d : p.serving.directions) {
      report::print_direction(out, model.resources, t.problem->skills, d, p.bits, false, style, 4);
    }
    for (const TiedPoint& tied : p.ties) {
      const kernel::KernelResult& k = tied.serving.kernel;
      out << fmt::format("    tie: {}  {}  [kernel: {}]\n", tied.serving.claim.text,
                         prover::verdict_name(tied.serving.verdict),
                         k.accepted() ? "accepted" : kernel::rejection_name(k.rejection));
    }
    for (const NoCheaper& nc : p.no_cheaper) {
      const TaskDesign& other = r.tasks[nc.task];
      if (nc.too_few_bodies) {
        out << fmt::format("    nothing cheaper for {}: it needs {} bodies, more than {}\n", other.task,
                           other.problem->min_bodies, p.bodies);
        continue;
      }
      const TaskSolve& s = other.solves[nc.solve];
      out << fmt::format(
          "    nothing cheaper for {} (k* <= {}): every team of at most {} bodies costs at least {} "
          "(team tree, {}){}\n",
          other.task, p.bits, s.least.max_bodies, s.least.threshold, s.check_error.empty() ? "checked" : "NOT accepted",
          nc.channel_cost > 0 ? fmt::format(", plus at least {} for its channels", nc.channel_cost) : "");
    }
  }
}

}  // namespace iinv::design
