// `iinv mems equilibria`: every part's stable and unstable orientations, its symmetry period, the potential.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/mems/mems_figures.hpp"
#include "cli/mems/part_options.hpp"

namespace iinv::cli {

namespace {

int run_equilibria(const CommonOptions& o, const PartOptions& options, const PartLookup& lookup) {
  const auto parts = load_parts(options, lookup);
  if (!parts) return 2;
  const mems::Device device = device_of(options);
  nlohmann::json out = nlohmann::json::array();
  plot::Figure figure;
  for (const auto& [name, part] : *parts) {
    const mems::DeviceAnalysis analysis = mems::analyse(part, device);
    nlohmann::json entry{{"part", name}, {"device", mems::device_name(device)}, {"period_rad", analysis.period}};
    for (const auto& e : analysis.equilibria)
      entry["equilibria"].push_back({{"angle_rad", e.angle}, {"stable", e.stable}, {"potential", e.potential}});
    out.push_back(entry);
    if (text_format(o)) {
      std::cout << name << " (" << mems::device_name(device) << "): symmetry period " << analysis.period << " rad\n";
      for (const auto& e : analysis.equilibria)
        std::cout << "  " << (e.stable ? "stable  " : "unstable") << " theta = " << e.angle
                  << " rad  U = " << e.potential << "\n";
    }
    potential_panel(figure, analysis, name + ": potential and equilibria");
  }
  if (!text_format(o)) std::cout << out.dump(2) << "\n";
  return write_picture(figure, o.output) ? 0 : 2;
}

}  // namespace

Action register_mems_equilibria(CLI::App& mems_app, CommonOptions& o, const PartLookup& lookup) {
  auto options = std::make_shared<PartOptions>();
  CLI::App* cmd =
      mems_app.add_subcommand("equilibria", "stable and unstable orientations, symmetry period, potential plot");
  add_part_options(*cmd, o, *options);
  return [&o, options, lookup] { return run_equilibria(o, *options, lookup); };
}

}  // namespace iinv::cli
