// A program too deep for lowering (E0412), which text cannot produce: the parser stops at 256 levels (E0003).
#include <gtest/gtest.h>

#include <filesystem>

#include "elab/elaborate.hpp"

namespace iinv::diag {
namespace {

namespace fs = std::filesystem;

// The program tree is built directly, 600 levels of `repeat` around `a`.
TEST(Codes, ProgramsTooDeepForLoweringAreE0412) {
  SourceManager sources;
  Diagnostics diags;
  elab::LoadedProgram loaded = elab::load_text("deep.iinv", "resource m : effector;\nskill a uses m;\nskill b = a;\n",
                                               fs::temp_directory_path(), sources, diags);
  ASSERT_FALSE(diags.has_errors());
  auto root = std::make_shared<ast::File>(*loaded.files.front());
  loaded.files.front() = root;
  for (ast::SkillDecl& skill : root->declarations.of<ast::SkillDecl>()) {
    if (skill.name.text != "b") continue;
    for (int i = 0; i < 600; ++i) {
      ast::Expr wrap;
      wrap.kind = ast::ExprKind::repeat;
      wrap.span = skill.body->span;
      wrap.children.push_back(std::move(*skill.body));
      skill.body = std::move(wrap);
    }
  }
  (void)elab::elaborate(loaded, diags);
  bool found = false;
  for (const Diagnostic& d : diags.items()) found = found || d.code == "E0412";
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace iinv::diag
