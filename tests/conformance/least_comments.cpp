#include "least_comments.hpp"

#include <regex>
#include <sstream>

namespace iinv::conformance {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  const auto e = s.find_last_not_of(' ');
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Splits on a separator that is not inside braces.
std::vector<std::string> split_outside_braces(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '{') ++depth;
    if (s[i] == '}') --depth;
    if (depth == 0 && s.compare(i, sep.size(), sep) == 0) {
      out.push_back(s.substr(start, i - start));
      start = i + sep.size();
      i += sep.size() - 1;
    }
  }
  out.push_back(s.substr(start));
  return out;
}

}  // namespace

std::optional<NameCounts> parse_name_counts(const std::string& raw) {
  const std::string text = trim(raw);
  if (text.size() < 2 || text.front() != '{' || text.back() != '}') return std::nullopt;
  NameCounts out;
  const std::string inner = text.substr(1, text.size() - 2);
  if (trim(inner).empty()) return out;
  static const std::regex item(R"(^\s*(?:(\d+)\s+x\s+)?([A-Za-z][A-Za-z0-9_?-]*)\s*$)");
  std::stringstream items(inner);
  std::string one;
  while (std::getline(items, one, ',')) {
    std::smatch m;
    if (!std::regex_match(one, m, item)) return std::nullopt;
    out[m[2]] += m[1].matched ? std::stoull(m[1]) : 1;
  }
  return out;
}

std::vector<LeastComment> parse_least_comments(const std::string& text) {
  // "A <= B: R* = ALTERNATIVES (cost C), k* = K"; ALTERNATIVES may end in "| ... (N least in all)".
  static const std::regex pair(
      R"(^\s*([A-Za-z][A-Za-z0-9_?-]*)\s*<=\s*([A-Za-z][A-Za-z0-9_?-]*)\s*:\s*R\*\s*=\s*(.*)\s*\(cost\s+(\d+)\)\s*,\s*k\*\s*=\s*(\d+)\s*$)");
  static const std::regex in_all(R"(\|\s*\.\.\.\s*\((\d+)\s+least in all\)\s*$)");
  std::vector<LeastComment> out;
  std::stringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.rfind("# ", 0) != 0 || line.find("R*") == std::string::npos) continue;
    for (const std::string& part : split_outside_braces(line.substr(2), "; ")) {
      std::smatch m;
      if (!std::regex_match(part, m, pair)) continue;
      LeastComment c;
      c.from = m[1];
      c.to = m[2];
      c.cost = std::stoull(m[4]);
      c.added_bits = std::stoull(m[5]);
      c.line = number;
      std::string alternatives = trim(m[3]);
      std::smatch tail;
      if (std::regex_search(alternatives, tail, in_all)) {
        c.total_count = std::stoul(tail[1]);
        alternatives = trim(alternatives.substr(0, static_cast<std::size_t>(tail.position(0))));
      }
      for (const std::string& alt : split_outside_braces(alternatives, "|")) {
        auto counts = parse_name_counts(alt);
        if (!counts) {
          c.readable = false;  // the test reports it rather than silently skipping the pair
          break;
        }
        c.alternatives.push_back(*counts);
      }
      out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace iinv::conformance
