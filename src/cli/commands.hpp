#pragma once
/// The subcommands of `iinv` (docs/language.md §8). Each registers itself on the app and returns its exit code.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "prover/search.hpp"

namespace iinv::cli {

/// The options of every command, one instance for the whole command line (only one command runs): the
/// spec files, format and output of every command (`mems` and `sim` too), and the prover's limits of the
/// reporting ones. A command family's own options extend it (cli/mems/part_options.hpp, cli/sim/sim_io.hpp).
struct CommonOptions {
  std::vector<std::string> spec_files;  // -f, repeatable
  std::string format;                   // --format, settled by resolve_format (cli/output_format.hpp); mems: text|json
  std::string output;                   // -o PATH (mems: a picture; sim: JSON results)
  std::string cert_dir;                 // --cert-dir DIR
  std::uint64_t budget = prover::default_budget;  // --budget N (search nodes per claim)
  std::optional<double> time_limit;               // --time-limit SECONDS per claim
  bool verbose = false;
};

/// Where a command's result goes once it has run.
using Action = std::function<int()>;

/// The options every reporting command shares; `formats` are those it implements, the first the default.
void add_common(CLI::App& cmd, CommonOptions& o, bool with_files, const std::vector<std::string>& formats);

Action register_check(CLI::App& app, CommonOptions& o);
Action register_prove(CLI::App& app, CommonOptions& o);
Action register_reduce(CLI::App& app, CommonOptions& o);
Action register_signature(CLI::App& app, CommonOptions& o);
Action register_table(CLI::App& app, CommonOptions& o);
Action register_lattice(CLI::App& app, CommonOptions& o);
Action register_verify(CLI::App& app, CommonOptions& o);
Action register_design(CLI::App& app, CommonOptions& o);
Action register_explain(CLI::App& app, CommonOptions& o);
Action register_fmt(CLI::App& app, CommonOptions& o);
Action register_man(CLI::App& app, CommonOptions& o);
Action register_completion(CLI::App& app, CommonOptions& o);
/// `iinv mems ...` (cli/mems/) and `iinv sim ...` (cli/sim/; an empty action and no command without the simulator).
Action register_mems(CLI::App& app, CommonOptions& o);
Action register_sim(CLI::App& app, CommonOptions& o);

/// The message for a first argument that is no subcommand ("did you mean 'check'?"), or nothing.
std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc, const char* const* argv);
Action register_lsp(CLI::App& app, CommonOptions& o);

}  // namespace iinv::cli
