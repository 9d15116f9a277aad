// The exact sorting search (sorting.hpp): one line angle per interval between the critical angles where some part's
// outcome changes, breadth first over deduplicated outcomes.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "sorting.hpp"
#include "sorting_parts.hpp"

namespace iinv::mems {
namespace {

constexpr double pi = std::numbers::pi;
using sorting_detail::PartModel;

// Per part, the sorted basin indices (0 .. count - 1) it can rest in, relative to the last line.
using State = std::vector<std::vector<long>>;

struct Node {
  State state;
  long parent = -1;
  double turn = 0.0;  // line angle of this squeeze minus the previous one
};

long reduce(long k, long n) { return ((k % n) + n) % n; }

// The basins part `model` can reach from basins `from` when the next line is `turn` past the last: a part resting
// at stable angle s relative to the old line sees the new one at s + turn, within +-slack.
std::vector<long> squeeze(const PartModel& model, const std::vector<long>& from, double turn, double slack) {
  const long n = static_cast<long>(model.function.count());
  std::vector<long> to;
  for (long k : from) {
    const double theta = model.function.stable(k) + turn;
    for (double probe : {theta - slack, theta + slack}) to.push_back(reduce(model.function.basin_of(probe), n));
  }
  std::sort(to.begin(), to.end());
  to.erase(std::unique(to.begin(), to.end()), to.end());
  return to;
}

// Turns in [0, pi) at which some probe of some part crosses one of its unstable angles: turn = u_j - s_k -+ slack.
// Critical angles closer than 1e-12 rad are merged (an outcome confined to a narrower interval is not physical).
std::vector<double> critical_turns(const std::vector<PartModel>& models, const State& state, double slack) {
  std::vector<double> turns;
  for (std::size_t p = 0; p < models.size(); ++p) {
    const SqueezeFunction& f = models[p].function;
    const long n = static_cast<long>(f.count());
    // Unstable angles over a whole pi: the function repeats with its period, pi / period times.
    const long copies = std::max(1L, std::lround(pi / f.period()));
    for (long k : state[p])
      for (long j = 0; j < n * copies; ++j)
        for (double sign : {-1.0, 1.0}) {
          double turn = std::fmod(f.unstable(j) - f.stable(k) + sign * slack, pi);
          if (turn < 0.0) turn += pi;
          turns.push_back(turn);
        }
  }
  std::sort(turns.begin(), turns.end());
  std::vector<double> merged;
  for (double t : turns)
    if (merged.empty() || t - merged.back() > 1e-12) merged.push_back(t);
  if (merged.size() > 1 && merged.front() + pi - merged.back() <= 1e-12) merged.pop_back();
  return merged;
}

std::vector<std::vector<double>> stable_angles_of(const std::vector<PartModel>& models, const State& state) {
  std::vector<std::vector<double>> angles(models.size());
  for (std::size_t p = 0; p < models.size(); ++p)
    for (long k : state[p]) angles[p].push_back(models[p].function.stable(k));
  return angles;
}

std::vector<double> program_of(const std::vector<Node>& nodes, long index) {
  std::vector<double> turns;
  for (long i = index; nodes[static_cast<std::size_t>(i)].parent >= 0; i = nodes[static_cast<std::size_t>(i)].parent)
    turns.push_back(nodes[static_cast<std::size_t>(i)].turn);
  std::reverse(turns.begin(), turns.end());
  std::vector<double> angles{0.0};
  for (double turn : turns) angles.push_back(std::fmod(angles.back() + turn, pi));
  return angles;
}

}  // namespace

SortingResult find_sorting_program(const std::vector<std::pair<std::string, Polygon>>& parts, double gate_tolerance,
                                   std::size_t length_bound, double slack, std::size_t state_budget) {
  SortingResult result;
  const auto models = sorting_detail::build_models(parts, length_bound, slack, result);
  if (!models) return result;
  // After the first squeeze (at angle 0) each part may rest in any of its basins.
  State first;
  for (const PartModel& model : *models) {
    std::vector<long> all(model.function.count());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<long>(k);
    first.push_back(all);
  }
  std::vector<Node> nodes{{first, -1, 0.0}};
  std::map<State, long> seen{{first, 0}};
  std::vector<long> level{0};
  for (std::size_t length = 1; length <= result.length_bound && !level.empty(); ++length) {
    // Every state of this length is a distinct outcome; keep the widest gap among those the gate accepts.
    long best = -1;
    double best_gap = -1.0;
    for (long index : level) {
      ++result.programs_tried;
      const auto outcome = sorting_detail::gate_outcome(
          *models, stable_angles_of(*models, nodes[static_cast<std::size_t>(index)].state));
      if (outcome.gap >= gate_tolerance && outcome.gap > best_gap) {
        best = index;
        best_gap = outcome.gap;
      }
    }
    if (best >= 0) {
      const auto outcome =
          sorting_detail::gate_outcome(*models, stable_angles_of(*models, nodes[static_cast<std::size_t>(best)].state));
      sorting_detail::record_program(program_of(nodes, best), outcome, result);
      return result;
    }
    if (length == result.length_bound) break;
    std::vector<long> next;
    for (long index : level) {
      const State state = nodes[static_cast<std::size_t>(index)].state;
      const std::vector<double> turns = critical_turns(*models, state, slack);
      for (std::size_t i = 0; i < turns.size(); ++i) {
        // One turn inside each interval between consecutive critical turns (the last wraps around pi).
        const double upper = i + 1 < turns.size() ? turns[i + 1] : turns.front() + pi;
        const double turn = std::fmod(0.5 * (turns[i] + upper), pi);
        State child;
        for (std::size_t p = 0; p < models->size(); ++p) child.push_back(squeeze((*models)[p], state[p], turn, slack));
        if (seen.count(child) > 0) continue;
        if (seen.size() >= state_budget) {
          result.exhaustive = false;
          continue;
        }
        seen.emplace(child, static_cast<long>(nodes.size()));
        next.push_back(static_cast<long>(nodes.size()));
        nodes.push_back({child, index, turn});
      }
    }
    level = std::move(next);
  }
  result.reason = "no program of at most " + std::to_string(result.length_bound) +
                  " squeezes separates the parts by the gate tolerance (" + std::to_string(seen.size()) +
                  " distinct outcomes" + (result.exhaustive ? ", all of them" : ", state budget reached") + ")";
  return result;
}

}  // namespace iinv::mems
