#include "lsp/formatting.hpp"

#include "format/format.hpp"

namespace iinv::lsp {

std::optional<nlohmann::json> formatting_edits(const std::string& name, const std::string& text,
                                               PositionEncoding encoding) {
  diag::SourceManager sources;
  const diag::FileId id = sources.add(name, text);
  diag::Diagnostics diags;
  const std::optional<std::string> out = format::format_file(sources, id, diags);
  if (!out) return std::nullopt;
  nlohmann::json edits = nlohmann::json::array();
  if (*out == text) return edits;
  const LineIndex lines(text);
  const Position end = lines.position(static_cast<std::uint32_t>(text.size()), encoding);
  edits.push_back(
      {{"range",
        {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", end.line}, {"character", end.character}}}}},
       {"newText", *out}});
  return edits;
}

}  // namespace iinv::lsp
