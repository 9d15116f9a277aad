// The code registry (src/diag/codes.cpp) against the source, the docs and the tests: every code the source
// can emit is registered, documented, and triggered by some test; every registered example triggers its code.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "diag/codes.hpp"
#include "driver/check.hpp"

namespace iinv::diag {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The codes written in the C++ sources under `dirs` (as "E0410" literals or "[E0410]" in printed text).
std::map<std::string, std::string> codes_in_sources(const std::vector<std::string>& dirs) {
  const std::regex code(R"((?:"|\[)([EW][0-9]{4})(?:"|\]))");
  std::map<std::string, std::string> out;  // code -> first file
  for (const std::string& d : dirs) {
    const fs::path dir = fs::path(IINV_SOURCE_DIR) / d;
    if (!fs::exists(dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      if (e.path().filename() == "codes.cpp") continue;  // the registry itself
      const std::string text = slurp(e.path());
      for (std::sregex_iterator it(text.begin(), text.end(), code), end; it != end; ++it) {
        out.emplace((*it)[1].str(), e.path().string());
      }
    }
  }
  return out;
}

// Every file under tests/ as one text, to find the codes some test triggers or expects.
std::string all_tests_text() {
  std::string out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(IINV_SOURCE_DIR) / "tests")) {
    if (!e.is_regular_file() || e.path().filename() == "codes_test.cpp") continue;
    out += slurp(e.path());
  }
  return out;
}

TEST(Codes, AreUniqueSortedAndComplete) {
  std::string previous = "E0000";
  for (const CodeInfo& c : all_codes()) {
    EXPECT_TRUE(std::regex_match(std::string(c.code), std::regex("[EW][0-9]{4}"))) << c.code;
    EXPECT_LT(previous.substr(1), std::string(c.code.substr(1))) << "out of order or repeated: " << c.code;
    previous = c.code;
    EXPECT_FALSE(c.meaning.empty()) << c.code;
    EXPECT_FALSE(c.help.empty()) << c.code;
    EXPECT_FALSE(c.fix.empty()) << c.code;
    EXPECT_FALSE(c.example.empty() && c.trigger.empty()) << c.code << " says neither an example nor a trigger";
    EXPECT_EQ(find_code(c.code), &c);
  }
  EXPECT_EQ(find_code("e0410"), find_code("E0410"));
  EXPECT_EQ(find_code("E9999"), nullptr);
}

TEST(Codes, EveryCodeTheSourceEmitsIsRegistered) {
  for (const auto& [code, file] : codes_in_sources({"src", "grammar", "sim"})) {
    EXPECT_NE(find_code(code), nullptr) << code << " (in " << file << ") is not in src/diag/codes.cpp";
  }
}

TEST(Codes, EveryRegisteredCodeIsDocumented) {
  const std::string language = slurp(fs::path(IINV_SOURCE_DIR) / "docs" / "language.md");
  const std::string simulator = slurp(fs::path(IINV_SOURCE_DIR) / "docs" / "simulator.md");
  for (const CodeInfo& c : all_codes()) {
    if (c.docs.starts_with("docs/simulator.md")) {
      EXPECT_NE(simulator.find(std::string(c.code)), std::string::npos) << c.code << " is not in " << c.docs;
    }
    // Every code has its row in docs/language.md §10, saying what the registry says.
    EXPECT_NE(language.find("| " + std::string(c.code) + " | " + std::string(c.meaning) + " |"), std::string::npos)
        << c.code << ": docs/language.md §10 and the registry disagree on its meaning";
  }
}

// Each example is a spec `iinv check` reads; it must raise its code (the simulator's examples are checked
// by the simulator's own tests, named in their trigger).
TEST(Codes, EveryExampleTriggersItsCode) {
  for (const CodeInfo& c : all_codes()) {
    if (c.example.empty() || !c.trigger.empty()) continue;
    const driver::CheckedProgram p = driver::load_text("example.iinv", std::string(c.example));
    bool found = false;
    std::string seen;
    for (const Diagnostic& d : p.diags.items()) {
      found = found || d.code == c.code;
      seen += d.code + " " + d.message + "\n";
    }
    EXPECT_TRUE(found) << c.code << "'s example raised instead:\n" << seen;
  }
}

// Known gaps: simulator codes whose trigger needs a simulated run (the simulator's own tests do not name the
// code yet): E0913 (a protocol of four bodies), E0914 (a misspelt scenario), E0920 (a behaviour using an
// undeclared resource); and W0517, which takes a least-cover search past 1,000,000 nodes.
const std::set<std::string> not_yet_triggered = {"E0913", "E0914", "E0920", "W0517"};

TEST(Codes, EveryCodeIsTriggeredBySomeTest) {
  const std::string tests = all_tests_text();
  for (const CodeInfo& c : all_codes()) {
    if (!c.example.empty() && c.trigger.empty()) continue;  // EveryExampleTriggersItsCode triggers it
    if (not_yet_triggered.count(std::string(c.code))) {
      EXPECT_EQ(tests.find(std::string(c.code)), std::string::npos)
          << c.code << " is tested now: drop it from the gaps";
      continue;
    }
    EXPECT_NE(tests.find(std::string(c.code)), std::string::npos) << c.code << " is triggered by no test";
  }
}

}  // namespace
}  // namespace iinv::diag
