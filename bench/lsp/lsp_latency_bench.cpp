// Per-request latencies of `iinv lsp`, measured as an editor sees them: round trips over pipes to the
// server process. For each bundled spec and a generated 1 MB spec: diagnostics after a one-character edit,
// hover, completion, definition, references and document symbols, each repeated; median and worst.
// Baseline in this process: loading and elaborating the same text with the library (what `iinv check`
// does before deciding claims), so "diagnostics / front end" is the server's own overhead as a ratio.
// Last, in process: a small document importing the 1 MB spec, edited again and again, re-analysed by the
// server's workspace (only the edited file parsed again) against a fresh load each time.
// Usage: lsp_latency_bench [REPEATS]   (default 30)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lsp/analysis.hpp"
#include "lsp/lsp_client.hpp"

namespace fs = std::filesystem;
using iinv::test_support::json;
using iinv::test_support::LspClient;
using Clock = std::chrono::steady_clock;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A large, valid spec: families of resources, a robot, primitive and composite skills and a protocol,
/// family i referring to family i/2 (names resolve across the whole file): skin-i also provides eye-(i/2),
/// which task-i looks at.
std::string generated_spec(std::size_t target_bytes) {
  std::string out = "# generated for the language server's benchmark\n";
  for (std::size_t i = 0; out.size() < target_bytes; ++i) {
    const std::string n = std::to_string(i);
    out += "resource motor-" + n + " : effector cost 2;\n";
    out += "resource eye-" + n + " : sensor;\n";
    const std::string half = std::to_string(i / 2);
    out += "resource skin-" + n + " : sensor provides eye-" + n + (i ? ", eye-" + half : "") + ";\n";
    out += "robot bot-" + n + " has motor-" + n + ", skin-" + n + ";\n";
    out += "skill move-" + n + " uses motor-" + n + ";\n";
    out += "skill look-" + n + " uses eye-" + n + ";\n";
    out += "skill task-" + n + " = repeat (move-" + n + " | look-" + n + ")" + " ; look-" + half + ";\n";
    out += "protocol team-" + n + " {\n  agent a, b : bot-" + n + " runs task-" + n +
           ";\n  link a <-> b : sync bits 8;\n}\n";
  }
  return out;
}

struct Stats {
  double median_ms = 0, worst_ms = 0;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.back()};
}

template <typename F>
double time_ms(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void run(const fs::path& file, const std::string& text, int repeats) {
  // Baseline: the front end alone, in this process.
  std::vector<double> front;
  for (int i = 0; i < std::max(3, repeats / 5); ++i)
    front.push_back(time_ms([&] {
      iinv::frontend::Workspace fresh;
      (void)iinv::lsp::analyze(fresh, file, text);
    }));
  iinv::frontend::Workspace workspace;
  const auto analysis = iinv::lsp::analyze(workspace, file, text);
  // Positions of names to ask about, spread over the file: every k-th occurrence.
  std::vector<json> names;
  const auto& occ = analysis->index->occurrences();
  std::vector<const iinv::lsp::Occurrence*> in_root;
  for (const auto& o : occ) {
    if (o.span.file == analysis->root_file) in_root.push_back(&o);
  }
  for (int i = 0; i < repeats && !in_root.empty(); ++i) {
    const auto* o = in_root[(static_cast<std::size_t>(i) * 7919) % in_root.size()];
    const auto p = analysis->lines.at(analysis->root_file).position(o->span.begin, iinv::lsp::PositionEncoding::utf16);
    names.push_back({{"line", p.line}, {"character", p.character}});
  }
  LspClient c(file.parent_path());
  c.initialize(file.parent_path());
  const std::string uri = LspClient::uri(file);
  const double open_ms = time_ms([&] {
    c.open(file, text);
    c.diagnostics(file, std::chrono::minutes(5));
  });
  std::vector<double> diag, hover, completion, definition, references, symbols;
  std::string edited = text;
  for (int i = 0; i < repeats; ++i) {
    edited.push_back(i % 2 ? '\n' : ' ');  // one character, at the end
    diag.push_back(time_ms([&] {
      c.notify("textDocument/didChange",
               {{"textDocument", {{"uri", uri}, {"version", i + 2}}}, {"contentChanges", {{{"text", edited}}}}});
      c.diagnostics(file, std::chrono::minutes(5));
    }));
    const json at = {{"textDocument", {{"uri", uri}}},
                     {"position", names.empty() ? json({{"line", 0}, {"character", 0}})
                                                : names[static_cast<std::size_t>(i) % names.size()]}};
    hover.push_back(time_ms([&] { c.request("textDocument/hover", at, std::chrono::minutes(5)); }));
    completion.push_back(time_ms([&] { c.request("textDocument/completion", at, std::chrono::minutes(5)); }));
    definition.push_back(time_ms([&] { c.request("textDocument/definition", at, std::chrono::minutes(5)); }));
    json ref = at;
    ref["context"] = {{"includeDeclaration", true}};
    references.push_back(time_ms([&] { c.request("textDocument/references", ref, std::chrono::minutes(5)); }));
    symbols.push_back(time_ms([&] {
      c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}}, std::chrono::minutes(5));
    }));
  }
  c.request("shutdown", nullptr, std::chrono::minutes(5));
  c.notify("exit", nullptr);
  const Stats f = stats(front), d = stats(diag);
  std::printf("%-28s %8zu B  open %8.1f ms  front end %7.2f ms\n", file.filename().c_str(), text.size(), open_ms,
              f.median_ms);
  auto row = [](const char* what, const Stats& s) {
    std::printf("    %-22s median %8.2f ms   worst %8.2f ms\n", what, s.median_ms, s.worst_ms);
  };
  row("diagnostics after edit", d);
  row("hover", stats(hover));
  row("completion", stats(completion));
  row("definition", stats(definition));
  row("references", stats(references));
  row("document symbols", stats(symbols));
  std::printf("    diagnostics / front end (median) %.2f\n", d.median_ms / f.median_ms);
}

// A document of a few lines importing `library`, edited `repeats` times: each edit analysed by one workspace
// (the library's tree reused) and, as the baseline, by a fresh one (everything parsed again).
void edits_beside_a_large_import(const fs::path& library, int repeats) {
  const fs::path root = library.parent_path() / "edited.iinv";
  const std::string head = "import \"" + library.filename().string() + "\";\n";
  iinv::frontend::Workspace workspace;
  (void)iinv::lsp::analyze(workspace, root, head);
  std::vector<double> incremental, fresh;
  std::string text = head;
  for (int i = 0; i < repeats; ++i) {
    text += "skill edit-" + std::to_string(i) + " = move-" + std::to_string(i) + ";\n";
    incremental.push_back(time_ms([&] { (void)iinv::lsp::analyze(workspace, root, text); }));
    const std::size_t parsed = workspace.files_parsed();
    fresh.push_back(time_ms([&] {
      iinv::frontend::Workspace once;
      (void)iinv::lsp::analyze(once, root, text);
    }));
    if (parsed != 1) std::printf("    (the workspace parsed %zu files, not 1)\n", parsed);
  }
  const Stats w = stats(incremental), f = stats(fresh);
  std::printf("%-28s edits of a small file importing %s\n", "edited.iinv", library.filename().c_str());
  std::printf("    %-22s median %8.2f ms   worst %8.2f ms\n", "workspace (incremental)", w.median_ms, w.worst_ms);
  std::printf("    %-22s median %8.2f ms   worst %8.2f ms\n", "fresh load", f.median_ms, f.worst_ms);
  std::printf("    fresh / incremental (median) %.2f\n", f.median_ms / w.median_ms);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // rows appear as they are measured
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 30;
  // Each spec is copied into a scratch workspace so that references scan only it and its imports.
  const fs::path work = fs::temp_directory_path() / ("iinv-lsp-bench-" + std::to_string(::getpid()));
  fs::create_directories(work);
  fs::copy(fs::path(IINV_SOURCE_DIR) / "specs", work / "specs", fs::copy_options::recursive);
  std::vector<fs::path> specs;
  for (const auto& e : fs::recursive_directory_iterator(work / "specs")) {
    if (e.path().extension() == ".iinv") specs.push_back(e.path());
  }
  std::sort(specs.begin(), specs.end());
  for (const fs::path& s : specs) run(fs::canonical(s), slurp(s), repeats);
  const fs::path big = fs::canonical(work) / "generated-1mb.iinv";
  const std::string text = generated_spec(1 << 20);
  std::ofstream(big) << text;
  run(big, text, std::max(3, repeats / 6));
  edits_beside_a_large_import(big, std::max(3, repeats / 3));
  fs::remove_all(work);
  return 0;
}
