// The covering bound (DenseCovering::lower_bound): exact on complete assignments, and never above the
// cheapest completion of a partial one. The second method is tests/prover/brute_force.hpp's direct count.
#include <gtest/gtest.h>

#include <functional>

#include "calculus/covering.hpp"
#include "prover/brute_force.hpp"

namespace iinv::calc {
namespace {

// Resources: wheel (effector, cost 2), contact (cost 1), gyro (cost 3), skin provides gyro (cost 1),
// ring provides skin and contact (cost 4). Groups: 3 agents demanding {wheel, gyro}, 2 demanding
// {contact, gyro}, an off-board demand {contact}. B offers 2 wheel, 1 skin, 1 contact on bodies and 1 ring off-board.
struct Example {
  ResourceTable resources;
  CoveringProblem problem;
  ResourceId wheel{}, contact{}, gyro{}, skin{}, ring{};

  Example() {
    auto add = [&](std::string name, Kind kind, std::uint64_t cost, std::vector<ResourceId> provides) {
      Resource r;
      r.name = std::move(name);
      r.kind = kind;
      r.exclusive = kind == Kind::effector;
      r.cost = cost;
      r.provides = std::move(provides);
      return resources.add(std::move(r));
    };
    wheel = add("wheel", Kind::effector, 2, {});
    contact = add("contact", Kind::sensor, 1, {});
    gyro = add("gyro", Kind::sensor, 3, {});
    skin = add("skin", Kind::sensor, 1, {gyro});
    ring = add("ring", Kind::sensor, 4, {skin, contact});
    resources.close();
    group(3, on_body, {{wheel, 1}, {gyro, 1}});
    group(2, on_body, {{contact, 1}, {gyro, 1}});
    group(1, off_board, {{contact, 1}});
    problem.available[on_body] = {{wheel, 2}, {skin, 1}, {contact, 1}};
    problem.available[off_board] = {{ring, 1}};
  }
  void group(std::uint64_t count, int pool, ResourceCounts units) {
    DemandGroup g;
    g.count = count;
    g.pool = pool;
    g.demand.units = std::move(units);
    g.covers = minimal_covers(resources, g.demand, {}).covers;
    problem.groups.push_back(std::move(g));
  }
};

// Calls `f` with every complete assignment of the problem.
void for_each_assignment(const CoveringProblem& p, const std::function<void(const Assignment&)>& f) {
  Assignment x(p.groups.size());
  std::function<void(std::size_t, std::size_t, std::uint64_t)> go = [&](std::size_t g, std::size_t c,
                                                                        std::uint64_t left) {
    if (g == p.groups.size()) return f(x);
    const std::size_t n = p.groups[g].covers.size();
    if (c == 0) x[g].assign(n, 0);
    if (c + 1 == n) {
      x[g][c] = left;
      return go(g + 1, 0, g + 1 < p.groups.size() ? p.groups[g + 1].count : 0);
    }
    for (std::uint64_t v = 0; v <= left; ++v) {
      x[g][c] = v;
      go(g, c + 1, left - v);
    }
  };
  go(0, 0, p.groups.empty() ? 0 : p.groups[0].count);
}

PartialAssignment exact(const Assignment& x, bool drop_last) {
  PartialAssignment partial(x.size());
  for (std::size_t g = 0; g < x.size(); ++g) {
    const std::size_t keep = drop_last && !x[g].empty() ? x[g].size() - 1 : x[g].size();
    for (std::size_t c = 0; c < keep; ++c) partial[g].push_back({x[g][c], x[g][c]});
  }
  return partial;
}

TEST(CoveringBound, TheExampleHasTheCoversWorkedOutByHand) {
  Example e;
  // {wheel, gyro}: wheel+gyro, wheel+skin, wheel+ring. {contact, gyro}: contact+gyro, contact+skin, ring.
  EXPECT_EQ(e.problem.groups[0].covers.size(), 3u);
  EXPECT_EQ(e.problem.groups[1].covers.size(), 3u);
  EXPECT_EQ(e.problem.groups[2].covers.size(), 2u);  // contact, ring
}

TEST(CoveringBound, ExactOnEveryCompleteAssignment) {
  Example e;
  const DenseCovering dense(e.resources, e.problem, Measure{{}, false});
  std::size_t seen = 0;
  for_each_assignment(e.problem, [&](const Assignment& x) {
    ++seen;
    ASSERT_TRUE(assignment_shape_ok(e.problem, x));
    const std::uint64_t direct = total_cost(e.resources, additions_needed(e.problem, x));
    EXPECT_EQ(dense.value(x), direct);
    EXPECT_EQ(dense.lower_bound(exact(x, false)), direct);
    // Leaving the last cover implicit (it takes the rest) is the same assignment.
    EXPECT_EQ(dense.lower_bound(exact(x, true)), direct);
  });
  EXPECT_EQ(seen, 10u * 6u * 2u);  // compositions: C(3+2,2) * C(2+2,2) * C(1+1,1)
}

TEST(CoveringBound, NeverAboveTheCheapestCompletion) {
  Example e;
  for (const Measure& m : {Measure{{}, false}, Measure{{}, true}, Measure{{{e.gyro, 1}}, true}}) {
    const DenseCovering dense(e.resources, e.problem, m);
    // Partial assignments: group 0's first count in an interval, everything else open.
    for (std::uint64_t lo = 0; lo <= 3; ++lo) {
      for (std::uint64_t hi = lo; hi <= 3; ++hi) {
        PartialAssignment partial(e.problem.groups.size());
        partial[0].push_back({lo, hi});
        std::uint64_t cheapest = UINT64_MAX;
        for_each_assignment(e.problem, [&](const Assignment& x) {
          if (x[0][0] >= lo && x[0][0] <= hi) cheapest = std::min(cheapest, dense.value(x));
        });
        EXPECT_LE(dense.lower_bound(partial), cheapest) << lo << ".." << hi;
      }
    }
    std::uint64_t cheapest = UINT64_MAX;
    for_each_assignment(e.problem, [&](const Assignment& x) { cheapest = std::min(cheapest, dense.value(x)); });
    EXPECT_LE(dense.lower_bound(PartialAssignment(e.problem.groups.size())), cheapest);
  }
}

TEST(CoveringBound, TheLeastCostByHand) {
  // On bodies: 3 {wheel,gyro} agents need 3 wheels (B has 2: +1 wheel, cost 2) and 3 gyro-servers; 2
  // {contact,gyro} agents need 2 contact-servers and 2 gyro-servers. B has 1 skin and 1 contact on bodies.
  // Off-board the ring serves the contact demand. So 5 gyro-servers, 1 from B's skin: 4 more at least
  // (skin, cost 1 each), and 1 more contact (cost 1): 2 + 4 + 1 = 7, or a ring (cost 4) replacing
  // skin + contact (cost 2) costs more. Least cost 7.
  Example e;
  const testing::BruteResult brute = testing::brute_least(e.resources, e.problem);
  EXPECT_EQ(brute.least_cost, 7u);
  std::uint64_t cheapest = UINT64_MAX;
  const DenseCovering dense(e.resources, e.problem, Measure{{}, false});
  for_each_assignment(e.problem, [&](const Assignment& x) { cheapest = std::min(cheapest, dense.value(x)); });
  EXPECT_EQ(cheapest, 7u);
}

}  // namespace
}  // namespace iinv::calc
