#include "fresh_process_peak.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace iinv::bench {

double own_peak_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) * 1024.0;  // "VmHWM:   1234 kB"
  }
  return -1;
}

// The child reports its own VmHWM on its standard output. Not the parent's wait4() rusage: ru_maxrss
// counts the moment before exec, when the spawned child still shares the parent's memory.
double peak_of_check_in_fresh_process(const std::filesystem::path& spec, bool with_json_report) {
  int out[2];
  if (pipe(out) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  std::string self = "/proc/self/exe", file = spec.string();
  std::string flag(with_json_report ? check_once_with_json_flag : check_once_flag);
  std::vector<char*> argv = {self.data(), flag.data(), file.data(), nullptr};
  pid_t child = 0;
  const int spawned = posix_spawn(&child, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  std::string reply;
  char buffer[64];
  for (ssize_t n; spawned == 0 && (n = read(out[0], buffer, sizeof buffer)) > 0;) reply.append(buffer, n);
  close(out[0]);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  try {
    return std::stod(reply);
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace iinv::bench
