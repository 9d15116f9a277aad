#include "report/style.hpp"

#include <cstdlib>

#include <unistd.h>

namespace iinv::report {

Style terminal_style(int fd) { return Style{isatty(fd) != 0 && std::getenv("NO_COLOR") == nullptr}; }

}  // namespace iinv::report
