#pragma once
/// The language server: reads JSON-RPC from a stream, keeps the open documents checked, answers requests.
/// Every failure becomes an LSP error reply or a clean exit; nothing a client sends crashes or hangs it.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "lsp/claim_lenses.hpp"
#include "lsp/completion.hpp"
#include "lsp/json_rpc.hpp"
#include "lsp/navigation.hpp"

namespace iinv::lsp {

struct ServerOptions {
  /// Decide claims in the background for code lenses and claim hovers (off for fuzzing).
  bool check_claims = true;
  prover::ProverOptions prover;
  std::vector<ScenarioKey> scenario_keys;
  /// Spec files of the workspace read for references, rename and workspace symbols, at most.
  std::size_t max_workspace_files = 2000;
};

class Server {
 public:
  Server(std::istream& in, std::ostream& out, ServerOptions options = {});
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Serves until `exit` or the end of the input. 0 after `shutdown` then `exit`, 1 otherwise (LSP's rule).
  int run();

 private:
  struct Document {
    std::filesystem::path path;
    std::string text;
    std::int64_t version = 0;
    std::shared_ptr<const Analysis> analysis;
  };

  void handle(const json& message);
  json request(const std::string& method, const json& params);
  void notification_received(const std::string& method, const json& params);

  json initialize(const json& params);
  void open(const json& params);
  void change(const json& params);
  void close(const json& params);
  void files_changed();

  json hover(const json& params);
  json definition(const json& params);
  json references(const json& params);
  json prepare_rename(const json& params);
  json rename(const json& params);
  json completion(const json& params);
  json code_lens(const json& params);
  json code_action(const json& params);
  json execute_command(const json& params);

  /// The open document a request names; an `invalid params` error when it is not open.
  Document& document(const json& params);
  /// The document's analysis and the byte offset of the request's position in it.
  std::pair<const Analysis*, std::uint32_t> cursor(const json& params);
  void check(const std::string& uri, Document& d);
  /// Checks again the open documents (other than `uri`) whose programs read the file at `path`.
  void check_importers(const std::filesystem::path& path, const std::string& uri);
  /// The open documents, then the workspace's spec files (not open), each checked as the root of its program.
  Programs programs();
  std::shared_ptr<const Analysis> workspace_file(const std::filesystem::path& path);

  FrameReader reader_;
  FrameWriter writer_;
  ServerOptions options_;
  PositionEncoding encoding_ = PositionEncoding::utf16;
  bool initialized_ = false;
  bool shutdown_ = false;
  bool exit_ = false;
  bool lens_refresh_ = false;
  std::atomic<std::uint64_t> next_request_id_{0};  // the checker thread sends requests too
  std::vector<std::filesystem::path> workspace_roots_;
  std::map<std::string, Document> documents_;
  struct Cached {
    std::filesystem::file_time_type newest;  // the newest modification time of the program's files
    std::shared_ptr<const Analysis> analysis;
  };
  std::map<std::filesystem::path, Cached> workspace_cache_;
  /// Every program above is loaded here, so an edit re-parses only the file it changed.
  frontend::Workspace workspace_;
  std::unique_ptr<ClaimChecker> checker_;
};

}  // namespace iinv::lsp
