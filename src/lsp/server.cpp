#include "lsp/server.hpp"

#include <algorithm>

#include "elab/loader.hpp"
#include "lsp/formatting.hpp"
#include "lsp/hover.hpp"

namespace iinv::lsp {

namespace fs = std::filesystem;

namespace {

/// A request that cannot be answered: becomes an error reply with this code.
struct RequestError {
  int code;
  std::string message;
};

const json& field(const json& j, const char* name) {
  static const json null;
  if (!j.is_object()) return null;
  const auto it = j.find(name);
  return it == j.end() ? null : *it;
}

std::string string_field(const json& j, const char* name) {
  const json& f = field(j, name);
  if (!f.is_string()) throw RequestError{error_code::invalid_params, std::string("'") + name + "' must be a string"};
  return f.get<std::string>();
}

std::string uri_of(const json& params) { return string_field(field(params, "textDocument"), "uri"); }

/// The path a document is checked as: its file, or for a URI that names no file (`untitled:`), a name in
/// the working directory, so that imports resolve somewhere sensible.
fs::path path_for(const std::string& uri) {
  fs::path p = path_of_uri(uri);
  if (p.empty() || !p.is_absolute()) {
    std::string name;
    for (char c : uri) name.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
    std::error_code ec;
    return fs::current_path(ec) / (name.substr(0, 100) + ".iinv");
  }
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? p : canonical;
}

json markdown(const std::string& text) { return {{"contents", {{"kind", "markdown"}, {"value", text}}}}; }

const ClaimSite* claim_at(const Analysis& a, std::uint32_t offset) {
  for (const ClaimSite& c : a.index->claims(a.root_file)) {
    if (c.span.begin <= offset && offset <= c.span.end) return &c;
  }
  return nullptr;
}

}  // namespace

Server::Server(std::istream& in, std::ostream& out, ServerOptions options)
    : reader_(in), writer_(out), options_(std::move(options)) {}

Server::~Server() = default;

int Server::run() {
  while (!exit_) {
    Frame f = reader_.next();
    if (f.status == Frame::Status::end_of_stream) break;  // the client went away: stop quietly
    if (f.status == Frame::Status::malformed) {
      writer_.write(error_response(nullptr, error_code::parse_error, f.error));
      continue;
    }
    handle(f.body);
  }
  checker_.reset();  // joins the claim thread before the documents it reads go
  return shutdown_ && exit_ ? 0 : 1;
}

void Server::handle(const json& message) {
  if (!message.is_object()) {
    writer_.write(error_response(nullptr, error_code::invalid_request,
                                 "a message must be a JSON object (batches are not part of LSP)"));
    return;
  }
  const json& id = field(message, "id");
  const json& method = field(message, "method");
  const bool has_id = message.contains("id");
  if (has_id && !id.is_number_integer() && !id.is_string() && !id.is_null()) {
    writer_.write(error_response(nullptr, error_code::invalid_request, "'id' must be a number or a string"));
    return;
  }
  if (method.is_null() && has_id) return;  // a reply to one of our requests (code lens refresh): nothing to do
  if (!method.is_string()) {
    if (has_id) writer_.write(error_response(id, error_code::invalid_request, "'method' must be a string"));
    else writer_.write(error_response(nullptr, error_code::invalid_request, "a message needs a 'method' string"));
    return;
  }
  const std::string name = method.get<std::string>();
  const json& params = field(message, "params");
  if (!has_id) {
    try {
      notification_received(name, params);
    } catch (const RequestError& e) {
      // Notifications get no reply; say what was wrong where the user can see it.
      writer_.write(notification("window/logMessage", {{"type", 1}, {"message", name + ": " + e.message}}));
    } catch (const std::exception& e) {
      writer_.write(notification("window/logMessage", {{"type", 1}, {"message", name + ": " + e.what()}}));
    }
    return;
  }
  try {
    writer_.write(response(id, request(name, params)));
  } catch (const RequestError& e) {
    writer_.write(error_response(id, e.code, e.message));
  } catch (const json::exception& e) {
    writer_.write(error_response(id, error_code::invalid_params, e.what()));
  } catch (const std::exception& e) {
    writer_.write(error_response(id, error_code::internal_error, e.what()));
  }
}

json Server::request(const std::string& method, const json& params) {
  if (method == "initialize") {
    if (initialized_) throw RequestError{error_code::invalid_request, "initialize was already received"};
    return initialize(params);
  }
  if (!initialized_) throw RequestError{error_code::server_not_initialized, "the first request must be initialize"};
  if (shutdown_) throw RequestError{error_code::invalid_request, "the server is shutting down; only exit is accepted"};
  if (method == "shutdown") {
    shutdown_ = true;
    checker_.reset();
    return nullptr;
  }
  if (method == "textDocument/hover") return hover(params);
  if (method == "textDocument/definition") return definition(params);
  if (method == "textDocument/references") return references(params);
  if (method == "textDocument/prepareRename") return prepare_rename(params);
  if (method == "textDocument/rename") return rename(params);
  if (method == "textDocument/completion") return completion(params);
  if (method == "textDocument/documentSymbol") return document_symbols(*document(params).analysis, encoding_);
  if (method == "workspace/symbol") {
    const json& q = field(params, "query");
    return workspace_symbols(programs(), q.is_string() ? q.get<std::string>() : "", encoding_);
  }
  if (method == "textDocument/formatting") {
    const Document& d = document(params);
    if (auto edits = formatting_edits(d.path.string(), d.text, encoding_)) return *edits;
    throw RequestError{error_code::request_failed,
                       "the document has syntax errors (see its diagnostics); iinv formats only what parses"};
  }
  if (method == "textDocument/codeLens") return code_lens(params);
  if (method == "textDocument/codeAction") return code_action(params);
  if (method == "workspace/executeCommand") return execute_command(params);
  throw RequestError{error_code::method_not_found, "unknown method '" + method + "'"};
}

void Server::notification_received(const std::string& method, const json& params) {
  if (method == "exit") {
    exit_ = true;
    return;
  }
  if (!initialized_ || shutdown_) return;  // LSP: notifications before initialize are dropped
  if (method == "textDocument/didOpen") open(params);
  else if (method == "textDocument/didChange") change(params);
  else if (method == "textDocument/didClose") close(params);
  else if (method == "textDocument/didSave" || method == "workspace/didChangeWatchedFiles") files_changed();
  // `initialized`, `$/cancelRequest` (requests are answered in order, at once), `$/setTrace` and the
  // rest need nothing.
}

json Server::initialize(const json& params) {
  initialized_ = true;
  const json& capabilities = field(params, "capabilities");
  const json& encodings = field(field(capabilities, "general"), "positionEncodings");
  if (encodings.is_array()) {
    for (const json& e : encodings) {
      if (e == "utf-8") encoding_ = PositionEncoding::utf8;
    }
  }
  lens_refresh_ = field(field(field(capabilities, "workspace"), "codeLens"), "refreshSupport") == true;
  const json& folders = field(params, "workspaceFolders");
  if (folders.is_array()) {
    for (const json& f : folders) {
      const fs::path p = path_of_uri(field(f, "uri").is_string() ? field(f, "uri").get<std::string>() : "");
      if (!p.empty()) workspace_roots_.push_back(p);
    }
  }
  if (workspace_roots_.empty() && field(params, "rootUri").is_string()) {
    const fs::path p = path_of_uri(field(params, "rootUri").get<std::string>());
    if (!p.empty()) workspace_roots_.push_back(p);
  }
  if (options_.check_claims) {
    checker_ = std::make_unique<ClaimChecker>(options_.prover, [this](const std::string&) {
      if (lens_refresh_) {
        writer_.write({{"jsonrpc", "2.0"},
                       {"id", "lens-" + std::to_string(next_request_id_++)},
                       {"method", "workspace/codeLens/refresh"}});
      }
    });
  }
  return {{"capabilities",
           {{"positionEncoding", encoding_ == PositionEncoding::utf8 ? "utf-8" : "utf-16"},
            {"textDocumentSync", {{"openClose", true}, {"change", 1}, {"save", true}}},
            {"hoverProvider", true},
            {"definitionProvider", true},
            {"referencesProvider", true},
            {"renameProvider", {{"prepareProvider", true}}},
            {"documentSymbolProvider", true},
            {"documentFormattingProvider", true},
            {"workspaceSymbolProvider", true},
            {"completionProvider", {{"triggerCharacters", json::array({":", " "})}}},
            {"codeLensProvider", {{"resolveProvider", false}}},
            {"codeActionProvider", {{"codeActionKinds", json::array({"quickfix"})}}},
            {"executeCommandProvider", {{"commands", json::array({"iinv.claimProof"})}}}}},
          {"serverInfo", {{"name", "iinv"}}}};
}

void Server::open(const json& params) {
  const json& doc = field(params, "textDocument");
  const std::string uri = string_field(doc, "uri");
  Document d;
  d.path = path_for(uri);
  d.text = string_field(doc, "text");
  d.version = field(doc, "version").is_number_integer() ? field(doc, "version").get<std::int64_t>() : 0;
  check(uri, documents_[uri] = std::move(d));
}

void Server::change(const json& params) {
  Document& d = document(params);
  const json& changes = field(params, "contentChanges");
  if (!changes.is_array()) throw RequestError{error_code::invalid_params, "'contentChanges' must be an array"};
  for (const json& c : changes) {
    std::string text = string_field(c, "text");
    const json& range = field(c, "range");
    if (range.is_null()) {
      d.text = std::move(text);
      continue;
    }
    // An incremental change (not asked for, but harmless to accept): positions clamp into the text.
    const LineIndex li(d.text);
    const auto start = position_of(field(range, "start"));
    const auto end = position_of(field(range, "end"));
    if (!start || !end)
      throw RequestError{error_code::invalid_params, "a change's range needs start and end positions"};
    const std::uint32_t b = li.offset(*start, encoding_);
    const std::uint32_t e = std::max(b, li.offset(*end, encoding_));
    d.text.replace(b, e - b, text);
  }
  const json& version = field(field(params, "textDocument"), "version");
  if (version.is_number_integer()) d.version = version.get<std::int64_t>();
  const std::string uri = uri_of(params);
  check(uri, d);
  check_importers(d.path, uri);
}

void Server::check_importers(const fs::path& path, const std::string& uri) {
  std::error_code ec;
  const fs::path changed = fs::weakly_canonical(path, ec);
  for (auto& [other_uri, other] : documents_) {
    if (other_uri == uri || !other.analysis) continue;
    const std::vector<fs::path>& read = other.analysis->program.syntax.paths;
    if (std::find(read.begin(), read.end(), changed) != read.end()) check(other_uri, other);
  }
}

void Server::close(const json& params) {
  const std::string uri = uri_of(params);
  const auto it = documents_.find(uri);
  const fs::path path = it == documents_.end() ? fs::path() : it->second.path;
  documents_.erase(uri);
  if (checker_) checker_->forget(uri);
  writer_.write(notification("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", json::array()}}));
  // Its importers read the file on disk again, unsaved edits dropped.
  if (!path.empty()) check_importers(path, uri);
}

void Server::files_changed() {
  // A saved or changed file may be imported by any open document: check them all again (they are few).
  for (auto& [uri, d] : documents_) check(uri, d);
}

void Server::check(const std::string& uri, Document& d) {
  // Imports read the editor's text of every other open document, saved or not.
  elab::UnsavedFiles unsaved;
  for (const auto& [other_uri, other] : documents_) {
    if (other_uri == uri) continue;
    std::error_code ec;
    unsaved.emplace(fs::weakly_canonical(other.path, ec), other.text);
  }
  d.analysis = analyze(workspace_, d.path, d.text, uri, &unsaved);
  json params = {{"uri", uri}, {"diagnostics", lsp_diagnostics(*d.analysis, encoding_)}};
  params["version"] = d.version;
  writer_.write(notification("textDocument/publishDiagnostics", std::move(params)));
  if (checker_) checker_->submit(uri, d.analysis);
}

Server::Document& Server::document(const json& params) {
  const std::string uri = uri_of(params);
  const auto it = documents_.find(uri);
  if (it == documents_.end()) throw RequestError{error_code::invalid_params, "document not open: " + uri};
  return it->second;
}

std::pair<const Analysis*, std::uint32_t> Server::cursor(const json& params) {
  const Analysis* a = document(params).analysis.get();
  const auto p = position_of(field(params, "position"));
  if (!p)
    throw RequestError{error_code::invalid_params, "'position' must be {line, character} with non-negative integers"};
  return {a, a->offset(a->root_file, *p, encoding_)};
}

json Server::hover(const json& params) {
  const auto [a, offset] = cursor(params);
  if (const Occurrence* o = a->index->at(a->root_file, offset)) {
    const Occurrence* def = a->index->definition_of(*o);
    if (!def) return nullptr;  // an unknown name: its diagnostic says so
    auto text = hover_name(*a, *def);
    if (!text) return nullptr;
    json h = markdown(*text);
    h["range"] = a->range(o->span, encoding_);
    return h;
  }
  if (const ImportSite* imp = a->index->import_at(a->root_file, offset)) {
    return markdown("import `" + imp->path + "` (relative to this file)");
  }
  if (const ClaimSite* c = claim_at(*a, offset)) {
    std::optional<std::map<std::uint32_t, ClaimVerdict>> verdicts;
    if (checker_) verdicts = checker_->verdicts(uri_of(params), a);
    const ClaimVerdict* v = nullptr;
    if (verdicts) {
      const auto it = verdicts->find(c->span.begin);
      if (it != verdicts->end()) v = &it->second;
    }
    json h = markdown(hover_claim(*c, v));
    h["range"] = a->range(c->span, encoding_);
    return h;
  }
  return nullptr;
}

json Server::definition(const json& params) {
  const auto [a, offset] = cursor(params);
  if (const Occurrence* o = a->index->at(a->root_file, offset)) {
    const Occurrence* def = a->index->definition_of(*o);
    if (!def || a->paths.at(def->span.file).empty()) return nullptr;
    return a->location(def->span, encoding_);
  }
  if (const ImportSite* imp = a->index->import_at(a->root_file, offset)) {
    std::error_code ec;
    const fs::path target = fs::weakly_canonical(a->paths.at(a->root_file).parent_path() / imp->path, ec);
    if (ec || !fs::exists(target, ec)) return nullptr;
    const json start = {{"line", 0}, {"character", 0}};
    return {{"uri", uri_of_path(target)}, {"range", {{"start", start}, {"end", start}}}};
  }
  return nullptr;
}

json Server::references(const json& params) {
  const auto [a, offset] = cursor(params);
  const Occurrence* o = a->index->at(a->root_file, offset);
  if (!o) return nullptr;
  const auto t = target_of(*a, *o);
  if (!t) return json::array();
  const bool with_declaration = field(field(params, "context"), "includeDeclaration") != false;
  return find_references(programs(), *t, with_declaration, encoding_);
}

json Server::prepare_rename(const json& params) {
  const auto [a, offset] = cursor(params);
  const Occurrence* o = a->index->at(a->root_file, offset);
  if (!o || !target_of(*a, *o)) return nullptr;  // not on a declared name: nothing to rename
  return {{"range", a->range(o->span, encoding_)}, {"placeholder", o->name}};
}

json Server::rename(const json& params) {
  const auto [a, offset] = cursor(params);
  const Occurrence* o = a->index->at(a->root_file, offset);
  if (!o)
    throw RequestError{error_code::request_failed, "there is no name here to rename (keywords cannot be renamed)"};
  const auto t = target_of(*a, *o);
  if (!t)
    throw RequestError{error_code::request_failed,
                       "'" + std::string(o->name) + "' is declared nowhere; declare it before renaming it"};
  const std::string new_name = string_field(params, "newName");
  const Programs all = programs();
  if (const std::string problem = rename_problem(all, *t, new_name); !problem.empty()) {
    throw RequestError{error_code::request_failed, problem};
  }
  return rename_edit(all, *t, new_name, encoding_);
}

json Server::completion(const json& params) {
  const auto [a, offset] = cursor(params);
  json items = complete(*a, offset, options_.scenario_keys);
  const bool capped = items.size() >= max_completion_items;
  return {{"isIncomplete", capped}, {"items", std::move(items)}};
}

json Server::code_lens(const json& params) {
  const std::string uri = uri_of(params);
  const Analysis* a = document(params).analysis.get();
  std::optional<std::map<std::uint32_t, ClaimVerdict>> verdicts;
  if (checker_) verdicts = checker_->verdicts(uri, a);
  json lenses = json::array();
  for (const ClaimSite& c : a->index->claims(a->root_file)) {
    std::string title = checker_ ? "checking..." : "claims are not checked";
    if (verdicts) {
      const auto it = verdicts->find(c.span.begin);
      title = it == verdicts->end() ? "not checked" : it->second.summary;
    }
    json range = a->range({c.span.file, c.span.begin, c.span.begin}, encoding_);
    lenses.push_back(
        {{"range", std::move(range)},
         {"command",
          {{"title", title}, {"command", "iinv.claimProof"}, {"arguments", json::array({uri, c.span.begin})}}}});
  }
  return lenses;
}

json Server::code_action(const json& params) {
  const std::string uri = uri_of(params);
  document(params);  // must be open
  json actions = json::array();
  const json& diagnostics = field(field(params, "context"), "diagnostics");
  if (!diagnostics.is_array()) return actions;
  for (const json& d : diagnostics) {
    const json& replacement = field(field(d, "data"), "replacement");
    if (!replacement.is_string() || !field(d, "range").is_object()) continue;
    const std::string name = replacement.get<std::string>();
    json edit = {{"changes", {{uri, json::array({{{"range", field(d, "range")}, {"newText", name}}})}}}};
    actions.push_back({{"title", "Replace with '" + name + "'"},
                       {"kind", "quickfix"},
                       {"diagnostics", json::array({d})},
                       {"isPreferred", true},
                       {"edit", std::move(edit)}});
  }
  return actions;
}

json Server::execute_command(const json& params) {
  if (string_field(params, "command") != "iinv.claimProof") {
    throw RequestError{error_code::invalid_params, "unknown command '" + string_field(params, "command") + "'"};
  }
  const json& args = field(params, "arguments");
  if (!args.is_array() || args.size() != 2 || !args[0].is_string() || !args[1].is_number_unsigned()) {
    throw RequestError{error_code::invalid_params, "iinv.claimProof takes a document URI and a claim's offset"};
  }
  const auto it = documents_.find(args[0].get<std::string>());
  if (it == documents_.end() || !checker_) return nullptr;
  const auto verdicts = checker_->verdicts(it->first, it->second.analysis.get());
  std::string text = "the claim is still being checked";
  if (verdicts) {
    const auto v = verdicts->find(args[1].get<std::uint32_t>());
    if (v != verdicts->end()) text = v->second.proof.empty() ? v->second.summary : v->second.proof;
  }
  writer_.write(notification("window/showMessage", {{"type", 3}, {"message", text}}));
  return nullptr;
}

Programs Server::programs() {
  Programs out;
  std::set<fs::path> open;
  for (const auto& [uri, d] : documents_) {
    out.push_back(d.analysis);
    open.insert(d.path);
  }
  std::size_t budget = options_.max_workspace_files;
  // Directory entries looked at, at most: a workspace opened at `/` must not mean walking the whole disk.
  std::size_t entries = 50 * budget;
  for (const fs::path& root : workspace_roots_) {
    std::error_code ec;
    fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator() && budget > 0 && entries-- > 0; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (it->is_directory(ec) && (name.starts_with(".") || name == "node_modules")) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->path().extension() != ".iinv" || !it->is_regular_file(ec)) continue;
      --budget;
      const fs::path p = fs::weakly_canonical(it->path(), ec);
      if (ec || open.count(p)) continue;
      if (auto a = workspace_file(p)) out.push_back(std::move(a));
    }
  }
  return out;
}

std::shared_ptr<const Analysis> Server::workspace_file(const fs::path& path) {
  auto newest = [](const Analysis& a) {
    fs::file_time_type t{};
    for (const fs::path& p : a.paths) {
      std::error_code ec;
      const auto m = fs::last_write_time(p, ec);
      if (!ec && m > t) t = m;
    }
    return t;
  };
  const auto it = workspace_cache_.find(path);
  if (it != workspace_cache_.end() && newest(*it->second.analysis) == it->second.newest) return it->second.analysis;
  std::string text;
  if (!elab::read_source_file(path, text)) {
    workspace_cache_.erase(path);  // vanished since it was listed
    return nullptr;
  }
  auto a = analyze(workspace_, path, std::move(text));
  workspace_cache_[path] = {newest(*a), a};
  return a;
}

}  // namespace iinv::lsp
