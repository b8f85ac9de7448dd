#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

using namespace skillforge::test;

TEST(PluginsCommand, ListsTheRandomOptimizerWithItsDescription) {
  const auto r = runSkillforge("plugins");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("optimizer:"), std::string::npos);
  EXPECT_NE(r.out.find("random 1.0.0  Uniform random search within the bounds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("skillforge_optimizer_random.so"), std::string::npos);
  EXPECT_NE(r.out.find("serial"), std::string::npos);
}

TEST(PluginsCommand, JsonIsValidAndDescribesSettings) {
  const auto r = runSkillforge("plugins --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);  // throws (fails the test) if not JSON
  bool found = false;
  for (const auto& p : json.at("plugins")) {
    if (p.at("name") != "random") continue;
    found = true;
    EXPECT_EQ(p.at("kind"), "optimizer");
    EXPECT_EQ(p.at("version"), "1.0.0");
    EXPECT_FALSE(p.at("description").get<std::string>().empty());
    EXPECT_NE(p.at("file").get<std::string>().find("skillforge_optimizer_random.so"), std::string::npos);
    ASSERT_FALSE(p.at("settings").empty());
    EXPECT_EQ(p.at("settings")[0].at("key"), "batch");
    EXPECT_EQ(p.at("settings")[0].at("default"), 10);
  }
  EXPECT_TRUE(found) << r.out;
  EXPECT_TRUE(json.at("failures").empty());
}

TEST(PluginsCommand, FilesThatFailAreListedWithWhyAndAreNotFatal) {
  const auto r = runSkillforge("plugins --json", std::string("SKILLFORGE_PLUGIN_PATH=") + kFixturePluginDir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  std::string reasons;
  for (const auto& f : json.at("failures")) reasons += f.at("reason").get<std::string>() + "\n";
  EXPECT_NE(reasons.find("built against SkillForge SDK ABI 999"), std::string::npos) << reasons;
  EXPECT_NE(reasons.find("undefined symbol: function_that_does_not_exist"), std::string::npos) << reasons;
  EXPECT_NE(reasons.find("not a SkillForge plugin"), std::string::npos) << reasons;
  EXPECT_NE(reasons.find("built for x86_64/libc++"), std::string::npos) << reasons;
  bool listed_misbehaving = false, listed_random = false;
  for (const auto& p : json.at("plugins")) {
    listed_misbehaving = listed_misbehaving || p.at("name") == "misbehaving";
    listed_random = listed_random || p.at("name") == "random";
  }
  EXPECT_TRUE(listed_misbehaving);
  EXPECT_TRUE(listed_random);  // the kernel's own folder is still searched
}

TEST(Cli, HelpForTheProgramAndEverySubcommand) {
  for (const std::string args : {"--help", "plugins --help", "check --help", "optimize --help"}) {
    const auto r = runSkillforge(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << args << ": " << r.out;
  }
}

TEST(Cli, BadArgumentsExitTwo) {
  for (const std::string args : {"", "frobnicate", "optimize", "optimize a.cfg --seed notanumber"}) {
    const auto r = runSkillforge(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find("skillforge: error:"), std::string::npos) << args;
  }
}
