// One CLI contract (docs/language.md §8): every subcommand run with every format, accepting exactly those it
// implements and refusing the rest (exit 2, nothing written); -o naming a format by its extension; verify
// reporting every file; "did you mean" for a misspelt command; the default input naming the files it read.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

using iinv::test_support::Cli;
using iinv::test_support::RunResult;
using iinv::test_support::slurp;
namespace fs = std::filesystem;
using nlohmann::json;

// Every claim holds: one motor serves `push`, the `pair` needs two (exclusive motors add under `|`). The
// least team for `solo` (one agent needing one motor) is one one-motor body: cost 2.
constexpr const char* spec = R"(resource motor : effector;
robot one-motor has motor;
skill push uses motor;
skill pair = push | push;
protocol solo { agent a : one-motor runs push; }
claim push <=0 pair;
claim not pair <=0 push;
catalogue lab { robot one-motor cost 2; }
design solo from lab : cost 2;
)";

const std::vector<std::string> every_format = {"text", "json", "sarif", "dot", "svg", "png", "html"};

struct Command {
  std::string args;                  // after `iinv`
  std::set<std::string> implements;  // its formats
};

// What each command implements, as docs/language.md §8's table says.
std::vector<Command> commands() {
  return {{"check spec.iinv", {"text", "json", "sarif"}},
          {"prove -f spec.iinv 'push <=0 pair'", {"text", "json", "sarif"}},
          {"reduce -f spec.iinv push pair", {"text", "json"}},
          {"signature -f spec.iinv solo", {"text", "json"}},
          {"table -f spec.iinv solo pair", {"text", "json"}},
          {"lattice -f spec.iinv solo pair", {"dot", "svg", "png"}},
          {"verify certs/spec-6.cert.json", {"text", "json"}},
          {"explain E0410", {"text"}},
          {"design -f spec.iinv solo --from lab", {"text", "json", "sarif"}}};
}

// Commands whose output has one form only take no --format at all.
const std::vector<std::string> formatless = {"fmt --check spec.iinv", "man", "completion bash", "lsp"};

// What a written format must look like, checked on its first bytes.
void expect_looks_like(const std::string& format, const std::string& content, const std::string& what) {
  ASSERT_FALSE(content.empty()) << what;
  if (format == "json") {
    EXPECT_FALSE(json::parse(content, nullptr, false).is_discarded()) << what;
  } else if (format == "sarif") {
    EXPECT_EQ(json::parse(content)["version"], "2.1.0") << what;
  } else if (format == "dot") {
    EXPECT_EQ(content.rfind("digraph", 0), 0u) << what;
  } else if (format == "svg") {
    EXPECT_NE(content.find("<svg"), std::string::npos) << what;
  } else if (format == "png") {
    EXPECT_EQ(content.substr(0, 4), "\x89PNG") << what;
  } else {
    EXPECT_NE(content.front(), '{') << what;
  }
}

class Contract : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    write("spec.iinv", spec);
    ASSERT_EQ(iinv("check spec.iinv --cert-dir certs").exit_code, 0);
    ASSERT_TRUE(fs::exists(dir_ / "certs" / "spec-6.cert.json"));
  }
};

TEST_F(Contract, EveryCommandAcceptsExactlyItsFormats) {
  for (const Command& c : commands()) {
    for (const std::string& f : every_format) {
      const std::string what = "iinv " + c.args + " --format " + f;
      // PNG is binary: it goes to a file. The rest go to stdout.
      const std::string out_file = "out-" + c.args.substr(0, c.args.find(' ')) + "-" + f;
      const RunResult r = iinv(c.args + " --format " + f + (f == "png" ? " -o " + out_file : ""));
      if (c.implements.count(f)) {
        EXPECT_EQ(r.exit_code, 0) << what << "\n" << r.err;
        expect_looks_like(f, f == "png" ? slurp(dir_ / out_file) : r.out, what);
      } else {
        EXPECT_EQ(r.exit_code, 2) << what;
        EXPECT_TRUE(r.out.empty()) << what << " wrote " << r.out.substr(0, 80);
        EXPECT_NE(r.err.find("--format " + f + " is not implemented"), std::string::npos) << what << "\n" << r.err;
        EXPECT_FALSE(fs::exists(dir_ / out_file)) << what;
      }
    }
  }
}

TEST_F(Contract, CommandsWithOneFormRefuseAnyFormat) {
  for (const std::string& args : formatless) {
    const RunResult r = iinv(args + " --format text </dev/null");
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(r.out.empty()) << args << " wrote " << r.out.substr(0, 80);
    EXPECT_NE(r.err.find("--format"), std::string::npos) << args << "\n" << r.err;
  }
  // Without it each does its one job: the spec is in the layout, the manual is roff, the script is bash.
  EXPECT_EQ(iinv("fmt --check spec.iinv").exit_code, 0);
  EXPECT_EQ(iinv("man").out.rfind(".TH IINV 1", 0), 0u);
  EXPECT_NE(iinv("completion bash").out.find("complete -F _iinv iinv"), std::string::npos);
}

TEST_F(Contract, OutputExtensionNamesTheFormatOrIsRefused) {
  // lattice -o l.png writes a PNG, -o l.svg an SVG, -o l.dot DOT.
  for (const std::string f : {"png", "svg", "dot"}) {
    ASSERT_EQ(iinv("lattice -f spec.iinv solo pair -o l." + f).exit_code, 0) << f;
    expect_looks_like(f, slurp(dir_ / ("l." + f)), "lattice -o l." + f);
  }
  // An extension naming a format the command does not write is refused and nothing is written.
  for (const std::string args : {"table -f spec.iinv solo -o t.sarif", "lattice -f spec.iinv solo -o l.json",
                                 "check spec.iinv --format json -o r.sarif", "explain E0410 -o e.json"}) {
    const RunResult r = iinv(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find("-o "), std::string::npos) << args << "\n" << r.err;
  }
  for (const char* left : {"t.sarif", "l.json", "r.sarif", "e.json"}) EXPECT_FALSE(fs::exists(dir_ / left)) << left;
  // The extension alone chooses: check -o r.sarif writes SARIF.
  ASSERT_EQ(iinv("check spec.iinv -o r.sarif").exit_code, 0);
  expect_looks_like("sarif", slurp(dir_ / "r.sarif"), "check -o r.sarif");
}

TEST_F(Contract, VerifyReportsEveryFile) {
  write("junk.json", "{ not json");
  write("other.json", "{\"format\": \"something else\"}");
  const RunResult r = iinv("verify certs/spec-6.cert.json junk.json missing.json other.json certs/spec-7.cert.json");
  EXPECT_EQ(r.exit_code, 2);  // input errors outrank acceptance
  EXPECT_NE(r.out.find("certs/spec-6.cert.json: accepted"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("certs/spec-7.cert.json: accepted"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("junk.json: error: not valid JSON at byte"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[E1002]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing.json: error: cannot read the certificate [E1001]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("other.json: error: not a certificate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[E1003]"), std::string::npos) << r.err;
  const json j = json::parse(iinv("verify certs/spec-6.cert.json junk.json certs/spec-7.cert.json --format json").out);
  EXPECT_EQ(j["results"].size(), 3u);
}

TEST_F(Contract, MisspeltCommandGetsASuggestion) {
  const RunResult r = iinv("chek spec.iinv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'chek'; did you mean 'check'?"), std::string::npos) << r.err;
}

TEST_F(Contract, ExplainPrintsTheCodesPage) {
  const RunResult r = iinv("explain e0410");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("E0410: a program names an unknown skill", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("skill work = repeat psh;"), std::string::npos) << r.out;  // the example
  EXPECT_NE(r.out.find("Fix: declare the skill"), std::string::npos) << r.out;
  const RunResult unknown = iinv("explain E0419");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("did you mean 'E0410'?"), std::string::npos) << unknown.err;
  EXPECT_NE(iinv("explain").out.find("W0522  a channel without `bits`"), std::string::npos);
}

TEST_F(Contract, DefaultInputNamesTheFilesItJoined) {
  // Two copies of one spec are each fine alone, but read together every name is declared twice.
  write("copy.iinv", spec);
  const RunResult r = iinv("table solo");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("read the 2 *.iinv files of this directory as one program: copy.iinv, spec.iinv"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("-f FILE"), std::string::npos) << r.err;
  EXPECT_EQ(iinv("table -f spec.iinv solo").exit_code, 0);
}

// lib.iinv has one claim, top.iinv (importing it) one more: checking both reports each claim once, under
// its own file; checking top.iinv alone still decides the imported claim.
TEST_F(Contract, ImportedClaimsAreDecidedOnceUnderTheirOwnFile) {
  write("d/lib.iinv", "resource motor : effector;\nskill push uses motor;\nclaim push =0 push;\n");
  write("d/top.iinv", "import \"lib.iinv\";\nskill pair = push | push;\nclaim push <=0 pair;\n");
  const json both = json::parse(iinv("check d --format json").out);
  ASSERT_EQ(both["files"].size(), 2u);
  EXPECT_EQ(both["files"][0]["claims"].size(), 1u);
  EXPECT_EQ(both["files"][1]["claims"].size(), 1u);
  const json alone = json::parse(iinv("check d/top.iinv --format json").out);
  EXPECT_EQ(alone["files"][0]["claims"].size(), 2u);
}

// The simulator's and the MEMS planners' own options follow the same rule: an unimplemented format is
// refused at parse time (exit 2), never ignored.
TEST_F(Contract, MemsAndSimRefuseFormatsTheyDoNotWrite) {
  write("parts.iinv", "part tri { polygon (0 mm, 0 mm), (4 mm, 0 mm), (0 mm, 3 mm); }\n");
  for (const std::string f : {"text", "json"}) {
    EXPECT_EQ(iinv("mems -f parts.iinv equilibria --part tri --format " + f).exit_code, 0) << f;
  }
  const RunResult sarif = iinv("mems -f parts.iinv equilibria --part tri --format sarif");
  EXPECT_EQ(sarif.exit_code, 2);
  EXPECT_NE(sarif.err.find("--format"), std::string::npos) << sarif.err;
#ifdef IINV_HAVE_SIM
  const RunResult sim = iinv("sim check -f spec.iinv --format json");
  EXPECT_EQ(sim.exit_code, 2);
  EXPECT_NE(sim.err.find("--format"), std::string::npos) << sim.err;
#endif
}

// A misspelt part is an input error (exit 2) that names the nearest part declared: "trj" is one edit from
// "tri" and five from "square" (Levenshtein distances, counted by hand).
TEST_F(Contract, AnUnknownPartSuggestsTheNearestDeclared) {
  write("parts.iinv",
        "part tri { polygon (0 mm, 0 mm), (4 mm, 0 mm), (0 mm, 3 mm); }\n"
        "part square { polygon (0 mm, 0 mm), (2 mm, 0 mm), (2 mm, 2 mm), (0 mm, 2 mm); }\n");
  const RunResult r = iinv("mems -f parts.iinv plan --part trj");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no part named 'trj'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'tri'?"), std::string::npos) << r.err;
}

TEST_F(Contract, AFileThatCannotBeReadIsE0100) {
  const RunResult r = iinv("check missing.iinv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot read 'missing.iinv' [E0100]"), std::string::npos) << r.err;
}

#ifdef IINV_HAVE_SIM
// The simulator refuses what it cannot run before simulating anything: an unknown protocol (E0910), an
// array agent (E0911).
TEST_F(Contract, SimulatorInputErrorsHaveTheirCodes) {
  write("sim.iinv", std::string(spec) +
                        "protocol many { agent cell[3] : one-motor runs push; }\n"
                        "scenario one-trial { trials 1; }\n");
  const RunResult unknown = iinv("sim run -f sim.iinv nope --scenario one-trial");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("[E0910]"), std::string::npos) << unknown.err;
  const RunResult array = iinv("sim run -f sim.iinv many --scenario one-trial");
  EXPECT_EQ(array.exit_code, 2);
  EXPECT_NE(array.err.find("[E0911]"), std::string::npos) << array.err;
}
#endif

}  // namespace
