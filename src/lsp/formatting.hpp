#pragma once
/// `textDocument/formatting`: the whole document in `iinv fmt`'s layout, as one edit.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "lsp/text_positions.hpp"

namespace iinv::lsp {

/// The edits that put `text` in the canonical layout: none when it is already, one replacing the whole text
/// otherwise; nothing when the text has syntax errors (there is no layout to keep).
std::optional<nlohmann::json> formatting_edits(const std::string& name, const std::string& text,
                                               PositionEncoding encoding);

}  // namespace iinv::lsp
