#include "set_cover_spec.hpp"

#include <algorithm>
#include <numeric>
#include <random>

#include <fmt/format.h>

namespace iinv::bench {

SetCoverSpec set_cover_spec(std::uint64_t seed, const SetCoverShape& shape) {
  std::mt19937_64 rng(seed);
  auto pick = [&](std::uint64_t lo, std::uint64_t hi) {
    return std::uniform_int_distribution<std::uint64_t>(lo, hi)(rng);
  };
  SetCoverSpec out;
  std::string& t = out.text;
  // A base kind costs 3 to 9; a provider of k kinds costs about what two of them would, give or take, so
  // providers usually pay and which ones to take is the question.
  for (std::size_t k = 0; k < shape.kinds; ++k) {
    out.kind_cost.push_back(pick(3, 9));
    t += fmt::format("resource b{} : sensor cost {};\n", k, out.kind_cost.back());
  }
  std::vector<std::size_t> all(shape.kinds);
  std::iota(all.begin(), all.end(), 0);
  for (std::size_t p = 0; p < shape.providers; ++p) {
    const std::size_t n = std::min<std::size_t>(shape.kinds, pick(shape.per_provider_lo, shape.per_provider_hi));
    std::shuffle(all.begin(), all.end(), rng);
    std::vector<std::size_t> kinds(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n));
    std::sort(kinds.begin(), kinds.end());
    out.provides.push_back(kinds);
    out.provider_cost.push_back(pick(2 * n - 1, 4 * n + 1));
    std::string list;
    for (std::size_t k : kinds) list += fmt::format("{}b{}", list.empty() ? "" : ", ", k);
    t += fmt::format("resource p{} : sensor cost {} provides {};\n", p, out.provider_cost.back(), list);
  }
  t += "resource motor : effector;\n";
  auto kinds_list = [](const std::vector<std::size_t>& kinds) {
    std::string list;
    for (std::size_t k : kinds) list += fmt::format("{}b{}", list.empty() ? "" : ", ", k);
    return list;
  };
  std::vector<std::size_t> every(shape.kinds);
  std::iota(every.begin(), every.end(), 0);
  out.demands.push_back(every);
  if (shape.second_agent) {
    std::shuffle(all.begin(), all.end(), rng);
    std::vector<std::size_t> half(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(shape.kinds / 2));
    std::sort(half.begin(), half.end());
    out.demands.push_back(half);
  }
  for (std::size_t a = 0; a < out.demands.size(); ++a)
    t += fmt::format("skill survey{} uses {};\n", a, kinds_list(out.demands[a]));
  t += fmt::format("robot kit has {};\n", kinds_list(every));
  // B's agent looks at what its providers provide, on a robot carrying just them: its signature is them.
  std::vector<std::size_t> providers(shape.providers);
  std::iota(providers.begin(), providers.end(), 0);
  std::shuffle(providers.begin(), providers.end(), rng);
  providers.resize(std::min(shape.supplied, shape.providers));
  std::sort(providers.begin(), providers.end());
  out.supplied = providers;
  std::vector<std::size_t> looked;
  std::string carried = "motor";
  for (std::size_t p : providers) {
    carried += fmt::format(", p{}", p);
    looked.insert(looked.end(), out.provides[p].begin(), out.provides[p].end());
  }
  std::sort(looked.begin(), looked.end());
  looked.erase(std::unique(looked.begin(), looked.end()), looked.end());
  t += fmt::format("skill look uses motor{}{};\n", looked.empty() ? "" : ", ", kinds_list(looked));
  t += fmt::format("robot spare has {};\n", carried);
  t += "protocol need {\n";
  for (std::size_t a = 0; a < out.demands.size(); ++a) t += fmt::format("  agent a{} : kit runs survey{};\n", a, a);
  t += "}\nprotocol base { agent z : spare runs look; }\n";
  return out;
}

}  // namespace iinv::bench
