// `iinv sim push`: one offset push of a box by a frictionless point pusher, then its release (docs/simulator.md,
// "Validating the floor model yourself"): heading rate in deg/m and stop distance for each offset.
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/sim/sim_io.hpp"
#include "sim/experiments/single_push.hpp"
#include "sim/physics/planar_geometry.hpp"

namespace iinv::cli {

namespace {

struct PushOptions {
  sim::SinglePushSettings push;
  std::vector<double> offsets{0.0, 0.05, 0.1};
};

int run_push(const CommonOptions& o, const PushOptions& options) {
  sim::SinglePushSettings settings = options.push;
  // Every offset is checked before any push runs, so a bad one leaves no partial table.
  for (double offset : options.offsets)
    if (!(std::abs(offset) < settings.box.width / 2)) {
      std::cerr << fmt::format(
          "error: --offset {} is not on the pushed face: give offsets with |offset| < width / 2 = {:.4g} m, or a "
          "larger --width\n",
          offset, settings.box.width / 2);
      return 2;
    }
  nlohmann::json runs = nlohmann::json::array();
  std::cout << fmt::format("box {:.3g} x {:.3g} m, {:.3g} kg, floor mu {:.3g}; push {:.3g} m/s for {:.3g} m\n",
                           settings.box.width, settings.box.length, settings.box.mass, settings.box.floor_friction,
                           settings.speed, settings.distance);
  std::cout
      << "offset [m]  heading rate [deg/m]  turned [deg]  release speed [m/s]  stop distance [mm]  stop turn [deg]\n";
  for (double offset : options.offsets) {
    settings.offset = offset;
    const sim::SinglePushResult r = sim::run_single_push(settings);
    std::cout << fmt::format("{:10.3f}  {:20.2f}  {:12.2f}  {:19.3f}  {:18.2f}  {:15.2f}\n", offset,
                             sim::degrees(r.heading_rate), sim::degrees(r.push_rotation), r.release_speed,
                             1000 * r.stop_distance, sim::degrees(r.stop_rotation));
    runs.push_back({{"offset_m", offset},
                    {"heading_rate_deg_per_m", sim::degrees(r.heading_rate)},
                    {"push_rotation_deg", sim::degrees(r.push_rotation)},
                    {"release_speed_m_s", r.release_speed},
                    {"stop_distance_m", r.stop_distance},
                    {"stop_rotation_deg", sim::degrees(r.stop_rotation)},
                    {"stop_time_s", r.stop_time}});
  }
  if (o.output.empty()) return 0;
  const nlohmann::json results{{"format", "iinv-sim-push"},
                               {"version", 1},
                               {"width_m", settings.box.width},
                               {"length_m", settings.box.length},
                               {"mass_kg", settings.box.mass},
                               {"floor_friction", settings.box.floor_friction},
                               {"speed_m_s", settings.speed},
                               {"distance_m", settings.distance},
                               {"runs", runs}};
  return emit_json(results, o.output) ? 0 : 2;
}

}  // namespace

Action register_sim_push(CLI::App& sim_app, CommonOptions& o) {
  auto options = std::make_shared<PushOptions>();
  CLI::App* push = sim_app.add_subcommand(
      "push", "one point push of a box at offsets along its rear face, then release: heading rate and stop distance");
  sim::SinglePushSettings& s = options->push;
  push->add_option("--width", s.box.width, "pushed face's length [m] (the box's x extent)")
      ->check(CLI::Range(0.05, 2.0))
      ->capture_default_str();
  push->add_option("--length", s.box.length, "extent along the push [m]")
      ->check(CLI::Range(0.05, 2.0))
      ->capture_default_str();
  push->add_option("--mass", s.box.mass, "[kg]")->check(CLI::Range(0.1, 10.0))->capture_default_str();
  push->add_option("--floor-friction", s.box.floor_friction, "box-floor Coulomb coefficient")
      ->check(CLI::Range(0.05, 1.5))
      ->capture_default_str();
  push->add_option("--offset", options->offsets, "push points from the face's centre [m] (several allowed)")
      ->capture_default_str();
  push->add_option("--speed", s.speed, "pushed point's speed [m/s]")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  push->add_option("--distance", s.distance, "pusher travel [m]")->check(CLI::Range(0.1, 5.0))->capture_default_str();
  push->add_option("-o,--output", o.output, "JSON results file");
  return [&o, options] { return run_push(o, *options); };
}

}  // namespace iinv::cli
