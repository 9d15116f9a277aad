#pragma once
/// Role swapping (the paper, "back-and-fill"): the two agents of a spec protocol such as
/// specs/back-and-fill.iinv carry a box between them, each running its own program, and swap the Pusher
/// and Steerer roles on their clocks' leg schedule (leg-over?), so the box goes forward and back again.
/// Agent 0 starts in front of the box facing it, agent 1 behind it; both are Lilies whose drives, when
/// unpowered, resist being back-driven like the Steerer's geared drive.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "calculus/signature.hpp"
#include "sim/behaviours/behaviour.hpp"
#include "sim/experiments/pusher_steerer.hpp"
#include "sim/experiments/reorientation.hpp"

namespace iinv::sim {

struct BackAndFillSettings {
  PusherSteererSettings pair;  ///< time step, push speed, frictions, start noise, back-drive force, timeouts
  ArcBox box;                  ///< 51 x 58 cm, 3 kg: the paper's first box
  int legs = 4;                ///< legs simulated
  double leg_time = 6.0;       ///< [s] the programs' leg-over? schedule
};

struct Leg {
  double start_x = 0.0;    ///< [m] box centre along the travel axis at the leg's start
  double end_x = 0.0;      ///< [m] and at its end
  double end_theta = 0.0;  ///< [rad] box orientation at the leg's end
};

struct BackAndFillResult {
  std::vector<Leg> legs;      ///< the legs completed before control was lost
  bool lost_control = false;  ///< a robot lost the box (the referee's 0.5 s / 2 s)
  double simulated_time = 0.0;
  ReorientationOutcome record;  ///< resources used and messages, for the signature check
  std::vector<std::string> signature_violations;
  std::vector<TrajectorySample> trajectory;  ///< when settings.pair.record_trajectory
};

/// One run of a bound two-agent protocol; deterministic in `seed`.
BackAndFillResult run_back_and_fill_trial(const ProtocolBinding& binding, const calc::Signature& signature,
                                          const BackAndFillSettings& settings, std::uint64_t seed);

}  // namespace iinv::sim
