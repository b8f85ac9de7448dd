// Runs the real `skillforge` executable as a user would and captures what it says.
#pragma once

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_paths.hpp"

namespace skillforge::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::filesystem::path freshTempDir(const std::string& name) {
  const auto dir = std::filesystem::path(kTestTempDir) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A fresh folder for the running test alone: ctest runs tests as parallel processes, so no two
// tests may share one.
inline std::filesystem::path testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return freshTempDir(std::string(info->test_suite_name()) + "." + info->name());
}

// `env` is prepended to the command line ("SKILLFORGE_PLUGIN_PATH=/x").
// Safe to call from several threads at once (a test may run commands side by side).
inline CommandResult runSkillforge(const std::string& args, const std::string& env = "") {
  static std::atomic<int> counter = 0;
  const auto dir = std::filesystem::path(kTestTempDir) / "commands";
  std::filesystem::create_directories(dir);
  // ctest runs tests in parallel processes: the pid keeps their files apart, the counter a test's threads'.
  const std::string id = std::to_string(getpid()) + "-" + std::to_string(counter++);
  const auto out = dir / ("out" + id + ".txt");
  const auto err = dir / ("err" + id + ".txt");
  const std::string command = env + (env.empty() ? "" : " ") + "'" + kSkillforgeExe + "' " + args +
                              " > '" + out.string() + "' 2> '" + err.string() + "' < /dev/null";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readFile(out);
  result.err = readFile(err);
  return result;
}

inline std::string writeConfig(const std::filesystem::path& dir, const std::string& name,
                               const std::string& text) {
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

}  // namespace skillforge::test
