#include "cli/mems/part_options.hpp"

#include <iostream>

#include "mems/part_io.hpp"

namespace iinv::cli {

void add_part_options(CLI::App& command, CommonOptions& o, PartOptions& parts) {
  command.add_option("--part", parts.part_names, "part declared in the spec files (repeatable for sort)");
  command.add_option("--polygon", parts.polygon_file,
                     "JSON part file: {\"units\": \"mm\", \"polygon\": [[x, y], ...]}");
  command.add_option("--device", parts.device, "squeeze or gripper")->check(CLI::IsMember({"squeeze", "gripper"}));
  command.add_option("--format", o.format, "text or json")->check(CLI::IsMember({"text", "json"}));
  command.add_option("-o,--output", o.output, "picture to write (.svg or .png)");
  command.add_option("--slack", parts.slack, "angular slack of each squeeze (rad); default 1e-3 of a period");
}

std::optional<NamedParts> load_parts(const PartOptions& options, const PartLookup& lookup) {
  const auto fail = [](const std::string& message) -> std::optional<NamedParts> {
    if (!message.empty()) std::cerr << message << "\n";
    return std::nullopt;
  };
  std::vector<mems::PartDescription> raw;
  std::string error;
  if (!options.polygon_file.empty()) {
    auto parts = mems::read_parts_file(options.polygon_file, error);
    if (!parts) return fail(error);
    raw = *parts;
  }
  for (const std::string& name : options.part_names) {
    if (!lookup) return fail("--part " + name + ": no spec files are loaded; use --polygon FILE.json");
    auto vertices = lookup(name, error);
    if (!vertices) return fail("--part " + name + ": " + error);
    raw.push_back({name, *vertices, 0, 0});
  }
  if (raw.empty()) return fail("give a part: --part NAME or --polygon FILE.json");
  NamedParts parts;
  const std::string source = options.polygon_file.empty() ? std::string("--part") : options.polygon_file;
  for (const auto& description : raw) {
    mems::PolygonResult result = mems::validate_polygon(description.vertices);
    const std::string where = description.line > 0 ? source + ":" + std::to_string(description.line) + ":" +
                                                         std::to_string(description.column)
                                                   : source;
    if (!result.polygon) return fail(where + ": part '" + description.name + "': " + result.error);
    for (const auto& note : result.normalisations)
      std::cerr << where << ": part '" << description.name << "': note: " << note << "\n";
    parts.emplace_back(description.name, *result.polygon);
  }
  return parts;
}

mems::Device device_of(const PartOptions& options) {
  return options.device == "gripper" ? mems::Device::gripper : mems::Device::squeeze_field;
}

bool text_format(const CommonOptions& o) { return o.format.empty() || o.format == "text"; }

}  // namespace iinv::cli
