// `iinv lsp` over pipes on a two-file program (a library of resources and robots, and a spec importing it):
// diagnostics, hover, navigation across the import, rename, symbols, completion, quick fixes, claim lenses.
// Expected values come from the specs below by hand (demands by the laws of docs/calculus.md, the
// least addition from the pusher-steerer example of specs/cornell.iinv), positions by searching the text.
#include "lsp/lsp_fixture.hpp"

namespace iinv::test_support {
namespace {

const std::string lib_text =
    "# lib.iinv: resources and robots\n"
    "resource translate-motor : effector;\n"
    "resource rotate-motor    : effector;\n"
    "resource contact         : sensor;\n"
    "resource orientation     : sensor;\n"
    "resource bumper-8        : sensor provides contact, orientation;\n"
    "resource skin            : sensor cost 3 provides bumper-8;\n"
    "resource sonar           : sensor;\n"
    "resource path-info       : state bits 4096;\n"
    "robot Lily  has translate-motor, rotate-motor, bumper-8, path-info;\n"
    "robot Tommy has translate-motor, rotate-motor, bumper-8, path-info;\n";

const std::string main_text =
    "import \"lib.iinv\";\n"
    "skill prim-push uses translate-motor;\n"
    "skill align     uses rotate-motor, orientation;\n"
    "skill steer     uses rotate-motor, path-info;\n"
    "skill Pusher    = prim-push | align;\n"
    "protocol single-robot {\n"
    "  agent r : Lily runs repeat (prim-push | (align ; steer));\n"
    "}\n"
    "protocol pusher-steerer {\n"
    "  agent pusher  : Lily  runs repeat Pusher;\n"
    "  agent steerer : Tommy runs repeat steer;\n"
    "  couple pusher, steerer through object;\n"
    "}\n"
    "claim pusher-steerer <=0 single-robot;\n"
    "claim pusher-steerer <=0 single-robot + rotate-motor minimal;\n";

class LspFeatures : public LspTest {
 protected:
  void SetUp() override {
    LspTest::SetUp();
    lib_ = write("lib.iinv", lib_text);
    main_ = write("main.iinv", main_text);
  }
  LspClient& open_main(json capabilities = json::object()) {
    LspClient& c = start(std::move(capabilities));
    c.open(main_, main_text);
    EXPECT_EQ(c.diagnostics(main_), json::array());
    return c;
  }
  std::string hover(LspClient& c, const std::filesystem::path& file, const json& pos) {
    const json r = c.request("textDocument/hover", at(file, pos));
    return r["result"].is_null() ? "" : r["result"]["contents"]["value"].get<std::string>();
  }
  // The labels completion offers in `text` (opened as `name`) at `needle`'s first occurrence plus `shift`.
  std::set<std::string> completion_labels(LspClient& c, const std::string& name, const std::string& text,
                                          const std::string& needle, int shift) {
    const auto file = write(name, text);
    c.open(file, text);
    c.diagnostics(file);
    const json r = c.request("textDocument/completion", at(file, position(text, needle, 0, shift)));
    std::set<std::string> out;
    for (const json& i : r["result"]["items"]) out.insert(i["label"]);
    return out;
  }
  std::filesystem::path lib_, main_;
};

TEST_F(LspFeatures, AnUnknownNameIsReportedWithItsCodeSpanHelpAndSuggestion) {
  LspClient& c = start();
  const std::string text = "import \"lib.iinv\";\nrobot Bad has sonr, rotate-motor;\n";
  const auto file = write("bad.iinv", text);
  c.open(file, text);
  const json d = c.diagnostics(file);
  ASSERT_EQ(d.size(), 1u) << d.dump(2);
  EXPECT_EQ(d[0]["code"], "E0501");
  EXPECT_EQ(d[0]["severity"], 1);
  EXPECT_EQ(d[0]["range"], range(text, "sonr"));
  const std::string message = d[0]["message"];
  EXPECT_NE(message.find("did you mean 'sonar'?"), std::string::npos) << message;
  EXPECT_NE(message.find("\nhelp: replace 'sonr' with 'sonar'"), std::string::npos) << message;
  // The suggestion's declaration, in the imported file, as related information.
  ASSERT_EQ(d[0]["relatedInformation"].size(), 1u);
  EXPECT_EQ(d[0]["relatedInformation"][0]["location"]["uri"], LspClient::uri(lib_));
  EXPECT_EQ(d[0]["relatedInformation"][0]["location"]["range"], range(lib_text, "sonar"));

  // The quick fix replaces the name with the suggestion.
  const json actions = c.request(
      "textDocument/codeAction",
      {{"textDocument", {{"uri", LspClient::uri(file)}}}, {"range", d[0]["range"]}, {"context", {{"diagnostics", d}}}});
  ASSERT_EQ(actions["result"].size(), 1u);
  const json edit = actions["result"][0]["edit"]["changes"][LspClient::uri(file)][0];
  EXPECT_EQ(edit["newText"], "sonar");
  EXPECT_EQ(edit["range"], range(text, "sonr"));

  // Fixing it clears the diagnostics.
  const std::string fixed = "import \"lib.iinv\";\nrobot Bad has sonar, rotate-motor;\n";
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", LspClient::uri(file)}, {"version", 2}}},
                                      {"contentChanges", {{{"text", fixed}}}}});
  EXPECT_EQ(c.diagnostics(file), json::array());
}

TEST_F(LspFeatures, LintsAreShownAsIinvCheckReportsThem) {
  // main_text with one more skill that nothing uses: W0611 on its name, as a faded (unnecessary) warning.
  const std::string text = main_text + "skill spare uses sonar;\n";
  const auto file = write("linted.iinv", text);
  LspClient& c = start();
  c.open(file, text);
  const json d = c.diagnostics(file);
  ASSERT_EQ(d.size(), 1u) << d.dump(2);
  EXPECT_EQ(d[0]["code"], "W0611");
  EXPECT_EQ(d[0]["severity"], 2);
  EXPECT_EQ(d[0]["range"], range(text, "spare"));
  EXPECT_EQ(d[0]["tags"], json::array({1}));
  // The suppression comment silences it here as it does for `iinv check`.
  const std::string allowed = main_text + "skill spare uses sonar;  # iinv: allow(W0611)\n";
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", LspClient::uri(file)}, {"version", 2}}},
                                      {"contentChanges", {{{"text", allowed}}}}});
  EXPECT_EQ(c.diagnostics(file), json::array());
}

TEST_F(LspFeatures, AnErrorInAnImportedFileIsShownOnTheImport) {
  write("broken.iinv", "resource a : colour;\n");
  const std::string text = "import \"broken.iinv\";\nrobot R has a;\n";
  const auto file = write("uses-broken.iinv", text);
  LspClient& c = start();
  c.open(file, text);
  const json d = c.diagnostics(file);
  ASSERT_GE(d.size(), 1u);
  EXPECT_EQ(d[0]["range"]["start"], position(text, "import"));
  EXPECT_EQ(d[0]["relatedInformation"][0]["location"]["uri"], LspClient::uri(dir_ / "broken.iinv"));
}

TEST_F(LspFeatures, AnImportThatVanishesBecomesADiagnosticOnTheNextChange) {
  LspClient& c = open_main();
  std::filesystem::remove(lib_);
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", LspClient::uri(main_)}, {"version", 2}}},
                                      {"contentChanges", {{{"text", main_text}}}}});
  const json d = c.diagnostics(main_);
  ASSERT_GE(d.size(), 1u);
  EXPECT_EQ(d[0]["code"], "E0101");
  EXPECT_EQ(d[0]["range"], range(main_text, "\"lib.iinv\""));
  // Hover and navigation on what is left still answer.
  EXPECT_NE(hover(c, main_, position(main_text, "Pusher    =")).find("skill Pusher"), std::string::npos);
}

TEST_F(LspFeatures, HoverOnAResourceShowsKindSharingCostAndWhatItServesTransitively) {
  LspClient& c = start();
  c.open(lib_, lib_text);
  c.diagnostics(lib_);
  const std::string skin = hover(c, lib_, position(lib_text, "skin"));
  EXPECT_NE(skin.find("**resource skin** : sensor, shared, cost 3"), std::string::npos) << skin;
  EXPECT_NE(skin.find("provides bumper-8"), std::string::npos) << skin;
  // skin -> bumper-8 -> contact, orientation.
  EXPECT_NE(skin.find("serves (transitively) contact, orientation, bumper-8"), std::string::npos) << skin;
  const std::string motor = hover(c, lib_, position(lib_text, "rotate-motor"));
  EXPECT_NE(motor.find(": effector, exclusive, cost 1"), std::string::npos) << motor;
  const std::string contact = hover(c, lib_, position(lib_text, "contact", 1));  // in bumper-8's provides
  EXPECT_NE(contact.find("also served by bumper-8, skin"), std::string::npos) << contact;
}

TEST_F(LspFeatures, HoverOnASkillShowsItsPeakDemandAndTheLaws) {
  LspClient& c = open_main();
  const std::string h = hover(c, main_, position(main_text, "Pusher    ="));
  // prim-push | align: the effectors are exclusive and add, orientation (a sensor) is shared.
  EXPECT_NE(h.find("peak demand D(Pusher) = {orientation, rotate-motor, translate-motor}"), std::string::npos) << h;
  EXPECT_NE(h.find("by the law of '|': exclusive resources add up, shared ones take the most either part needs"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("D(align) = {orientation, rotate-motor}   by its uses list (a primitive skill)"), std::string::npos)
      << h;
}

TEST_F(LspFeatures, HoverOnARobotAProtocolAndAnAgent) {
  LspClient& c = open_main();
  const std::string robot = hover(c, main_, position(main_text, "Lily"));
  EXPECT_NE(robot.find("**robot Lily** has bumper-8, path-info, rotate-motor, translate-motor"), std::string::npos)
      << robot;
  EXPECT_NE(robot.find("cost 4 (4 instances)"), std::string::npos) << robot;
  const std::string protocol = hover(c, main_, position(main_text, "pusher-steerer <=0"));
  EXPECT_NE(protocol.find("signature of pusher-steerer"), std::string::npos) << protocol;
  EXPECT_NE(protocol.find("couple pusher, steerer through object"), std::string::npos) << protocol;
  const std::string agent = hover(c, main_, position(main_text, "steerer : Tommy"));
  EXPECT_NE(agent.find("demand  {path-info, rotate-motor}"), std::string::npos) << agent;
}

TEST_F(LspFeatures, PositionsOutOfRangeGiveNothingAndBadOnesAnError) {
  LspClient& c = open_main();
  EXPECT_TRUE(c.request("textDocument/hover", at(main_, {{"line", 9999}, {"character", 0}}))["result"].is_null());
  EXPECT_TRUE(
      c.request("textDocument/hover", at(main_, {{"line", 1}, {"character", 4000000000u}}))["result"].is_null());
  EXPECT_EQ(c.request("textDocument/hover", at(main_, {{"line", -1}, {"character", 0}}))["error"]["code"], -32602);
  EXPECT_TRUE(c.request("textDocument/definition", at(main_, {{"line", 99}, {"character", 99}}))["result"].is_null());
}

TEST_F(LspFeatures, DefinitionCrossesTheImport) {
  LspClient& c = open_main();
  const json r = c.request("textDocument/definition", at(main_, position(main_text, "Tommy")));
  EXPECT_EQ(r["result"]["uri"], LspClient::uri(lib_));
  EXPECT_EQ(r["result"]["range"], range(lib_text, "Tommy"));
  // An agent's definition is in its protocol.
  const json agent = c.request("textDocument/definition", at(main_, position(main_text, "steerer through")));
  EXPECT_EQ(agent["result"]["range"]["start"], position(main_text, "steerer :"));
  // The import's path opens the file.
  const json imp = c.request("textDocument/definition", at(main_, position(main_text, "lib.iinv")));
  EXPECT_EQ(imp["result"]["uri"], LspClient::uri(lib_));
}

TEST_F(LspFeatures, ReferencesFromTheLibraryFindTheUsesInFilesThatImportIt) {
  LspClient& c = start();
  c.open(lib_, lib_text);  // main.iinv is not open: it is found in the workspace
  c.diagnostics(lib_);
  const json r = c.request("textDocument/references", {{"textDocument", {{"uri", LspClient::uri(lib_)}}},
                                                       {"position", position(lib_text, "rotate-motor")},
                                                       {"context", {{"includeDeclaration", true}}}});
  // lib: declaration, Lily, Tommy; main: align, steer, the second claim's addition.
  ASSERT_EQ(r["result"].size(), 6u) << r.dump(2);
  int in_lib = 0, in_main = 0;
  for (const json& l : r["result"]) (l["uri"] == LspClient::uri(lib_) ? in_lib : in_main)++;
  EXPECT_EQ(in_lib, 3);
  EXPECT_EQ(in_main, 3);
  const json without = c.request("textDocument/references", {{"textDocument", {{"uri", LspClient::uri(lib_)}}},
                                                             {"position", position(lib_text, "rotate-motor")},
                                                             {"context", {{"includeDeclaration", false}}}});
  EXPECT_EQ(without["result"].size(), 5u);
}

TEST_F(LspFeatures, RenameEditsEveryFileAndRefusesKeywordsAndClashes) {
  LspClient& c = open_main();
  const json r = c.request("textDocument/rename", {{"textDocument", {{"uri", LspClient::uri(main_)}}},
                                                   {"position", position(main_text, "rotate-motor")},
                                                   {"newName", "turn-motor"}});
  const json& changes = r["result"]["changes"];
  ASSERT_EQ(changes.size(), 2u) << r.dump(2);
  EXPECT_EQ(changes[LspClient::uri(lib_)].size(), 3u);
  EXPECT_EQ(changes[LspClient::uri(main_)].size(), 3u);
  EXPECT_EQ(changes[LspClient::uri(main_)][0]["range"], range(main_text, "rotate-motor"));
  EXPECT_EQ(changes[LspClient::uri(main_)][0]["newText"], "turn-motor");

  auto refused = [&](const json& pos, const std::string& name) {
    const json e =
        c.request("textDocument/rename",
                  {{"textDocument", {{"uri", LspClient::uri(main_)}}}, {"position", pos}, {"newName", name}});
    EXPECT_TRUE(e.contains("error")) << name << ": " << e.dump();
    return e.value("error", json::object()).value("message", "");
  };
  EXPECT_NE(refused(position(main_text, "rotate-motor"), "repeat").find("reserved word"), std::string::npos);
  EXPECT_NE(refused(position(main_text, "rotate-motor"), "Lily").find("already declared"), std::string::npos);
  EXPECT_NE(refused(position(main_text, "rotate-motor"), "2x").find("not a name"), std::string::npos);
  EXPECT_NE(refused(position(main_text, "skill"), "x").find("no name here"), std::string::npos);
  // Agents are local to their protocol: `r` of single-robot does not clash with anything elsewhere.
  const json agent = c.request("textDocument/rename", {{"textDocument", {{"uri", LspClient::uri(main_)}}},
                                                       {"position", position(main_text, "pusher  :")},
                                                       {"newName", "shover"}});
  EXPECT_EQ(agent["result"]["changes"][LspClient::uri(main_)].size(), 2u);  // the agent and the coupling
  EXPECT_TRUE(c.request("textDocument/prepareRename", at(main_, position(main_text, "protocol")))["result"].is_null());
}

TEST_F(LspFeatures, DocumentAndWorkspaceSymbols) {
  LspClient& c = open_main();
  const json s =
      c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", LspClient::uri(main_)}}}})["result"];
  std::vector<std::string> names;
  for (const json& x : s) names.push_back(x["name"]);
  const std::vector<std::string> expected = {"prim-push",
                                             "align",
                                             "steer",
                                             "Pusher",
                                             "single-robot",
                                             "pusher-steerer",
                                             "claim pusher-steerer <=0 single-robot",
                                             "claim pusher-steerer <=0 single-robot + rotate-motor minimal"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(s[5]["children"].size(), 2u);
  EXPECT_EQ(s[5]["selectionRange"], range(main_text, "pusher-steerer"));
  const json w = c.request("workspace/symbol", {{"query", "mtr"}})["result"];
  std::set<std::string> found;
  for (const json& x : w) found.insert(x["name"]);
  EXPECT_EQ(found, (std::set<std::string>{"translate-motor", "rotate-motor"}));
}

TEST_F(LspFeatures, CompletionOffersWhatThePlaceExpects) {
  LspClient& c = start();
  auto labels = [&](const std::string& text, const std::string& needle, int shift) {
    return completion_labels(c, "c.iinv", text, needle, shift);
  };
  const auto kinds = labels("resource x : \n", ": ", 2);
  EXPECT_EQ(kinds, (std::set<std::string>{"sensor", "effector", "state", "computation", "communication", "clock",
                                          "mechanics"}));
  const auto resources = labels("import \"lib.iinv\";\nrobot R has so", "has so", 6);
  EXPECT_EQ(resources, (std::set<std::string>{"sonar"}));
  const auto units = labels("part p { (3c", "(3c", 3);
  EXPECT_EQ(units, (std::set<std::string>{"cm"}));
  // In a program: the skills and the words of skill expressions, no declarations, resources or robots.
  const auto program = labels("import \"main.iinv\";\nprotocol q { agent a : Lily runs ", "runs ", 5);
  EXPECT_EQ(program, (std::set<std::string>{"prim-push", "align", "steer", "Pusher", "repeat", "if", "then", "else",
                                            "until", "skip", "not", "and", "or"}));
  EXPECT_EQ(labels("import \"main.iinv\";\nprotocol q { agent a : Lily runs p", "runs p", 6),
            (std::set<std::string>{"prim-push"}));
}

TEST_F(LspFeatures, CatalogueEntriesAndDesignsAreCompletedAndCataloguesHovered) {
  LspClient& c = start();
  auto labels = [&](const std::string& text, const std::string& needle, int shift) {
    return completion_labels(c, "d.iinv", text, needle, shift);
  };
  const std::string head = "import \"main.iinv\";\n";
  // An entry's start: the four entry keywords (docs/language.md §11), nothing else.
  EXPECT_EQ(labels(head + "catalogue lab { ", "{ ", 2),
            (std::set<std::string>{"robot", "resource", "link", "broadcast"}));
  // After `robot`: the robots (lib.iinv's Lily and Tommy); after its name: its attributes.
  EXPECT_EQ(labels(head + "catalogue lab { robot ", "robot ", 6), (std::set<std::string>{"Lily", "Tommy"}));
  EXPECT_EQ(labels(head + "catalogue lab { robot Lily cost 5 l", "5 l", 3), (std::set<std::string>{"limit"}));
  EXPECT_EQ(labels(head + "catalogue lab { resource so", "resource so", 11), (std::set<std::string>{"sonar"}));
  EXPECT_EQ(labels(head + "catalogue lab { link bits 1 ", "bits 1 ", 7),
            (std::set<std::string>{"bits", "cost", "limit"}));
  // A design: tasks, then `from` and the catalogues, then the options and the expectations.
  const std::string cat = head + "catalogue lab { robot Lily cost 5; }\n";
  EXPECT_EQ(labels(cat + "design single-robot from ", "from ", 5), (std::set<std::string>{"lab"}));
  EXPECT_EQ(labels(cat + "design single-robot from lab max", "lab max", 7),
            (std::set<std::string>{"max-bodies", "max-bits"}));
  EXPECT_EQ(labels(cat + "design single-robot from lab : ", "lab : ", 6),
            (std::set<std::string>{"cost", "front", "none"}));
  EXPECT_EQ(labels(cat + "design single-r", "design single-r", 15), (std::set<std::string>{"single-robot"}));
  // Hover on the catalogue's name: its entries with prices and limits, as declared.
  const std::string text = head +
                           "catalogue lab { robot Lily cost 5 limit 2; robot Tommy cost 4; resource sonar cost 2; "
                           "link bits 1 cost 3 limit 1; }\n";
  const auto file = write("h.iinv", text);
  c.open(file, text);
  EXPECT_EQ(c.diagnostics(file), json::array());
  const std::string h = hover(c, file, position(text, "lab"));
  EXPECT_NE(h.find("**catalogue lab**"), std::string::npos) << h;
  EXPECT_NE(h.find("robots: Lily at 5 (limit 2), Tommy at 4"), std::string::npos) << h;
  EXPECT_NE(h.find("parts: sonar at 2"), std::string::npos) << h;
  EXPECT_NE(h.find("channels: link of 1 bit at 3 (limit 1)"), std::string::npos) << h;
}

TEST_F(LspFeatures, ClaimVerdictsArriveAsCodeLensesAndAChangeReplacesThem) {
  LspClient& c = open_main({{"workspace", {{"codeLens", {{"refreshSupport", true}}}}}});
  c.wait_for("workspace/codeLens/refresh");
  const json lenses =
      c.request("textDocument/codeLens", {{"textDocument", {{"uri", LspClient::uri(main_)}}}})["result"];
  ASSERT_EQ(lenses.size(), 2u);
  EXPECT_EQ(lenses[0]["range"]["start"], position(main_text, "claim"));
  // Two robots each need a rotate-motor where one robot had one (specs/cornell.iinv, the pusher-steerer).
  EXPECT_EQ(lenses[0]["command"]["title"], "fails: least additions {rotate-motor} (cost 1)");
  EXPECT_EQ(lenses[1]["command"]["title"], "holds");
  const std::string h = hover(c, main_, position(main_text, "claim"));
  EXPECT_NE(h.find("refuted, NOT as written"), std::string::npos) << h;

  // Two quick edits: the first version's verdicts are dropped, the last one's arrive.
  std::string edited = main_text;
  edited.replace(edited.find("+ rotate-motor minimal"), 22, "+ translate-motor");
  for (int v = 2; v <= 3; ++v) {
    c.notify("textDocument/didChange", {{"textDocument", {{"uri", LspClient::uri(main_)}, {"version", v}}},
                                        {"contentChanges", {{{"text", v == 2 ? main_text + "\n" : edited}}}}});
  }
  json last;
  for (int tries = 0; tries < 5; ++tries) {
    c.wait_for("workspace/codeLens/refresh");
    last = c.request("textDocument/codeLens", {{"textDocument", {{"uri", LspClient::uri(main_)}}}})["result"];
    if (last[1]["command"]["title"] != "checking...") break;
  }
  EXPECT_EQ(last[1]["command"]["title"], "fails: least additions {rotate-motor} (cost 1)");
}

TEST_F(LspFeatures, UnsavedEditsOfAnImportReachTheFilesImportingIt) {
  LspClient& c = open_main();
  c.open(lib_, lib_text);
  EXPECT_EQ(c.diagnostics(lib_), json::array());
  // Rename Tommy in lib.iinv without saving: main.iinv's `Tommy` (the steerer's robot) is now unknown.
  std::string edited = lib_text;
  edited.replace(edited.find("robot Tommy"), 11, "robot Tomy ");
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", LspClient::uri(lib_)}, {"version", 2}}},
                                      {"contentChanges", json::array({{{"text", edited}}})}});
  EXPECT_EQ(c.diagnostics(lib_), json::array());
  const json d = c.diagnostics(main_);
  ASSERT_EQ(d.size(), 1u) << d.dump(2);
  EXPECT_EQ(d[0]["code"], "E0511");
  EXPECT_EQ(d[0]["range"], range(main_text, "Tommy"));
  // Closing lib.iinv drops the edit: main.iinv reads the file on disk again, where Tommy is declared.
  c.notify("textDocument/didClose", {{"textDocument", {{"uri", LspClient::uri(lib_)}}}});
  EXPECT_EQ(c.diagnostics(lib_), json::array());
  EXPECT_EQ(c.diagnostics(main_), json::array());
}

TEST_F(LspFeatures, FormattingIsIinvFmtsLayoutAsOneEdit) {
  LspClient& c = open_main();
  auto format = [&](const std::filesystem::path& file) {
    return c.request("textDocument/formatting", {{"textDocument", {{"uri", LspClient::uri(file)}}},
                                                 {"options", {{"tabSize", 2}, {"insertSpaces", true}}}});
  };
  // main.iinv is already in the layout (its columns are the ones iinv fmt aligns): nothing to change.
  EXPECT_EQ(format(main_)["result"], json::array());

  // Spacing and indentation by the rules of docs/language.md ("Layout and `iinv fmt`"), written out by hand.
  const std::string messy =
      "import \"lib.iinv\";\nskill go uses   translate-motor ;\nprotocol p {\n"
      "agent a:Lily runs repeat go;}\n";
  const auto file = write("messy.iinv", messy);
  c.open(file, messy);
  const json edits = format(file)["result"];
  ASSERT_EQ(edits.size(), 1u) << edits.dump(2);
  EXPECT_EQ(edits[0]["range"]["start"], json({{"line", 0}, {"character", 0}}));
  EXPECT_EQ(edits[0]["range"]["end"], json({{"line", 4}, {"character", 0}}));
  EXPECT_EQ(
      edits[0]["newText"],
      "import \"lib.iinv\";\nskill go uses translate-motor;\nprotocol p {\n  agent a : Lily runs repeat go;\n}\n");

  // A document that does not parse has no layout to keep: the request fails and says why.
  const std::string broken = "resource a : ;\n";
  const auto bad = write("broken.iinv", broken);
  c.open(bad, broken);
  const json reply = format(bad);
  EXPECT_EQ(reply["error"]["code"], -32803) << reply.dump(2);
}

}  // namespace
}  // namespace iinv::test_support
