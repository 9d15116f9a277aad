// Catalogue and design declarations: what elaboration keeps, and the errors it reports (docs/language.md,
// "Catalogues and designs").
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "driver/check.hpp"

namespace iinv {
namespace {

const char* const base =
    "resource motor : effector;\nresource eye : sensor;\nresource ghost : mechanics realizes look;\n"
    "robot Bot has motor, eye;\nskill look uses eye;\nprotocol watch { agent a : Bot runs look; }\n";

driver::CheckedProgram load(const std::string& extra) { return driver::load_text("design.iinv", base + extra); }

bool has_code(const driver::CheckedProgram& p, const std::string& code) {
  for (const diag::Diagnostic& d : p.diags.items()) {
    if (d.code == code) return true;
  }
  return false;
}

TEST(DesignElab, CatalogueAndDesignAreKept) {
  const auto p = load(
      "catalogue lab { robot Bot cost 5 limit 2; resource eye cost 1; }\n"
      "design watch from lab max-bodies 3 : front (5, 0, 1);\n"
      "design watch from lab max-bits 0 : cost 5;\ndesign watch from lab : none;\n");
  ASSERT_FALSE(p.input_errors());
  const elab::Catalogue& c = p.model.catalogues.at("lab");
  ASSERT_EQ(c.robots.size(), 1u);
  EXPECT_EQ(c.robots[0].cost, 5u);
  EXPECT_EQ(c.robots[0].limit, std::optional<std::uint64_t>(2));
  ASSERT_EQ(c.parts.size(), 1u);
  EXPECT_EQ(p.model.resources[c.parts[0].resource].name, "eye");
  ASSERT_EQ(p.model.designs.size(), 3u);
  EXPECT_EQ(p.model.designs[0].max_bodies, std::optional<std::uint64_t>(3));
  EXPECT_EQ(p.model.designs[0].front, (std::vector<elab::FrontPoint>{{5, 0, 1}}));
  EXPECT_EQ(p.model.designs[0].text, "watch from lab max-bodies 3: front (5, 0, 1)");
  EXPECT_EQ(p.model.designs[1].expect, elab::Design::Expect::cost);
  EXPECT_EQ(p.model.designs[2].expect, elab::Design::Expect::none);
}

TEST(DesignElab, ErrorsAreReportedWithTheirCodes) {
  EXPECT_TRUE(has_code(load("catalogue lab { robot Bto cost 5; }\n"), "E0801"));
  EXPECT_TRUE(has_code(load("catalogue lab { resource eey cost 5; }\n"), "E0802"));
  EXPECT_TRUE(has_code(load("catalogue lab { robot Bot cost 5 cost 6; }\n"), "E0803"));
  EXPECT_TRUE(has_code(load("catalogue lab { robot Bot; }\n"), "E0804"));
  EXPECT_TRUE(has_code(load("catalogue lab { robot Bot cost 1; robot Bot cost 2; }\n"), "E0805"));
  EXPECT_TRUE(has_code(load("catalogue lab { robot Bot cost 1 limit 0; }\n"), "E0806"));
  EXPECT_TRUE(has_code(load("catalogue lab { robot Bot cost 1; resource ghost cost 1; }\n"), "W0809"));
  EXPECT_TRUE(has_code(load("design watch from lba : none;\n"), "E0807"));
  EXPECT_TRUE(has_code(load("catalogue lab { robot Bot cost 1; }\ndesign wach from lab : none;\n"), "E0808"));
  EXPECT_TRUE(has_code(
      load("catalogue lab { robot Bot cost 1; }\ndesign watch from lab : front (1, 0, 1), (2, 0, 1);\n"), "E0810"));
  EXPECT_TRUE(has_code(load("catalogue lab { robot Bot cost 1; }\ncatalogue lab { robot Bot cost 2; }\n"), "E0201"));
}

TEST(DesignElab, SyntaxErrorsPointAtTheDeclaration) {
  const auto p = load("catalogue lab { robot Bot cost ; }\ndesign watch from lab : cheap;\n");
  ASSERT_TRUE(p.input_errors());
  std::size_t errors = 0;
  for (const diag::Diagnostic& d : p.diags.items()) {
    if (d.severity == diag::Severity::error) ++errors;
  }
  EXPECT_GE(errors, 2u);  // one per broken declaration: recovery goes on after the first
}

TEST(DesignElab, ACatalogueIsImportable) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "iinv-design-import-test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "lab.iinv") << base << "catalogue lab { robot Bot cost 5; }\n";
  std::ofstream(dir / "use.iinv") << "import \"lab.iinv\";\ndesign watch from lab : cost 5;\n";
  const auto p = driver::load(dir / "use.iinv");
  EXPECT_FALSE(p.input_errors());
  EXPECT_EQ(p.model.designs.size(), 1u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace iinv
