#include "large_spec.hpp"

#include <fmt/format.h>

namespace iinv::bench {

std::string large_spec(std::size_t target_bytes) {
  std::string out;
  out.reserve(target_bytes + 4096);
  // A block of a few resources, robots, skills and two protocols with claims between them, repeated with
  // fresh names: each block is a small, realistic spec, and every claim is decided.
  for (std::size_t b = 0; out.size() < target_bytes; ++b) {
    out += fmt::format(
        "# block {0}: a pusher and a steerer against one robot doing both\n"
        "resource motor-{0} : effector cost 2;\n"
        "resource contact-{0} : sensor;\n"
        "resource orientation-{0} : sensor;\n"
        "resource bumper-{0} : sensor cost 2 provides contact-{0}, orientation-{0};\n"
        "resource map-{0} : state bits 64;\n"
        "robot Lily-{0} has 2 motor-{0}, bumper-{0}, map-{0};\n"
        "robot Tommy-{0} has motor-{0}, contact-{0};\n"
        "skill push-{0} uses motor-{0};\n"
        "skill align-{0} uses motor-{0}, orientation-{0};\n"
        "skill steer-{0} uses motor-{0}, map-{0};\n"
        "skill touch-{0}? uses contact-{0};\n"
        "skill pusher-{0} = (push-{0} | align-{0}) until not touch-{0}?;\n"
        "protocol alone-{0} {{ agent r : Lily-{0} runs repeat (push-{0} | (align-{0} ; steer-{0})); }}\n"
        "protocol team-{0} {{\n"
        "  agent p : Lily-{0} runs repeat pusher-{0};\n"
        "  agent s : Lily-{0} runs repeat steer-{0};\n"
        "  link p -> s : heading bits 8;\n"
        "}}\n"
        "protocol crowd-{0} {{ agent cell[100] : Tommy-{0} runs push-{0} | touch-{0}?; }}\n"
        "claim team-{0} <=8 alone-{0} + motor-{0}, map-{0} minimal;\n"
        "claim not team-{0} <=0 alone-{0};\n"
        "claim alone-{0} <=0 team-{0};\n"
        "claim not crowd-{0} <= alone-{0};\n\n",
        b);
  }
  return out;
}

}  // namespace iinv::bench
