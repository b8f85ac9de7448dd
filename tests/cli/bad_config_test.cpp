// Bad configs: one line naming file:line and what is wrong, exit 2.
#include <fstream>

#include <gtest/gtest.h>

#include "cli_expect.hpp"

using namespace skillforge::test;

class BadConfig : public ::testing::Test {
 protected:
  std::filesystem::path dir = testDir();
  std::string cfg(const std::string& text) { return writeConfig(dir, "run.cfg", text); }
  const std::string good_rest =
      "problem = { function = \"sphere\"; dimension = 3; };\n"
      "algorithm = { name = \"random\"; };\n";
};

TEST_F(BadConfig, AGoodConfigChecksOk) {
  const auto r = runSkillforge("check " + cfg(good_rest));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("run.cfg: ok"), std::string::npos);
}

TEST_F(BadConfig, MissingFile) {
  const auto r = runSkillforge("check " + (dir / "absent.cfg").string());
  expectOneLineError(r, 2, {"absent.cfg: cannot read the config file"});
}

TEST_F(BadConfig, SyntaxErrorHasFileAndLine) {
  const auto r = runSkillforge("check " + cfg(good_rest + "budget = { evaluations = 10 }\nseed = ;\n"));
  expectOneLineError(r, 2, {"run.cfg:4: syntax error"});
}

TEST_F(BadConfig, WrongTypeOfAKernelSetting) {
  const auto r = runSkillforge("check " + cfg(good_rest + "seed = \"seven\";\n"));
  expectOneLineError(r, 2, {"run.cfg:3: 'seed' must be an integer, not a string"});
}

TEST_F(BadConfig, WrongTypeOfAPluginSetting) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; };\n"
                                              "algorithm = { name = \"random\"; batch = true; };\n"));
  expectOneLineError(r, 2, {"run.cfg:2: 'algorithm.batch' must be an integer, not a boolean"});
}

TEST_F(BadConfig, UnknownTopLevelKeySuggestsTheNearest) {
  const auto r = runSkillforge("check " + cfg(good_rest + "sed = 3;\n"));
  expectOneLineError(r, 2, {"run.cfg:3: unknown setting 'sed' for an optimize config; did you mean 'seed'?"});
}

TEST_F(BadConfig, UnknownPluginKeySuggestsTheNearest) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; };\n"
                                              "algorithm = { name = \"random\"; bacth = 4; };\n"));
  expectOneLineError(r, 2, {"run.cfg:2: unknown setting 'algorithm.bacth' for optimizer 'random'; did you mean 'batch'?"});
}

TEST_F(BadConfig, UnknownProblemKey) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; dimensions = 3; };\n"
                                              "algorithm = { name = \"random\"; };\n"));
  expectOneLineError(r, 2, {"run.cfg:1: unknown setting 'problem.dimensions'", "did you mean 'dimension'?"});
}

TEST_F(BadConfig, MissingRequiredGroup) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; };\n"));
  expectOneLineError(r, 2, {"an optimize config needs 'algorithm'"});
}

TEST_F(BadConfig, PluginGroupWithoutName) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; };\nalgorithm = { batch = 3; };\n"));
  expectOneLineError(r, 2, {"run.cfg:2: 'algorithm' needs name = \"...\""});
}

TEST_F(BadConfig, OutOfRangeNumber) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; dimension = 0; };\n"
                                              "algorithm = { name = \"random\"; };\n"));
  expectOneLineError(r, 2, {"run.cfg:1: 'problem.dimension' is 0, outside [1, 10000]"});
}

TEST_F(BadConfig, AScaleOutsideTheBoxsWidth) {
  for (const char* scale : {"0.0", "-0.1", "1.5"}) {
    const auto r = runSkillforge("check " + cfg(std::string("problem = { function = \"sphere\";\n scale = ") + scale +
                                                "; };\nalgorithm = { name = \"hcr\"; };\n"));
    expectOneLineError(r, 2, {"run.cfg:2: problem.scale = ", "must be in (0, 1]"});
  }
}

TEST_F(BadConfig, UnknownSettingOfAnOptimizerSuggestsTheNearest) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; };\n"
                                              "algorithm = { name = \"tabu\"; tabuRadus = 1.0; };\n"));
  expectOneLineError(r, 2, {"run.cfg:2: unknown setting 'algorithm.tabuRadus' for optimizer 'tabu'; did you mean 'tabuRadius'?"});
}

TEST_F(BadConfig, UnknownBenchmarkFunction) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"spere\"; };\nalgorithm = { name = \"random\"; };\n"));
  expectOneLineError(r, 2, {"run.cfg:1: unknown benchmark function 'spere'; did you mean 'sphere'?"});
}

TEST_F(BadConfig, UnlimitedBudgetIsRefused) {
  const auto r = runSkillforge("check " + cfg(good_rest + "budget = { evaluations = 0; };\n"));
  expectOneLineError(r, 2, {"the budget has no limit"});
}

// Accepted silently before (issue #24): each is now one line naming the culprit.
TEST_F(BadConfig, CmaesWithOneSamplePerGenerationIsRefused) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; dimension = 3; };\n"
                                              "algorithm = { name = \"cmaes\"; popSize = 1; };\n"));
  expectOneLineError(r, 2, {"run.cfg:2", "popSize = 1 is too small for CMA-ES"});
}

TEST_F(BadConfig, AnUnknownCmaesRestartRegimeIsRefused) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; dimension = 3; };\n"
                                              "algorithm = { name = \"cmaes\"; restartRegime = \"bipopp\"; };\n"));
  expectOneLineError(r, 2, {"run.cfg:2", "'restartRegime' must be \"bipop\", \"ipop\" or \"none\", not \"bipopp\""});
}

TEST_F(BadConfig, ASeedThatIsNoWholeNumberIsRefused) {
  const std::string config = cfg(good_rest);
  for (const char* seed : {"-1", "99999999999999999999999", "1.5"})
    expectOneLineError(runSkillforge("optimize " + config + " --seed " + seed + " --out " + (dir / "never").string()), 2,
                       {"--seed"});
  EXPECT_FALSE(std::filesystem::exists(dir / "never"));
  expectOneLineError(runSkillforge("optimize " + config + " --seed -1 --out " + (dir / "never").string()), 2,
                     {"--seed -1: a seed is a whole number from 0 to 18446744073709551615"});
}

TEST_F(BadConfig, AMisspeltCommandIsNamedWithTheNearest) {
  expectOneLineError(runSkillforge("optimise " + cfg(good_rest)), 2, {"unknown command 'optimise'; did you mean 'optimize'?"});
}

TEST_F(BadConfig, ABehaviourOfAnUnknownTypeNamesTheXmlFile) {
  std::ofstream(dir / "walk.xml") << "<?xml version=\"1.0\"?>\n<behavior name=\"W\" type=\"WalkBehavior\">\n</behavior>\n";
  const auto r = runSkillforge("run " + writeConfig(dir, "walk.cfg", "behaviour = { file = \"walk.xml\"; };\n"));
  expectOneLineError(r, 2, {"walk.xml:2: type=\"WalkBehavior\" names the skill model 'walk', which no skill plugin provides"});
}

TEST_F(BadConfig, AFlatKeyNearAnAlgorithmSettingIsNamedAsOne) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; dimension = 3; };\n"
                                              "algorithm = { name = \"cmaes\"; };\nsigma00 = 0.3;\n"));
  expectOneLineError(r, 2, {"run.cfg:3", "unknown setting 'sigma00'; did you mean 'sigma0' (a setting of the algorithm"});
}

TEST_F(BadConfig, AnAbbreviatedNestedKeyIsCompleted) {
  const auto r = runSkillforge("check " + cfg("problem = { function = \"sphere\"; dimension = 3; };\n"
                                              "algorithm = { name = \"cmaes\"; };\nbudget = { evaluat = 10; };\n"));
  expectOneLineError(r, 2, {"run.cfg:3", "'budget.evaluat'", "did you mean 'evaluations'?"});
}

TEST_F(BadConfig, AnAlgorithmThatIsNoNameOrAMissingOneIsSaidSo) {
  expectOneLineError(runSkillforge("check " + cfg("problem = { function = \"sphere\"; dimension = 3; };\nalgorithm = 5;\n")), 2,
                     {"run.cfg:2", "'algorithm' names an optimizer plugin"});
  expectOneLineError(runSkillforge("check " + cfg("problem = { function = \"sphere\"; dimension = 3; };\nsigma0 = 0.3;\n")), 2,
                     {"run.cfg:2", "unknown setting 'sigma0', and the config names no algorithm"});
}

TEST_F(BadConfig, ABoxTooWideToSearchIsRefusedAtItsLine) {
  expectOneLineError(runSkillforge("check " + cfg("problem = { function = \"sphere\"; dimension = 3;\n"
                                                  "  lower = -1e308; upper = 1e308; };\nalgorithm = \"random\";\n")), 2,
                     {"run.cfg:2", "too wide to search"});
}

TEST_F(BadConfig, AStringLeftOpenIsNamedAtItsOwnLine) {
  // libconfig gave up lines later, at no line at all ("syntax error").
  const auto r = runSkillforge("check " + cfg("# a comment with a \" in it\nname = \"x;\nseed = 1;\n" + good_rest));
  expectOneLineError(r, 2, {"run.cfg:2: a string is not closed"});
}
