#pragma once
/// The words that begin declarations, and what each begins: the one table the statement counter (parse.cpp,
/// which sizes each kind's list before parsing) and error recovery (broken.cpp, which keeps the name a
/// broken statement declared) read. The rules themselves spell the same words in rules_def.hpp.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "ast/broken.hpp"
#include "ast/declarations.hpp"
#include "ast/kind_lists.hpp"

namespace iinv::grammar {

using Declarations = ast::KindLists<ast::Declaration>;

struct DeclarationWord {
  std::string_view word;
  std::size_t kind;  // the declaration's list in Declarations (`protocol NAME = ...` is the alias's, below)
  std::optional<ast::BrokenDecl::Kind> declares;  // the kind of the name it declares; none for import, claim
};

inline constexpr std::array<DeclarationWord, 10> declaration_words = {{
    {"import", Declarations::index_of<ast::Import>(), std::nullopt},
    {"resource", Declarations::index_of<ast::ResourceDecl>(), ast::BrokenDecl::Kind::resource},
    {"robot", Declarations::index_of<ast::RobotDecl>(), ast::BrokenDecl::Kind::robot},
    {"skill", Declarations::index_of<ast::SkillDecl>(), ast::BrokenDecl::Kind::skill},
    {"protocol", Declarations::index_of<ast::ProtocolDecl>(), ast::BrokenDecl::Kind::protocol},
    {"part", Declarations::index_of<ast::PartDecl>(), ast::BrokenDecl::Kind::part},
    {"scenario", Declarations::index_of<ast::ScenarioDecl>(), ast::BrokenDecl::Kind::scenario},
    {"claim", Declarations::index_of<ast::ClaimDecl>(), std::nullopt},
    {"catalogue", Declarations::index_of<ast::CatalogueDecl>(), ast::BrokenDecl::Kind::catalogue},
    {"design", Declarations::index_of<ast::DesignDecl>(), std::nullopt},
}};

/// The entry of a word that begins a declaration; null for any other word.
inline const DeclarationWord* declaration_word(std::string_view word) {
  for (const DeclarationWord& w : declaration_words) {
    if (w.word == word) return &w;
  }
  return nullptr;
}

}  // namespace iinv::grammar
