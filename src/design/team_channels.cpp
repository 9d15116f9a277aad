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

// Each state as a plan: `columns[i]` is the (kind, bits) of the channel bought `taken[i]` times.
std::vector<ChannelPlan> plans_of(const std::vector<State>& states, std::uint64_t total,
                                  const std::vector<std::pair<calc::Channel::Kind, std::uint64_t>>& columns) {
  std::vector<ChannelPlan> out;
  for (const State& s : states) {
    ChannelPlan p{s.cost, total - s.carried, {}};
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (s.taken[i] == 0) continue;
      calc::Channel c;
      c.kind = columns[i].first;
      c.bits = columns[i].second;
      c.multiplicity = s.taken[i];
      c.label = "bought";
      p.bought.push_back(std::move(c));
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::string too_many_plans() {
  return "the task's channels can be bought in more ways than the design takes (" + std::to_string(plan_cap) +
         " least-cost plans)";
}

// With limits the cheapest offer of a kind may run out and a channel falls to a dearer or larger one, and
// offers are shared between the task's sizes: no longer one knapsack item per size. Exact instead by
// enumerating, per kind, how many of each offer to buy (at most its limit, and never more than the task's
// channels it could carry); what a purchase carries is a matching in which a task channel of b bits may
// take any bought channel of at least b, and for such nested choices the largest task channels first, each
// on the smallest bought channel that fits, carry the most bits. Kinds are then combined.
constexpr std::uint64_t purchase_cap = 1 << 16;  // purchases enumerated per kind

struct Offer {
  std::uint64_t bits = 0, cost = 0, most = 0;  // most: the number that may be worth buying
};

// The bits carried by `bought[o]` channels of each offer (offers by increasing bits) of the task's
// channels `sizes` (bits, count), largest first.
std::uint64_t carried_bits(const std::vector<Offer>& offers, std::vector<std::uint64_t> bought,
                           const std::vector<std::pair<std::uint64_t, std::uint64_t>>& sizes) {
  std::uint64_t carried = 0;
  for (auto it = sizes.rbegin(); it != sizes.rend(); ++it) {
    std::uint64_t left = it->second;
    for (std::size_t o = 0; o < offers.size() && left > 0; ++o) {
      if (offers[o].bits < it->first) continue;
      const std::uint64_t n = std::min(left, bought[o]);
      bought[o] -= n;
      left -= n;
      carried += n * it->first;
    }
  }
  return carried;
}

ChannelPlans limited_plans(const std::vector<calc::Channel>& task, const std::vector<elab::CatalogueChannel>& offers) {
  ChannelPlans out;
  std::uint64_t total = 0;
  // Across kinds: states whose `taken` counts each (kind, offer) pair, in the order of `columns`.
  std::vector<std::pair<calc::Channel::Kind, std::uint64_t>> columns;
  std::vector<State> states{{0, 0, {}}};
  for (const calc::Channel::Kind kind : {calc::Channel::Kind::link, calc::Channel::Kind::broadcast}) {
    std::map<std::uint64_t, std::uint64_t> by_size;
    for (const calc::Channel& c : task) {
      if (c.kind != kind) continue;
      total += c.bits * c.multiplicity;
      if (c.bits > 0) by_size[c.bits] += c.multiplicity;
    }
    const std::vector<std::pair<std::uint64_t, std::uint64_t>> sizes(by_size.begin(), by_size.end());
    std::vector<Offer> kinds;
    for (const elab::CatalogueChannel& o : offers) {
      if (o.kind != kind) continue;
      std::uint64_t fits = 0;
      for (const auto& [bits, count] : sizes) fits += bits <= o.bits ? count : 0;
      if (fits > 0) kinds.push_back({o.bits, o.cost, o.limit ? std::min(*o.limit, fits) : fits});
    }
    std::sort(kinds.begin(), kinds.end(), [](const Offer& a, const Offer& b) { return a.bits < b.bits; });
    std::uint64_t purchases = 1;
    for (const Offer& o : kinds) {
      purchases *= o.most + 1;
      if (purchases > purchase_cap) {
        out.error = "the catalogue's limited channels can be bought in more ways than the design takes (" +
                    std::to_string(purchase_cap) + " purchases of one kind)";
        return out;
      }
    }
    // Every purchase of this kind: (cost, carried, counts), then its Pareto states.
    std::vector<State> mine;
    std::vector<std::uint64_t> x(kinds.size(), 0);
    for (std::uint64_t i = 0; i < purchases; ++i) {
      std::uint64_t rest = i, cost = 0;
      for (std::size_t o = 0; o < kinds.size(); ++o) {
        x[o] = rest % (kinds[o].most + 1);
        rest /= kinds[o].most + 1;
        cost += x[o] * kinds[o].cost;
      }
      mine.push_back({carried_bits(kinds, x, sizes), cost, x});
    }
    mine = pareto(std::move(mine));
    std::vector<State> next;
    for (const State& s : states) {
      for (const State& m : mine) {
        State t{s.carried + m.carried, s.cost + m.cost, s.taken};
        t.taken.insert(t.taken.end(), m.taken.begin(), m.taken.end());
        next.push_back(std::move(t));
      }
    }
    states = pareto(std::move(next));
    if (states.size() > plan_cap) {
      out.error = too_many_plans();
      return out;
    }
    for (const Offer& o : kinds) columns.emplace_back(kind, o.bits);
  }
  out.plans = plans_of(states, total, columns);
  return out;
}

}  // namespace

ChannelPlans channel_plans(const std::vector<calc::Channel>& task, const std::vector<elab::CatalogueChannel>& offers) {
  for (const elab::CatalogueChannel& o : offers) {
    if (o.limit) return limited_plans(task, offers);
  }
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
        out.error = too_many_plans();
        return out;
      }
    }
  }
  std::vector<std::pair<calc::Channel::Kind, std::uint64_t>> columns;
  for (const Item& item : items) columns.emplace_back(item.kind, item.offer);
  out.plans = plans_of(states, total, columns);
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
