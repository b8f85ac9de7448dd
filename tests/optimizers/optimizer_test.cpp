// Each optimizer plugin on analytic functions: it converges, it keeps its promises (elitism,
// tabu, the annealing acceptance rule), and a seed repeats it exactly.
#include <Eigen/Dense>

#include "core/config_file.hpp"
#include "core/plugin_selection.hpp"
#include "optimizer_fixture.hpp"
#include "skillforge/random.hpp"

namespace skillforge::test {
namespace {

struct Case {
  std::string name, settings;
  std::size_t budget;
  double reach;  // the sphere's best fitness must beat this (the start is -160)
  std::string variant = {};  // names the test when one plugin has several algorithms
};

// What ctest shows of a case: its plugin (and algorithm), not its bytes.
void PrintTo(const Case& c, std::ostream* out) { *out << c.name << (c.variant.empty() ? "" : ":" + c.variant); }

class EveryOptimizer : public ::testing::TestWithParam<Case> {};

TEST_P(EveryOptimizer, ConvergesOnASphereWithinItsBudget) {
  const Case& c = GetParam();
  OptimizerRun run(c.name, box(10, 5.0), c.settings);
  EXPECT_GT(run.run(sphere, c.budget), c.reach);
}

TEST_P(EveryOptimizer, StartsFromTheStartingPoint) {
  const Case& c = GetParam();
  OptimizerRun run(c.name, box(3, 2.5), c.settings);
  run.run(sphere, 1);
  ASSERT_FALSE(run.evaluated.empty());
  EXPECT_EQ(run.evaluated.front().first, ParameterVector(3, 2.5));
}

TEST_P(EveryOptimizer, StaysInsideTheBounds) {
  const Case& c = GetParam();
  OptimizerRun run(c.name, box(4, 0.9, 0.0, 1.0), c.settings);  // the optimum (1, ...) is on the edge
  run.run([](const ParameterVector& x) { return sphere(x) + 100 * x[0]; }, 400);
  for (const auto& [x, f] : run.evaluated)
    for (double v : x) ASSERT_TRUE(v >= 0.0 && v <= 1.0) << v;
}

TEST_P(EveryOptimizer, TheSameSeedRepeatsTheRunExactly) {
  const Case& c = GetParam();
  OptimizerRun a(c.name, box(5, 4.0), c.settings, 9), b(c.name, box(5, 4.0), c.settings, 9),
      other(c.name, box(5, 4.0), c.settings, 10);
  a.run(sphere, 300);
  b.run(sphere, 300);
  other.run(sphere, 300);
  EXPECT_EQ(a.evaluated, b.evaluated);
  // hc and NLopt's local algorithms (all but crs2_lm) draw nothing at random.
  const bool draws = c.name != "hc" && !(c.name == "nlopt" && c.variant != "crs2_lm");
  if (draws) EXPECT_NE(a.evaluated, other.evaluated);
}

TEST_P(EveryOptimizer, SurvivesFailedEvaluations) {
  const Case& c = GetParam();
  OptimizerRun run(c.name, box(4, 3.0), c.settings);
  int k = 0;  // every third evaluation fails (-inf), the first one too
  const double best = run.run([&](const ParameterVector& x) {
    return k++ % 3 == 0 ? -std::numeric_limits<double>::infinity() : sphere(x);
  }, 600);
  EXPECT_GT(best, -16.0);
}

std::vector<Case> everyOptimizer() {
  std::vector<Case> cases = {
      // At their defaults: steps from the space's scale (a tenth of the box here), adapted.
      {"hc", "", 2000, -1e-6},
      {"hcr", "", 3000, -1e-6},
      {"tabu", "", 3000, -1e-6},
      {"sa", "", 3000, -1e-4},
      {"ga", "", 3000, -0.1},
      {"cmaes", "", 3000, -1e-8},
      {"de", "", 3000, -1e-3},
      // The thesis's algorithms, as a config with the thesis's keys gets them.
      {"hc", "thesis = true; minChange = -1.0; maxChange = 1.0;", 2000, -1e-6, "thesis"},
      {"hcr", "thesis = true; minChange = -0.5; maxChange = 0.5;", 3000, -2.0, "thesis"},
      {"tabu", "thesis = true; minChange = -0.5; maxChange = 0.5;", 3000, -2.0, "thesis"},
      {"sa", "thesis = true; minChange = -0.5; maxChange = 0.5; temperature = 1.0; cool = 0.995;", 3000, -2.0, "thesis"},
      {"ga", "thesis = true; minChange = -1.0; maxChange = 1.0; popSize = 30; nElite = 2;", 6000, -1.0, "thesis"},
      {"cmaes", "thesis = true; minChange = -1.0; maxChange = 1.0;", 3000, -1e-8, "thesis"},
      // The 1/5th success rule closes in on the optimum where fixed ranges only hop around it.
      {"hcr", "thesis = true; minChange = -0.5; maxChange = 0.5; stepAdaptation = true;", 3000, -1e-6, "thesis_adaptive"},
      {"tabu", "thesis = true; minChange = -0.5; maxChange = 0.5; stepAdaptation = true;", 3000, -1e-6,
       "thesis_adaptive"},
      {"sa", "thesis = true; minChange = -0.5; maxChange = 0.5; temperature = 1.0; cool = 0.995; stepAdaptation = true;",
       3000, -1e-3, "thesis_adaptive"},
  };
#ifdef SKILLFORGE_HAVE_NLOPT_PLUGIN  // the NLopt bridge, built where NLopt is installed
  for (const auto& [algorithm, reach] : std::vector<std::pair<std::string, double>>{
           {"bobyqa", -1e-8}, {"sbplx", -1e-6}, {"neldermead", -1e-3}, {"cobyla", -1e-4}, {"crs2_lm", -1.0}})
    cases.push_back({"nlopt", "nloptAlgorithm = \"" + algorithm + "\";", 3000, reach, algorithm});
#endif
#ifdef SKILLFORGE_HAVE_PAGMO_PLUGIN  // the pagmo2 bridge, built where pagmo2 is installed
  struct PagmoCase {
    std::string algorithm;
    std::size_t budget;
    double reach;
  };
  const std::vector<PagmoCase> pagmo = {
      {"cmaes", 3000, -1e-5}, {"de", 3000, -1.0}, {"pso", 3000, -1.0}, {"sga", 3000, -20.0},
      {"sa_corana", 3000, -5.0}, {"xnes", 3000, -0.1},
  };
  for (const auto& [algorithm, budget, reach] : pagmo)
    cases.push_back({"pagmo", "pagmoAlgorithm = \"" + algorithm + "\";", budget, reach, algorithm});
#endif
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Plugins, EveryOptimizer, ::testing::ValuesIn(everyOptimizer()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name + (info.param.variant.empty() ? "" : "_" + info.param.variant);
                         });

#ifdef SKILLFORGE_HAVE_PAGMO_PLUGIN
TEST(PagmoBridge, RejectsAnUnknownAlgorithmNamingTheAvailableOnes) {
  try {
    OptimizerRun("pagmo", box(2, 0), "pagmoAlgorithm = \"cmaez\";");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("optimizer.cfg:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown pagmoAlgorithm 'cmaez'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cmaes, xnes, de"), std::string::npos) << e.what();
  }
}

TEST(PagmoBridge, RejectsAPopulationTooSmallForTheAlgorithm) {
  EXPECT_THROW(OptimizerRun("pagmo", box(2, 0), "pagmoAlgorithm = \"de\"; popSize = 3;"), InputError);
}

TEST(PagmoBridge, ItsFirstPopulationSpreadsAroundTheStartByTheScale) {
  SearchSpace space = box(3, 0.0, -10, 10);
  for (auto& p : space) p.scale = 0.01;
  OptimizerRun near("pagmo", space, "pagmoAlgorithm = \"de\";"), anywhere("pagmo", space, "pagmoAlgorithm = \"de\"; sigma0 = 0.0;");
  near.run(sphere, 20);  // the first population: the start and 19 around it
  anywhere.run(sphere, 20);
  double widest_near = 0, widest_anywhere = 0;
  for (std::size_t k = 0; k < 20; ++k)
    for (std::size_t i = 0; i < 3; ++i) {
      widest_near = std::max(widest_near, std::abs(near.evaluated[k].first[i]));
      widest_anywhere = std::max(widest_anywhere, std::abs(anywhere.evaluated[k].first[i]));
    }
  EXPECT_LT(widest_near, 0.06);      // within 6 sigma of the start
  EXPECT_GT(widest_anywhere, 1.0);   // pagmo's own: uniform in [-10, 10]
}

TEST(PagmoBridge, CanBeDroppedMidRunWhilePagmoWaitsForAFitness) {
  OptimizerRun run("pagmo", box(4, 1.0), "pagmoAlgorithm = \"pso\";");
  run.optimizer->ask();  // pagmo's thread now waits for this point's fitness
  run.optimizer.reset();  // must return: the wait is cancelled and pagmo's thread joined
  SUCCEED();
}
#endif

#ifdef SKILLFORGE_HAVE_NLOPT_PLUGIN
TEST(NloptBridge, RejectsAnUnknownAlgorithmNamingTheAvailableOnes) {
  try {
    OptimizerRun("nlopt", box(2, 0), "nloptAlgorithm = \"bobyqua\";");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown nloptAlgorithm 'bobyqua' (available: bobyqa, cobyla"), std::string::npos)
        << e.what();
  }
}

TEST(NloptBridge, CanBeDroppedMidRunWhileNloptWaitsForAValue) {
  OptimizerRun run("nlopt", box(4, 1.0), "");
  run.optimizer->ask();   // NLopt's thread now waits for this point's value
  run.optimizer.reset();  // must return: the wait is cancelled and NLopt's thread joined
  SUCCEED();
}

TEST(NloptBridge, ItsFirstStepIsTheScale) {
  // BOBYQA's first points after the start move one coordinate by its initial step: sigma0 x scale.
  SearchSpace space = box(3, 0.0, -10, 10);
  for (auto& p : space) p.scale = 0.25;
  OptimizerRun run("nlopt", space, "sigma0 = 2.0;");  // not the default
  run.run(sphere, 4);
  ASSERT_EQ(run.evaluated.size(), 4u);
  for (std::size_t k = 1; k < 4; ++k) {
    double moved = 0;
    for (double v : run.evaluated[k].first) moved += std::abs(v);
    EXPECT_NEAR(moved, 0.5, 1e-12) << k;
  }
}
#endif

// The start is lucky once: its first evaluation says 100, every later one the truth (with a
// trace of noise, so no value repeats and re-evaluating goes on, as under real noise). A search
// that trusts that value never moves; re-evaluating wears the luck down and the search goes on.
class LuckyStart : public ::testing::TestWithParam<std::string> {};

TEST_P(LuckyStart, ReevaluatingTheCurrentSolutionWearsDownALuckyValue) {
  for (const bool reevaluate : {false, true}) {
    // The thesis's fixed neighbourhood: the adaptive one's 1/5th rule shrinks its step against
    // a lucky value until no neighbour can beat the worn-down mean (a limit of the defaults).
    OptimizerRun run(GetParam(), box(4, 3.0), std::string("thesis = true; minChange = -0.5; maxChange = 0.5; ") +
                                                  (reevaluate ? "reevaluate = 3;" : ""));
    int k = 0;
    run.run([&](const ParameterVector& x) { return k++ == 0 ? 100.0 : sphere(x) + 1e-9 * (k % 7); }, 600);
    double last = -std::numeric_limits<double>::infinity();  // where the search is: the best of its last 50
    for (std::size_t e = run.evaluated.size() - 50; e < run.evaluated.size(); ++e)
      last = std::max(last, sphere(run.evaluated[e].first));  // the start is at -16, the optimum at 0
    if (reevaluate)
      EXPECT_GT(last, -1.0) << GetParam() << " did not get past the lucky start";
    else if (GetParam() != "sa")  // sa may still accept a worse move; the others are stuck for good
      EXPECT_LT(last, -8.0) << GetParam() << " left a start it believes is 100";
  }
}

TEST(Reevaluation, ADeterministicObjectiveIsReevaluatedOnlyOnce) {
  for (const std::string algorithm : {"hcr", "tabu"}) {  // sa would leave the start: moves of equal fitness pass
  OptimizerRun run(algorithm, box(3, 2.0), "minChange = -0.5; maxChange = 0.5; reevaluate = 2;");
  const ParameterVector start(3, 2.0);
  run.run([](const ParameterVector&) { return -1.0; }, 300);  // nothing ever improves: the start stays current
  const auto repeats = std::count_if(run.evaluated.begin(), run.evaluated.end(),
                                     [&](const auto& e) { return e.first == start; });
  EXPECT_EQ(repeats, 2) << algorithm;  // the first evaluation and one re-evaluation that repeated the value
  }
}

INSTANTIATE_TEST_SUITE_P(LocalSearch, LuckyStart, ::testing::Values("hcr", "tabu", "sa"));

TEST(GeneticAlgorithm, ElitismKeepsTheBest) {
  OptimizerRun run("ga", box(6, 4.0), "popSize = 10; nElite = 1; minChange = -1.0; maxChange = 1.0;");
  double best = -std::numeric_limits<double>::infinity();
  for (int generation = 0; generation < 30; ++generation) {
    const auto batch = run.optimizer->ask();
    if (generation > 0) EXPECT_EQ(batch.size(), 9u);  // popSize - nElite new children
    std::vector<double> f;
    for (const auto& x : batch) f.push_back(sphere(x));
    run.optimizer->tell(batch, f);
    for (double v : f) best = std::max(best, v);
    // The population's best is the best ever seen: the elite is never lost.
    const std::string status = run.optimizer->status();
    EXPECT_DOUBLE_EQ(std::stod(status.substr(status.find("best=") + 5)), best) << status;
  }
}

TEST(GeneticAlgorithm, RejectsMoreElitesThanItsPopulation) {
  EXPECT_THROW(OptimizerRun("ga", box(2, 0), "popSize = 4; nElite = 4;"), InputError);
  EXPECT_THROW(OptimizerRun("ga", box(2, 0), "popSize = 1;"), InputError);
}

TEST(SimulatedAnnealing, RejectsANegativeTemperature) {
  EXPECT_THROW(OptimizerRun("sa", box(2, 0), "temperature = -1.0;"), InputError);
}

// The share of moves accepted when every move is worse than the current solution by `worse`.
double acceptedShare(const std::string& settings, double worse) {
  OptimizerRun run("sa", box(1, 0.0), settings + " cool = 1.0; saRestart = 100000000; reevaluate = 0;");
  const auto start = run.optimizer->ask();
  run.optimizer->tell(start, {0.0});
  int accepted = 0;
  const int trials = 20000;
  double current_fitness = 0;
  for (int t = 0; t < trials; ++t) {
    const auto batch = run.optimizer->ask();
    // We learn whether the move was accepted from the current fitness the status reports.
    const double f = current_fitness - worse;
    run.optimizer->tell(batch, {f});
    const std::string status = run.optimizer->status();
    const double now = std::stod(status.substr(status.find("current=") + 8));
    if (now == f) ++accepted;
    current_fitness = now;
  }
  return static_cast<double>(accepted) / trials;
}

TEST(SimulatedAnnealing, AcceptsAWorseMoveWithProbabilityExpDeltaOverT) {
  // Every move is worse by exactly 1; with T = 1 (fitness units) it is accepted with probability e^-1.
  EXPECT_NEAR(acceptedShare("thesis = true; temperature = 1.0;", 1.0), std::exp(-1.0), 0.015);
}

TEST(SimulatedAnnealing, ItsDefaultTemperatureIsRelativeToTheFitnessSpread) {
  // Every move is worse by the same D: the observed spread is D, so T = D and the share is e^-1
  // whatever D's scale; the thesis's T = 1 in fitness units accepts nothing of D = 1000.
  for (const double worse : {1e-3, 1.0, 1e3})
    EXPECT_NEAR(acceptedShare("relativeTemperature = 1.0;", worse), std::exp(-1.0), 0.015) << worse;
  EXPECT_LT(acceptedShare("thesis = true; temperature = 1.0;", 1e3), 1e-3);
}

// Noisy shifted Rosenbrock in 60 dimensions, as bench/optimizers' cell where sa lost to random
// search: the noise's sd is 28% of f at the start, more than any one step gains. A user takes a
// run's best observed point; a search that takes the noise for progress wanders uphill and its
// luckiest value lies on a worse point than the start as often as not (sa's did in 11 of these
// 20 runs before it measured the noise; now in 4).
TEST(SimulatedAnnealing, UnderNoiseItDoesNotEndWorseThanItsStart) {
  const std::size_t n = 60;
  skillforge::Random shift_random(7);
  ParameterVector optimum(n);
  for (double& c : optimum) c = shift_random.uniform(-2, 2);
  auto rosenbrock = [&](const ParameterVector& x) {
    double f = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double a = x[i] - optimum[i] + 1, b = x[i + 1] - optimum[i + 1] + 1;
      f += 100 * (b - a * a) * (b - a * a) + (1 - a) * (1 - a);
    }
    return f;
  };
  const double at_start = rosenbrock(ParameterVector(n, 0.0)), sigma = at_start / 3.6;
  int better = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    OptimizerRun run("sa", box(n, 0.0, -5, 5), "", seed);
    skillforge::Random noise(seed * 31 + 5);
    double best_observed = std::numeric_limits<double>::infinity(), true_at_best = 0;
    run.run([&](const ParameterVector& x) {
      const double f = rosenbrock(x), observed = f + noise.normal(0, sigma);
      if (observed < best_observed) {
        best_observed = observed;
        true_at_best = f;
      }
      return -observed;
    }, 2500);
    if (true_at_best < at_start) ++better;
  }
  EXPECT_GE(better, 13);  // a coin would give 10; measured: 16
}

TEST(SimulatedAnnealing, ItsNoiseMarginLeavesADeterministicRunAsItWas) {
  // A deterministic objective is seen to be one by its first re-evaluation: the measured noise is
  // 0, and the margin (in units of it) changes no step of the run.
  OptimizerRun none("sa", box(10, 3.0), "noiseMargin = 0.0;"), wide("sa", box(10, 3.0), "noiseMargin = 5.0;");
  none.run(sphere, 1000);
  wide.run(sphere, 1000);
  EXPECT_EQ(none.evaluated, wide.evaluated);
}

TEST(TabuSearch, NeverRetriesASolutionLikeOneItTried) {
  // One parameter, neighbours anywhere in [0, 4], its step 2: with a threshold of 0.05 no two
  // tried solutions may lie within 0.1 of each other (12 of them leave plenty of room).
  OptimizerRun run("tabu", box(1, 2.0, 0.0, 4.0), "thesis = true; minChange = -2.0; maxChange = 2.0; threshold = 0.05;");
  run.run([](const ParameterVector&) { return 0.0; }, 12);  // flat: it never moves
  for (std::size_t i = 0; i < run.evaluated.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(std::abs(run.evaluated[i].first[0] - run.evaluated[j].first[0]), 0.1) << i << " " << j;
}

TEST(TabuSearch, TheThesisSumTestIsAvailable) {
  OptimizerRun run("tabu", box(2, 0.0), "thesis = true; similarity = \"sum\"; threshold = 0.5;");
  EXPECT_GT(run.run(sphere, 200), -2.0);
  EXPECT_THROW(OptimizerRun("tabu", box(2, 0.0), "similarity = \"cosine\";"), InputError);
}

TEST(TabuSearch, DiffersFromHcrInHighDimensions) {
  // At their defaults, in 20 dimensions: the tabu test fires (a neighbour too near a tried point
  // is drawn again), so the runs differ; the thesis's tests never fire there, and tabu was hcr.
  OptimizerRun tabu("tabu", box(20, 5.0), ""), hcr("hcr", box(20, 5.0), "");
  tabu.run(sphere, 300);
  hcr.run(sphere, 300);
  EXPECT_NE(tabu.evaluated, hcr.evaluated);
  const std::string status = tabu.optimizer->status();
  EXPECT_GT(std::stoll(status.substr(status.find("rejected=") + 9)), 0) << status;
  OptimizerRun thesis_tabu("tabu", box(20, 5.0), "thesis = true;"), thesis_hcr("hcr", box(20, 5.0), "thesis = true;");
  thesis_tabu.run(sphere, 300);
  thesis_hcr.run(sphere, 300);
  EXPECT_EQ(thesis_tabu.evaluated, thesis_hcr.evaluated);  // why the default changed
}

TEST(Optimizers, StepsFollowTheSpacesScale) {
  // The same problem in two units (x and 1000 x, scale and bounds alike): an optimizer at its
  // defaults makes the same run, scaled, because its steps are the space's scale.
  for (const std::string algorithm : {"hcr", "tabu", "sa", "ga", "cmaes", "de", "hc"}) {
    SearchSpace small = box(5, 2.0, -5, 5), large = box(5, 2000.0, -5000, 5000);
    for (auto& p : small) p.scale = 0.5;
    for (auto& p : large) p.scale = 500;
    OptimizerRun a(algorithm, small, ""), b(algorithm, large, "");
    a.run(sphere, 200);
    b.run([](const ParameterVector& x) {
      ParameterVector y = x;
      for (double& v : y) v /= 1000;
      return sphere(y);
    }, 200);
    ASSERT_EQ(a.evaluated.size(), b.evaluated.size()) << algorithm;
    for (std::size_t k = 0; k < a.evaluated.size(); ++k)
      for (std::size_t i = 0; i < 5; ++i)
        ASSERT_NEAR(a.evaluated[k].first[i] * 1000, b.evaluated[k].first[i], 1e-6) << algorithm << " " << k;
  }
}

TEST(Cmaes, SolvesARotatedIllConditionedEllipsoid) {
  const int n = 8;
  Eigen::MatrixXd rotation = Eigen::MatrixXd::Random(n, n);
  rotation = Eigen::HouseholderQR<Eigen::MatrixXd>(rotation).householderQ();
  auto ellipsoid = [&](const ParameterVector& x) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = x[std::size_t(i)] - 1.0;
    const Eigen::VectorXd r = rotation * v;
    double f = 0;
    for (int i = 0; i < n; ++i) f += std::pow(1e4, double(i) / (n - 1)) * r[i] * r[i];  // condition 1e4
    return -f;
  };
  OptimizerRun run("cmaes", box(n, 3.0), "minChange = -1.0; maxChange = 1.0;");
  EXPECT_GT(run.run(ellipsoid, 8000), -1e-8);
}


double rastrigin(const ParameterVector& x) {  // optimum 0 at x = 1, a local minimum at every other integer point
  double f = 0;
  for (double v : x) f += (v - 1) * (v - 1) - 10 * std::cos(2 * M_PI * (v - 1)) + 10;
  return -f;
}

// What a status line says after `key=`.
double statusValue(const Optimizer& optimizer, const std::string& key) {
  const std::string status = optimizer.status();
  return std::stod(status.substr(status.find(key + "=") + key.size() + 1));
}

TEST(Cmaes, BipopRestartsAlternateLargeAndSmallPopulations) {
  // Rastrigin in 5-D traps a run in a local minimum; it stagnates, and BIPOP restarts it: within
  // 4,000 evaluations a large run with twice the population, and small runs (at most the first
  // population, measured: 2) in between.
  OptimizerRun run("cmaes", box(5, 4.0, -5, 5), "restartRegime = \"bipop\";", 3);
  const double first = statusValue(*run.optimizer, "lambda");
  double largest = first, smallest = first;
  while (run.evaluated.size() < 4000 && !run.optimizer->done()) {
    run.run(rastrigin, run.evaluated.size() + 1);  // one generation
    largest = std::max(largest, statusValue(*run.optimizer, "lambda"));
    smallest = std::min(smallest, statusValue(*run.optimizer, "lambda"));
  }
  EXPECT_GE(statusValue(*run.optimizer, "restarts"), 1);
  EXPECT_GE(statusValue(*run.optimizer, "small"), 1);
  EXPECT_GE(largest, 2 * first);
  EXPECT_LE(smallest, first);
  // The same seed, the same run.
  OptimizerRun again("cmaes", box(5, 4.0, -5, 5), "restartRegime = \"bipop\";", 3);
  again.run(rastrigin, run.evaluated.size());
  EXPECT_EQ(again.evaluated, run.evaluated);
}

TEST(Cmaes, RestartRegimes) {
  // ipop doubles the population at every restart; none stops at the first stagnation.
  OptimizerRun ipop("cmaes", box(5, 4.0, -5, 5), "restartRegime = \"ipop\"; restarts = 2;", 3);
  ipop.run(rastrigin, 100000);
  EXPECT_TRUE(ipop.optimizer->done());
  EXPECT_EQ(statusValue(*ipop.optimizer, "restarts"), 2);
  EXPECT_EQ(statusValue(*ipop.optimizer, "lambda"), 4 * 8);  // 4 + 3 ln 5 = 8, doubled twice
  OptimizerRun none("cmaes", box(5, 4.0, -5, 5), "restartRegime = \"none\";", 3);
  none.run(rastrigin, 100000);
  EXPECT_TRUE(none.optimizer->done());
  EXPECT_EQ(statusValue(*none.optimizer, "restarts"), 0);
  EXPECT_EQ(statusValue(*none.optimizer, "lambda"), 8);
  EXPECT_LT(none.evaluated.size(), ipop.evaluated.size());
  EXPECT_THROW(OptimizerRun("cmaes", box(2, 0), "restartRegime = \"cipop\";"), InputError);
}
}  // namespace
}  // namespace skillforge::test
