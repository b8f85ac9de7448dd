// Every way a plugin file can be wrong: one line naming the file and what to do, exit 2,
// never a crash. And a plugin that breaks its contract at run time: exit 1, results kept.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "skillforge/version.hpp"

using namespace skillforge::test;
namespace fs = std::filesystem;

namespace {
const std::string kFixtures = std::string("SKILLFORGE_PLUGIN_PATH=") + kFixturePluginDir;

std::string config(const std::string& algorithm, const std::string& extra = "") {
  return extra + "problem = { function = \"sphere\"; dimension = 3; };\n"
                 "algorithm = { " + algorithm + " };\nbudget = { evaluations = 20; };\n";
}
}  // namespace

class BadPlugin : public ::testing::Test {
 protected:
  fs::path dir = testDir();
  std::string cfg(const std::string& text) { return writeConfig(dir, "run.cfg", text); }
};

TEST_F(BadPlugin, UnknownNameListsTheOnesThatExist) {
  const auto r = runSkillforge("check " + cfg(config("name = \"randm\";")));
  expectOneLineError(r, 2, {"run.cfg:2: unknown optimizer 'randm'", "did you mean 'random'?", "available: cmaes, de, ga, hc, hcr, ", "random, sa, tabu; searched"});
}

TEST_F(BadPlugin, MissingFile) {
  const auto r = runSkillforge("check " + cfg(config("name = \"x\";", "plugins = [\"no/such/plugin.so\"];\n")));
  expectOneLineError(r, 2, {"run.cfg:1:", "no/such/plugin.so: plugin file not found"});
}

TEST_F(BadPlugin, NotASharedObject) {
  std::ofstream(dir / "text.so") << "this is text, not ELF\n";
  const auto r = runSkillforge("check " + cfg(config("name = \"x\";", "plugins = [\"text.so\"];\n")));
  expectOneLineError(r, 2, {"text.so: not a shared object", "skillforge_add_plugin"});
}

TEST_F(BadPlugin, AnExecutableIsRefused) {
  // Debian builds executables as PIE, which are ELF shared objects: it is the missing entry
  // points that give it away.
  fs::copy_file("/bin/true", dir / "true.so");
  const auto r = runSkillforge("check " + cfg(config("name = \"x\";", "plugins = [\"true.so\"];\n")));
  expectOneLineError(r, 2, {"true.so: not a SkillForge plugin"});
}

TEST_F(BadPlugin, AnObjectFileIsNotASharedObject) {
  const std::string source = (dir / "f.cpp").string(), object = (dir / "f.so").string();
  std::ofstream(source) << "int f() { return 1; }\n";
  ASSERT_EQ(std::system(("c++ -c -o '" + object + "' '" + source + "'").c_str()), 0);
  const auto r = runSkillforge("check " + cfg(config("name = \"x\";", "plugins = [\"f.so\"];\n")));
  expectOneLineError(r, 2, {"f.so: not a shared object (an ELF executable or object file)"});
}

TEST_F(BadPlugin, MissingEntryPoints) {
  const auto r = runSkillforge("check " + cfg(config("name = \"not_a_plugin\";")), kFixtures);
  expectOneLineError(r, 2, {"skillforge_optimizer_not_a_plugin.so: not a SkillForge plugin",
                            "exports no skillforge_abi_" SKILLFORGE_STRINGIFY(SKILLFORGE_ABI_VERSION)});
}

TEST_F(BadPlugin, UnresolvedSymbolIsAnErrorNotAnAbort) {
  const auto r = runSkillforge("optimize " + cfg(config("name = \"unresolved\";")) + " --out " +
                                   (dir / "run").string(), kFixtures);
  expectOneLineError(r, 2, {"skillforge_optimizer_unresolved.so: cannot be loaded",
                            "undefined symbol: function_that_does_not_exist"});
}

TEST_F(BadPlugin, AnotherSdkAbiIsRefusedBeforeItsCodeRuns) {
  // The fixture's functions abort: reaching any of them would end the process with SIGABRT.
  const auto r = runSkillforge("check " + cfg(config("name = \"other_abi\";")), kFixtures);
  expectOneLineError(r, 2, {"skillforge_optimizer_other_abi.so: built against SkillForge SDK ABI 999",
                            "this kernel has ABI " SKILLFORGE_STRINGIFY(SKILLFORGE_ABI_VERSION), "rebuild the plugin"});
}

TEST_F(BadPlugin, AnotherStandardLibraryIsRefusedBeforeItsInfoRuns) {
  const auto r = runSkillforge("check " + cfg(config("name = \"other_compiler\";")), kFixtures);
  expectOneLineError(r, 2, {"built for x86_64/libc++", "same compiler and C++ standard library"});
}

TEST_F(BadPlugin, AStrippedPluginStillLoads) {
  fs::copy_file(fs::path(kPluginDir) / "skillforge_optimizer_random.so", dir / "skillforge_optimizer_random.so");
  ASSERT_EQ(std::system(("strip --strip-all '" + (dir / "skillforge_optimizer_random.so").string() + "'").c_str()), 0);
  const auto r = runSkillforge("check " + cfg(config("name = \"random\";", "plugins = [\"skillforge_optimizer_random.so\"];\n")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(BadPlugin, SettingTheFactoryRefusesIsBadInput) {
  const auto r = runSkillforge("check " + cfg(config("name = \"misbehaving\"; mode = \"bad_setting\";")), kFixtures);
  expectOneLineError(r, 2, {"optimizer 'misbehaving':", "run.cfg:2: mode 'bad_setting' is refused on purpose"});
}

TEST_F(BadPlugin, AnExceptionAtRunTimeNamesThePluginAndKeepsTheResults) {
  const fs::path run = dir / "run";
  const auto r = runSkillforge("optimize " + cfg(config("name = \"misbehaving\"; mode = \"throw\";")) +
                                   " --out " + run.string(), kFixtures);
  expectOneLineError(r, 1, {"optimizer 'misbehaving' failed in ask(): deliberate failure"});
  const auto summary = nlohmann::json::parse(readFile(run / "summary.json"));
  EXPECT_EQ(summary.at("evaluations"), 3);
  EXPECT_NE(summary.at("stop_reason").get<std::string>().find("failed: optimizer 'misbehaving'"), std::string::npos);
  const std::string csv = readFile(run / "log.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header + 3 evaluations
}

TEST_F(BadPlugin, ACandidateOfTheWrongSizeIsCaught) {
  const auto r = runSkillforge("optimize " + cfg(config("name = \"misbehaving\"; mode = \"wrong_size\";")) +
                                   " --out " + (dir / "run").string(), kFixtures);
  expectOneLineError(r, 1, {"optimizer 'misbehaving': ask() returned a candidate of 1 values for a problem of 3"});
}

TEST_F(BadPlugin, ACandidateOutsideTheBoundsIsCaught) {
  const auto r = runSkillforge("optimize " + cfg(config("name = \"misbehaving\"; mode = \"out_of_bounds\";")) +
                                   " --out " + (dir / "run").string(), kFixtures);
  expectOneLineError(r, 1, {"optimizer 'misbehaving': ask() returned 1005 for 'x0', outside its bounds [-5, 5]"});
}
