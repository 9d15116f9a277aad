// The command line as a user meets it (docs/language.md §8): the exit codes 0/1/2/3, --help/--version, the
// JSON and SARIF formats, saved certificates and `verify`, atomic -o, and --affected-by.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "prover/priced_spec.hpp"

namespace {

using iinv::test_support::Cli;
using iinv::test_support::RunResult;
using iinv::test_support::slurp;
namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* good = iinv::test_support::seer_and_blind;

// Line 3 holds a claim that does not come out as written.
constexpr const char* failing_tail = "claim seer <=0 blind;\n";

TEST_F(Cli, ExitZeroWhenEveryClaimComesOutAsWritten) {
  write("good.iinv", good);
  EXPECT_EQ(iinv("check good.iinv").exit_code, 0);
}

TEST_F(Cli, ExitOneWhenAClaimDoesNot) {
  write("bad.iinv", std::string(good) + failing_tail);
  EXPECT_EQ(iinv("check bad.iinv").exit_code, 1);
}

TEST_F(Cli, ExitTwoOnInputErrors) {
  write("broken.iinv", "resource motor : efector;\n");
  const RunResult r = iinv("check broken.iinv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.iinv:1:"), std::string::npos) << r.err;
  EXPECT_EQ(iinv("check --no-such-option").exit_code, 2);
  EXPECT_EQ(iinv("check missing-file.iinv").exit_code, 2);
}

TEST_F(Cli, CheckValidatesScenariosAndWarnsWithWerror) {
  // A misspelt key (line 3, column 14) and a mass unit on an angle (column 38): both are input errors for
  // `iinv check`, with or without the simulator, as `iinv sim` would report them.
  write("scenario.iinv",
        "resource m : effector;\nskill push uses m;\nscenario s { objekt-length 1 m; goal 90 kg; }\n"
        "claim push ~ push by simulation s;\n");
  const RunResult r = iinv("check scenario.iinv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("scenario.iinv:3:14: error: unknown scenario key 'objekt-length' [E0901]"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("scenario.iinv:3:38:"), std::string::npos) << r.err;
  // An unused resource (W0611) passes, unless warnings are errors.
  write("unused.iinv", std::string(good) + "resource spare : sensor;\n");
  EXPECT_EQ(iinv("check unused.iinv").exit_code, 0);
  const RunResult w = iinv("check unused.iinv --werror");
  EXPECT_EQ(w.exit_code, 2);
  EXPECT_NE(w.err.find("W0611"), std::string::npos) << w.err;
  // A machine report states the exit code the process returns, --werror included.
  const RunResult j = iinv("check unused.iinv --werror --format json");
  EXPECT_EQ(j.exit_code, 2);
  EXPECT_EQ(json::parse(j.out)["exit_code"], 2);
}

TEST_F(Cli, PedanticFlagsAdditionsThatAreNotLeast) {
  // seer's agent needs {motor, eye}; groper's robot has a motor. The camera (cost 5) provides an eye, so
  // `+ camera` serves, but the eye alone (cost 1) is the least addition: R* = {eye}. The claim on line 10
  // holds as written either way; only --pedantic says it overstates.
  const std::string spec =
      "resource motor : effector;\nresource eye : sensor cost 1;\nresource camera : sensor cost 5 provides eye;\n"
      "robot full has motor, eye;\nrobot blind has motor;\nskill push uses motor;\nskill look uses eye;\n"
      "protocol seer { agent a : full runs push | look; }\nprotocol groper { agent b : blind runs push; }\n";
  write("overstated.iinv", spec + "claim seer <=0 groper + camera;\n");
  const RunResult plain = iinv("check overstated.iinv");
  EXPECT_EQ(plain.exit_code, 0);
  EXPECT_EQ(plain.err.find("W0614"), std::string::npos) << plain.err;
  const RunResult pedantic = iinv("check --pedantic overstated.iinv");
  EXPECT_EQ(pedantic.exit_code, 0);
  EXPECT_NE(
      pedantic.err.find("overstated.iinv:10:1: warning: the additions cost 5, but {eye} (cost 1) serves too [W0614]"),
      std::string::npos)
      << pedantic.err;
  EXPECT_EQ(iinv("check --pedantic --werror overstated.iinv").exit_code, 2);
  // Silenced on the line above; and the least addition itself draws no warning.
  write("allowed.iinv", spec + "# iinv: allow(W0614)\nclaim seer <=0 groper + camera;\n");
  EXPECT_EQ(iinv("check --pedantic --werror allowed.iinv").exit_code, 0);
  write("least.iinv", spec + "claim seer <=0 groper + eye;\n");
  const RunResult least = iinv("check --pedantic least.iinv");
  EXPECT_EQ(least.exit_code, 0);
  EXPECT_EQ(least.err.find("W0614"), std::string::npos) << least.err;  // (the unused camera is W0611)
  // seer serves groper's push with nothing added (its robot has the motor), so R* = {} and `+ eye` is more
  // than it needs: said in words, not as the empty set.
  write("empty.iinv", spec + "claim groper <=0 seer + eye;\n");
  const RunResult empty = iinv("check --pedantic empty.iinv");
  EXPECT_EQ(empty.exit_code, 0);
  EXPECT_NE(empty.err.find("empty.iinv:10:1: warning: the additions cost 1, but the claim holds with nothing added "
                           "[W0614]"),
            std::string::npos)
      << empty.err;
  EXPECT_NE(empty.err.find("help: drop the additions"), std::string::npos) << empty.err;
}

TEST_F(Cli, QuietPrintsOnlyWhatNeedsAttention) {
  // The three claims of `good` hold as written: nothing to say, exit 0.
  write("good.iinv", good);
  const RunResult quiet = iinv("check -q good.iinv");
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.out, "");
  // With the failing claim on line 12 (after good's 11 lines), only it and the summary are printed.
  write("bad.iinv", std::string(good) + failing_tail);
  const RunResult bad = iinv("check --quiet bad.iinv");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.out.find("bad.iinv:9:1"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("bad.iinv:12:1  claim seer <=0 blind"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("4 claim(s): 3 as written, 1 not as written"), std::string::npos) << bad.out;
  EXPECT_EQ(iinv("check -q -v good.iinv").exit_code, 2);
}

TEST_F(Cli, VerboseProofsWrapAtTheWidthAsked) {
  write("good.iinv", good);
  const RunResult whole = iinv("check -v good.iinv");
  const RunResult narrow = iinv("check -v good.iinv", "COLUMNS=40");
  ASSERT_EQ(narrow.exit_code, 0);
  // Piped output keeps its lines whole; at 40 columns every line with a space fits, and no word is lost,
  // split or moved.
  auto words = [](const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
  };
  EXPECT_EQ(words(narrow.out), words(whole.out));
  bool some_longer = false;
  std::istringstream lines(whole.out);
  for (std::string line; std::getline(lines, line);) some_longer = some_longer || line.size() > 40;
  EXPECT_TRUE(some_longer) << "the test needs lines to wrap";
  std::istringstream wrapped(narrow.out);
  for (std::string line; std::getline(wrapped, line);) {
    const bool one_word = line.find(' ', line.find_first_not_of(' ')) == std::string::npos;
    EXPECT_TRUE(line.size() <= 40 || one_word) << line;
  }
}

TEST_F(Cli, ManualAndCompletionsComeFromTheCommandsThemselves) {
  // Every command and nested command is in the manual page, with its options (check's --werror, mems
  // plan's --slack).
  const RunResult man = iinv("man");
  EXPECT_EQ(man.exit_code, 0);
  for (const char* section :
       {".SS \"iinv check\"", ".SS \"iinv fmt\"", ".SS \"iinv mems plan\"", ".SS \"iinv explain\""}) {
    EXPECT_NE(man.out.find(section), std::string::npos) << section;
  }
  EXPECT_NE(man.out.find("\\-\\-werror"), std::string::npos);
  // Bash completes a command, a nested command and an option from the generated script.
  ASSERT_EQ(iinv("completion bash -o iinv.bash").exit_code, 0);
  const std::string script = (dir_ / "iinv.bash").string();
  auto complete = [&](const std::string& words, int cword) {
    const std::string cmd = "cd '" + dir_.string() + "' && bash -c 'source " + script + "; COMP_WORDS=(" + words +
                            "); COMP_CWORD=" + std::to_string(cword) + "; _iinv; echo \"${COMPREPLY[*]}\"' 2>&1";
    std::string out;
    if (FILE* p = popen(cmd.c_str(), "r")) {
      char buf[512];
      while (fgets(buf, sizeof buf, p)) out += buf;
      pclose(p);
    }
    return out;
  };
  EXPECT_EQ(complete("iinv mems pl", 2), "plan\n");
  EXPECT_EQ(complete("iinv check --wer", 2), "--werror\n");
  EXPECT_EQ(complete("iinv ver", 1), "verify\n");
  EXPECT_EQ(iinv("completion tcsh").exit_code, 2);
}

// The zsh and fish scripts, each run by its shell (both installed by scripts/install-deps.sh).
TEST_F(Cli, CompletionsWorkInZshAndFish) {
  auto run = [&](const std::string& command) {
    std::string out;
    if (FILE* p = popen(("cd '" + dir_.string() + "' && " + command + " 2>&1").c_str(), "r")) {
      char buf[512];
      while (fgets(buf, sizeof buf, p)) out += buf;
      pclose(p);
    }
    return out;
  };
  if (run("command -v zsh").empty() || run("command -v fish").empty()) GTEST_SKIP() << "zsh or fish is not installed";
  ASSERT_EQ(iinv("completion zsh -o _iinv").exit_code, 0);
  ASSERT_EQ(iinv("completion fish -o iinv.fish").exit_code, 0);
  // zsh runs the bash function through bashcompinit's compgen, as its completion system does; zsh then
  // filters the words by what is typed itself, so what matters is that they are the nested command's.
  auto zsh = [&](const std::string& words, int cword, const std::string& cur) {
    return "\n" + run("zsh -c 'autoload -U +X compinit && compinit -u -d ./zcompdump; source ./_iinv; COMP_WORDS=(" +
                      words + "); COMP_CWORD=" + std::to_string(cword) + "; compgen -F _iinv -- " + cur + "'");
  };
  const std::string mems = zsh("iinv mems pl", 2, "pl");
  EXPECT_NE(mems.find("\nplan\n"), std::string::npos) << mems;
  EXPECT_EQ(mems.find("\ncheck\n"), std::string::npos) << mems;
  const std::string check = zsh("iinv check --wer", 2, "--wer");
  EXPECT_NE(check.find("\n--werror\n"), std::string::npos) << check;
  EXPECT_EQ(check.find("\n--slack\n"), std::string::npos) << check;  // mems plan's, not check's
  // fish: `complete -C` lists what the command line completes to, each with its description.
  EXPECT_EQ(run("fish -c 'source iinv.fish; complete -C \"iinv mems pl\"'").rfind("plan\t", 0), 0u);
  EXPECT_EQ(run("fish -c 'source iinv.fish; complete -C \"iinv check --wer\"'").rfind("--werror\t", 0), 0u);
  EXPECT_EQ(run("fish -c 'source iinv.fish; complete -C \"iinv ver\"'").rfind("verify\t", 0), 0u);
}

TEST_F(Cli, ExitThreeWhenTheBudgetRunsOut) {
  write("good.iinv", good);
  EXPECT_EQ(iinv("check good.iinv --budget 1").exit_code, 3);
  // A failing claim outranks an unknown one.
  write("bad.iinv", std::string(good) + failing_tail);
  EXPECT_NE(iinv("check bad.iinv --budget 1").exit_code, 0);
}

TEST_F(Cli, JobsGiveTheSameReportAsOneThread) {
  // The one-thread run is the reference: -j changes when claims are decided, never what is reported.
  write("bad.iinv", std::string(good) + failing_tail);
  write("seer.iinv", iinv::test_support::seer_and_blind);
  for (const char* format : {"text", "json", "sarif"}) {
    for (const char* budget : {"", " --budget 1"}) {
      const std::string args = std::string("check bad.iinv seer.iinv --format ") + format + budget;
      const RunResult one = iinv(args + " -j 1 --cert-dir one");
      for (const char* jobs : {" -j 3", " -j 0"}) {
        const RunResult many = iinv(args + jobs + " --cert-dir many");
        EXPECT_EQ(many.exit_code, one.exit_code) << args << jobs;
        EXPECT_EQ(many.out, one.out) << args << jobs;
        std::size_t certificates = 0;
        for (const auto& cert : std::filesystem::directory_iterator(dir_ / "one")) {
          EXPECT_EQ(slurp(dir_ / "many" / cert.path().filename()), slurp(cert.path())) << cert.path();
          ++certificates;
        }
        EXPECT_GT(certificates, 2u);  // seer.iinv's three claims have one each
      }
    }
  }
  // A negative count is a usage error, not a wrapped-around number of threads.
  const RunResult negative = iinv("check seer.iinv -j -1");
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("--jobs"), std::string::npos) << negative.err;
}

TEST_F(Cli, HelpAndVersion) {
  const RunResult help = iinv("--help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* command : {"check", "prove", "reduce", "signature", "table", "lattice", "verify"}) {
    EXPECT_NE(help.out.find(command), std::string::npos) << command;
  }
  const RunResult version = iinv("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("iinv ", 0), 0u) << version.out;
  EXPECT_EQ(iinv("check --help").exit_code, 0);
}

TEST_F(Cli, JsonReportParsesAndIsVersioned) {
  write("bad.iinv", std::string(good) + failing_tail);
  const RunResult r = iinv("check bad.iinv --format json");
  EXPECT_EQ(r.exit_code, 1);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["format"], "iinv-report");
  EXPECT_TRUE(j["version"].is_number_integer());
  EXPECT_EQ(j["exit_code"], 1);
  ASSERT_EQ(j["files"].size(), 1u);
  EXPECT_EQ(j["files"][0]["claims"].size(), 4u);
  EXPECT_EQ(j["files"][0]["claims"][3]["outcome"], "not-as-written");
  EXPECT_EQ(j["files"][0]["claims"][3]["location"]["line"], 12);
}

TEST_F(Cli, SarifPointsAtTheFailingClaimsLine) {
  write("bad.iinv", std::string(good) + failing_tail);
  const RunResult r = iinv("check bad.iinv --format sarif");
  EXPECT_EQ(r.exit_code, 1);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["version"], "2.1.0");
  ASSERT_EQ(j["runs"].size(), 1u);
  EXPECT_EQ(j["runs"][0]["tool"]["driver"]["name"], "iinv");
  const json& results = j["runs"][0]["results"];
  ASSERT_EQ(results.size(), 1u);  // only the failing claim
  EXPECT_EQ(results[0]["level"], "error");
  const json& location = results[0]["locations"][0]["physicalLocation"];
  EXPECT_EQ(location["region"]["startLine"], 12);  // the line of `claim seer <=0 blind;`
  EXPECT_NE(location["artifactLocation"]["uri"].get<std::string>().find("bad.iinv"), std::string::npos);
}

TEST_F(Cli, VerifyAcceptsASavedCertificateAndRejectsAnEditedOne) {
  write("good.iinv", good);
  ASSERT_EQ(iinv("check good.iinv --cert-dir certs").exit_code, 0);
  std::vector<fs::path> certs;
  for (const auto& e : fs::directory_iterator(dir_ / "certs")) certs.push_back(e.path());
  ASSERT_EQ(certs.size(), 3u);  // one per claim
  std::sort(certs.begin(), certs.end());
  for (const fs::path& c : certs) EXPECT_EQ(iinv("verify '" + c.string() + "'").exit_code, 0) << c;
  // Edit one on disk: the refutation of `seer <=0 blind` (claim 2) gets a leaf bound it does not have.
  const fs::path target = dir_ / "certs" / "good-10.cert.json";
  ASSERT_TRUE(fs::exists(target));
  json cert = json::parse(slurp(target));
  json* node = &cert["directions"][0]["infeasible"]["tree"];
  while (!node->contains("bound")) node = &(*node)["children"][0]["node"];
  (*node)["bound"] = 1000;
  std::ofstream(target) << cert.dump();
  const RunResult rejected = iinv("verify '" + target.string() + "'");
  EXPECT_EQ(rejected.exit_code, 1);
  EXPECT_NE(rejected.out.find("REJECTED"), std::string::npos) << rejected.out;
  // Not JSON at all: an input error.
  write("junk.json", "{ not json");
  EXPECT_EQ(iinv("verify junk.json").exit_code, 2);
}

TEST_F(Cli, OutputIsWrittenWholeOrNotAtAll) {
  write("good.iinv", good);
  ASSERT_EQ(iinv("check good.iinv --format json -o report.json").exit_code, 0);
  EXPECT_EQ(json::parse(slurp(dir_ / "report.json"))["format"], "iinv-report");
  // A destination that cannot be written (its parent is a regular file): exit 2 and nothing left behind.
  write("blocker", "x");
  const RunResult r = iinv("check good.iinv -o blocker/report.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "blocker" / "report.json"));
  // Replacing an existing file leaves no temporary beside it and no mix of old and new content.
  write("report.txt", std::string(100000, 'x'));
  ASSERT_EQ(iinv("check good.iinv -o report.txt").exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "report.txt").find('x' + std::string(10, 'x')), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST_F(Cli, AffectedByChecksExactlyTheImporters) {
  write("specs/lib.iinv", "resource motor : effector;\nrobot R has motor;\nskill push uses motor;\n");
  write("specs/mid.iinv", "import \"lib.iinv\";\nprotocol mid { agent a : R runs push; }\n");
  write("specs/top.iinv", "import \"mid.iinv\";\nprotocol top { agent t : R runs push; }\nclaim top =0 mid;\n");
  write("specs/other.iinv", "resource eye : sensor;\nrobot E has eye;\nskill look uses eye;\nclaim look =0 look;\n");
  const RunResult r = iinv("check --affected-by specs/lib.iinv specs --format json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  std::set<std::string> checked;
  for (const json& f : j["files"]) checked.insert(fs::path(f["file"].get<std::string>()).filename().string());
  EXPECT_EQ(checked, (std::set<std::string>{"lib.iinv", "mid.iinv", "top.iinv"}));
  // A change to a file nobody imports checks that file alone.
  const json only_other = json::parse(iinv("check --affected-by specs/other.iinv specs --format json").out);
  ASSERT_EQ(only_other["files"].size(), 1u);
  EXPECT_EQ(fs::path(only_other["files"][0]["file"].get<std::string>()).filename(), "other.iinv");
}

}  // namespace

namespace {

// priced_spec.hpp's minimality, by hand: p and q must be priced 1 (tests/prover/lp_relaxation_test.cpp),
// each agent's cheapest cover then costs 1, B's one p is worth 1, so every installation buys at least
// 2 - 1 = 1.
TEST_F(Cli, MinimalityIsExplainedByItsPriceArgument) {
  write("priced.iinv", iinv::test_support::priced_spec);
  const RunResult r = iinv("prove -f priced.iinv 'two <= one + q minimal'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("priced bound"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("p 1, q 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 agent(s) of a: the cheapest cover costs 1 each"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("at least 2 - 1, that is 1"), std::string::npos) << r.out;
}

}  // namespace
