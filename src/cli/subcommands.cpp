#include "cli/subcommands.hpp"

namespace iinv::cli {

void Subcommands::add(const CLI::App& parent, Action action) {
  if (!action) return;
  members_.emplace_back(parent.get_subcommands({}).back(), std::move(action));
}

int Subcommands::run() const {
  for (const auto& [command, action] : members_) {
    if (command->parsed()) return action();
  }
  return 0;
}

}  // namespace iinv::cli
