#pragma once
/// Terminal styling: colour only when writing to a terminal (and NO_COLOR is unset).
#include <string>

namespace iinv::report {

struct Style {
  bool colour = false;
  std::string good(const std::string& s) const { return colour ? "\x1b[1;32m" + s + "\x1b[0m" : s; }
  std::string bad(const std::string& s) const { return colour ? "\x1b[1;31m" + s + "\x1b[0m" : s; }
  std::string warn(const std::string& s) const { return colour ? "\x1b[1;33m" + s + "\x1b[0m" : s; }
  std::string bold(const std::string& s) const { return colour ? "\x1b[1m" + s + "\x1b[0m" : s; }
  std::string dim(const std::string& s) const { return colour ? "\x1b[2m" + s + "\x1b[0m" : s; }
};

/// Colour for stdout when it is a terminal and NO_COLOR is not set.
Style terminal_style(int fd);

}  // namespace iinv::report
