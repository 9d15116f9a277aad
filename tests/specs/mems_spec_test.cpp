// specs/mems.iinv states the squeeze's broadcast size per step; it must be the size the MEMS planner
// derives for the same array (src/mems broadcast_budget), or the spec's claims compare the wrong numbers.
#include <gtest/gtest.h>

#include "elab/elaborate.hpp"
#include "mems/actuator_array.hpp"
#include "mems/planner.hpp"
#include "mems/polygon.hpp"

namespace {

std::uint64_t broadcast_bits(const iinv::elab::Model& m, const std::string& protocol) {
  const iinv::calc::Protocol* p = m.protocol(protocol);
  EXPECT_NE(p, nullptr) << protocol;
  if (!p) return 0;
  for (const iinv::calc::Channel& c : p->channels) {
    if (c.kind == iinv::calc::Channel::Kind::broadcast) return c.bits;
  }
  ADD_FAILURE() << protocol << " has no broadcast";
  return 0;
}

TEST(MemsSpec, BroadcastBitsMatchThePlannersBudget) {
  iinv::diag::SourceManager sources;
  iinv::diag::Diagnostics diags;
  const auto loaded = iinv::elab::load_program(IINV_SOURCE_DIR "/specs/mems.iinv", sources, diags);
  const iinv::elab::Model model = iinv::elab::elaborate(loaded, diags);
  ASSERT_FALSE(diags.has_errors());
  // The spec's numbers are for the paper's ratchet part and its squeeze-field plan (specs/parts/).
  const auto parts = iinv::elab::load_program(IINV_SOURCE_DIR "/specs/parts/mems-parts.iinv", sources, diags);
  const iinv::elab::Model part_model = iinv::elab::elaborate(parts, diags);
  ASSERT_FALSE(diags.has_errors());
  const iinv::elab::Part* ratchet = part_model.part("ratchet");
  ASSERT_NE(ratchet, nullptr);
  std::vector<iinv::mems::Point> vertices;
  for (const auto& [x, y] : ratchet->polygon) vertices.emplace_back(x, y);
  const iinv::mems::PolygonResult polygon = iinv::mems::validate_polygon(vertices);
  ASSERT_TRUE(polygon.polygon.has_value());
  const iinv::mems::Plan plan = iinv::mems::plan_orientation(*polygon.polygon, iinv::mems::Device::squeeze_field);
  ASSERT_TRUE(plan.exists);
  for (const auto& [cells, protocol] :
       {std::pair<std::int64_t, const char*>{7000, "spmd-squeeze-7000"}, {11000, "spmd-squeeze-11000"}}) {
    const auto array = iinv::mems::array_with_cells(cells);
    const auto budget = iinv::mems::broadcast_budget(array, static_cast<std::int64_t>(plan.length()), plan.slack);
    EXPECT_EQ(broadcast_bits(model, protocol), static_cast<std::uint64_t>(budget.bits_per_step)) << protocol;
    // Every cell of the array runs the squeeze program.
    const iinv::calc::Protocol* p = model.protocol(protocol);
    ASSERT_NE(p, nullptr);
    std::uint64_t elements = 0;
    for (const auto& a : p->agents)
      if (a.is_array) elements += a.count;
    EXPECT_EQ(elements, static_cast<std::uint64_t>(cells));
  }
}

}  // namespace
