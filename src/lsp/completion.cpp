#include "lsp/completion.hpp"

#include <algorithm>
#include <set>
#include <string_view>

#include <fmt/format.h>

#include "calculus/resources.hpp"

namespace iinv::lsp {

namespace {

// LSP CompletionItemKind values.
constexpr int item_keyword = 14, item_unit = 11, item_enum_member = 20, item_property = 10, item_class = 7,
              item_function = 3, item_constant = 21, item_struct = 22, item_module = 9, item_field = 5;

int item_kind(SymbolKind k) {
  switch (k) {
    case SymbolKind::resource: return item_constant;
    case SymbolKind::robot: return item_struct;
    case SymbolKind::skill: return item_function;
    case SymbolKind::protocol: return item_class;
    case SymbolKind::part: return item_module;
    case SymbolKind::scenario: return item_module;
    case SymbolKind::agent: return item_field;
    case SymbolKind::catalogue: return item_module;
  }
  return item_constant;
}

bool name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '?';
}

/// What the place before the cursor expects, read off the statement so far (which may not parse yet).
struct Place {
  bool unit = false;          // right after a number
  bool kind = false;          // `resource NAME :`
  bool scenario_key = false;  // inside `scenario NAME { ... }` or a claim's overrides, at a key
  std::set<SymbolKind> names;
  bool keywords = true;
  bool program = false;  // in a skill expression: only its keywords apply
  std::string scope;     // the protocol around the cursor, for its agents
  /// The words of a catalogue entry or a design declaration that fit here (offered instead of keywords).
  std::vector<std::string> words;
};

// A catalogue's entries and a design's words (docs/language.md §11): entry keywords at an entry's start,
// the named robot or resource after `robot` / `resource`, then the entry's attributes.
void catalogue_place(const std::vector<std::string>& w, Place& p) {
  using K = SymbolKind;
  p.keywords = false;
  const std::string first = w.empty() ? "" : w.front();
  if (w.empty()) p.words = {"robot", "resource", "link", "broadcast"};
  else if (first == "robot" && w.size() == 1) p.names = {K::robot};
  else if (first == "robot") p.words = {"cost", "limit"};
  else if (first == "resource" && w.size() == 1) p.names = {K::resource};
  else if (first == "resource") p.words = {"cost"};
  else if (first == "link" || first == "broadcast") p.words = {"bits", "cost", "limit"};
}

void design_place(const std::vector<std::string>& w, Place& p) {
  using K = SymbolKind;
  p.keywords = false;
  auto seen = [&](const std::string& word) { return std::find(w.begin(), w.end(), word) != w.end(); };
  if (seen(":")) p.words = {"cost", "front", "none"};
  else if (w.back() == "from") p.names = {K::catalogue};
  else if (seen("from")) p.words = {"max-bodies", "max-bits"};
  else p.names = {K::protocol, K::skill}, p.words = {"from"};
}

/// The words of the statement around the cursor, from its start (after `;`, `{` or `}`) to `end`.
std::vector<std::string> words_before(const std::string& text, std::uint32_t end, char& opener) {
  std::uint32_t b = end;
  opener = 0;
  while (b > 0) {
    const char c = text[b - 1];
    if (c == ';' || c == '{' || c == '}') {
      opener = c;
      break;
    }
    --b;
  }
  std::vector<std::string> words;
  std::string cur;
  bool comment = false;
  for (std::uint32_t i = b; i < end; ++i) {
    const char c = text[i];
    if (comment) {
      if (c == '\n') comment = false;
      continue;
    }
    if (c == '#') {
      comment = true;
    } else if (name_char(c)) {
      cur.push_back(c);
      continue;
    }
    if (!cur.empty()) words.push_back(std::move(cur));
    cur.clear();
    if (c == ':' || c == '=' || c == '+' || c == '|' || c == '(' || c == '<' || c == '>' || c == '~' || c == ',') {
      words.emplace_back(1, c);
    }
  }
  if (!cur.empty()) words.push_back(cur);
  return words;
}

/// The keyword of the innermost `NAME {` block the cursor is in: "protocol NAME" or "scenario NAME".
std::pair<std::string, std::string> enclosing_block(const std::string& text, std::uint32_t end) {
  int depth = 0;
  for (std::uint32_t i = end; i > 0; --i) {
    const char c = text[i - 1];
    if (c == '}') ++depth;
    if (c == '{' && depth-- == 0) {
      char opener = 0;
      const auto words = words_before(text, i - 1, opener);
      for (std::size_t w = 0; w + 1 < words.size(); ++w) {
        if (words[w] == "protocol" || words[w] == "scenario" || words[w] == "catalogue")
          return {words[w], words[w + 1]};
        if (words[w] == "claim") return {"claim", ""};
      }
      return {};
    }
  }
  return {};
}

Place place_at(const std::string& text, std::uint32_t prefix_begin) {
  Place p;
  if (prefix_begin > 0 && text[prefix_begin - 1] >= '0' && text[prefix_begin - 1] <= '9') {
    p.unit = true;
    p.keywords = false;
    return p;
  }
  const auto [block, block_name] = enclosing_block(text, prefix_begin);
  if (block == "protocol") p.scope = block_name;
  char opener = 0;
  const std::vector<std::string> w = words_before(text, prefix_begin, opener);
  if ((block == "scenario" || block == "claim") && w.empty()) {
    p.scenario_key = true;
    p.keywords = false;
    return p;
  }
  if (block == "catalogue") {
    catalogue_place(w, p);
    return p;
  }
  if (!w.empty() && w.front() == "design") {
    design_place(w, p);
    return p;
  }
  const std::string first = w.empty() ? "" : w.front();
  auto seen = [&](const std::string& word) {
    for (const std::string& x : w) {
      if (x == word) return true;
    }
    return false;
  };
  const std::string last = w.empty() ? "" : w.back();
  using K = SymbolKind;
  if (first == "resource") {
    if (last == ":") p.kind = true;
    else if (seen("realizes")) p.names = {K::skill};
    else if (seen("provides")) p.names = {K::resource};
  } else if (first == "robot" && seen("has")) {
    p.names = {K::resource};
  } else if (first == "skill") {
    if (seen("uses")) p.names = {K::resource};
    else if (seen("=")) p.names = {K::skill}, p.program = true;
  } else if (first == "agent") {
    if (seen("runs")) p.names = {K::skill}, p.program = true;
    else if (seen(":")) p.names = {K::robot};
  } else if (first == "uses") {
    p.names = {K::resource};
  } else if (first == "link" || first == "broadcast" || first == "couple") {
    p.names = {K::agent};
  } else if (first == "claim") {
    if (seen("simulation")) p.names = {K::scenario};
    else if (seen("+")) p.names = {K::resource};
    else p.names = {K::protocol, K::skill};
  } else if (first == "protocol" && seen("with")) {
    p.names = (last == ":") ? std::set<K>{K::robot} : std::set<K>{K::agent};
  }
  return p;
}

json item(const std::string& label, int kind, const std::string& detail, const std::string& sort_group) {
  json j = {{"label", label}, {"kind", kind}, {"sortText", sort_group + label}};
  if (!detail.empty()) j["detail"] = detail;
  return j;
}

}  // namespace

const std::vector<std::string>& keywords() {
  static const std::vector<std::string> words = {
      "resource", "robot",    "skill",      "protocol",  "claim",     "import",    "scenario", "part",
      "has",      "uses",     "runs",       "agent",     "link",      "broadcast", "couple",   "through",
      "with",     "provides", "realizes",   "shared",    "exclusive", "bits",      "cost",     "not",
      "minimal",  "repeat",   "if",         "then",      "else",      "until",     "skip",     "or",
      "and",      "by",       "simulation", "catalogue", "design"};
  return words;
}

const std::vector<std::string>& units() {
  static const std::vector<std::string> u = {"mm", "cm", "m", "um", "deg", "rad", "g", "kg", "ms", "s", "N", "uN"};
  return u;
}

json complete(const Analysis& a, std::uint32_t offset, const std::vector<ScenarioKey>& scenario_keys) {
  const std::string& text = a.text(a.root_file);
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text.size()));
  std::uint32_t begin = offset;
  while (begin > 0 && name_char(text[begin - 1])) --begin;
  // A number's unit: the digits are not part of the word being completed.
  std::uint32_t word = begin;
  while (word < offset && text[word] >= '0' && text[word] <= '9') ++word;
  const bool after_number = word > begin;
  const std::string prefix = text.substr(word, offset - word);
  Place place;
  if (after_number) {
    place.unit = true;
  } else {
    place = place_at(text, begin);
  }
  json items = json::array();
  auto offer = [&](std::string_view label) { return label.compare(0, prefix.size(), prefix) == 0; };
  if (place.unit) {
    for (const std::string& u : units()) {
      if (offer(u)) items.push_back(item(u, item_unit, "unit", "0"));
    }
    return items;
  }
  if (place.kind) {
    for (int k = 0; k <= static_cast<int>(calc::Kind::mechanics); ++k) {
      const std::string name = calc::kind_name(static_cast<calc::Kind>(k));
      if (offer(name)) items.push_back(item(name, item_enum_member, "resource kind", "0"));
    }
    return items;
  }
  if (place.scenario_key) {
    for (const ScenarioKey& k : scenario_keys) {
      if (offer(k.key))
        items.push_back(item(k.key, item_property, k.unit.empty() ? k.meaning : k.unit + ": " + k.meaning, "0"));
    }
    return items;
  }
  std::set<std::string> offered;
  // A place of words alone (a catalogue entry's attributes, a design's options) takes no names.
  const bool names_here = !place.names.empty() || place.words.empty();
  for (const Occurrence& o : a.index->occurrences()) {
    if (!names_here) break;
    if (!o.definition || !o.kind || !offer(o.name)) continue;
    if (*o.kind == SymbolKind::agent && o.scope != place.scope) continue;
    if (!place.names.empty() && !place.names.count(*o.kind)) continue;
    if (place.names.empty() && *o.kind == SymbolKind::agent) continue;
    if (!offered.insert(fmt::format("{}\n{}", o.scope, o.name)).second) continue;
    // Enough to choose from; more typed letters narrow it (the reply is marked incomplete).
    if (items.size() >= max_completion_items) break;
    items.push_back(item(std::string(o.name), item_kind(*o.kind), symbol_kind_name(*o.kind), "0"));
  }
  for (const std::string& k : place.words) {
    if (offer(k)) items.push_back(item(k, item_keyword, "keyword", "1"));
  }
  if (place.keywords) {
    static const std::set<std::string> program_keywords = {"repeat", "if",  "then", "else", "until",
                                                           "skip",   "not", "and",  "or"};
    for (const std::string& k : keywords()) {
      if (place.program && !program_keywords.count(k)) continue;
      if (offer(k)) items.push_back(item(k, item_keyword, "keyword", "1"));
    }
  }
  return items;
}

}  // namespace iinv::lsp
