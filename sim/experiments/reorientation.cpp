#include "sim/experiments/reorientation.hpp"

#include <cmath>
#include <deque>
#include <numbers>

#include "diag/edit_distance.hpp"
#include "sim/physics/planar_world.hpp"
#include "sim/physics/random.hpp"
#include "sim/program/program_runner.hpp"

namespace iinv::sim {

namespace {

// Primitive skills a program can reach, composites unfolded (conditions included).
void collect_primitives(const calc::SkillTable& skills, const calc::Program& program, std::set<std::string>& out,
                        std::set<calc::SkillId>& open) {
  auto visit_skill = [&](calc::SkillId id) {
    const calc::Skill& skill = skills[id];
    if (!skill.composite) {
      out.insert(skill.name);
      return;
    }
    if (!open.insert(id).second) return;
    collect_primitives(skills, skill.body, out, open);
  };
  if (program.op == calc::Program::Op::skill) visit_skill(program.skill);
  for (const auto& all : program.condition.any_of_all)
    for (const auto& predicate : all) visit_skill(predicate.skill);
  for (const auto& child : program.children) collect_primitives(skills, child, out, open);
}

bool has_resource(const calc::ResourceTable& resources, const calc::ResourceCounts& inventory, const char* name) {
  auto id = resources.find(name);
  return id && inventory.count(*id) != 0;
}

// A contact site of the plan, in the object's frame: where the robot's centre goes and which way it
// pushes. For a counter-clockwise goal: A below the right end pushing up, B above the left end pushing
// down (together a couple about the centre), C at the right end face pushing left (a jammer that the
// object meets in A's turns). A clockwise goal mirrors them left-right.
struct Site {
  Vec2 contact;           // on the face
  double push_direction;  // heading of the pushing robot
};

std::vector<Site> plan_sites(double length, double width, double goal) {
  const double s = goal >= 0 ? 1.0 : -1.0;
  const double inset = std::min(0.15, length / 4.0);
  return {{{s * (length / 2 - inset), -width / 2}, std::numbers::pi / 2},
          {{-s * (length / 2 - inset), width / 2}, -std::numbers::pi / 2},
          {{s * length / 2, 0.0}, s > 0 ? std::numbers::pi : 0.0}};
}

}  // namespace

std::optional<ProtocolBinding> bind_protocol(const calc::Protocol& protocol, const calc::SkillTable& skills,
                                             const calc::ResourceTable& resources, const BehaviourRegistry& registry,
                                             diag::Diagnostics& diags, diag::Span span,
                                             const std::map<std::string, diag::Span>& skill_spans) {
  ProtocolBinding binding;
  binding.protocol = &protocol;
  binding.skills = &skills;
  binding.resources = &resources;
  bool ok = true;
  for (const calc::Agent& agent : protocol.agents) {
    if (agent.is_array || agent.count != 1) {
      diags.error(span, "E0911",
                  "agent '" + agent.name + "' of protocol '" + protocol.name +
                      "' is an array; the simulator runs single agents only");
      ok = false;
      continue;
    }
    const bool body = has_resource(resources, agent.inventory, "translate-motor");
    binding.has_body.push_back(body);
    binding.body_count += body ? 1 : 0;
    std::vector<std::string> targets;
    for (const calc::Channel& channel : protocol.channels) {
      if (channel.kind != calc::Channel::Kind::link) continue;
      if (channel.from == agent.name)
        for (const auto& to : channel.to) targets.push_back(to);
      // `A <-> B` is one statement with two channels: B also reaches A.
      else if (channel.multiplicity == 2 && channel.to.size() == 1 && channel.to[0] == agent.name)
        targets.push_back(channel.from);
    }
    binding.link_targets.push_back(targets);
    std::set<std::string> mechanics;
    for (const auto& [id, count] : agent.inventory)
      if (resources[id].kind == calc::Kind::mechanics && resources[id].realizes)
        mechanics.insert(skills[*resources[id].realizes].name);
    binding.mechanics_skills.push_back(mechanics);
    std::set<std::string> primitives;
    std::set<calc::SkillId> open;
    collect_primitives(skills, agent.program, primitives, open);
    for (const auto& name : primitives) {
      if (mechanics.count(name)) continue;
      if (!registry.has(name)) {
        const auto declared = skill_spans.find(name);
        auto& d = diags.error(declared != skill_spans.end() ? declared->second : span, "E0912",
                              "skill '" + name + "' (agent '" + agent.name + "' of protocol '" + protocol.name +
                                  "') has no behaviour in the simulator");
        if (declared != skill_spans.end())
          d.notes.push_back({span, "protocol '" + protocol.name + "' is simulated here"});
        const auto closest = diag::closest_name(name, registry.names());
        d.help = (closest ? "did you mean '" + *closest + "'? " : std::string()) +
                 "simulated skills are listed in docs/simulator.md, \"Behaviours\"";
        ok = false;
      }
      if (name == "goto" || name == "schedule-done?") binding.uses_plan = true;
    }
  }
  if (ok && (binding.body_count < 1 || binding.body_count > 3)) {
    diags.error(span, "E0913",
                "protocol '" + protocol.name + "' has " + std::to_string(binding.body_count) +
                    " robots with bodies; the reorientation scene takes 1 to 3");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return binding;
}

class ReorientationTrial::Impl {
 public:
  Impl(const ProtocolBinding& binding, const ScenarioSettings& settings, std::uint64_t trial,
       const BehaviourRegistry& registry, bool with_agents, double record_interval)
      : settings_(settings), with_agents_(with_agents), record_interval_(record_interval) {
    outcome_.trial = trial;
    const std::uint64_t seed = trial_seed(settings.seed, trial);
    Random random(seed);
    world_ = std::make_unique<PlanarWorld>(settings.time_step);
    BoxSpec box;
    box.name = "object";
    box.width = settings.object_length;  // BoxSpec's width is its x extent
    box.length = settings.object_width;
    box.mass = settings.object_mass;
    box.floor_friction = random.uniform(settings.floor_friction.low, settings.floor_friction.high);
    box.contact_friction = random.uniform(settings.contact_friction.low, settings.contact_friction.high);
    outcome_.floor_friction = box.floor_friction;
    outcome_.contact_friction = box.contact_friction;
    const double theta0 = random.uniform(-settings.orientation_noise, settings.orientation_noise);
    start_ = {0.0, 0.0, theta0};
    object_ = world_->add_box(box, start_);
    radius_of_gyration_ = std::sqrt((box.width * box.width + box.length * box.length) / 12.0);

    const auto sites = plan_sites(settings.object_length, settings.object_width, settings.goal);
    const double standoff = 0.25;
    const calc::Protocol& protocol = *binding.protocol;
    std::size_t body_index = 0;
    for (std::size_t a = 0; a < protocol.agents.size(); ++a) {
      const std::uint64_t agent_seed = splitmix64(seed ^ (0xA5A5ULL + a));
      if (!binding.has_body[a]) {
        ios_.push_back(std::make_unique<AgentIo>(protocol.agents[a].name, *world_, channel_, agent_seed));
        robot_of_agent_.push_back(-1);
      } else {
        RobotSpec robot;
        robot.name = protocol.agents[a].robot;
        robot.rolling_resistance = settings.backdrive_force;
        robot.traction = settings.traction == WheelTraction::coulomb ? Traction::coulomb : Traction::ideal;
        robot.wheel_friction = settings.wheel_friction;
        robot.mass = settings.robot_mass;
        robot.drive_force_limit = settings.drive_force;
        if (settings.drive_free_speed > 0.0) robot.drive_free_speed = settings.drive_free_speed;
        robot.cornering_stiffness = settings.cornering_stiffness;
        robot.relaxation_length = settings.relaxation_length;
        const Site& site = sites[body_index % sites.size()];
        const Vec2 back = rotate({-std::cos(site.push_direction), -std::sin(site.push_direction)}, 0.0);
        const Vec2 centre_local = site.contact + (robot.radius + standoff) * back;
        const Vec2 noise{random.uniform(-settings.placement_noise, settings.placement_noise),
                         random.uniform(-settings.placement_noise, settings.placement_noise)};
        const Vec2 centre = rotate(centre_local, theta0) + noise;
        const double heading =
            site.push_direction + theta0 + random.uniform(-settings.heading_noise, settings.heading_noise);
        const RobotId id = world_->add_robot(robot, {centre.x, centre.y, heading});
        OdometrySpec odometry{settings.odometry_noise, settings.odometry_noise};
        SonarSpec sonar;
        sonar.noise_sigma = settings.sonar_noise;
        auto io =
            std::make_unique<AgentIo>(protocol.agents[a].name, *world_, id, channel_, agent_seed, odometry, sonar);
        if (binding.uses_plan) {
          // The planner's output (from the geometric model and the object's known start): the contact
          // point, just off the face, and this robot's push distances.
          const Vec2 goal_local = site.contact + (robot.radius + 0.005) * back;
          const Vec2 goal = rotate(goal_local, theta0);
          io->set_goal("contact-point", {goal.x, goal.y, site.push_direction + theta0});
          io->set_schedule(plan_schedule(body_index));
        }
        robot_of_agent_.push_back(static_cast<long>(id));
        ios_.push_back(std::move(io));
        ++body_index;
      }
      ios_.back()->set_link_targets(binding.link_targets[a]);
      if (with_agents)
        runners_.push_back(std::make_unique<ProgramRunner>(protocol.agents[a].program, skill_lookup(*binding.skills),
                                                           registry, binding.mechanics_skills[a]));
    }
    if (binding.uses_plan) outcome_.offboard_used = {"planner", "geo-model"};
    // Token rings start with the first agent holding the token (placed before the run, not sent).
    if (!protocol.agents.empty()) channel_.deliver_initial({"", protocol.agents[0].name, "token", 0, 0.0});
    previous_theta_ = theta0;
    samples_.push_back({0.0, start_});
    record(true);
  }

  // Turns of the schedule: A and B alternate pivoting the object about each other's contact, each turn
  // about 15 degrees (the lever is the distance between their contacts along the face); C's turns are
  // empty (it only jams).
  PushSchedule plan_schedule(std::size_t site_index) const {
    const double inset = std::min(0.15, settings_.object_length / 4.0);
    const double lever = settings_.object_length - 2.0 * inset;
    const double per_turn = radians(15.0);
    const int pairs = std::max(1, static_cast<int>(std::ceil(std::abs(settings_.goal) / (2.0 * per_turn))));
    const double distance = lever * std::abs(settings_.goal) / (2.0 * pairs);
    PushSchedule schedule;
    schedule.push_distances.assign(static_cast<std::size_t>(pairs), site_index < 2 ? distance : 0.0);
    return schedule;
  }

  void step(const std::vector<WheelCommand>* replayed = nullptr) {
    if (finished_) return;
    if (with_agents_ && !halted_) {
      for (auto& io : ios_) io->begin_tick();
      for (std::size_t a = 0; a < runners_.size(); ++a) {
        if (runners_[a]->finished()) continue;
        const Status status = runners_[a]->tick(*ios_[a]);
        if (status == Status::failure)
          outcome_.behaviour_failures.push_back(ios_[a]->name() +
                                                ": program failed at t = " + std::to_string(world_->time()) + " s");
      }
      for (auto& io : ios_) io->end_tick();
    } else if (halted_) {
      for (auto& io : ios_) {
        io->begin_tick();
        io->end_tick();
      }
    }
    if (replayed != nullptr) apply(*replayed);
    world_->step();
    for (auto& io : ios_) io->after_world_step();
    referee();
  }

  void apply(const std::vector<WheelCommand>& commands) {
    std::size_t body = 0;
    for (long id : robot_of_agent_)
      if (id >= 0) world_->wheels(static_cast<RobotId>(id)).apply(commands.at(body++));
  }

  std::vector<WheelCommand> wheel_commands() const {
    std::vector<WheelCommand> commands;
    for (long id : robot_of_agent_)
      if (id >= 0) commands.push_back(world_->wheels(static_cast<RobotId>(id)).command());
    return commands;
  }

  static constexpr std::size_t running_window_factor = 4;

  void referee() {
    const Pose2 pose = world_->object_pose(object_);
    rotation_ += wrap_angle(pose.theta - previous_theta_);
    previous_theta_ = pose.theta;
    const double now = world_->time();
    const double period = 2.0 * std::numbers::pi / settings_.symmetry;
    const double off_goal = std::abs(std::remainder(rotation_ - settings_.goal, period));
    if (!halted_ && off_goal < settings_.goal_tolerance) {
      halted_ = true;
      outcome_.reached_goal = true;
      outcome_.time_to_goal = now;
      for (auto& io : ios_) io->halt();
    }
    bool all_ended = with_agents_ && !runners_.empty();
    for (auto& runner : runners_) all_ended = all_ended && runner->finished();
    outcome_.programs_ended = all_ended;
    // Settling is judged every window / 8 against the pose one window earlier. While the robots still
    // work (not stopped, programs running) a pause is not yet a limit: a robot may be grazing or spinning
    // back to the object, so the window is running_window_factor times longer.
    const double sample_period = settings_.settle_window / 8.0;
    if (now + 1e-12 >= samples_.back().first + sample_period) {
      samples_.push_back({now, {pose.x, pose.y, rotation_}});
      while (samples_.size() > 8 * running_window_factor + 1) samples_.pop_front();
      const bool moved_at_all =
          distance({pose.x - start_.x, pose.y - start_.y, rotation_}) > 5.0 * settings_.settle_tolerance;
      const bool robots_working = !halted_ && !all_ended;
      const double window = settings_.settle_window * (robots_working ? running_window_factor : 1.0);
      const std::size_t back =
          std::min<std::size_t>(samples_.size() - 1, robots_working ? 8 * running_window_factor : 8);
      const Pose2 d = displacement_from(samples_[samples_.size() - 1 - back].second);
      const bool window_full = now - samples_[samples_.size() - 1 - back].first >= window - 1e-9;
      if (window_full && distance(d) < settings_.settle_tolerance && (halted_ || all_ended || moved_at_all)) {
        outcome_.converged = true;
        finished_ = true;
      }
    }
    record(false);
    if (now >= settings_.time_limit - 1e-12) finished_ = true;
    if (finished_) {
      outcome_.end_time = now;
      outcome_.final_displacement = {pose.x - start_.x, pose.y - start_.y, rotation_};
      record(true);
    }
  }

  Pose2 displacement_from(const Pose2& earlier) const {
    const Pose2 pose = world_->object_pose(object_);
    return {pose.x - earlier.x, pose.y - earlier.y, rotation_ - earlier.theta};
  }
  double distance(const Pose2& d) const {
    return std::sqrt(d.x * d.x + d.y * d.y + radius_of_gyration_ * radius_of_gyration_ * d.theta * d.theta);
  }

  void record(bool force) {
    if (record_interval_ <= 0.0) return;
    const double now = world_->time();
    if (!force && now < last_record_ + record_interval_ - 1e-12) return;
    last_record_ = now;
    SceneSample sample{now, world_->object_pose(object_), {}};
    for (long id : robot_of_agent_)
      if (id >= 0) sample.robots.push_back(world_->robot_pose(static_cast<RobotId>(id)));
    outcome_.trajectory.push_back(sample);
    outcome_.rotation_curve.emplace_back(now, rotation_);
  }

  ReorientationOutcome outcome() const {
    ReorientationOutcome result = outcome_;
    for (const auto& io : ios_) result.resources_used.push_back(io->resources_used());
    result.messages = channel_.sent();
    return result;
  }

  bool finished() const { return finished_; }
  std::uint64_t steps() const { return world_->step_count(); }

 private:
  ScenarioSettings settings_;
  bool with_agents_;
  double record_interval_;
  double last_record_ = -1e9;
  std::unique_ptr<PlanarWorld> world_;
  ObjectId object_ = 0;
  Pose2 start_;
  double radius_of_gyration_ = 0.0;
  Channel channel_;
  std::vector<std::unique_ptr<AgentIo>> ios_;
  std::vector<std::unique_ptr<ProgramRunner>> runners_;
  std::vector<long> robot_of_agent_;
  double rotation_ = 0.0;
  double previous_theta_ = 0.0;
  bool halted_ = false;
  bool finished_ = false;
  std::deque<std::pair<double, Pose2>> samples_;
  ReorientationOutcome outcome_;
};

ReorientationTrial::ReorientationTrial(const ProtocolBinding& binding, const ScenarioSettings& settings,
                                       std::uint64_t trial, const BehaviourRegistry& registry, bool with_agents,
                                       double record_interval)
    : impl_(std::make_unique<Impl>(binding, settings, trial, registry, with_agents, record_interval)) {}
ReorientationTrial::~ReorientationTrial() = default;
void ReorientationTrial::step() { impl_->step(); }
void ReorientationTrial::step_replaying(const std::vector<WheelCommand>& commands) { impl_->step(&commands); }
std::vector<WheelCommand> ReorientationTrial::wheel_commands() const { return impl_->wheel_commands(); }
void ReorientationTrial::run() {
  while (!impl_->finished()) impl_->step();
}
bool ReorientationTrial::finished() const { return impl_->finished(); }
ReorientationOutcome ReorientationTrial::outcome() const { return impl_->outcome(); }
std::uint64_t ReorientationTrial::steps() const { return impl_->steps(); }

ReorientationOutcome run_reorientation_trial(const ProtocolBinding& binding, const ScenarioSettings& settings,
                                             std::uint64_t trial, const BehaviourRegistry& registry,
                                             double record_interval) {
  ReorientationTrial run(binding, settings, trial, registry, true, record_interval);
  run.run();
  return run.outcome();
}

}  // namespace iinv::sim
