// The server's twin (the ode simulator) against the recordings of the official server in
// tests/data/server-recordings: what it must match on each (recording_fidelity.hpp), without the
// server. The recordings are remade by that folder's record.sh when a recorded behaviour changes.
#include <gtest/gtest.h>

#include "plugin_registry.hpp"
#include "recording_fidelity.hpp"
#include "run_command.hpp"

namespace skillforge::test {
namespace {

const std::string kRecordings = std::string(kSourceDir) + "/tests/data/server-recordings";

std::optional<Value> simulatorNamed(const char* name) {
  Value group = Value::group();
  group.set("name", Value(name));
  return group;
}

TEST(ServerRecordings, EveryProbeKickAndWalkIsRecordedInATrainingOrAValidationSet) {
  const auto recordings = kernel::readServerRecordings(kRecordings);
  std::map<std::string, int> per_set;
  for (const auto& r : recordings) {
    ++per_set[r.set];
    EXPECT_GT(r.server.truth.size(), 50u) << r.name;  // every cycle of the experiment
    EXPECT_TRUE(r.server.data.failure.empty()) << r.name << ": " << r.server.data.failure;
  }
  EXPECT_GE(per_set["training"], 10);
  EXPECT_GE(per_set["validation"], 15);  // the probes held back, and every shipped kick and walk
}

TEST(ServerRecordings, TheTwinHoldsOnEveryValidationRecording) {
#ifndef SKILLFORGE_HAVE_ODE_PLUGIN
  GTEST_SKIP() << "the ode simulator is not built (apt install libode-dev)";
#endif
  kernel::PluginRegistry registry({std::filesystem::path(kPluginDir)});
  std::vector<kernel::ServerRecording> validation;
  for (auto& r : kernel::readServerRecordings(kRecordings))
    if (r.set == "validation") validation.push_back(std::move(r));
  const auto results = kernel::measureRecordings(validation, registry, simulatorNamed("ode"));
  ASSERT_EQ(results.size(), validation.size());
  for (const auto& r : results) {
    std::string misses;
    for (const auto& m : r.misses) misses += m + "; ";
    EXPECT_TRUE(r.misses.empty()) << r.name << ": " << misses;
    EXPECT_EQ(r.server.fell, r.simulated.fell) << r.name;
  }
}

TEST(ServerRecordings, ARecordingWithoutItsTraceIsOneLineNamingTheFile) {
  const auto dir = testDir();
  std::filesystem::create_directories(dir / "validation" / "broken");
  std::ofstream(dir / "validation" / "broken" / "run.cfg") << "name = \"x\";\n";
  try {
    kernel::readServerRecordings(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "validation" / "broken" / "server.csv").string() + ": cannot read the recording's trace");
  }
}

}  // namespace
}  // namespace skillforge::test
