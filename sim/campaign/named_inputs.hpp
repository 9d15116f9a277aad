#pragma once
/// Names a user gives the simulator (protocols, scenarios) and where they wrote them, so that an unknown
/// name is a located error with "did you mean": a word of the command line (added to the spec's sources
/// as the file "command line", so the diagnostic shows it under a caret) or the name inside a claim.
#include <string>
#include <vector>

#include "sim/campaign/campaign.hpp"

namespace iinv::sim {

/// The spans of `words` in a one-line source "command line" added to `spec`'s sources.
std::vector<diag::Span> command_line_spans(LoadedSpec& spec, const std::vector<std::string>& words);

/// The first whole-word occurrence of `name` inside `within` (a claim); `within` itself if none.
diag::Span name_span(const diag::SourceManager& sources, diag::Span within, const std::string& name);

/// The protocol `name`, or E0910 at `span` with the closest protocol name; nullptr then.
const calc::Protocol* find_protocol(const LoadedSpec& spec, const std::string& name, diag::Span span,
                                    diag::Diagnostics& diags);

/// The scenario `name`, or E0914 at `span` with the closest scenario name; false then.
bool has_scenario(const LoadedSpec& spec, const std::string& name, diag::Span span, diag::Diagnostics& diags);

}  // namespace iinv::sim
