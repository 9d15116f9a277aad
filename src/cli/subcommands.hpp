#pragma once
/// The subcommands of one command (`iinv`, `iinv mems`, `iinv sim`), each with the action that gives its exit
/// code: registering one is adding it to the parent and keeping its action; running is running the parsed one.
#include <utility>
#include <vector>

#include "cli/commands.hpp"

namespace iinv::cli {

class Subcommands {
 public:
  /// `action` belongs to `parent`'s newest subcommand; an empty action registered none (a command not built in).
  void add(const CLI::App& parent, Action action);
  /// The exit code of the subcommand that was parsed (0 when none was).
  int run() const;

 private:
  std::vector<std::pair<const CLI::App*, Action>> members_;
};

}  // namespace iinv::cli
