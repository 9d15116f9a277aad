// `iinv check` decides `design` declarations like claims: exit codes, and the text, JSON and SARIF
// reports. The least costs are by hand: one agent needs a motor and an eye, which one R0 (5) brings.
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/cli_fixture.hpp"

namespace iinv {
namespace {

using test_support::Cli;

constexpr const char* lab = R"(resource motor : effector;
resource eye : sensor;
robot Any has motor, eye;
robot R0 has motor, eye;
robot R1 has motor;
skill look uses motor, eye;
protocol task { agent a : Any runs look; }
catalogue lab { robot R0 cost 5; robot R1 cost 1; resource eye cost 6; }
)";

TEST_F(Cli, CheckDecidesADesignAsWritten) {
  // R1 + eye would be 1 + 6 = 7: R0 alone (5) is least.
  write("lab.iinv", std::string(lab) + "design task from lab : cost 5;\n");
  const auto r = iinv("check lab.iinv");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("lab.iinv:9:1: design task from lab"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 design(s): 1 as written, 0 not as written, 0 unknown"), std::string::npos) << r.out;
}

TEST_F(Cli, CheckFailsOnADesignNotAsWritten) {
  write("lab.iinv", std::string(lab) + "claim task <=0 task;\ndesign task from lab : cost 4;\n");
  const auto text = iinv("check lab.iinv");
  EXPECT_EQ(text.exit_code, 1) << text.out << text.err;
  EXPECT_NE(text.out.find("not as written: least cost 5"), std::string::npos) << text.out;

  const auto json = iinv("check lab.iinv --format json");
  EXPECT_EQ(json.exit_code, 1);
  const nlohmann::json report = nlohmann::json::parse(json.out);
  EXPECT_EQ(report["exit_code"], 1);
  const nlohmann::json& d = report["files"][0]["designs"][0];
  EXPECT_EQ(d["outcome"], "not-as-written");
  EXPECT_EQ(d["location"]["line"], 10);
  EXPECT_EQ(d["front"][0]["cost"], 5);

  const auto sarif = iinv("check lab.iinv --format sarif");
  EXPECT_EQ(sarif.exit_code, 1);
  const nlohmann::json log = nlohmann::json::parse(sarif.out);
  bool found = false;
  for (const nlohmann::json& res : log["runs"][0]["results"]) {
    if (res["ruleId"] != "design-fails") continue;
    found = true;
    EXPECT_EQ(res["locations"][0]["physicalLocation"]["region"]["startLine"], 10);
  }
  EXPECT_TRUE(found) << sarif.out;
}

TEST_F(Cli, CheckReportsADesignOutOfBudgetAsUnknown) {
  // A budget of no nodes: the team search cannot take its root (one node is enough here: the root's
  // price bound closes it).
  write("lab.iinv", std::string(lab) + "design task from lab : cost 5;\n");
  const auto r = iinv("check lab.iinv --budget 0");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("1 design(s): 0 as written, 0 not as written, 1 unknown"), std::string::npos) << r.out;
}

TEST_F(Cli, AnImportedDesignIsDecidedOnceUnderItsOwnFile) {
  write("lab.iinv", std::string(lab) + "design task from lab : cost 5;\n");
  write("user.iinv", "import \"lab.iinv\";\ndesign task from lab : none;\n");
  // Checked together: lab's design under lab.iinv, user's (wrong: R0 serves) under user.iinv.
  const auto r = iinv("check lab.iinv user.iinv --format json");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["files"].size(), 2u);
  EXPECT_EQ(report["files"][0]["designs"].size(), 1u);
  ASSERT_EQ(report["files"][1]["designs"].size(), 1u);
  EXPECT_EQ(report["files"][1]["designs"][0]["outcome"], "not-as-written");
}

TEST_F(Cli, DesignSavesTheTiesCertificatesForVerify) {
  // R0 and R2 carry the same at the same price 5: two one-body teams at (5, 0, 1), so one tie.
  write("lab.iinv",
        std::string(lab) + "robot R2 has motor, eye;\ncatalogue twins { robot R0 cost 5; robot R2 cost 5; }\n");
  const auto r = iinv("design -f lab.iinv task --from twins --cert-dir certs");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("also at (5, 0, 1): R"), std::string::npos) << r.out;  // R0 or R2, whichever is not the point's
  ASSERT_TRUE(std::filesystem::exists(dir_ / "certs/design-1-point-1-tie-1.cert.json"));
  const auto v = iinv("verify certs/design-1-point-1-tie-1.cert.json");
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
}

TEST_F(Cli, BoughtChannelCertificatesVerifyAndEditsAreRejected) {
  // The ring of docs/language.md §11: two bots (3 each) and, at k* = 0, both 1-bit links bought at 2: 10.
  write(
      "ring.iinv",
      "resource motor : effector;\nresource radio : communication;\nskill push uses motor;\n"
      "skill wait-token uses radio;\nrobot bot has motor, radio;\n"
      "protocol ring {\n  agent a, b : bot runs repeat (wait-token ; push);\n  link a -> b, b -> a : token bits 1;\n}\n"
      "catalogue shop { robot bot cost 3; link bits 1 cost 2; }\n");
  const auto r = iinv("design -f ring.iinv ring --from shop --max-bits 0 --cert-dir certs");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("2 x bot + 2 links of 1 bit"), std::string::npos) << r.out;
  const auto path = dir_ / "certs/design-1-point-1.cert.json";
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(iinv("verify certs/design-1-point-1.cert.json").exit_code, 0);
  // The evidence edited: the matching claims one bit unmatched, which is not what it leaves (0).
  nlohmann::json cert = nlohmann::json::parse(std::ifstream(path));
  ASSERT_EQ(cert["directions"][0]["channels"]["unmatched_bits"], 0);
  cert["directions"][0]["channels"]["unmatched_bits"] = 1;
  std::ofstream(path) << cert.dump(1);
  const auto v = iinv("verify certs/design-1-point-1.cert.json");
  EXPECT_EQ(v.exit_code, 1) << v.out << v.err;
}

}  // namespace
}  // namespace iinv
