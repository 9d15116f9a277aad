#pragma once
/// What every `iinv mems` subcommand takes beyond the common options (whose --format and -o it shares): the
/// parts, from spec files by name (--part) or from a JSON file (--polygon), the device, the squeeze slack.
/// Exit codes (docs/mems.md): 0 success, 1 a property fails (no plan, no sorting program, the array run
/// disagrees), 2 input errors (printed on stderr as "file: message").
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cli/commands.hpp"
#include "mems/equilibria.hpp"
#include "mems/polygon.hpp"

namespace iinv::cli {

struct PartOptions {
  std::vector<std::string> part_names;  // --part, repeatable
  std::string polygon_file;             // --polygon FILE.json
  std::string device = "squeeze";       // --device squeeze|gripper
  double slack = -1.0;                  // --slack RAD; <= 0: the planner's default
};

/// Looks up a part declared in spec files by name: its vertices in metres, or nullopt with `error` set.
using PartLookup =
    std::function<std::optional<std::vector<Eigen::Vector2d>>(const std::string& part_name, std::string& error)>;

using NamedParts = std::vector<std::pair<std::string, mems::Polygon>>;

/// --part, --polygon, --device, --format text|json, -o PICTURE, --slack.
void add_part_options(CLI::App& command, CommonOptions& o, PartOptions& parts);

/// The parts named by --polygon and --part, validated (normalisations noted on stderr); nullopt after
/// printing why (an input error).
std::optional<NamedParts> load_parts(const PartOptions& options, const PartLookup& lookup);

mems::Device device_of(const PartOptions& options);

/// --format text (the default) rather than json.
bool text_format(const CommonOptions& o);

/// `equilibria`, `plan`, `simulate` and `sort` under `mems_app`, their parts looked up through `lookup`.
Action register_mems_commands(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup);

Action register_mems_equilibria(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup);
Action register_mems_plan(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup);
Action register_mems_simulate(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup);
Action register_mems_sort(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup);

}  // namespace iinv::cli
