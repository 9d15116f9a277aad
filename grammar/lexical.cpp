#include "grammar/lexical.hpp"

#include <array>
#include <cstdio>
#include <numbers>

namespace iinv::grammar::lex {

const char* scan_identifier(const char* p, const char* end) {
  const char* q = p + 1;
  while (q < end) {
    if (is_name_char(*q)) {
      ++q;
    } else if (*q == '-' && q + 1 < end && is_name_char(q[1])) {
      q += 2;
    } else {
      break;
    }
  }
  if (q < end && *q == '?') ++q;
  return q;
}

const char* skip_trivia(const char* p, const char* end) {
  while (p < end) {
    if (is_space(*p)) {
      ++p;
    } else if (*p == '#') {
      while (p < end && *p != '\n') ++p;
    } else {
      break;
    }
  }
  return p;
}

namespace {
// The first ten start a declaration (is_declaration_keyword relies on the order).
constexpr std::array<std::string_view, 37> keywords = {
    "resource",  "robot",   "skill",   "protocol", "claim",     "import", "scenario",  "part",
    "catalogue", "design",  "has",     "uses",     "runs",      "agent",  "link",      "broadcast",
    "couple",    "through", "with",    "provides", "realizes",  "shared", "exclusive", "bits",
    "cost",      "not",     "minimal", "repeat",   "if",        "then",   "else",      "until",
    "skip",      "or",      "and",     "by",       "simulation"};
}  // namespace

bool is_keyword(std::string_view word) {
  for (std::string_view k : keywords) {
    if (k == word) return true;
  }
  return false;
}

bool is_declaration_keyword(std::string_view word) {
  for (std::size_t i = 0; i < 10; ++i) {
    if (keywords[i] == word) return true;
  }
  return false;
}

bool unit_factor(std::string_view word, double& factor) {
  struct unit {
    std::string_view name;
    double factor;
  };
  // SI bases: metre, radian, kilogram, second, newton.
  static constexpr std::array<unit, 12> units = {{{"mm", 1e-3},
                                                  {"cm", 1e-2},
                                                  {"m", 1.0},
                                                  {"um", 1e-6},
                                                  {"deg", std::numbers::pi / 180.0},
                                                  {"rad", 1.0},
                                                  {"g", 1e-3},
                                                  {"kg", 1.0},
                                                  {"ms", 1e-3},
                                                  {"s", 1.0},
                                                  {"N", 1.0},
                                                  {"uN", 1e-6}}};
  for (const auto& u : units) {
    if (u.name == word) {
      factor = u.factor;
      return true;
    }
  }
  return false;
}

const char* token_end(const char* p, const char* end) {
  if (p >= end) return end;
  if (is_name_start(*p)) return scan_identifier(p, end);
  if (is_digit(*p)) {
    while (p < end && (is_digit(*p) || *p == '.' || is_name_char(*p))) {
      if (*p == '.' && p + 1 < end && p[1] == '.') break;  // `1..2` is a range
      ++p;
    }
    return p;
  }
  if (*p == '"') {
    ++p;
    while (p < end && *p != '"' && *p != '\n') ++p;
    return p < end && *p == '"' ? p + 1 : p;
  }
  const std::string_view rest(p, static_cast<std::size_t>(end - p));
  for (std::string_view op : {"<->", "->", "<=", ">=", ".."}) {
    if (rest.starts_with(op)) return p + op.size();
  }
  return p + 1;
}

std::string describe_token(const char* p, const char* end) {
  p = skip_trivia(p, end);
  if (p >= end) return "end of file";
  const char* e = token_end(p, end);
  std::string text(p, static_cast<std::size_t>(e - p));
  if (is_name_start(*p)) {
    return is_keyword(text) ? "the reserved word `" + text + "`" : "`" + text + "`";
  }
  if (*p == '"') return "a string";
  const auto byte = static_cast<unsigned char>(*p);
  if (byte < 0x20 || byte >= 0x7f) {
    std::array<char, 8> hex{};
    std::snprintf(hex.data(), hex.size(), "0x%02X", byte);
    return std::string("the byte ") + hex.data();
  }
  return "`" + text + "`";
}

}  // namespace iinv::grammar::lex
