// The plugins a config gets without naming them, all from core/plugin_defaults.hpp, and the
// thesis's keys that choose or reach a plugin: numThread picks the executor, serverRestartTime
// goes to a simulator that takes it, objectiveScript and the thesis's objective names become
// objective plugins.
#include <gtest/gtest.h>

#include "core/config_file.hpp"
#include "core/plugin_defaults.hpp"
#include "core/plugin_selection.hpp"
#include "optimization/optimize_job.hpp"
#include "optimization/thesis_config.hpp"
#include "run_command.hpp"

using namespace skillforge;
using namespace skillforge::kernel;

class PluginDefaults : public ::testing::Test {
 protected:
  PluginRegistry registry{{std::filesystem::path(test::kPluginDir)}};
  std::filesystem::path dir = test::testDir();
  Settings thesisKeys(const std::string& text) {
    return readThesisKeys(readConfigFile(test::writeConfig(dir, "c.cfg", text)), registry, OptimizeJob::schema());
  }
};

TEST_F(PluginDefaults, AGroupWithoutANameSelectsTheKindsDefault) {
  for (PluginKind kind : {PluginKind::Simulator, PluginKind::Executor, PluginKind::SearchMethod}) {
    const SelectedPlugin selected = selectPlugin(registry, kind, Value::group());
    EXPECT_STREQ(selected.plugin->info().name, defaultPluginName(kind)) << toString(kind);
  }
  EXPECT_EQ(defaultPluginName(PluginKind::Optimizer), nullptr);
  EXPECT_THROW(selectPlugin(registry, PluginKind::Optimizer, Value::group()), InputError);
}

TEST_F(PluginDefaults, NumThreadChoosesTheExecutor) {
  const Settings one = thesisKeys("numThread = 1;\n");
  EXPECT_EQ(one.at("executor").text("name"), defaultPluginName(PluginKind::Executor));
  EXPECT_EQ(one.at("executor").find("threads"), nullptr);
  const Settings three = thesisKeys("numThread = 3;\n");
  EXPECT_EQ(three.at("executor").text("name"), kThreadPoolExecutor);
  EXPECT_EQ(three.at("executor").integer("threads"), 3);
}

TEST_F(PluginDefaults, ServerRestartTimeGoesOnlyToASimulatorThatTakesIt) {
  const Settings server = thesisKeys("serverRestartTime = 60.0;\nsimulator = { name = \"simspark\"; };\n");
  ASSERT_NE(server.at("simulator").find("serverRestartTime"), nullptr);
  EXPECT_DOUBLE_EQ(server.at("simulator").real("serverRestartTime"), 60.0);
  for (const char* simulator : {"simulator = { name = \"simbody\"; };\n", "simulator = { mode = \"fast\"; };\n"}) {
    const Settings embedded = thesisKeys(std::string("serverRestartTime = 60.0;\n") + simulator);
    EXPECT_EQ(embedded.at("simulator").find("serverRestartTime"), nullptr) << simulator;
    EXPECT_EQ(embedded.find("serverRestartTime"), nullptr) << simulator;
  }
}

TEST_F(PluginDefaults, TheThesisObjectiveKeysSelectObjectivePlugins) {
  const Settings script = thesisKeys("objectiveScript = \"f.lua\";\n");
  EXPECT_EQ(script.at("objective").text("name"), kScriptObjective);
  EXPECT_EQ(script.at("objective").text(kScriptObjectiveKey), "f.lua");
  EXPECT_EQ(script.at("objective").at(kScriptObjectiveKey).where.line, 1);  // messages name the thesis key's line
  EXPECT_EQ(script.find("objectiveScript"), nullptr);

  const Settings side = thesisKeys("objective = \"sideKick\";\nobjectiveTarget = 5.0;\n");
  EXPECT_EQ(side.at("objective").text("name"), "side_kick");
  EXPECT_EQ(side.at("objective").find("target"), nullptr);  // side_kick takes none: ignored, as the thesis did
  EXPECT_EQ(side.find("objectiveTarget"), nullptr);

  const Settings distance = thesisKeys("objective = \"distanceKick\";\nobjectiveTarget = 5.0;\n");
  EXPECT_EQ(distance.at("objective").text("name"), "distance_kick");
  EXPECT_DOUBLE_EQ(distance.at("objective").real("target"), 5.0);

  EXPECT_THROW(thesisKeys("objectiveScript = \"f.lua\";\nobjective = \"side_kick\";\n"), InputError);
}

TEST_F(PluginDefaults, TheThesisChangeRangesAskForTheThesisAlgorithm) {
  const Settings thesis = thesisKeys("algorithm = \"hcr\";\nminChange = -5.0;\nmaxChange = 5.0;\n");
  EXPECT_TRUE(thesis.at("algorithm").flag("thesis"));
  EXPECT_EQ(thesis.at("algorithm").at("thesis").where.line, 2);  // the key that asked for it
  EXPECT_DOUBLE_EQ(thesis.at("algorithm").real("minChange"), -5.0);
  // Without them, or in the algorithm's own group, the plugin's defaults (scaled, adaptive steps).
  EXPECT_EQ(thesisKeys("algorithm = \"hcr\";\n").at("algorithm").find("thesis"), nullptr);
  EXPECT_EQ(thesisKeys("algorithm = { name = \"hcr\"; minChange = -1.0; };\n").at("algorithm").find("thesis"), nullptr);
  // A config that says which it wants keeps it.
  EXPECT_FALSE(thesisKeys("algorithm = { name = \"hcr\"; thesis = false; };\nminChange = -5.0;\n")
                   .at("algorithm").flag("thesis"));
  // An algorithm without a thesis form (de) takes none.
  EXPECT_EQ(thesisKeys("algorithm = \"random\";\nbatch = 3;\n").at("algorithm").find("thesis"), nullptr);
}
