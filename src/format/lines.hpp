#pragma once
/// The formatter's output before it becomes text: lines of code pieces, each with the spaces before it.
#include <string>
#include <string_view>
#include <vector>

namespace iinv::format {

struct Piece {
  std::string_view text;
  int spaces_before = 0;
};

struct Line {
  int indent = 0;
  std::vector<Piece> pieces;
  std::string_view comment;  // a trailing comment, or the whole line when there are no pieces
  bool blank_before = false;
  bool continuation = false;    // carries on the statement begun on a line above
  int statements_begun = 0;     // statements that begin on this line
  bool ends_statement = false;  // the line's last piece ends a statement
};

/// Pads the names of runs of like declarations into columns, and the trailing comments of consecutive lines.
void align(std::vector<Line>& lines);

/// The lines as text: one newline after each, a blank line where `blank_before` says.
std::string render(const std::vector<Line>& lines);

}  // namespace iinv::format
