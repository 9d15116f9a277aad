#include "lsp/analysis.hpp"

namespace iinv::lsp {

namespace fs = std::filesystem;

std::optional<diag::FileId> Analysis::file_of(const fs::path& path) const {
  for (diag::FileId id = 0; id < paths.size(); ++id) {
    if (!paths[id].empty() && paths[id] == path) return id;
  }
  return std::nullopt;
}

json Analysis::range(diag::Span span, PositionEncoding encoding) const {
  const LineIndex& li = lines.at(span.file);
  const Position b = li.position(span.begin, encoding);
  const Position e = li.position(std::max(span.begin, span.end), encoding);
  return {{"start", {{"line", b.line}, {"character", b.character}}},
          {"end", {{"line", e.line}, {"character", e.character}}}};
}

json Analysis::location(diag::Span span, PositionEncoding encoding) const {
  return {{"uri", uri(span.file)}, {"range", range(span, encoding)}};
}

std::uint32_t Analysis::offset(diag::FileId file, Position p, PositionEncoding encoding) const {
  return lines.at(file).offset(p, encoding);
}

std::shared_ptr<const Analysis> analyze(frontend::Workspace& workspace, const fs::path& path, std::string text,
                                        const std::string& uri, const elab::UnsavedFiles* unsaved) {
  auto a = std::make_shared<Analysis>();
  a->root_uri = uri;
  // The same checks as `iinv check` (scenarios, lints, suppressions), so the editor shows what CI will say.
  a->program = workspace.load_text(path, std::move(text), unsaved);
  a->index = a->program.names;
  a->root_file = a->program.root_file;
  const diag::SourceManager& sources = *a->program.sources;
  const elab::LoadedProgram& syntax = a->program.syntax;
  a->paths.resize(sources.size());
  for (std::size_t i = 0; i < syntax.files.size(); ++i) a->paths.at(syntax.files[i]->file) = syntax.paths[i];
  a->paths.at(a->root_file) = path;
  for (const diag::FileId id : a->program.files) a->lines.emplace(id, LineIndex(sources.file(id).text()));
  return a;
}

std::optional<std::string> suggested_name(const std::string& message) {
  const std::string marker = "did you mean '";
  const auto at = message.find(marker);
  if (at == std::string::npos) return std::nullopt;
  const auto begin = at + marker.size();
  const auto end = message.find('\'', begin);
  if (end == std::string::npos || end == begin) return std::nullopt;
  return message.substr(begin, end - begin);
}

std::optional<Position> position_of(const json& j) {
  if (!j.is_object()) return std::nullopt;
  const auto line = j.find("line");
  const auto character = j.find("character");
  if (line == j.end() || character == j.end() || !line->is_number_unsigned() || !character->is_number_unsigned()) {
    return std::nullopt;
  }
  // Larger than any file: clamped by LineIndex like any other position past the end.
  const auto clamp = [](std::uint64_t v) { return static_cast<std::uint32_t>(std::min<std::uint64_t>(v, UINT32_MAX)); };
  return Position{clamp(line->get<std::uint64_t>()), clamp(character->get<std::uint64_t>())};
}

namespace {

int severity_of(diag::Severity s) {
  switch (s) {
    case diag::Severity::error: return 1;
    case diag::Severity::warning: return 2;
    case diag::Severity::note: return 3;
  }
  return 1;
}

/// The root's import statement through which `file` was read: the direct import of it, else the first.
std::optional<diag::Span> import_leading_to(const Analysis& a, diag::FileId file) {
  std::optional<diag::Span> first;
  for (const auto& f : a.program.syntax.files) {
    if (f->file != a.root_file) continue;
    for (const ast::Import& imp : f->declarations.of<ast::Import>()) {
      if (!first) first = imp.span;
      std::error_code ec;
      const fs::path target = fs::weakly_canonical(a.paths.at(a.root_file).parent_path() / imp.path, ec);
      if (target == a.paths.at(file)) return imp.span;
    }
  }
  return first;
}

}  // namespace

json lsp_diagnostics(const Analysis& a, PositionEncoding encoding) {
  json out = json::array();
  for (const diag::Diagnostic& d : a.program.diags.items()) {
    json item;
    item["severity"] = severity_of(d.severity);
    item["code"] = d.code;
    item["source"] = "iinv";
    if (d.code == "W0611") item["tags"] = json::array({1});  // DiagnosticTag.Unnecessary: editors fade the name
    item["message"] = d.help ? d.message + "\nhelp: " + *d.help : d.message;
    json related = json::array();
    if (d.span.file == a.root_file) {
      item["range"] = a.range(d.span, encoding);
    } else if (auto imp = import_leading_to(a, d.span.file); imp && !a.paths.at(d.span.file).empty()) {
      item["range"] = a.range(*imp, encoding);
      item["message"] =
          "in imported file " + a.paths.at(d.span.file).filename().string() + ": " + item["message"].get<std::string>();
      related.push_back({{"location", a.location(d.span, encoding)}, {"message", d.message}});
    } else {
      continue;  // a file that could not be read has no place to show it but the import, handled above
    }
    for (const diag::Note& n : d.notes) {
      if (n.span.file < a.paths.size() && !a.paths[n.span.file].empty()) {
        related.push_back({{"location", a.location(n.span, encoding)}, {"message", n.message}});
      }
    }
    if (auto name = suggested_name(d.message)) {
      // The suggestion's declaration as related information, and the name for the quick fix.
      const Occurrence probe{*name, "", {}, false, std::nullopt};
      if (const Occurrence* def = a.index->definition_of(probe)) {
        related.push_back({{"location", a.location(def->span, encoding)},
                           {"message", "did you mean '" + *name + "'? declared here"}});
      }
      if (d.span.file == a.root_file) item["data"] = {{"replacement", *name}};
    }
    if (!related.empty()) item["relatedInformation"] = std::move(related);
    out.push_back(std::move(item));
  }
  return out;
}

}  // namespace iinv::lsp
