#include "design/front.hpp"

#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include "calculus/cover_memo.hpp"
#include "design/team_check.hpp"
#include "design/team_lp.hpp"

namespace iinv::design {

DesignQuery query_of(const elab::Design& d) {
  return DesignQuery{d.text, d.tasks, d.catalogue, d.max_bodies, d.max_bits};
}

namespace {

// The least team at each body bound, from the query's bound down: each search's team sets the next bound
// one below its own body count, so every step of the cost-against-bodies staircase is found once.
// One team LP serves the whole chain (and later the task's tie searches): each search only tightens bounds.
void solve_task(TaskDesign& t, TeamLp& lp, prover::Budget& budget, DesignResult& out) {
  const TeamProblem& p = *t.problem;
  std::uint64_t bound = p.max_bodies;
  while (bound >= p.min_bodies) {
    TaskSolve s;
    s.least = least_team(p, bound, budget, lp, t.solves.empty() ? nullptr : &t.solves.back().least);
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
// The search's own installation is handed over, so the prover need not search for it again.
prover::ClaimResult serve(const TaskDesign& t, const Team& team, const calc::ResourceCounts& additions,
                          const calc::Assignment& installation, std::size_t plan, const elab::Model& model,
                          const prover::ProverOptions& options) {
  const TeamProblem& p = *t.problem;
  const ChannelPlan& channels = p.plans[plan];
  calc::Protocol protocol = team_protocol(p, team, channels.bought);
  calc::ClaimStatement claim;
  claim.lhs = t.task;
  claim.rhs = protocol.name;
  claim.bits = channels.bits;
  claim.additions = additions;
  claim.text = fmt::format("{} <={} {}", t.task, channels.bits, protocol.name);
  if (!additions.empty()) claim.text += " + " + calc::format_counts(model.resources, additions);
  prover::ProverOptions serving = options;
  serving.least = prover::LeastAdditions::when_not_as_written;
  serving.installation_hint = &installation;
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
void find_ties(FrontPoint& point, const std::vector<std::unique_ptr<TeamLp>>& lps, const elab::Model& model,
               const prover::ProverOptions& options, std::uint64_t& nodes_left, DesignResult& out) {
  point.teams_here = 0;
  for (std::size_t i = 0; i < out.tasks.size(); ++i) {
    const TaskDesign& t = out.tasks[i];
    if (t.excluded_by_bits || point.bodies < t.problem->min_bodies || point.bodies > t.problem->max_bodies) continue;
    // Only the task's least channels within the point's bits can leave its bodies the point's cost (any
    // dearer purchase would need a team cheaper than the proved least), and only if they leave exactly its bits.
    const auto plan = cheapest_plan_within(t.problem->plans, point.bits);
    if (!plan || t.problem->plans[*plan].bits != point.bits) continue;
    const std::uint64_t channel_cost = t.problem->plans[*plan].cost;
    if (channel_cost > point.cost) continue;
    // The task's team tree at the point's bodies, checked: only its leaves at or below the cost can hold ties.
    const TeamNode* proof = nullptr;
    for (const TaskSolve& s : t.solves) {
      if (s.least.max_bodies >= point.bodies && s.check_error.empty() && s.least.threshold >= point.cost - channel_cost)
        proof = &s.least.tree;
    }
    const Ties ties =
        tied_teams(*t.problem, *lps[i], point.bodies, point.cost - channel_cost, i == point.task ? point.team : Team{},
                   tie_list_cap, std::min(tie_budget, nodes_left), proof);
    nodes_left -= std::min(nodes_left, ties.nodes);
    point.teams_here += ties.count;
    point.ties_complete = point.ties_complete && ties.complete;
    for (const TiedTeam& tied : ties.teams) {
      if (point.ties.size() >= tie_list_cap) break;
      TiedPoint tp{i, tied.team, tied.additions, *plan,
                   serve(t, tied.team, tied.additions, tied.installation, *plan, model, options)};
      record_serving(tp.serving, point, out);
      point.ties.push_back(std::move(tp));
    }
  }
  // The point's own team is among those found unless the tie search ran out before reaching it.
  point.teams_here = std::max<std::uint64_t>(point.teams_here, point.ties.size() + 1);
}

}  // namespace

DesignResult run_design(const elab::Model& model, const DesignQuery& query, const prover::ProverOptions& given) {
  // Every serving claim (a point's and each listed tie's) covers the same task's demands over the same
  // robot types: their covers and signatures are computed once per query, not once per claim (the options
  // given may bring a memo of their own, over the same table). The kernel recomputes its own.
  calc::CoverMemo memo(model.resources);
  prover::ProverOptions options = given;
  if (!options.covers || &options.covers->resources() != &model.resources) options.covers = &memo;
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
      // Excluded when even the most channels the catalogue sells leave more bits than allowed.
      t.excluded_by_bits = query.max_bits && t.problem->plans.back().bits > *query.max_bits;
    }
    out.tasks.push_back(std::move(t));
  }
  if (out.input_error) return out;
  std::vector<std::unique_ptr<TeamLp>> lps;  // per task, once the tasks no longer move
  for (TaskDesign& t : out.tasks) {
    lps.push_back(t.excluded_by_bits ? nullptr : std::make_unique<TeamLp>(*t.problem));
    if (lps.back()) solve_task(t, *lps.back(), budget, out);
  }

  // Candidates: every search's team with each of its task's channel plans (within max-bits); the front
  // keeps those no other beats (ties to the first found).
  std::vector<FrontPoint> candidates;
  for (std::size_t i = 0; i < out.tasks.size(); ++i) {
    const TeamProblem& p = *out.tasks[i].problem;
    for (const TaskSolve& s : out.tasks[i].solves) {
      if (s.least.team.empty() || s.least.cost >= p.no_team_cost) continue;
      for (std::size_t plan = 0; plan < p.plans.size(); ++plan) {
        if (query.max_bits && p.plans[plan].bits > *query.max_bits) continue;
        FrontPoint fp;
        fp.task = i;
        fp.plan = plan;
        fp.cost = s.least.cost + p.plans[plan].cost;
        fp.bits = p.plans[plan].bits;
        fp.bodies = TeamProblem::bodies(s.least.team);
        fp.team = s.least.team;
        fp.additions = s.least.additions;
        fp.installation = s.least.installation;
        fp.proved = s.least.status == LeastTeam::Status::found;
        fp.lower_bound = s.least.lower_bound + p.plans[plan].cost;
        candidates.push_back(std::move(fp));
      }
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
    point.serving =
        serve(out.tasks[point.task], point.team, point.additions, point.installation, point.plan, model, options);
    record_serving(point.serving, point, out);
    // Nothing cheaper: for each task whose channels can get within the point's bits, its search whose body
    // bound covers the point's, plus the least those channels cost (a team's bodies never bear on them).
    for (std::size_t i = 0; i < out.tasks.size(); ++i) {
      const TaskDesign& t = out.tasks[i];
      if (t.excluded_by_bits) continue;
      const auto plan = cheapest_plan_within(t.problem->plans, point.bits);
      if (!plan) continue;
      NoCheaper nc;
      nc.task = i;
      nc.channel_cost = t.problem->plans[*plan].cost;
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
      if (!s.check_error.empty() || s.least.threshold + nc.channel_cost < point.cost) point.proved = false;
      point.no_cheaper.push_back(nc);
    }
    if (point.proved) find_ties(point, lps, model, options, tie_nodes_left, out);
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
