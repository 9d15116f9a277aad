// Unit tests of src/diag: positions, the printer, sorting, and "did you mean". Every expected string and
// number below is worked by hand from the input text next to it (byte offsets counted on the literal).
#include <gtest/gtest.h>

#include <sstream>

#include "diag/diagnostics.hpp"
#include "diag/edit_distance.hpp"
#include "diag/source_file.hpp"

namespace iinv::diag {
namespace {

// Offsets: "skill a;\n" is bytes 0-8 (the newline at 8), "robot r;\r\n" starts at 9, its '\r' is at 17.
const char* const two_lines = "skill a;\nrobot r;\r\n";

TEST(SourceFile, LineAndColumnCountBytesFromOne) {
  const SourceFile f("f.iinv", two_lines);
  EXPECT_EQ(f.line_column(0).line, 1u);
  EXPECT_EQ(f.line_column(0).column, 1u);
  EXPECT_EQ(f.line_column(6).column, 7u);  // 'a'
  EXPECT_EQ(f.line_column(8).line, 1u);    // the newline belongs to its line
  EXPECT_EQ(f.line_column(8).column, 9u);
  EXPECT_EQ(f.line_column(9).line, 2u);  // the first byte after it starts line 2
  EXPECT_EQ(f.line_column(9).column, 1u);
  EXPECT_EQ(f.line_column(15).column, 7u);  // 'r'
}

TEST(SourceFile, OffsetsPastTheEndAreClampedToIt) {
  const SourceFile f("f.iinv", "ab");
  EXPECT_EQ(f.line_column(100).line, 1u);
  EXPECT_EQ(f.line_column(100).column, 3u);  // just after 'b'
}

TEST(SourceFile, LineTextDropsTheLineEndIncludingCarriageReturn) {
  const SourceFile f("f.iinv", two_lines);
  EXPECT_EQ(f.line_text(1), "skill a;");
  EXPECT_EQ(f.line_text(2), "robot r;");
  EXPECT_EQ(f.line_text(3), "");  // the empty line after the last newline
  EXPECT_EQ(f.line_text(0), "");
  EXPECT_EQ(f.line_text(4), "");
}

TEST(Printer, ShowsLocationMessageCodeSnippetAndCaretUnderTheSpan) {
  SourceManager sources;
  const FileId id = sources.add("f.iinv", two_lines);
  Diagnostics diags;
  // "r" at bytes 15-16 of line 2, column 7: the caret sits under it, 6 columns of padding after "| ".
  diags.error(Span{id, 15, 16}, "E0000", "unknown robot 'r'").help = "declare it";
  std::ostringstream out;
  print_all(out, sources, diags, false);
  EXPECT_EQ(out.str(),
            "f.iinv:2:7: error: unknown robot 'r' [E0000]\n"
            "    2 | robot r;\n"
            "      |       ^\n"
            "      = help: declare it\n");
}

TEST(Printer, AWideSpanIsUnderlinedToItsEndAndANoteGetsItsOwnSnippet) {
  SourceManager sources;
  const FileId id = sources.add("f.iinv", two_lines);
  Diagnostic d;
  d.severity = Severity::warning;
  d.span = Span{id, 0, 5};  // "skill", five columns: a caret and four tildes
  d.message = "unused";
  d.notes.push_back(Note{Span{id, 9, 14}, "also here"});  // "robot" on line 2
  std::ostringstream out;
  print_diagnostic(out, sources, d, false);
  EXPECT_EQ(out.str(),
            "f.iinv:1:1: warning: unused\n"
            "    1 | skill a;\n"
            "      | ^~~~~\n"
            "f.iinv:2:1: note: also here\n"
            "    2 | robot r;\n"
            "      | ^~~~~\n");
}

TEST(Printer, TabsBeforeTheSpanKeepTheCaretAligned) {
  SourceManager sources;
  const FileId id = sources.add("t.iinv", "\tx;\n");
  Diagnostic d;
  d.span = Span{id, 1, 2};  // 'x' after one tab: the padding is that tab, so a terminal lines them up
  d.message = "m";
  std::ostringstream out;
  print_diagnostic(out, sources, d, false);
  EXPECT_EQ(out.str(), "t.iinv:1:2: error: m\n    1 | \tx;\n      | \t^\n");
}

TEST(Diagnostics, SortByFileAndPositionThenDropExactDuplicates) {
  Diagnostics diags;
  diags.error(Span{1, 0, 1}, "E2", "second file");
  diags.error(Span{0, 9, 10}, "E1", "later");
  diags.warning(Span{0, 2, 3}, "W1", "earlier");
  diags.error(Span{0, 9, 10}, "E1", "later");  // the same as the second: dropped
  diags.sort_and_unique();
  ASSERT_EQ(diags.items().size(), 3u);
  EXPECT_EQ(diags.items()[0].message, "earlier");
  EXPECT_EQ(diags.items()[1].message, "later");
  EXPECT_EQ(diags.items()[2].message, "second file");
  EXPECT_EQ(diags.error_count(), 2u);  // the warning is not an error
  EXPECT_TRUE(diags.has_errors());
}

TEST(Diagnostics, ALocationOutsideTheSourcesSaysSo) {
  const SourceManager none;
  EXPECT_EQ(location(none, Span{3, 0, 0}), "<input>");
}

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndAdjacentSwaps) {
  EXPECT_EQ(edit_distance("motor", "motor"), 0u);
  EXPECT_EQ(edit_distance("motr", "motor"), 1u);   // one insertion
  EXPECT_EQ(edit_distance("mtoor", "motor"), 1u);  // one adjacent swap, not two substitutions
  EXPECT_EQ(edit_distance("rotor", "motor"), 1u);  // one substitution
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // the textbook example: k->s, e->i, +g
}

TEST(ClosestName, AllowsAThirdOfTheNameAndTakesTheAlphabeticallyFirstOnTies) {
  const std::vector<std::string> names = {"translate-motor", "rotate-motor", "bumper"};
  EXPECT_EQ(closest_name("rotate-motr", names), "rotate-motor");
  EXPECT_EQ(closest_name("bumpr", names), "bumper");      // 5 letters: 1 edit allowed
  EXPECT_EQ(closest_name("bmpr", names), std::nullopt);   // 4 letters, 1 edit allowed, 2 needed
  EXPECT_EQ(closest_name("ab", {"ac"}), std::nullopt);    // two letters: no guess at all
  EXPECT_EQ(closest_name("cat", {"cut", "bat"}), "bat");  // both one edit away: the smaller name wins
}

}  // namespace
}  // namespace iinv::diag
