#pragma once
// Runs the built `iinv` binary (IINV_BINARY) in a fresh temporary directory per test, as a user would:
// exit code, stdout, and stderr kept apart.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace iinv::test_support {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout only; stderr goes to err_file
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A spec whose three claims all come out as written (checked by hand): seer needs the eye that blind lacks,
// so `blind <=0 seer` holds, `seer <=0 blind` is refuted, and `+ eye` is its least addition.
inline constexpr const char* seer_and_blind = R"(resource motor : effector;
resource eye : sensor;
robot Full has motor, eye;
robot Blind has motor;
skill push uses motor;
skill look uses eye;
protocol seer { agent a : Full runs push | look; }
protocol blind { agent b : Blind runs push; }
claim blind <=0 seer;
claim not seer <=0 blind;
claim seer <=0 blind + eye minimal;
)";

// A fresh directory per test, removed afterwards.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() / ("iinv-cli-" + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

  // `launcher` goes before the binary (mpiexec -n 2, say).
  RunResult iinv(const std::string& args, const std::string& launcher = "") {
    const std::filesystem::path err_file = dir_ / ".stderr";
    const std::string command =
        "cd '" + dir_.string() + "' && " + launcher + " '" IINV_BINARY "' " + args + " 2>'" + err_file.string() + "'";
    RunResult r;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = slurp(err_file);
    return r;
  }

  std::filesystem::path dir_;
};

}  // namespace iinv::test_support
