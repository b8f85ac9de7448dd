// The server's twin (the ode simulator) against the recordings of the official server in
// tests/data/server-recordings: what it must match on each (recording_fidelity.hpp), without the
// server. The recordings are remade by that folder's record.sh when a recorded behaviour changes.
#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/plugin_registry.hpp"
#include "run_command.hpp"
#include "tools/recording_fidelity.hpp"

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
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    if (r.misses.empty()) continue;
    std::string misses;
    for (const auto& m : r.misses) misses += (misses.empty() ? "" : "; ") + m;
    // Every recording holds, the walks too (docs/fidelity.md: 34 of 34). A walk of 20 cycles can
    // be chaotic: a micrometre in the first pose, finer than the server's print, can end it
    // elsewhere (docs/twin.md), which no model short of a bit-exact one predicts. So a walk that
    // misses is also run 24 times beamed a micrometre off, to say which it is: a walk that has
    // turned chaotic (the server's ending among the twin's; make it steadier, as FrontF and Back
    // were: docs/walking.md) or a twin that is wrong.
    std::string diagnosis;
    if (r.kind == kernel::RecordingKind::Walk) {
      const auto micro = writeConfig(testDir(), "micro_" + r.name + ".cfg", "simulator = { name = \"ode\"; beamNoise = 0.000001; };\n");
      const auto run = runSkillforge("run '" + validation[i].config.string() + "' --simulator '" + micro +
                                     "' --experiments 24 --json");
      ASSERT_LE(run.exit_code, 1) << run.err;
      bool fell_too = false;
      double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9, turn_lo = 1e9, turn_hi = -1e9;
      for (const nlohmann::json& e : nlohmann::json::parse(run.out)) {
        fell_too = fell_too || e["fell"].get<bool>() == r.server.fell;
        const double x = e["agent_displacement_m"]["x"].get<double>(), y = e["agent_displacement_m"]["y"].get<double>();
        const double turn = e["agent_turn_deg"].get<double>();
        x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x), y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
        turn_lo = std::min(turn_lo, turn), turn_hi = std::max(turn_hi, turn);
      }
      const Vec3 d = r.server.agent_displacement_m;
      const bool among = fell_too && d.x > x_lo - 0.1 && d.x < x_hi + 0.1 && d.y > y_lo - 0.1 && d.y < y_hi + 0.1 &&
                         r.server.agent_turn_deg > turn_lo - 15 && r.server.agent_turn_deg < turn_hi + 15;
      diagnosis = among ? " (the server's ending is among the twin's runs beamed a micrometre off: the walk is chaotic)"
                        : " (nor is the server's ending among the twin's runs beamed a micrometre off)";
    }
    ADD_FAILURE() << r.name << ": " << misses << diagnosis;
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
