// The cover memo (cover_memo.cpp) against the functions it remembers: on random set-cover-shaped robots (the
// generator of signature_cover_test.cpp's shape, each server providing 1 to 3 of the demanded kinds), every
// look-up, first or repeated, equals a fresh call of minimal_covers or signature_cover with the same
// arguments; a memo filled past its bound starts over and still answers the same.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "calculus/cover_memo.hpp"

namespace iinv::calc {
namespace {

struct Robots {
  ResourceTable resources;
  std::vector<Demand> demands;
  std::vector<ResourceCounts> inventories;
};

Robots random_robots(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Robots out;
  constexpr std::size_t kinds = 6, servers = 10;
  for (std::size_t k = 0; k < kinds; ++k) {
    Resource r;
    r.name = "k" + std::to_string(k);
    out.resources.add(r);
  }
  for (std::size_t s = 0; s < servers; ++s) {
    Resource r;
    r.name = "p" + std::to_string(s);
    r.cost = rng() % 3;
    const std::size_t n = 1 + rng() % 3;
    for (std::size_t i = 0; i < n; ++i) r.provides.push_back(static_cast<ResourceId>(rng() % kinds));
    out.resources.add(r);
  }
  out.resources.close();
  for (int i = 0; i < 4; ++i) {
    Demand d;
    for (ResourceId k = 0; k < kinds; ++k) {
      if (rng() % 2) d.units[k] = 1;
    }
    out.demands.push_back(d);
    ResourceCounts inventory;
    for (std::size_t s = 0; s < servers; ++s) {
      if (rng() % 2) inventory[static_cast<ResourceId>(kinds + s)] = 1;
    }
    out.inventories.push_back(inventory);
  }
  return out;
}

void expect_same(const CoverList& a, const CoverList& b) {
  EXPECT_EQ(a.covers, b.covers);
  EXPECT_EQ(a.capped, b.capped);
}

void expect_same(const SignatureCover& a, const SignatureCover& b) {
  EXPECT_EQ(a.cover, b.cover);
  EXPECT_EQ(a.tied, b.tied);
  EXPECT_EQ(a.missing, b.missing);
  EXPECT_EQ(a.proved, b.proved);
}

TEST(CoverMemo, AnswersAsTheFunctionsItRemembers) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Robots x = random_robots(seed);
    CoverMemo memo(x.resources);
    for (int pass = 0; pass < 2; ++pass) {  // the second pass reads what the first kept
      for (const Demand& d : x.demands) {
        for (std::size_t cap : {std::size_t{2}, std::size_t{4096}}) {
          expect_same(memo.minimal_covers(d, cap), minimal_covers(x.resources, d, nullptr, cap));
          expect_same(minimal_covers_of(x.resources, d, cap, &memo), minimal_covers(x.resources, d, nullptr, cap));
        }
        for (const ResourceCounts& inv : x.inventories) {
          expect_same(memo.signature_cover(d, inv), signature_cover(x.resources, d, inv));
          expect_same(signature_cover_of(x.resources, d, inv, &memo), signature_cover(x.resources, d, inv));
        }
      }
    }
  }
}

TEST(CoverMemo, StartsOverPastItsBound) {
  const Robots x = random_robots(7);
  CoverMemo memo(x.resources);
  // Caps 1 .. most_entries + 3 are distinct keys: the memo is cleared once on the way and answers the same.
  const Demand& d = x.demands.front();
  for (std::size_t cap = 1; cap <= CoverMemo::most_entries + 3; ++cap) memo.minimal_covers(d, cap);
  expect_same(memo.minimal_covers(d, 1), minimal_covers(x.resources, d, nullptr, 1));
  expect_same(memo.minimal_covers(d, 4096), minimal_covers(x.resources, d, nullptr, 4096));
}

TEST(CoverMemo, RefusesAnotherTable) {
  const Robots x = random_robots(3), y = random_robots(4);
  CoverMemo memo(x.resources);
  EXPECT_THROW(minimal_covers_of(y.resources, y.demands.front(), 8, &memo), std::logic_error);
  EXPECT_THROW(signature_cover_of(y.resources, y.demands.front(), y.inventories.front(), &memo), std::logic_error);
}

}  // namespace
}  // namespace iinv::calc
