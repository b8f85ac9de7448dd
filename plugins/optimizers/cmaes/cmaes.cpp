// CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016) with IPOP restarts: beyond the
// thesis, the state of the art for tuning noisy robot skills.
//
// It searches in normalized coordinates, each parameter in units of its own step (half its
// change range: minChange..maxChange degrees for angles, minChangeDelta..maxChangeDelta seconds
// for durations), starting at the hand-made behaviour with step size sigma0. A sample outside
// the bounds is drawn again (up to 10 times), then clamped, and the clamped point is what is
// evaluated and learned from. A run restarts from the best point so far with twice the
// population (IPOP) once sigma collapses, the best fitness stagnates or C is ill-conditioned.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "local_search.hpp"
#include "neighbourhood.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;
using Eigen::MatrixXd;
using Eigen::VectorXd;

class Cmaes final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return ChangeRanges::schema() + SettingsSchema{
        {"sigma0", Value(1.0), "initial step size, in units of each parameter's step", 1e-12, 1e6},
        {"popSize", Value(0), "samples per generation, 2 or more (0: 4 + 3 ln n)", 0, 100000},
        {"restarts", Value(9), "IPOP restarts, each with twice the population", 0, 100},
        {"tolX", Value(1e-7), "restart when sigma times the largest axis falls below this", 0, 1},
    };
  }
  explicit Cmaes(const OptimizerContext& c)
      : space_(c.space), ranges_(ChangeRanges::from(c.settings)), n_(static_cast<int>(c.space.size())),
        sigma0_(c.settings.real("sigma0")), max_restarts_(static_cast<int>(c.settings.integer("restarts"))),
        tol_x_(c.settings.real("tolX")), random_(c.seed) {
    requireParameters(space_, "cmaes");
    const int given = static_cast<int>(c.settings.integer("popSize"));
    if (given == 1)  // one sample a generation ranks nothing: CMA-ES needs two to select from
      throw InputError(c.settings.at("popSize").where.describe() + ": popSize = 1 is too small for CMA-ES; give 2 or more (0: 4 + 3 ln n)");
    lambda_ = given > 0 ? given : 4 + static_cast<int>(std::floor(3 * std::log(n_)));
    lambda_ = std::max(lambda_, 2);
    origin_ = initialPoint(space_);
    for (const auto& p : space_) scale_.push_back(ranges_.scale(p));
    best_z_ = VectorXd::Zero(n_);
    startRun(best_z_);
  }

  std::vector<ParameterVector> ask() override {
    if (!started_) return {origin_};
    if (eigen_stale_) decompose();
    samples_.assign(std::size_t(lambda_), VectorXd());
    std::vector<ParameterVector> batch;
    for (int k = 0; k < lambda_; ++k) {
      VectorXd z;
      for (int attempt = 0; attempt < 10; ++attempt) {
        VectorXd normal(n_);
        for (int i = 0; i < n_; ++i) normal[i] = random_.normal();
        z = mean_ + sigma_ * (B_ * D_.cwiseProduct(normal));
        if (inBounds(z)) break;
      }
      const ParameterVector x = clampToBounds(space_, toX(z));
      samples_[std::size_t(k)] = toZ(x);
      batch.push_back(x);
    }
    return batch;
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    if (!started_) {
      started_ = true;
      best_fitness_ = fitness[0];
      return;
    }
    std::vector<std::size_t> order(candidates.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
    if (fitness[order[0]] > best_fitness_) {
      best_fitness_ = fitness[order[0]];
      best_z_ = samples_[order[0]];
    }
    update(order);
    history_.push_back(fitness[order[0]]);
    ++generation_;
    if (shouldRestart() && restarts_ < max_restarts_) {
      ++restarts_;
      lambda_ *= 2;
      startRun(best_z_);
    }
  }

  bool done() const override { return restarts_ >= max_restarts_ && shouldRestart(); }

  std::string status() const override {
    return "sigma=" + describe(sigma_) + " lambda=" + std::to_string(lambda_) + " restarts=" + std::to_string(restarts_);
  }

 private:
  void startRun(const VectorXd& mean) {
    mu_ = lambda_ / 2;
    weights_.resize(mu_);
    for (int i = 0; i < mu_; ++i) weights_[i] = std::log(mu_ + 0.5) - std::log(i + 1.0);
    weights_ /= weights_.sum();
    mu_eff_ = 1 / weights_.squaredNorm();
    const double n = n_;
    c_sigma_ = (mu_eff_ + 2) / (n + mu_eff_ + 5);
    d_sigma_ = 1 + 2 * std::max(0.0, std::sqrt((mu_eff_ - 1) / (n + 1)) - 1) + c_sigma_;
    c_c_ = (4 + mu_eff_ / n) / (n + 4 + 2 * mu_eff_ / n);
    c_1_ = 2 / ((n + 1.3) * (n + 1.3) + mu_eff_);
    c_mu_ = std::min(1 - c_1_, 2 * (mu_eff_ - 2 + 1 / mu_eff_) / ((n + 2) * (n + 2) + mu_eff_));
    chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
    mean_ = mean;
    sigma_ = sigma0_;
    C_ = MatrixXd::Identity(n_, n_);
    B_ = MatrixXd::Identity(n_, n_);
    D_ = VectorXd::Ones(n_);
    p_sigma_ = VectorXd::Zero(n_);
    p_c_ = VectorXd::Zero(n_);
    history_.clear();
    run_generation_ = 0;
    eigen_stale_ = false;
  }

  void update(const std::vector<std::size_t>& order) {
    const VectorXd old_mean = mean_;
    mean_.setZero();
    for (int i = 0; i < mu_; ++i) mean_ += weights_[i] * samples_[order[std::size_t(i)]];
    const VectorXd y_w = (mean_ - old_mean) / sigma_;
    const VectorXd C_inv_sqrt_y = B_ * (B_.transpose() * y_w).cwiseQuotient(D_);
    p_sigma_ = (1 - c_sigma_) * p_sigma_ + std::sqrt(c_sigma_ * (2 - c_sigma_) * mu_eff_) * C_inv_sqrt_y;
    ++run_generation_;
    const double norm_p = p_sigma_.norm() / std::sqrt(1 - std::pow(1 - c_sigma_, 2.0 * run_generation_));
    const bool h_sigma = norm_p < (1.4 + 2 / (n_ + 1.0)) * chi_n_;
    p_c_ = (1 - c_c_) * p_c_ + (h_sigma ? std::sqrt(c_c_ * (2 - c_c_) * mu_eff_) : 0.0) * y_w;
    MatrixXd rank_mu = MatrixXd::Zero(n_, n_);
    for (int i = 0; i < mu_; ++i) {
      const VectorXd y = (samples_[order[std::size_t(i)]] - old_mean) / sigma_;
      rank_mu += weights_[i] * y * y.transpose();
    }
    C_ = (1 - c_1_ - c_mu_) * C_ +
         c_1_ * (p_c_ * p_c_.transpose() + (h_sigma ? 0.0 : c_c_ * (2 - c_c_)) * C_) + c_mu_ * rank_mu;
    sigma_ *= std::exp((c_sigma_ / d_sigma_) * (p_sigma_.norm() / chi_n_ - 1));
    eigen_stale_ = true;
  }

  void decompose() {
    C_ = 0.5 * (C_ + C_.transpose());
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eigen(C_);
    B_ = eigen.eigenvectors();
    D_ = eigen.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
    eigen_stale_ = false;
  }

  bool shouldRestart() const {
    if (!started_ || run_generation_ == 0) return false;
    if (sigma_ * D_.maxCoeff() < tol_x_) return true;
    if (D_.maxCoeff() > 1e7 * D_.minCoeff()) return true;
    const std::size_t window = 10 + std::size_t(std::ceil(30.0 * n_ / lambda_));
    if (history_.size() >= window) {
      const auto first = history_.end() - std::ptrdiff_t(window);
      const auto [lo, hi] = std::minmax_element(first, history_.end());
      if (*hi - *lo <= 1e-12 * (std::abs(*hi) + 1e-12)) return true;
    }
    return false;
  }

  ParameterVector toX(const VectorXd& z) const {
    ParameterVector x(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i) x[std::size_t(i)] = origin_[std::size_t(i)] + scale_[std::size_t(i)] * z[i];
    return x;
  }
  VectorXd toZ(const ParameterVector& x) const {
    VectorXd z(n_);
    for (int i = 0; i < n_; ++i) z[i] = (x[std::size_t(i)] - origin_[std::size_t(i)]) / scale_[std::size_t(i)];
    return z;
  }
  bool inBounds(const VectorXd& z) const {
    const ParameterVector x = toX(z);
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i] < space_[i].lower || x[i] > space_[i].upper) return false;
    return true;
  }

  SearchSpace space_;
  ChangeRanges ranges_;
  int n_;
  double sigma0_;
  int max_restarts_;
  double tol_x_;
  Random random_;
  ParameterVector origin_;
  std::vector<double> scale_;
  int lambda_ = 0, mu_ = 0;
  VectorXd weights_;
  double mu_eff_ = 0, c_sigma_ = 0, d_sigma_ = 0, c_c_ = 0, c_1_ = 0, c_mu_ = 0, chi_n_ = 0;
  VectorXd mean_, p_sigma_, p_c_, D_;
  MatrixXd C_, B_;
  double sigma_ = 1;
  bool eigen_stale_ = false;
  std::vector<VectorXd> samples_;
  std::vector<double> history_;
  int run_generation_ = 0, generation_ = 0, restarts_ = 0;
  bool started_ = false;
  double best_fitness_ = -std::numeric_limits<double>::infinity();
  VectorXd best_z_;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(Cmaes, "cmaes", "1.0.0",
                            "CMA-ES with IPOP restarts (Hansen's tutorial), in each parameter's step units")
