#include "sim/campaign/named_inputs.hpp"

#include <cctype>

#include "diag/edit_distance.hpp"

namespace iinv::sim {

std::vector<diag::Span> command_line_spans(LoadedSpec& spec, const std::vector<std::string>& words) {
  std::string text;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> offsets;
  for (const auto& word : words) {
    if (!text.empty()) text += ' ';
    offsets.emplace_back(static_cast<std::uint32_t>(text.size()),
                         static_cast<std::uint32_t>(text.size() + word.size()));
    text += word;
  }
  const diag::FileId file = spec.sources->add("command line", text + "\n");
  std::vector<diag::Span> spans;
  for (const auto& [begin, end] : offsets) spans.push_back({file, begin, end});
  return spans;
}

diag::Span name_span(const diag::SourceManager& sources, diag::Span within, const std::string& name) {
  if (!sources.contains(within.file) || name.empty()) return within;
  const std::string_view text = sources.file(within.file).text();
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'; };
  for (std::size_t at = text.find(name, within.begin); at != std::string_view::npos && at + name.size() <= within.end;
       at = text.find(name, at + 1)) {
    const bool starts = at == 0 || !word_char(text[at - 1]);
    const bool ends = at + name.size() >= text.size() || !word_char(text[at + name.size()]);
    if (starts && ends)
      return {within.file, static_cast<std::uint32_t>(at), static_cast<std::uint32_t>(at + name.size())};
  }
  return within;
}

namespace {

void suggest(diag::Diagnostic& d, const std::string& name, const std::vector<std::string>& candidates,
             const std::string& kind) {
  std::string listed;
  for (const auto& c : candidates) listed += (listed.empty() ? "" : ", ") + c;
  if (auto closest = diag::closest_name(name, candidates))
    d.help = "did you mean '" + *closest + "'? (" + kind + ": " + listed + ")";
  else if (!candidates.empty()) d.help = kind + " in this spec: " + listed;
  else d.help = "this spec declares no " + kind;
}

}  // namespace

const calc::Protocol* find_protocol(const LoadedSpec& spec, const std::string& name, diag::Span span,
                                    diag::Diagnostics& diags) {
  if (const calc::Protocol* protocol = spec.model.protocol(name)) return protocol;
  std::vector<std::string> names;
  for (const auto& p : spec.model.protocols) names.push_back(p.name);
  suggest(diags.error(span, "E0910", "no protocol named '" + name + "'"), name, names, "protocols");
  return nullptr;
}

bool has_scenario(const LoadedSpec& spec, const std::string& name, diag::Span span, diag::Diagnostics& diags) {
  if (spec.model.scenario(name)) return true;
  std::vector<std::string> names;
  for (const auto& s : spec.model.scenarios) names.push_back(s.name);
  suggest(diags.error(span, "E0914", "no scenario named '" + name + "'"), name, names, "scenarios");
  return false;
}

}  // namespace iinv::sim
