#pragma once
/// The settings of one simulation experiment (docs/simulator.md, "Scenario keys": every key, its unit and its
/// range), and a scenario's checked entries as elaboration hands them to the simulator: typed, in SI units,
/// with no syntax left (scenario_entries.hpp reads them from the syntax tree).
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace iinv::sim {

/// A closed interval a trial draws uniformly from (low == high: a fixed value).
struct UniformRange {
  double low = 0.0;
  double high = 0.0;
};

enum class CompareCoordinates { theta, pose };

/// How robot wheels meet the floor (the simulator's Traction; docs/simulator.md, "Wheel traction").
enum class WheelTraction { ideal, coulomb };

/// Every scenario key with its default; SI units (m, kg, s, rad).
struct ScenarioSettings {
  std::string name;
  // The object: a box, length along its x axis, width along y.
  double object_length = 1.2;
  double object_width = 0.45;
  double object_mass = 3.0;
  int symmetry = 2;  ///< rotational symmetry order used to reduce theta
  UniformRange floor_friction{0.30, 0.40};
  UniformRange contact_friction{0.30, 0.50};
  // Randomised starts and noise.
  double placement_noise = 0.05;     ///< [m] uniform +- on each robot's start position
  double heading_noise = 0.1;        ///< [rad] uniform +- on each robot's start heading
  double orientation_noise = 0.035;  ///< [rad] uniform +- on the object's start orientation
  double sonar_noise = 0.01;         ///< [m] sonar range sigma
  double odometry_noise = 0.01;      ///< relative sigma per step
  double backdrive_force = 15.0;     ///< [N] an unpowered drive train's resistance
  // The robots' wheels and motors.
  WheelTraction traction = WheelTraction::ideal;
  double wheel_friction = 0.6;       ///< tyre-floor Coulomb coefficient (coulomb traction)
  double robot_mass = 2.0;           ///< [kg]
  double drive_force = 25.0;         ///< [N] the drive's stall force at the wheels
  double drive_free_speed = 0.0;     ///< [m/s] the drive's no-load speed; 0: no speed limit
  double cornering_stiffness = 0.0;  ///< [1/rad] C_alpha per unit normal load (coulomb traction); 0: rigid
  double relaxation_length = 0.03;   ///< [m] the tyres' relaxation length
  // Pusher/Steerer's control-lost rules.
  double stray_tolerance = 0.25;  ///< [m] off the commanded circle
  double slip_limit = 0.05;       ///< [m] the Steerer's total side-slip
  // The task.
  double goal = 1.5707963267948966;        ///< [rad] rotation to achieve (counter-clockwise)
  std::map<std::string, double> goal_for;  ///< `goal-for PROTOCOL ANGLE`: a protocol's own goal
  double goal_tolerance = 0.0524;          ///< [rad] the experimenter stops the robots within this of the goal
  // Runs and termination.
  std::uint64_t trials = 20;
  std::uint64_t seed = 1;           ///< the left side of a comparison; the right side uses seed + 1
  double time_step = 0.004;         ///< [s]
  double time_limit = 60.0;         ///< [s] of simulated time
  double settle_tolerance = 0.002;  ///< [m] (pose distance, rho * dtheta for rotation)
  double settle_window = 2.0;       ///< [s]
  // Comparison.
  CompareCoordinates compare = CompareCoordinates::theta;
  double epsilon = 0.1745;  ///< [rad] for theta, [m] for pose
  int bootstrap_resamples = 1000;
  int permutations = 999;
  double confidence = 0.95;
  double success_margin = 0.25;     ///< success rates within this are equivalent
  double power = 0.8;               ///< the minimum trials give the success-rate test this power...
  double design_success = 0.9;      ///< ... when both sides succeed this often
  std::uint64_t max_trials = 1000;  ///< `--trials auto`: the sequential run's last look
  int looks = 1;                    ///< planned looks (set by `--trials auto`, not a key)
};

/// One documented key: what the docs table and "did you mean" are built from.
struct ScenarioKeyInfo {
  const char* key;
  const char* unit;   ///< "m", "kg", "rad", "s", "N", "" (a plain number), "name"
  const char* range;  ///< as documented
  const char* meaning;
};
const std::vector<ScenarioKeyInfo>& scenario_keys();

/// A scenario block's (or a claim's overrides') entries, each checked and converted to SI units: applied on
/// top of an experiment's own defaults, in the order written (a later entry of the same key wins).
class ScenarioOverrides {
 public:
  using Setter = std::function<void(ScenarioSettings&)>;
  void add(Setter set) { setters_.push_back(std::move(set)); }
  /// `later`'s entries after this one's: a claim's overrides after its scenario's.
  void append(const ScenarioOverrides& later);
  void apply_to(ScenarioSettings& settings) const;
  std::size_t size() const { return setters_.size(); }

 private:
  std::vector<Setter> setters_;
};

}  // namespace iinv::sim
