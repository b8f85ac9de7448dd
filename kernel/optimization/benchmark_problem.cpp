#include "optimization/benchmark_problem.hpp"

#include <algorithm>
#include <cmath>

#include "core/nearest_name.hpp"
#include "skillforge/random.hpp"

namespace skillforge::kernel {
namespace {

constexpr double kPi = 3.14159265358979323846;

// z is the point relative to the optimum, rotated; every function has f(0) = 0.
double sphere(const Eigen::VectorXd& z) { return z.squaredNorm(); }

double rosenbrock(const Eigen::VectorXd& z) {
  double f = 0;
  for (Eigen::Index i = 0; i + 1 < z.size(); ++i) {
    const double a = z[i] + 1, b = z[i + 1] + 1;  // the classic optimum (1, ..., 1) moved to 0
    f += 100 * (b - a * a) * (b - a * a) + (1 - a) * (1 - a);
  }
  return f;
}

double rastrigin(const Eigen::VectorXd& z) {
  double f = 10.0 * static_cast<double>(z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) f += z[i] * z[i] - 10 * std::cos(2 * kPi * z[i]);
  return f;
}

double ackley(const Eigen::VectorXd& z) {
  const double n = static_cast<double>(z.size());
  double squares = 0, cosines = 0;
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    squares += z[i] * z[i];
    cosines += std::cos(2 * kPi * z[i]);
  }
  return -20 * std::exp(-0.2 * std::sqrt(squares / n)) - std::exp(cosines / n) + 20 + std::exp(1.0);
}

// A uniformly random orthogonal matrix: QR of a Gaussian matrix, signs fixed by R's diagonal.
Eigen::MatrixXd randomRotation(int n, Random& random) {
  Eigen::MatrixXd g(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g(i, j) = random.normal();
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
  Eigen::MatrixXd q = qr.householderQ();
  const Eigen::MatrixXd r = qr.matrixQR();
  for (int j = 0; j < n; ++j)
    if (r(j, j) < 0) q.col(j) *= -1;
  return q;
}

}  // namespace

std::vector<std::string> BenchmarkProblem::functionNames() {
  return {"sphere", "rosenbrock", "rastrigin", "ackley"};
}

SettingsSchema BenchmarkProblem::schema() {
  return {
      requiredSetting("function", Value(""), "sphere | rosenbrock | rastrigin | ackley"),
      {"dimension", Value(10), "number of variables", 1, 10000},
      {"lower", Value(-5.0), "lower bound of every variable"},
      {"upper", Value(5.0), "upper bound of every variable"},
      {"shift", Value(false), "move the optimum to a random point of [-2, 2]^D (inside the bounds)"},
      {"rotate", Value(false), "rotate the function by a random orthogonal matrix"},
      {"noiseSigma", Value(0.0), "standard deviation of additive Gaussian noise on each evaluation", 0},
      {"instanceSeed", Value(1), "seeds the shift and rotation: the same instance for every run seed", 0},
      {"start", Value(0.0), "the starting point, every variable"},
      {"scale", Value(kRealScaleOfWidth),
       "each variable's typical change, a fraction of the box's width, in (0, 1]: optimizers' steps and spreads"},
  };
}

BenchmarkProblem::BenchmarkProblem(const Settings& settings) {
  function_ = settings.text("function");
  const auto names = functionNames();
  if (std::find(names.begin(), names.end(), function_) == names.end()) {
    const Value& v = settings.at("function");
    const std::string near = nearestName(function_, names);
    throw InputError(v.where.describe() + ": unknown benchmark function '" + function_ + "'" +
                     (near.empty() ? "" : "; did you mean '" + near + "'?") +
                     " (available: " + joinNames(names) + ")");
  }
  const int n = static_cast<int>(settings.integer("dimension"));
  const double lower = settings.real("lower"), upper = settings.real("upper"), start = settings.real("start");
  if (!(lower < upper))
    throw InputError(settings.at("upper").where.describe() + ": problem.upper must be above problem.lower");
  // Every optimizer samples or steps across the box: its width must be a number (1e308 - -1e308 is not).
  if (!std::isfinite(upper - lower) || upper - lower > 1e100)
    throw InputError(settings.at("upper").where.describe() + ": the box [problem.lower, problem.upper] is too wide to "
                     "search (at most 1e100 across); give the region the optimum lies in");
  if (start < lower || start > upper)
    throw InputError(settings.at("start").where.describe() + ": problem.start must lie within [lower, upper]");
  noise_sigma_ = settings.real("noiseSigma");
  const double scale = settings.real("scale");
  if (!(scale > 0) || scale > 1)
    throw InputError(settings.at("scale").where.describe() + ": problem.scale = " + std::to_string(scale) +
                     " must be in (0, 1]: a fraction of the box's width (larger would step outside the box)");

  for (int i = 0; i < n; ++i)
    space_.push_back({"x" + std::to_string(i), start, lower, upper, ParameterKind::Real, scale * (upper - lower)});

  Random random(static_cast<std::uint64_t>(settings.integer("instanceSeed")));
  optimum_ = Eigen::VectorXd::Zero(n);
  if (settings.flag("shift")) {
    const double lo = std::max(lower, -2.0), hi = std::min(upper, 2.0);
    for (int i = 0; i < n; ++i) optimum_[i] = random.uniform(lo, hi);
  }
  rotation_ = settings.flag("rotate") ? randomRotation(n, random) : Eigen::MatrixXd::Identity(n, n);
}

double BenchmarkProblem::value(const ParameterVector& x) const {
  const Eigen::VectorXd z =
      rotation_ * (Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())) - optimum_);
  if (function_ == "sphere") return sphere(z);
  if (function_ == "rosenbrock") return rosenbrock(z);
  if (function_ == "rastrigin") return rastrigin(z);
  return ackley(z);
}

double BenchmarkProblem::observe(const ParameterVector& x, std::uint64_t noise_seed,
                                 std::uint64_t evaluation_id) const {
  const double f = value(x);
  if (noise_sigma_ == 0) return f;
  Random noise(noise_seed ^ (kSplitMix64Increment * (evaluation_id + 1)));
  return f + noise.normal(0, noise_sigma_);
}

}  // namespace skillforge::kernel
