#pragma once
// The two baselines our design search is measured against, each computed without it:
// - brute force: every team multiset within the limits, its least additions by the prover's minimize;
// - CBC: the team integer program (robot counts, agents per cover, additions per resource and pool: the
//   rows of src/design/team_lp.cpp, all integer) written as an LP file and solved by CbcMain1; the front by
//   re-solving with one body fewer than the last optimum, as our search does.
#include <chrono>
#include <ctime>
#include <filesystem>
#include <tuple>
#include <vector>

#include "design/team_problem.hpp"

namespace iinv::bench {

/// This thread's CPU time, as a std::chrono clock.
struct ThreadClock {
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<ThreadClock>;
  static constexpr bool is_steady = true;
  static time_point now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return time_point(duration(std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec));
  }
};

/// (cost, bits, bodies), sorted.
using Point = std::tuple<std::uint64_t, std::uint64_t, std::uint64_t>;
std::vector<Point> pareto(std::vector<Point> all);

struct BruteForce {
  bool finished = false;  // every team evaluated within the node budget
  std::vector<Point> front;
};
/// `nodes`: the prover's search nodes for all teams together (some labs make single teams slow to price).
BruteForce brute_force_front(const design::TeamProblem& p, std::uint64_t nodes);

/// The integer program in CPLEX LP format, bodies between the problem's minimum and `max_bodies`.
std::string team_lp_file(const design::TeamProblem& p, std::uint64_t max_bodies);

struct CbcResult {
  bool finished = false;  // proved optimal or infeasible within the time limit
  bool feasible = false;
  std::uint64_t cost = 0;
  std::uint64_t bodies = 0;
  double seconds = 0;  // CBC's solves alone (not writing or reading the file)
};
CbcResult cbc_least(const design::TeamProblem& p, std::uint64_t max_bodies, const std::filesystem::path& dir,
                    double seconds);

struct CbcFront {
  bool finished = false;
  std::vector<Point> front;
  double seconds = 0;
};
/// `seconds`: for the whole chain of solves.
CbcFront cbc_front(const design::TeamProblem& p, const std::filesystem::path& dir, double seconds);

}  // namespace iinv::bench
