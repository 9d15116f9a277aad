#include "design/team_channels.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include <fmt/format.h>

namespace iinv::design {

namespace {

// One knapsack item: `count` channels of the task, carried by channels bought at `unit` each.
struct Item {
  calc::Channel::Kind kind;
  std::uint64_t bits = 0;   // of the task's channel
  std::uint64_t offer = 0;  // bits of the offer that carries it
  std::uint64_t unit = 0;
  std::uint64_t count = 0;
};

// A partial plan: bits carried so far, its cost, and how many of each item it buys.
struct State {
  std::uint64_t carried = 0;
  std::uint64_t cost = 0;
  std::vector<std::uint64_t> taken;
};

// The states no other beats: cost increasing, carried bits strictly increasing.
std::vector<State> pareto(std::vector<State> all) {
  std::sort(all.begin(), all.end(), [](const State& a, const State& b) {
    return std::tie(a.cost, b.carried) < std::tie(b.cost, a.carried);  // cost up, then most carried first
  });
  std::vector<State> out;
  for (State& s : all) {
    if (!out.empty() && s.carried <= out.back().carried) continue;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

ChannelPlans channel_plans(const std::vector<calc::Channel>& task, const std::vector<elab::CatalogueChannel>& offers) {
  ChannelPlans out;
  // The task's channels by kind and size; each carried by the cheapest offer of its kind with enough bits.
  std::map<std::pair<calc::Channel::Kind, std::uint64_t>, std::uint64_t> groups;
  std::uint64_t total = 0;
  for (const calc::Channel& c : task) {
    total += c.bits * c.multiplicity;
    if (c.bits > 0) groups[{c.kind, c.bits}] += c.multiplicity;
  }
  std::vector<Item> items;
  for (const auto& [key, count] : groups) {
    const elab::CatalogueChannel* best = nullptr;
    for (const elab::CatalogueChannel& o : offers) {
      if (o.kind != key.first || o.bits < key.second) continue;
      if (!best || o.cost < best->cost || (o.cost == best->cost && o.bits < best->bits)) best = &o;
    }
    if (best) items.push_back({key.first, key.second, best->bits, best->cost, count});
  }
  // Bounded knapsack: each item's count split in powers of two, every split a take-it-or-not choice.
  std::vector<State> states{{0, 0, std::vector<std::uint64_t>(items.size(), 0)}};
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::uint64_t left = items[i].count;
    for (std::uint64_t chunk = 1; left > 0; chunk *= 2) {
      const std::uint64_t n = std::min(chunk, left);
      left -= n;
      std::vector<State> next = states;
      for (const State& s : states) {
        State t = s;
        t.carried += n * items[i].bits;
        t.cost += n * items[i].unit;
        t.taken[i] += n;
        next.push_back(std::move(t));
      }
      states = pareto(std::move(next));
      if (states.size() > plan_cap) {
        out.error = "the task's channels can be bought in more ways than the design takes (" +
                    std::to_string(plan_cap) + " least-cost plans)";
        return out;
      }
    }
  }
  for (const State& s : states) {
    ChannelPlan p{s.cost, total - s.carried, {}};
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (s.taken[i] == 0) continue;
      calc::Channel c;
      c.kind = items[i].kind;
      c.bits = items[i].offer;
      c.multiplicity = s.taken[i];
      c.label = "bought";
      p.bought.push_back(std::move(c));
    }
    out.plans.push_back(std::move(p));
  }
  return out;
}

std::string channels_text(const std::vector<calc::Channel>& bought) {
  std::string out;
  for (const calc::Channel& c : bought) {
    const char* kind = c.kind == calc::Channel::Kind::link ? "link" : "broadcast";
    out += fmt::format("{}{} {}{} of {} bit{}", out.empty() ? "" : ", ", c.multiplicity, kind,
                       c.multiplicity == 1 ? "" : "s", c.bits, c.bits == 1 ? "" : "s");
  }
  return out;
}

std::optional<std::size_t> cheapest_plan_within(const std::vector<ChannelPlan>& plans, std::uint64_t bits) {
  for (std::size_t i = 0; i < plans.size(); ++i) {
    if (plans[i].bits <= bits) return i;
  }
  return std::nullopt;
}

}  // namespace iinv::design
