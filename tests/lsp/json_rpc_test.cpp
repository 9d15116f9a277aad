// Framing read from byte strings, and whole sessions through the server in-process (no claims decided):
// every malformed message gets an error reply and the session goes on.
#include <gtest/gtest.h>

#include <sstream>

#include "lsp/json_rpc.hpp"
#include "lsp/server.hpp"

namespace iinv::lsp {
namespace {

std::string frame(const std::string& body) {
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

std::vector<json> replies(const std::string& bytes) {
  std::istringstream in(bytes);
  FrameReader reader(in);
  std::vector<json> out;
  while (true) {
    Frame f = reader.next();
    if (f.status == Frame::Status::end_of_stream) return out;
    EXPECT_EQ(f.status, Frame::Status::message) << f.error;
    out.push_back(f.body);
  }
}

/// Runs a server over `session` and returns its exit code and replies.
std::pair<int, std::vector<json>> serve(const std::string& session) {
  std::istringstream in(session);
  std::ostringstream out;
  ServerOptions options;
  options.check_claims = false;
  Server server(in, out, options);
  const int code = server.run();
  return {code, replies(out.str())};
}

const std::string init = frame(R"({"jsonrpc":"2.0","id":1,"method":"initialize","params":{"capabilities":{}}})");

TEST(FrameReader, ReadsConsecutiveMessagesWithOtherHeadersAndBareLineFeeds) {
  std::istringstream in(frame(R"({"a":1})") +
                        "Content-Type: application/vscode-jsonrpc; charset=utf-8\nContent-Length: 7\n\n{\"b\":2}");
  FrameReader r(in);
  EXPECT_EQ(r.next().body, json({{"a", 1}}));
  EXPECT_EQ(r.next().body, json({{"b", 2}}));
  EXPECT_EQ(r.next().status, Frame::Status::end_of_stream);
}

TEST(FrameReader, ReportsBadHeadersAndBodiesAndKeepsReading) {
  std::istringstream in("Content-Length: x1\r\n\r\nContent-Type: a\r\n\r\n" + frame("{not json") + frame("[1]"));
  FrameReader r(in);
  Frame a = r.next();
  EXPECT_EQ(a.status, Frame::Status::malformed);
  EXPECT_NE(a.error.find("not a number"), std::string::npos);
  Frame b = r.next();
  EXPECT_EQ(b.status, Frame::Status::malformed);
  EXPECT_NE(b.error.find("without a Content-Length"), std::string::npos);
  EXPECT_EQ(r.next().status, Frame::Status::malformed);  // not JSON
  EXPECT_EQ(r.next().body, json::array({1}));
}

TEST(FrameReader, ABodyCutShortIsTheEndOfTheStream) {
  std::istringstream in("Content-Length: 100\r\n\r\n{\"a\":");
  FrameReader r(in);
  EXPECT_EQ(r.next().status, Frame::Status::end_of_stream);
}

TEST(FrameReader, ABodyOverTheLimitIsRefusedNotBuffered) {
  std::istringstream in("Content-Length: " + std::to_string(max_body_bytes + 1) + "\r\n\r\n");
  FrameReader r(in);
  EXPECT_EQ(r.next().status, Frame::Status::end_of_stream);  // the stream ends inside the skipped body
}

TEST(Session, RequestsBeforeInitializeAreRefusedWithServerNotInitialized) {
  auto [code, out] = serve(frame(R"({"jsonrpc":"2.0","id":7,"method":"textDocument/hover","params":{}})"));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0]["id"], 7);
  EXPECT_EQ(out[0]["error"]["code"], error_code::server_not_initialized);
  EXPECT_EQ(code, 1);  // the input ended without shutdown and exit
}

TEST(Session, EveryMalformedMessageGetsItsOwnErrorAndTheSessionGoesOn) {
  const std::string session =
      init + frame("{oops") + frame("[]") + frame(R"({"jsonrpc":"2.0","id":{"x":1},"method":"a"})") +
      frame(R"({"jsonrpc":"2.0","id":2})") + frame(R"({"jsonrpc":"2.0","id":3,"method":4})") +
      frame(R"({"jsonrpc":"2.0","id":4,"method":"no/such"})") +
      frame(R"({"jsonrpc":"2.0","method":"no/such/notification"})") +
      frame(R"({"jsonrpc":"2.0","id":5,"method":"textDocument/hover","params":{"textDocument":{"uri":1}}})") +
      frame(R"({"jsonrpc":"2.0","id":6,"method":"shutdown"})") + frame(R"({"jsonrpc":"2.0","method":"exit"})");
  auto [code, out] = serve(session);
  ASSERT_EQ(out.size(), 8u);  // initialize, 5 errors (the bare reply {id:2} is ignored), hover error, shutdown
  EXPECT_TRUE(out[0]["result"].contains("capabilities"));
  EXPECT_EQ(out[1]["error"]["code"], error_code::parse_error);
  EXPECT_EQ(out[2]["error"]["code"], error_code::invalid_request);  // a batch
  EXPECT_EQ(out[3]["error"]["code"], error_code::invalid_request);  // an object id
  EXPECT_EQ(out[4]["error"]["code"], error_code::invalid_request);  // a number for a method
  EXPECT_EQ(out[5]["error"]["code"], error_code::method_not_found);
  EXPECT_EQ(out[6]["id"], 5);
  EXPECT_EQ(out[6]["error"]["code"], error_code::invalid_params);
  EXPECT_EQ(out[7]["id"], 6);
  EXPECT_TRUE(out[7]["result"].is_null());
  EXPECT_EQ(code, 0);
}

TEST(Session, RequestsAfterShutdownAreInvalidAndExitWithoutShutdownIsOne) {
  auto [code, out] = serve(init + frame(R"({"jsonrpc":"2.0","id":2,"method":"shutdown"})") +
                           frame(R"({"jsonrpc":"2.0","id":3,"method":"workspace/symbol","params":{"query":""}})") +
                           frame(R"({"jsonrpc":"2.0","method":"exit"})"));
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2]["error"]["code"], error_code::invalid_request);
  EXPECT_EQ(code, 0);
  auto [code2, out2] = serve(init + frame(R"({"jsonrpc":"2.0","method":"exit"})"));
  EXPECT_EQ(code2, 1);
}

TEST(Session, RequestsOnADocumentNotOpenAreInvalidParams) {
  auto [code, out] = serve(
      init +
      frame(
          R"({"jsonrpc":"2.0","id":2,"method":"textDocument/hover","params":{"textDocument":{"uri":"file:///nowhere.iinv"},"position":{"line":0,"character":0}}})"));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1]["error"]["code"], error_code::invalid_params);
  EXPECT_NE(out[1]["error"]["message"].get<std::string>().find("not open"), std::string::npos);
}

}  // namespace
}  // namespace iinv::lsp
