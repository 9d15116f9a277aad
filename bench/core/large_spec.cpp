#include "large_spec.hpp"

#include <algorithm>
#include <set>
#include <string_view>

#include <fmt/format.h>

namespace iinv::bench {

// One block is a small spec of its own (fresh names per block), shaped like the bundled specs/: those
// hold 27 claims in 14,140 bytes (specs/**/*.iinv, the library they import included), one claim per
// 524 bytes, 39% of the bytes in comments and about three declarations per claim. A block has 9 claims
// (8 decided by `iinv check`, one simulation claim) and 28 declarations in 4,451 bytes: one claim per
// 495 bytes, 48% comments. (The previous generator wrote one claim per 265 bytes with hardly a comment,
// and a quarter of its claims did not come out as written.)
// It exercises every kind of declaration but `import` (an in-memory text has no directory to import
// from): resources of every kind and attribute, robots, primitive, labelled and composite skills (';',
// '|', until, if/else, repeat), protocol blocks with agents, an array, off-board uses, a link, a broadcast
// and a coupling, a re-binding, a part, a scenario, and claims with every relation, `not`, bits,
// additions and `minimal`. Every claim comes out as written (the comments say why; `iinv check` proves
// it, and the benchmark fails when one does not).
std::string large_spec(std::size_t target_bytes) {
  std::string out;
  out.reserve(target_bytes + 8192);
  for (std::size_t b = 0; out.size() < target_bytes; ++b) {
    out += fmt::format(
        "# ---- block {0}: a pusher and a steerer against one robot doing both ------------------------\n"
        "# The Cornell robots of docs/background.md §4, renamed per block so that the blocks share no name. Pushing a\n"
        "# box along a path takes a push along the heading, an alignment against the face and steering\n"
        "# along the planned path; one robot can do all three, or two robots can split them and keep in\n"
        "# step through a link (or through the box itself). The claims below compare the two.\n"
        "#\n"
        "# Effectors are exclusive: a body that pushes and aligns at the same moment needs two motors.\n"
        "# Sensors are shared, and the bumper serves both contact and orientation (`provides`).\n"
        "resource motor-{0} : effector cost 2;                  # drive or steering motor\n"
        "resource contact-{0} : sensor;                         # touching the object?\n"
        "resource orientation-{0} : sensor;                     # relative angle to a face\n"
        "resource bumper-{0} : sensor cost 2 provides contact-{0}, orientation-{0};\n"
        "resource map-{0} : state bits 64;                      # the path the steerer follows\n"
        "resource radio-{0} : communication shared;\n"
        "resource planner-{0} : computation;                    # off-board, run before execution\n"
        "resource fence-{0} : mechanics realizes align-{0};     # a flat fence aligns passively\n"
        "resource clock-{0} : clock;\n"
        "resource odometry-{0} : sensor cost 1;                 # dead reckoning, for goto\n"
        "resource host-cpu-{0} : computation exclusive;         # the host's controller\n"
        "\n"
        "# Bodies. Camel has no orientation sensor: its fence does the aligning.\n"
        "robot Lily-{0} has 2 motor-{0}, bumper-{0}, map-{0}, radio-{0};\n"
        "robot Tommy-{0} has motor-{0}, contact-{0};\n"
        "robot Camel-{0} has 2 motor-{0}, fence-{0}, contact-{0}, map-{0};\n"
        "robot Host-{0} has host-cpu-{0}, radio-{0}, clock-{0};  # stands for the machine, not a robot\n"
        "\n"
        "# Skills: primitives name what they use, composites are programs over other skills.\n"
        "skill push-{0} uses motor-{0};                         # compliant push along the heading\n"
        "skill align-{0} uses motor-{0}, orientation-{0};       # turn against the face\n"
        "skill steer-{0} uses motor-{0}, map-{0};\n"
        "skill touch-{0}? uses contact-{0};                     # a predicate\n"
        "skill goto-{0}(place) uses motor-{0}, map-{0};         # the label names a place\n"
        "skill pusher-{0} = (push-{0} | align-{0}) until not touch-{0}?;\n"
        "skill tracker-{0} = if touch-{0}? then (push-{0} ; align-{0}) else goto-{0}(corner);\n"
        "\n"
        "# Protocols. One robot does everything; two split the work and talk over a link, and are also\n"
        "# synchronised by the box they push; a host drives an array of a hundred cells with one\n"
        "# broadcast. The re-binding moves the pusher onto Camel, whose fence aligns for free.\n"
        "protocol alone-{0} {{ agent r : Lily-{0} runs repeat (push-{0} | (align-{0} ; steer-{0})); }}\n"
        "protocol team-{0} {{\n"
        "  uses planner-{0};                                    # the schedule is planned off-board\n"
        "  agent p : Lily-{0} runs repeat pusher-{0};\n"
        "  agent s : Lily-{0} runs repeat steer-{0};\n"
        "  link p -> s : heading bits 8;                        # the pusher tells the steerer\n"
        "  couple p, s through box-{0};\n"
        "}}\n"
        "protocol crowd-{0} {{\n"
        "  agent host : Lily-{0} runs steer-{0};\n"
        "  agent cell[100] : Tommy-{0} runs push-{0} | touch-{0}?;\n"
        "  broadcast host -> cell : go bits 1;                  # one channel for the whole array\n"
        "}}\n"
        "protocol team-camel-{0} = team-{0} with p : Camel-{0};  # the pusher on the robot with the fence\n"
        "\n"
        "# The object and the experiment, for the simulator (iinv check keeps them as written).\n"
        "part tray-{0} {{ polygon (0, 0), (40 mm, 0), (40 mm, 25 mm), (0, 25 mm); }}\n"
        "scenario trial-{0} {{ object-length 60 cm; floor-friction 0.2 .. 0.4; time-limit 10 s; trials 5; }}\n"
        "\n"
        "# Claims, each as `iinv check` proves it. Two pushing agents need a second motor and the\n"
        "# planner, and the heading link costs 8 bits: nothing cheaper than motor + planner works.\n"
        "claim team-{0} <=8 alone-{0} + motor-{0}, planner-{0} minimal;\n"
        "claim not team-{0} <=0 alone-{0};                      # not without additions\n"
        "claim alone-{0} <=0 team-{0};                          # the team's bodies carry enough\n"
        "# A hundred cells need a hundred motors and contact sensors that one robot cannot give.\n"
        "claim not crowd-{0} <= alone-{0};\n"
        "# The fence makes Camel's aligning free, so the re-bound team needs no more than the team;\n"
        "# the other way the team must add what Camel's fence replaced.\n"
        "claim team-camel-{0} <=0 team-{0};\n"
        "claim team-{0} <=0 team-camel-{0} + motor-{0}, orientation-{0} minimal;\n"
        "claim pusher-{0} >=0 push-{0};                         # push is part of pusher\n"
        "claim not tracker-{0} =0 steer-{0};                    # tracker senses, steer does not\n"
        "claim alone-{0} ~ team-{0} by simulation trial-{0} {{ time-limit 5 s; }};\n"
        "\n",
        b);
  }
  return out;
}

std::string issue_shaped_spec(std::size_t target_bytes) {
  static constexpr const char* kinds[] = {"sensor", "effector", "state bits 16", "computation", "communication"};
  std::string out;
  out.reserve(target_bytes + 1024);
  for (int i = 0; i < 600; ++i) {
    out += fmt::format("resource res-kind-{} : {} cost {}", i, kinds[i % 5], 1 + i % 4);
    if (i >= 400 && i % 5 != 1) {  // a shared kind provides one of the first 400, never an effector
      int provided = (i * 7) % 400;
      if (provided % 5 == 1) ++provided;
      out += fmt::format(" provides res-kind-{}", provided);
    }
    out += ";\n";
  }
  // Skill s uses two kinds; robot j carries skill j's kinds and four more.
  const auto skill_kind = [](int s, int t) { return (s * 11 + t * 53) % 600; };
  for (int s = 0; s < 200; ++s) {
    const int a = skill_kind(s, 0), b = skill_kind(s, 1);
    out += fmt::format("skill skill-{} uses res-kind-{}, res-kind-{};\n", s, std::min(a, b), std::max(a, b));
  }
  for (int j = 0; j < 200; ++j) {
    std::set<int> carried = {skill_kind(j, 0), skill_kind(j, 1)};
    for (int t = 0; t < 4; ++t) carried.insert((j * 13 + t * 37) % 600);
    std::string list;
    for (int r : carried) list += fmt::format("{}res-kind-{}", list.empty() ? "" : ", ", r);
    out += fmt::format("robot Robot-{} has {};\n", j, list);
  }
  for (int p = 0; out.size() < target_bytes; ++p) {
    const int a = p % 200, b = (p * 7 + 1) % 200;
    out += fmt::format(
        "protocol proto-{0}-a {{ agent worker : Robot-{1} runs skill-{1}; agent helper : Robot-{2} runs skill-{2}; "
        "link worker -> helper : msg bits 4; }}\n"
        "protocol proto-{0}-b {{ agent worker : Robot-{2} runs skill-{2}; agent helper : Robot-{1} runs skill-{1}; "
        "link helper -> worker : msg bits 4; }}\n"
        "claim proto-{0}-a =0 proto-{0}-b;\nclaim proto-{0}-b <= proto-{0}-a;\n"
        "claim proto-{0}-a <=4 proto-{0}-b;\nclaim proto-{0}-b =0 proto-{0}-a;\n",
        p, a, b);
  }
  return out;
}

std::string without_comments(const std::string& spec) {
  std::string out;
  out.reserve(spec.size());
  std::size_t begin = 0;
  while (begin < spec.size()) {
    std::size_t end = spec.find('\n', begin);
    if (end == std::string::npos) end = spec.size();
    std::string_view line(spec.data() + begin, end - begin);
    line = line.substr(0, line.find('#'));  // the generator writes '#' only to start a comment
    while (!line.empty() && line.back() == ' ') line.remove_suffix(1);
    if (!line.empty()) out.append(line).push_back('\n');
    begin = end + 1;
  }
  return out;
}

}  // namespace iinv::bench
