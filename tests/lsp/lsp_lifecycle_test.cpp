// `iinv lsp` as a process: the LSP lifecycle, and clients that misbehave (garbage, exiting mid-message,
// closing their end), which must end in error replies or a clean exit, never a crash or a hang.
#include "lsp/lsp_fixture.hpp"

namespace iinv::test_support {
namespace {

TEST_F(LspTest, InitializeShutdownExitEndsWithZero) {
  LspClient c(dir_);
  const json r =
      c.request("initialize", {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", json::object()}});
  const json& caps = r["result"]["capabilities"];
  EXPECT_EQ(caps["textDocumentSync"]["change"], 1);  // full text
  EXPECT_EQ(caps["positionEncoding"], "utf-16");     // the client offered nothing else
  EXPECT_TRUE(caps["hoverProvider"].get<bool>());
  EXPECT_TRUE(c.request("shutdown", nullptr)["result"].is_null());
  c.notify("exit", nullptr);
  EXPECT_EQ(c.wait_exit(10s), 0);
}

TEST_F(LspTest, Utf8IsChosenWhenTheClientOffersIt) {
  LspClient c(dir_);
  const json r =
      c.request("initialize", {{"capabilities", {{"general", {{"positionEncodings", {"utf-16", "utf-8"}}}}}}});
  EXPECT_EQ(r["result"]["capabilities"]["positionEncoding"], "utf-8");
}

TEST_F(LspTest, AClientThatClosesItsEndStopsTheServerWithOne) {
  LspClient& c = start();
  c.open(write("a.iinv", "resource a : sensor;\n"), "resource a : sensor;\n");
  c.diagnostics(dir_ / "a.iinv");
  c.close_input();
  EXPECT_EQ(c.wait_exit(10s), 1);  // no shutdown was asked for
}

TEST_F(LspTest, AClientThatDiesMidMessageStopsTheServer) {
  LspClient& c = start();
  c.send_raw("Content-Length: 500\r\n\r\n{\"jsonrpc\":\"2.0\",");
  c.close_input();
  EXPECT_EQ(c.wait_exit(10s), 1);
}

TEST_F(LspTest, GarbageGetsParseErrorsAndTheServerStillAnswers) {
  LspClient& c = start();
  c.send_raw("hello\r\n\r\n");
  EXPECT_EQ(c.wait_for("", 10s)["error"]["code"], -32700);  // a reply has no method
  c.send_raw("Content-Length: 3\r\n\r\n{x}");
  EXPECT_EQ(c.wait_for("", 10s)["error"]["code"], -32700);
  const json r = c.request("workspace/symbol", {{"query", ""}});
  EXPECT_TRUE(r["result"].is_array());
  EXPECT_EQ(c.request("no/such/method", json::object())["error"]["code"], -32601);
}

TEST_F(LspTest, AServerWhoseClientStopsReadingIsNotKilledByAClosedPipe) {
  LspClient& c = start();
  c.close_output();
  // Replies to a closed pipe: the writes fail (SIGPIPE is ignored) and the server serves on to the end.
  for (int i = 0; i < 5; ++i)
    c.send({{"jsonrpc", "2.0"}, {"id", 100 + i}, {"method", "workspace/symbol"}, {"params", {{"query", ""}}}});
  c.close_input();
  EXPECT_EQ(c.wait_exit(10s), 1);  // not 128 + SIGPIPE
}

}  // namespace
}  // namespace iinv::test_support
