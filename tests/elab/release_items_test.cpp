// elab::elaborate_releasing (src/elab/elaborate.cpp): a protocol's items are released once elaborated,
// when the trees are the loader's and this program's alone, and the model and diagnostics are those of
// elab::elaborate, which keeps the trees whole (the reference here).
#include <gtest/gtest.h>

#include <memory>

#include "diag/diagnostics.hpp"
#include "elab/elaborate.hpp"
#include "elab/loader.hpp"

namespace iinv::elab {
namespace {

// Protocols of every item kind, a re-binding (which reads its base's elaborated protocol, not its items),
// a claim over both, and an error (E0514: the robot cannot serve the skill) that must survive the release.
constexpr const char* spec = R"(resource motor : effector;
resource eye : sensor;
resource radio : communication;
robot R has motor, eye, radio;
robot Blind has motor;
skill push uses motor;
skill look uses eye;
protocol pair { agent a : R runs push; agent b : R runs look; link a -> b : msg bits 2; broadcast a -> b : beat bits 1; uses radio; }
protocol blind = pair with b : Blind;
claim pair <=0 blind;
)";

std::size_t items_left(const LoadedProgram& p) {
  std::size_t n = 0;
  for (const auto& file : p.files) {
    for (const ast::ProtocolDecl& d : file->declarations.of<ast::ProtocolDecl>()) n += d.items.size();
  }
  return n;
}

struct Run {
  diag::SourceManager sources;
  diag::Diagnostics diags;
  LoadedProgram loaded;
  Model model;
};

std::unique_ptr<Run> run(bool releasing, bool hold_a_tree = false) {
  auto r = std::make_unique<Run>();
  r->loaded = load_text("t.iinv", spec, ".", r->sources, r->diags);
  // A second owner (an editor's cache would be one): the tree is no longer this program's alone.
  const std::shared_ptr<const ast::File> held = hold_a_tree ? r->loaded.files.front() : nullptr;
  r->model = releasing ? elaborate_releasing(r->loaded, r->diags) : elaborate(r->loaded, r->diags);
  r->diags.sort_and_unique();
  return r;
}

TEST(ReleaseItems, SameModelAndDiagnosticsWithTheItemsGone) {
  const auto kept = run(false);
  const auto released = run(true);
  EXPECT_EQ(items_left(kept->loaded), 5u);  // pair's two agents, its link, broadcast and uses, as written
  EXPECT_EQ(items_left(released->loaded), 0u);
  ASSERT_EQ(kept->diags.items().size(), released->diags.items().size());
  ASSERT_EQ(kept->diags.items().size(), 1u);  // E0514 on `b : Blind`
  EXPECT_EQ(released->diags.items().front().code, "E0514");
  ASSERT_EQ(kept->model.protocols.size(), released->model.protocols.size());
  for (std::size_t i = 0; i < kept->model.protocols.size(); ++i) {
    const calc::Protocol& a = kept->model.protocols[i];
    const calc::Protocol& b = released->model.protocols[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.agents.size(), b.agents.size());
    EXPECT_EQ(a.channels.size(), b.channels.size());
    EXPECT_EQ(a.offboard, b.offboard);
  }
  EXPECT_EQ(released->model.protocols.front().channels.size(), 2u);  // the link and the broadcast
  EXPECT_EQ(kept->model.claims.size(), released->model.claims.size());
}

TEST(ReleaseItems, TreesHeldElsewhereStayWhole) {
  const auto held = run(true, true);
  EXPECT_EQ(items_left(held->loaded), 5u);
}

}  // namespace
}  // namespace iinv::elab
