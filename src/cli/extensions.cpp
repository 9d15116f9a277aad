#include "cli/extensions.hpp"

namespace iinv::cli {

void register_extensions(CLI::App&) {}

}  // namespace iinv::cli
