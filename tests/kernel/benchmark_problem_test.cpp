#include <cmath>

#include <gtest/gtest.h>

#include "core/config_file.hpp"
#include "optimization/benchmark_problem.hpp"

using namespace skillforge;
using namespace skillforge::kernel;

namespace {
BenchmarkProblem make(const std::string& function, int dimension, bool shift, bool rotate,
                      double noise = 0.0) {
  Value given = Value::group();
  given.set("function", Value(function));
  given.set("dimension", Value(dimension));
  given.set("shift", Value(shift));
  given.set("rotate", Value(rotate));
  given.set("noiseSigma", Value(noise));
  return BenchmarkProblem(applySchema(given, BenchmarkProblem::schema(), "problem"));
}
ParameterVector at(const Eigen::VectorXd& v) { return ParameterVector(v.data(), v.data() + v.size()); }
}  // namespace

TEST(BenchmarkProblem, EveryFunctionIsZeroAtItsOptimumAndPositiveElsewhere) {
  for (const auto& name : BenchmarkProblem::functionNames())
    for (bool shift : {false, true})
      for (bool rotate : {false, true}) {
        const auto p = make(name, 20, shift, rotate);
        ParameterVector opt = at(p.optimum());
        EXPECT_NEAR(p.value(opt), 0.0, 1e-9) << name;
        opt[3] += 0.5;
        EXPECT_GT(p.value(opt), 1e-3) << name;
      }
}

TEST(BenchmarkProblem, KnownValuesAtTheOrigin) {
  // sphere at z = (1, ..., 1) in 5-D: 5.
  EXPECT_NEAR(make("sphere", 5, false, false).value(ParameterVector(5, 1.0)), 5.0, 1e-12);
  // rastrigin at z = 1: 10n + n(1 - 10 cos 2pi) = 10n + n(1 - 10) = n.
  EXPECT_NEAR(make("rastrigin", 4, false, false).value(ParameterVector(4, 1.0)), 4.0, 1e-9);
  // rosenbrock (shifted so the optimum is at 0) at x = -1: each term is 100 (0 - 0)^2 + 1 = 1.
  EXPECT_NEAR(make("rosenbrock", 3, false, false).value(ParameterVector(3, -1.0)), 2.0, 1e-12);
  // ackley at z = 0 is 0 (checked above); at z = 1 in 1-D: -20 e^-0.2 - e + 20 + e.
  EXPECT_NEAR(make("ackley", 1, false, false).value({1.0}), 20 - 20 * std::exp(-0.2), 1e-9);
}

TEST(BenchmarkProblem, ShiftLiesInsideMinusTwoTwo) {
  const auto p = make("sphere", 60, true, false);
  EXPECT_GT(p.optimum().norm(), 1.0);
  for (Eigen::Index i = 0; i < p.optimum().size(); ++i) {
    EXPECT_GE(p.optimum()[i], -2.0);
    EXPECT_LE(p.optimum()[i], 2.0);
  }
}

TEST(BenchmarkProblem, RotationKeepsDistances) {
  // A rotated sphere is the same sphere: the rotation must be orthogonal.
  const auto plain = make("sphere", 20, false, false), rotated = make("sphere", 20, false, true);
  ParameterVector x(20);
  for (int i = 0; i < 20; ++i) x[i] = 0.1 * i - 1;
  EXPECT_NEAR(plain.value(x), rotated.value(x), 1e-9);
  EXPECT_NE(make("rastrigin", 20, false, false).value(x), make("rastrigin", 20, false, true).value(x));
}

TEST(BenchmarkProblem, NoiseIsSeededByEvaluationId) {
  const auto p = make("sphere", 3, false, false, 0.5);
  const ParameterVector x{1, 1, 1};
  EXPECT_EQ(p.observe(x, 11, 5), p.observe(x, 11, 5));
  EXPECT_NE(p.observe(x, 11, 5), p.observe(x, 11, 6));
  EXPECT_NE(p.observe(x, 11, 5), p.value(x));
}

TEST(BenchmarkProblem, UnknownFunctionSuggestsTheNearest) {
  try {
    make("rosenbrok", 2, false, false);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'rosenbrock'?"), std::string::npos) << e.what();
  }
}
