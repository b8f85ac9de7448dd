// Experiments on the real Simbody plugin, set up from a config as a user writes one.
#pragma once

#include <memory>
#include <string>
#include <gtest/gtest.h>

#include "experiment/experiment_setup.hpp"
#include "optimization/run_job.hpp"
#include "run_command.hpp"

namespace skillforge::test {

inline std::string behaviourPath(const std::string& file) {
  return std::string(kSourceDir) + "/behaviors/" + file;
}

// A run config: `simulator` and `experiment` are the groups' bodies.
inline std::string experimentConfig(const std::string& behaviour_file, const std::string& experiment,
                                    const std::string& simulator = "mode = \"fast\";") {
  return "simulator = { name = \"simbody\"; " + simulator + " };\n"
         "behaviour = { file = \"" + behaviourPath(behaviour_file) + "\"; };\n"
         "experiment = { " + experiment + " };\n";
}

struct Experiments {
  kernel::PluginRegistry registry{{std::filesystem::path(kPluginDir)}};
  std::unique_ptr<kernel::RunJob> job;

  // The config's experiment, ready to run (or to make simulators from).
  const kernel::ExperimentSetup& load(const std::string& config_text, std::uint64_t seed = 1) {
    static int counter = 0;  // the test's folder is kept: it may hold the behaviour file
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto dir = std::filesystem::path(kTestTempDir) / (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::create_directories(dir);
    const std::string file = writeConfig(dir, "experiment" + std::to_string(counter++) + ".cfg", config_text);
    job = std::make_unique<kernel::RunJob>(file, registry, seed);
    return job->setup();
  }
  std::vector<skillforge::ExperimentOutcome> run(const std::string& config_text, std::uint64_t seed = 1,
                                                 const kernel::CycleObserver& observer = {}) {
    load(config_text, seed);
    return job->run(observer);
  }
  skillforge::ExperimentOutcome runOne(const std::string& config_text) {
    auto all = run(config_text);
    EXPECT_EQ(all.size(), 1u);
    return all.at(0);
  }
};

// The kicks as shipped, at the ball positions of configs/kicks.
inline const char* kForwardKickExperiment =
    "beamAgent = [0.0, 0.0, 0.0]; beamBall = [0.17, -0.055]; prepare = \"" SKILLFORGE_SOURCE_DIR
    "/behaviors/stand.xml\"; useGyroStabilization = true; waitAfter = 6.0;";
inline const char* kSideKickExperiment =
    "beamAgent = [0.0, 0.0, 0.0]; beamBall = [0.03, 0.16]; prepare = \"" SKILLFORGE_SOURCE_DIR
    "/behaviors/stand.xml\"; useGyroStabilization = true; waitAfter = 6.0;";

}  // namespace skillforge::test
