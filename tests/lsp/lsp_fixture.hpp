#pragma once
// A fresh directory of spec files per test and a server running in it; positions found by searching the
// text (an independent way to get the line and column the server must report).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>

#include "lsp/lsp_client.hpp"

namespace iinv::test_support {

class LspTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() / ("iinv-lsp-" + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
    dir_ = std::filesystem::canonical(dir_);
  }
  void TearDown() override {
    client_.reset();
    std::filesystem::remove_all(dir_);
  }

  std::filesystem::path write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

  LspClient& start(json capabilities = json::object()) {
    client_ = std::make_unique<LspClient>(dir_);
    client_->initialize(dir_, std::move(capabilities));
    return *client_;
  }

  /// The 0-based line and ASCII column of the `nth` occurrence of `needle` (plus `shift` characters).
  static json position(const std::string& text, const std::string& needle, int nth = 0, int shift = 0) {
    std::size_t at = text.find(needle);
    for (int i = 0; i < nth && at != std::string::npos; ++i) at = text.find(needle, at + 1);
    if (at == std::string::npos) throw std::runtime_error("'" + needle + "' not in the text");
    at += static_cast<std::size_t>(shift);
    const std::size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
    const std::size_t line =
        static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    const std::size_t column = line_start == std::string::npos ? at : at - line_start - 1;
    return {{"line", line}, {"character", column}};
  }
  /// The range `needle` covers.
  static json range(const std::string& text, const std::string& needle, int nth = 0) {
    json b = position(text, needle, nth);
    json e = b;
    e["character"] = b["character"].get<int>() + static_cast<int>(needle.size());
    return {{"start", b}, {"end", e}};
  }
  static json at(const std::filesystem::path& file, json pos) {
    return {{"textDocument", {{"uri", LspClient::uri(file)}}}, {"position", std::move(pos)}};
  }

  std::filesystem::path dir_;
  std::unique_ptr<LspClient> client_;
};

}  // namespace iinv::test_support
