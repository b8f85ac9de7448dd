#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_expect.hpp"

using namespace skillforge::test;
namespace fs = std::filesystem;

class OptimizeCommand : public ::testing::Test {
 protected:
  fs::path dir = testDir();
  std::string config = writeConfig(dir, "run.cfg",
                                   "name = \"sphere-test\";\nseed = 5;\n"
                                   "problem = { function = \"sphere\"; dimension = 4; shift = true; start = 4.5; noiseSigma = 0.01; };\n"
                                   "algorithm = { name = \"random\"; batch = 7; };\n"
                                   "budget = { evaluations = 200; };\n");
  CommandResult optimize(const std::string& out, const std::string& extra = "") {
    return runSkillforge("optimize " + config + " --out " + (dir / out).string() + " " + extra);
  }
};

TEST_F(OptimizeCommand, WritesARunDirectoryWithTheSummary) {
  const auto r = optimize("run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("run directory: " + (dir / "run").string()), std::string::npos) << r.out;
  const auto summary = nlohmann::json::parse(readFile(dir / "run" / "summary.json"));
  EXPECT_EQ(summary.at("algorithm").at("name"), "random");
  EXPECT_EQ(summary.at("seed"), 5);
  EXPECT_EQ(summary.at("evaluations"), 200);  // counted exactly, though 200 is no multiple of 7
  EXPECT_EQ(summary.at("stop_reason"), "evaluation budget spent");
  const auto& best = summary.at("best");
  EXPECT_LT(best.at("fitness").get<double>(), 0.0);
  EXPECT_EQ(best.at("parameters").size(), 4u);
  EXPECT_EQ(best.at("parameters").begin().key(), "x0");
  // Random search over 200 points does better than a start in a corner of the box.
  const std::string csv = readFile(dir / "run" / "log.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 201);
  const double start_f = std::stod(csv.substr(csv.find('\n') + 1).substr(4));  // "0,0,<fitness>"
  EXPECT_GT(best.at("fitness").get<double>(), start_f);
  EXPECT_NE(readFile(dir / "run" / "fitness.svg").find("best so far"), std::string::npos);
}

TEST_F(OptimizeCommand, TheSameSeedRepeatsExactly) {
  ASSERT_EQ(optimize("a").exit_code, 0);
  ASSERT_EQ(optimize("b").exit_code, 0);
  EXPECT_EQ(readFile(dir / "a" / "log.csv"), readFile(dir / "b" / "log.csv"));
  const auto a = nlohmann::json::parse(readFile(dir / "a" / "summary.json"));
  const auto b = nlohmann::json::parse(readFile(dir / "b" / "summary.json"));
  EXPECT_EQ(a.at("best"), b.at("best"));
}

TEST_F(OptimizeCommand, SeedOverrideChangesTheRun) {
  ASSERT_EQ(optimize("a").exit_code, 0);
  ASSERT_EQ(optimize("c", "--seed 6").exit_code, 0);
  const auto c = nlohmann::json::parse(readFile(dir / "c" / "summary.json"));
  EXPECT_EQ(c.at("seed"), 6);
  EXPECT_NE(readFile(dir / "a" / "log.csv"), readFile(dir / "c" / "log.csv"));
}

TEST_F(OptimizeCommand, NeverOverwritesAnEarlierRun) {
  ASSERT_EQ(optimize("run").exit_code, 0);
  const std::string before = readFile(dir / "run" / "log.csv");
  const auto r = optimize("run");
  expectOneLineError(r, 2, {"the run directory exists and is not empty"});
  EXPECT_EQ(readFile(dir / "run" / "log.csv"), before);
}

TEST_F(OptimizeCommand, DefaultRunDirectoryIsUnderOutput) {
  const std::string cfg = writeConfig(dir, "out.cfg",
                                      "name = \"n\"; output = \"" + (dir / "runs").string() + "\";\n"
                                      "problem = { function = \"ackley\"; };\nalgorithm = { name = \"random\"; };\n"
                                      "budget = { evaluations = 10; };\n");
  const auto r = runSkillforge("optimize " + cfg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::is_directory(dir / "runs" / "n"));
  const auto run = fs::directory_iterator(dir / "runs" / "n")->path();
  EXPECT_EQ(run.filename().string().rfind("seed1-", 0), 0u);
  EXPECT_TRUE(fs::exists(run / "summary.json"));
}

TEST_F(OptimizeCommand, TheShippedBenchmarkJobRuns) {
  const auto r = runSkillforge("optimize " + std::string(kSourceDir) + "/configs/benchmarks/rosenbrock4_random.cfg --out " +
                               (dir / "main").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "main" / "summary.json"));
}

// The README's main job, the thesis's side kick optimization with CMA-ES as shipped, cut to its
// first 200 candidates (x 10 experiments, about 15 s, 33 s beside a build: 300 took 57 s there,
// near the 60 s a test may take; the whole 1,500 take 2.5 minutes, which is bench/main_job.sh's,
// with the README's own claims). On the 50 fresh experiments of the validation: the objective
// (eq. 3.1) at least 1.5 times the hand-made kick's (2.3x measured), the kick longer (1.86 ->
// 2.13 m), faster and not falling.
TEST_F(OptimizeCommand, TheReadmesMainJobImprovesTheSideKick) {
  const auto r = runSkillforge("optimize " + std::string(kSourceDir) + "/configs/thesis/side_kick_cmaes.cfg --budget 200 --out " +
                               (dir / "main").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(readFile(dir / "main" / "summary.json"));
  EXPECT_EQ(summary["evaluations"], 200);
  EXPECT_GT(summary["best"]["fitness"].get<double>(), 1.5 * summary["initial_fitness"].get<double>());
  const auto& validated = summary["validation"];
  EXPECT_GE(validated["best"]["fitness"].get<double>(), 1.5 * validated["initial"]["fitness"].get<double>());
  const auto& start = validated["initial"]["behaviour"];
  const auto& best = validated["best"]["behaviour"];
  EXPECT_GT(best["ball_distance_m"].get<double>(), 1.05 * start["ball_distance_m"].get<double>());
  EXPECT_LT(best["behaviour_duration_s"].get<double>(), start["behaviour_duration_s"].get<double>());
  EXPECT_LE(best["fell_fraction"].get<double>(), 0.02);
  EXPECT_TRUE(fs::exists(dir / "main" / "best.xml"));
}

#ifdef SKILLFORGE_HAVE_PAGMO_PLUGIN
// A third-party library wrapped as a plugin: pagmo2's CMA-ES optimizes through the kernel, with
// parallel workers, and a seed repeats it.
TEST(OptimizeWithPagmo, CmaesThroughTheKernelFindsTheSphereOptimum) {
  const fs::path dir = testDir();
  const std::string config = writeConfig(dir, "pagmo.cfg",
                                         "name = \"sphere-pagmo\";\nseed = 2;\n"
                                         "problem = { function = \"sphere\"; dimension = 8; shift = true; };\n"
                                         "algorithm = { name = \"pagmo\"; pagmoAlgorithm = \"cmaes\"; };\n"
                                         "executor = { name = \"threads\"; threads = 2; };\n"
                                         "budget = { evaluations = 1200; };\n");
  const auto a = runSkillforge("optimize " + config + " --out " + (dir / "a").string());
  const auto b = runSkillforge("optimize " + config + " --out " + (dir / "b").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto summary = nlohmann::json::parse(readFile(dir / "a" / "summary.json"));
  EXPECT_EQ(summary.at("evaluations"), 1200);
  EXPECT_LT(summary.at("initial_fitness").get<double>(), -1.0);
  EXPECT_GT(summary.at("best").at("fitness").get<double>(), -1e-4);
  EXPECT_EQ(readFile(dir / "a" / "log.csv"), readFile(dir / "b" / "log.csv"));
}
#endif
