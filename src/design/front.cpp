#include "design/front.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "design/team_check.hpp"

namespace iinv::design {

DesignQuery query_of(const elab::Design& d) {
  return DesignQuery{d.text, d.tasks, d.catalogue, d.max_bodies, d.max_bits};
}

namespace {

// The least team at each body bound, from the query's bound down: each search's team sets the next bound
// one below its own body count, so every step of the cost-against-bodies staircase is found once.
void solve_task(TaskDesign& t, prover::Budget& budget, DesignResult& out) {
  const TeamProblem& p = *t.problem;
  std::uint64_t bound = p.max_bodies;
  while (bound >= p.min_bodies) {
    TaskSolve s;
    s.least = least_team(p, bound, budget);
    out.nodes += s.least.nodes;
    if (s.least.status == LeastTeam::Status::budget) {
      out.budget_exhausted = true;
      s.check_error = "the search ran out of budget";
    } else {
      s.check_error = check_team_tree(p, bound, s.least.tree, s.least.threshold);
      if (!s.check_error.empty()) out.certificates_ok = false;
    }
    const bool found = s.least.status == LeastTeam::Status::found;
    const std::uint64_t bodies = found ? TeamProblem::bodies(s.least.team) : 0;
    t.solves.push_back(std::move(s));
    if (!found || bodies <= p.min_bodies) break;
    bound = bodies - 1;
  }
}

bool dominates(const FrontPoint& a, const FrontPoint& b) {
  return a.cost <= b.cost && a.bits <= b.bits && a.bodies <= b.bodies;
}

// `TASK <=k TEAM + R`, decided by the prover and checked by the kernel. The design needs only "does T + R
// serve A?": the claim's least additions R* would be a second, costlier search that nothing here reads.
prover::ClaimResult serve(const TaskDesign& t, const Team& team, const calc::ResourceCounts& additions,
                          const elab::Model& model, const prover::ProverOptions& options) {
  const TeamProblem& p = *t.problem;
  calc::Protocol protocol = team_protocol(p, team);
  calc::ClaimStatement claim;
  claim.lhs = t.task;
  claim.rhs = protocol.name;
  claim.bits = p.task_bits;
  claim.additions = additions;
  claim.text = fmt::format("{} <={} {}", t.task, p.task_bits, protocol.name);
  if (!additions.empty()) claim.text += " + " + calc::format_counts(model.resources, additions);
  prover::ProverOptions serving = options;
  serving.least = prover::LeastAdditions::when_not_as_written;
  return prover::decide_claim(model.resources, p.skills, claim, p.task, std::move(protocol), serving);
}

// Unknown: the budget ran out before the installation was found again; anything else but a kernel-accepted
// "holds" is a rejected certificate.
void record_serving(const prover::ClaimResult& r, FrontPoint& point, DesignResult& out) {
  if (r.verdict == prover::Verdict::unknown) {
    out.budget_exhausted = true;
    point.proved = false;
  } else if (r.verdict != prover::Verdict::holds || !r.kernel.accepted()) {
    out.certificates_ok = false;
  }
}

// Every task at the point's bits may have teams at its cost and bodies: the point is proved, so none of
// them is cheaper and "at most the cost" finds exactly the ties.
void find_ties(FrontPoint& point, const elab::Model& model, const prover::ProverOptions& options,
               std::uint64_t& nodes_left, DesignResult& out) {
  point.teams_here = 0;
  for (std::size_t i = 0; i < out.tasks.size(); ++i) {
    const TaskDesign& t = out.tasks[i];
    if (t.excluded_by_bits || t.problem->task_bits != point.bits || point.bodies < t.problem->min_bodies ||
        point.bodies > t.problem->max_bodies) {
      continue;
    }
    const Ties ties = tied_teams(*t.problem, point.bodies, point.cost, i == point.task ? point.team : Team{},
                                 tie_list_cap, std::min(tie_budget, nodes_left));
    nodes_left -= std::min(nodes_left, ties.nodes);
    point.teams_here += ties.count;
    point.ties_complete = point.ties_complete && ties.complete;
    for (const TiedTeam& tied : ties.teams) {
      if (point.ties.size() >= tie_list_cap) break;
      TiedPoint tp{i, tied.team, tied.additions, serve(t, tied.team, tied.additions, model, options)};
      record_serving(tp.serving, point, out);
      point.ties.push_back(std::move(tp));
    }
  }
  // The point's own team is among those found unless the tie search ran out before reaching it.
  point.teams_here = std::max<std::uint64_t>(point.teams_here, point.ties.size() + 1);
}

}  // namespace

DesignResult run_design(const elab::Model& model, const DesignQuery& query, const prover::ProverOptions& options) {
  DesignResult out;
  out.query = query;
  auto cat = model.catalogues.find(query.catalogue);
  if (cat == model.catalogues.end()) {
    out.input_error = true;
    out.error = "unknown catalogue '" + query.catalogue + "'";
    return out;
  }
  prover::Budget budget;
  budget.nodes_left = options.budget;
  for (const std::string& name : query.tasks) {
    TaskDesign t;
    t.task = name;
    const auto side = model.side(name);
    if (!side) {
      t.error = "unknown protocol or skill '" + name + "'";
      out.input_error = true;
      out.error = t.error;
      out.tasks.push_back(std::move(t));
      continue;
    }
    TeamProblemOrError made = make_team_problem(model, cat->second, *side, query.max_bodies);
    if (!made.problem) {
      t.error = made.error;
      out.input_error = true;
      out.error = made.error;
    } else {
      t.problem = std::move(made.problem);
      t.excluded_by_bits = query.max_bits && t.problem->task_bits > *query.max_bits;
      if (!t.excluded_by_bits) solve_task(t, budget, out);
    }
    out.tasks.push_back(std::move(t));
  }
  if (out.input_error) return out;

  // Candidates: every search's team; the front keeps those no other beats (ties to the first found).
  std::vector<FrontPoint> candidates;
  for (std::size_t i = 0; i < out.tasks.size(); ++i) {
    for (const TaskSolve& s : out.tasks[i].solves) {
      if (s.least.team.empty() || s.least.cost >= out.tasks[i].problem->no_team_cost) continue;
      FrontPoint fp;
      fp.task = i;
      fp.cost = s.least.cost;
      fp.bits = out.tasks[i].problem->task_bits;
      fp.bodies = TeamProblem::bodies(s.least.team);
      fp.team = s.least.team;
      fp.additions = s.least.additions;
      fp.proved = s.least.status == LeastTeam::Status::found;
      fp.lower_bound = s.least.lower_bound;
      candidates.push_back(std::move(fp));
    }
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    bool beaten = false;
    for (std::size_t j = 0; j < candidates.size() && !beaten; ++j) {
      if (i == j || !dominates(candidates[j], candidates[i])) continue;
      const bool same = dominates(candidates[i], candidates[j]);
      beaten = !same || j < i;
    }
    if (!beaten) out.front.push_back(std::move(candidates[i]));
  }
  std::sort(out.front.begin(), out.front.end(), [](const FrontPoint& a, const FrontPoint& b) {
    return std::tie(a.cost, a.bits, a.bodies) < std::tie(b.cost, b.bits, b.bodies);
  });
  std::uint64_t tie_nodes_left = query_tie_budget;
  for (FrontPoint& point : out.front) {
    point.serving = serve(out.tasks[point.task], point.team, point.additions, model, options);
    record_serving(point.serving, point, out);
    // Nothing cheaper: for each task at no more bits, its search whose body bound covers the point's.
    for (std::size_t i = 0; i < out.tasks.size(); ++i) {
      const TaskDesign& t = out.tasks[i];
      if (t.excluded_by_bits || t.problem->task_bits > point.bits) continue;
      NoCheaper nc;
      nc.task = i;
      if (point.bodies < t.problem->min_bodies) {
        nc.too_few_bodies = true;
        point.no_cheaper.push_back(nc);
        continue;
      }
      std::size_t pick = t.solves.size();
      for (std::size_t s = 0; s < t.solves.size(); ++s) {
        if (t.solves[s].least.max_bodies >= point.bodies) pick = s;
      }
      if (pick == t.solves.size()) continue;  // not searched that low (budget): the point is not proved
      nc.solve = pick;
      const TaskSolve& s = t.solves[pick];
      if (!s.check_error.empty() || s.least.threshold < point.cost) point.proved = false;
      point.no_cheaper.push_back(nc);
    }
    if (point.proved) find_ties(point, model, options, tie_nodes_left, out);
  }
  return out;
}

void judge(DesignResult& r, const elab::Design& expected) {
  if (r.input_error) return;
  std::vector<elab::FrontPoint> found;
  for (const FrontPoint& p : r.front) found.push_back({p.cost, p.bits, p.bodies});
  auto points_text = [](const std::vector<elab::FrontPoint>& ps) {
    std::string s;
    for (const elab::FrontPoint& p : ps)
      s += fmt::format("{}({}, {}, {})", s.empty() ? "" : ", ", p.cost, p.bits, p.bodies);
    return s.empty() ? std::string("none") : s;
  };
  if (!r.certificates_ok) {
    r.as_written = false;
    r.verdict_detail = "a certificate was rejected";
    return;
  }
  if (r.budget_exhausted) {
    r.as_written = std::nullopt;
    r.verdict_detail = "the search ran out of budget; best front found " + points_text(found);
    return;
  }
  switch (expected.expect) {
    case elab::Design::Expect::none:
      r.as_written = r.front.empty();
      r.verdict_detail = r.front.empty() ? "no team serves" : "teams serve: " + points_text(found);
      break;
    case elab::Design::Expect::cost:
      if (r.front.empty()) {
        r.as_written = false;
        r.verdict_detail = "no team serves";
      } else {
        r.as_written = r.front.front().cost == expected.least_cost;
        r.verdict_detail = fmt::format("least cost {}", r.front.front().cost);
      }
      break;
    case elab::Design::Expect::front: {
      std::vector<elab::FrontPoint> want = expected.front;
      auto order = [](const elab::FrontPoint& a, const elab::FrontPoint& b) {
        return std::tie(a.cost, a.bits, a.bodies) < std::tie(b.cost, b.bits, b.bodies);
      };
      std::sort(want.begin(), want.end(), order);
      r.as_written = want == found;
      r.verdict_detail = "front " + points_text(found);
      break;
    }
  }
}

int exit_code(const DesignResult& r) {
  if (r.input_error) return 2;
  if (r.budget_exhausted) return 3;
  if (!r.certificates_ok) return 1;
  if (r.as_written.has_value()) return *r.as_written ? 0 : 1;
  return r.front.empty() ? 1 : 0;  // a query without expectation: no team serves
}

int exit_code(const std::vector<DesignResult>& results) {
  // Input errors first, then failures, then unknowns.
  int code = 0;
  for (const DesignResult& r : results) {
    const int c = exit_code(r);
    if (c == 2 || (c == 1 && code != 2) || (c == 3 && code == 0)) code = c;
  }
  return code;
}

}  // namespace iinv::design
