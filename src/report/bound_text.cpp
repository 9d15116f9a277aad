#include "report/bound_text.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include <fmt/format.h>

namespace iinv::report {

namespace {

std::string pad(int n) { return std::string(static_cast<std::size_t>(n), ' '); }

std::uint64_t get(const calc::ResourceCounts& c, calc::ResourceId id) {
  auto it = c.find(id);
  return it == c.end() ? 0 : it->second;
}

// A price numerator over price_scale, as a person would write it: "1", "0.5", "0.333".
std::string price_text(double value) {
  std::string s = fmt::format("{:.3f}", value);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

double as_price(std::uint64_t numerator) {
  return static_cast<double>(numerator) / static_cast<double>(calc::price_scale);
}

}  // namespace

// The same sum as DenseCovering's price bound with nothing decided: each group's agents at their
// cheapest cover at these prices, less the value of the free supply; the integer printed last is the
// calculus's own, rounded up as the kernel rounds it.
void print_price_argument(std::ostream& out, const calc::ResourceTable& r, const calc::CoveringProblem& problem,
                          const calc::Measure& measure, const calc::ResourceCounts& prices, int indent) {
  std::string listed;
  for (const auto& [id, n] : prices)
    listed += fmt::format("{}{} {}", listed.empty() ? "" : ", ", r[id].name, price_text(as_price(n)));
  out << pad(indent) << "priced bound, each resource at a price of at most its "
      << (measure.unit_weights ? "weight (1)" : "cost") << ": " << listed << "\n";
  double paid = 0;
  for (const calc::DemandGroup& g : problem.groups) {
    double cheapest = std::numeric_limits<double>::max();
    for (const calc::Cover& c : g.covers) {
      double sum = 0;
      for (const auto& [id, n] : c) sum += as_price(get(prices, id)) * static_cast<double>(n);
      cheapest = std::min(cheapest, sum);
    }
    if (g.covers.empty()) continue;
    std::string agents;
    for (const std::string& a : g.agents) agents += (agents.empty() ? "" : ", ") + a;
    out << pad(indent + 2)
        << fmt::format("{} agent(s) of {}: the cheapest cover costs {} each\n", g.count, agents, price_text(cheapest));
    paid += cheapest * static_cast<double>(g.count);
  }
  double worth = 0;
  for (const auto& [id, n] : prices) {
    const std::uint64_t free = get(problem.available[calc::on_body], id) + get(problem.available[calc::off_board], id) +
                               get(measure.extra, id);
    worth += as_price(n) * static_cast<double>(free);
  }
  const calc::DenseCovering dense(r, problem, measure);
  const std::uint64_t bound = dense.lower_bound(calc::PartialAssignment(problem.groups.size()), prices);
  out << pad(indent + 2)
      << fmt::format("the instances there{} are worth {}; so every installation {} at least {} - {}, that is {}\n",
                     measure.extra.empty() ? "" : " and the additions", price_text(worth),
                     measure.unit_weights ? "lacks instances numbering" : "needs additions costing", price_text(paid),
                     price_text(worth), bound);
}

LeafCounts count_leaves(const calc::BoundNode& tree) {
  LeafCounts out;
  if (tree.leaf) {
    (tree.prices.empty() ? out.by_counting : out.by_prices) = 1;
    return out;
  }
  for (const calc::BoundChild& c : tree.children) {
    const LeafCounts sub = count_leaves(c.node);
    out.by_counting += sub.by_counting;
    out.by_prices += sub.by_prices;
  }
  return out;
}

}  // namespace iinv::report
