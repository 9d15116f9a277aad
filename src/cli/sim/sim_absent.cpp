// A build without the simulator (IINV_BUILD_SIM=OFF) has no `iinv sim`: no command, so an empty action.
#include "cli/commands.hpp"

namespace iinv::cli {

Action register_sim(CLI::App&, CommonOptions&) { return {}; }

}  // namespace iinv::cli
