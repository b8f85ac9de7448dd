// CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016) with IPOP restarts: beyond the
// thesis, the state of the art for tuning noisy robot skills.
//
// It searches in normalized coordinates, each parameter in units of its own step: its typical
// change (the search space's scale), or with `thesis = true` half its change range (minChange..
// maxChange degrees for angles, minChangeDelta..maxChangeDelta seconds for durations), starting at the hand-made behaviour with step size sigma0. A sample outside
// the bounds is drawn again (up to 10 times), then clamped, and the clamped point is what is
// evaluated and learned from. A run restarts from the best point so far once sigma collapses,
// the best fitness stagnates or C is ill-conditioned (and by default, not with `thesis = true`,
// on Hansen's other criteria: a diverging step, no improvement of a generation's best and median
// over 120 + 30 n / lambda generations; a flat generation grows the step), with twice the population
// (IPOP, `restartRegime = "ipop"`, the default) or alternating large and small populations
// (BIPOP, "bipop": see restart()). BIPOP is not the default, by measurement (bench/optimizers,
// docs/benchmarks.md): in 2,500 evaluations a run rarely stagnates (one run of 320 restarted,
// the same either way but for its own result), and at 25,000 in 20-D the small runs take half
// the budget from the large populations that solve Rastrigin (median 9.5 -> 15, rotated 8.5 ->
// 18); the functions where BIPOP wins (Schwefel, Gallagher, Katsuura) are not benchmarked.
//
// Beyond Hansen's tutorial, by default (not with `thesis = true`): each generation also evaluates
// its mean, which is not ranked. The mean lies nearer the optimum than any sample (a sample is
// sigma sqrt(n) away from it), so the best point a run has evaluated, the one a user takes, is
// better, and under noise it is a point the search trusts rather than a lucky sample; it costs
// one evaluation in lambda + 1. The mean also competes for the best point restarts go back to.
//
// And noise handling in the spirit of UH-CMA-ES (Hansen et al. 2009): the mean is evaluated twice,
// and the difference of the two measures the noise. Where the noise's standard deviation is above
// `noiseRatio` of the spread of a generation's fitness (the ranking is then noise as much as
// signal), the population grows by half, at most every 10 generations, up to 4 times its first
// size: more samples per update average the noise out (measured: doubling lambda wins every noisy
// cell of bench/optimizers and loses the noise-free ones, so it is done only where noise is seen).
// Two equal values of the first mean say the objective is deterministic: the second evaluation stops.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "adaptive_neighbourhood.hpp"
#include "local_search.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;
using Eigen::MatrixXd;
using Eigen::VectorXd;

class Cmaes final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return thesisSchema() + ChangeRanges::schema() + SettingsSchema{
        {"sigma0", Value(1.0), "initial step size, in units of each parameter's step", 1e-12, 1e6},
        {"popSize", Value(0), "samples per generation, 2 or more (0: 4 + 3 ln n)", 0, 100000},
        {"restarts", Value(9), "restarts with twice the population (with restartRegime = \"bipop\", the small runs between them are not counted)", 0, 100},
        {"restartRegime", Value("ipop"),
         "\"bipop\": alternate large-population restarts (IPOP) with small-population, small-step ones on an equal budget "
         "(Hansen 2009); \"ipop\": each restart with twice the population; \"none\": stop when the run stagnates"},
        {"tolX", Value(1e-7), "restart when sigma times the largest axis falls below this", 0, 1},
        {"noiseRatio", Value(0.3),
         "without thesis: grow the population where the noise's sd exceeds this fraction of a generation's fitness spread",
         0, 1e9},
    };
  }
  explicit Cmaes(const OptimizerContext& c)
      : space_(c.space), ranges_(ChangeRanges::from(c.settings)), n_(static_cast<int>(c.space.size())),
        sigma0_(c.settings.real("sigma0")), max_restarts_(static_cast<int>(c.settings.integer("restarts"))),
        tol_x_(c.settings.real("tolX")), noise_ratio_(c.settings.real("noiseRatio")), random_(c.seed) {
    requireParameters(space_, "cmaes");
    const Value& regime = c.settings.at("restartRegime");
    if (regime.asString() == "bipop") regime_ = Regime::Bipop;
    else if (regime.asString() == "ipop") regime_ = Regime::Ipop;
    else if (regime.asString() == "none") regime_ = Regime::None;
    else
      throw InputError(regime.where.describe() + ": 'restartRegime' must be \"bipop\", \"ipop\" or \"none\", not \"" +
                       regime.asString() + "\"");
    if (regime_ == Regime::None) max_restarts_ = 0;
    const int given = static_cast<int>(c.settings.integer("popSize"));
    if (given == 1)  // one sample a generation ranks nothing: CMA-ES needs two to select from
      throw InputError(c.settings.at("popSize").where.describe() + ": popSize = 1 is too small for CMA-ES; give 2 or more (0: 4 + 3 ln n)");
    lambda_ = given > 0 ? given : 4 + static_cast<int>(std::floor(3 * std::log(n_)));
    lambda_ = std::max(lambda_, 2);
    first_lambda_ = lambda_;
    origin_ = initialPoint(space_);
    const bool thesis = c.settings.flag("thesis");
    evaluate_mean_ = !thesis;
    more_criteria_ = !thesis;
    scale_ = stepScales(space_, thesis, ranges_);
    best_z_ = VectorXd::Zero(n_);
    startRun(best_z_, sigma0_);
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
    if (evaluate_mean_) batch.push_back(clampToBounds(space_, toX(mean_)));
    if (evaluate_mean_ && !noise_free_) batch.push_back(batch.back());  // its second value measures the noise
    return batch;
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    if (!started_) {
      started_ = true;
      best_fitness_ = fitness[0];
      return;
    }
    std::vector<std::size_t> order(samples_.size());  // the samples; the mean, if asked, comes after them
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
    if (fitness[order[0]] > best_fitness_) {
      best_fitness_ = fitness[order[0]];
      best_z_ = samples_[order[0]];
    }
    const std::size_t mean_at = samples_.size();
    if (candidates.size() > mean_at && fitness[mean_at] > best_fitness_) {
      best_fitness_ = fitness[mean_at];
      best_z_ = toZ(candidates[mean_at]);
    }
    run_evaluations_ += static_cast<long>(candidates.size());
    update(order);  // with this generation's weights; a population grown for noise starts with the next
    if (candidates.size() > mean_at + 1) measureNoise(fitness, fitness[mean_at] - fitness[mean_at + 1]);
    history_.push_back(fitness[order[0]]);
    median_history_.push_back(fitness[order[order.size() / 2]]);
    // Flat fitness (Hansen's tutorial, by default): the best and the 0.7 lambda-th sample are
    // equal, a plateau the step cannot see out of (a kick's samples that all fell alike); the
    // step grows to look beyond it. Were it to last, the equal best values restart the run.
    if (more_criteria_ && fitness[order[0]] == fitness[order[std::min(order.size() - 1, std::size_t(std::ceil(0.7 * lambda_)) - 1)]])
      sigma_ *= std::exp(0.2 + c_sigma_ / d_sigma_);
    ++generation_;
    if (shouldRestart() && restarts_ < max_restarts_) restart();
  }

  bool done() const override { return restarts_ >= max_restarts_ && shouldRestart(); }

  std::string status() const override {
    return "sigma=" + describe(sigma_) + " lambda=" + std::to_string(lambda_) + " restarts=" + std::to_string(restarts_) +
           (regime_ == Regime::Bipop ? " small=" + std::to_string(small_runs_) : "") +
           (noise_measurements_ > 0 ? " noise/spread=" + describe(std::sqrt(noise_variance_ / std::max(spread_variance_, 1e-300))) : "");
  }

 private:
  // A new run from the best point so far. IPOP: twice the population. BIPOP (Hansen, "Benchmarking
  // a BI-population CMA-ES on the BBOB-2009 function testbed"): two regimes, each given about the
  // same evaluations. The large one is IPOP's, lambda_def 2^i with sigma0 (i counts its restarts;
  // the first run is its i = 0): a large population smooths a multimodal landscape's global
  // structure (Rastrigin's bowl). The small one draws U, V uniform in [0, 1] and runs with
  // lambda_def (lambda_large / 2 lambda_def)^(U^2) samples and sigma0 10^(-2V): many cheap local
  // runs of varied reach, for weakly structured landscapes whose good basins are found by trying
  // often (BBOB's Schwefel, Gallagher, Katsuura, where BIPOP beats IPOP). The next run is the regime
  // that has spent fewer evaluations; only large restarts count against `restarts`.
  void restart() {
    double sigma = sigma0_;
    if (regime_ == Regime::Ipop) {
      ++restarts_;
      lambda_ *= 2;
    } else {
      (small_run_ ? small_evaluations_ : large_evaluations_) += run_evaluations_;
      small_run_ = small_evaluations_ < large_evaluations_;
      if (small_run_) {
        const double u = random_.uniform(), v = random_.uniform();
        const double large = double(first_lambda_) * std::pow(2.0, large_restarts_);
        lambda_ = std::max(2, static_cast<int>(std::floor(first_lambda_ * std::pow(0.5 * large / first_lambda_, u * u))));
        sigma = sigma0_ * std::pow(10.0, -2 * v);
        ++small_runs_;
      } else {
        ++restarts_;
        ++large_restarts_;
        lambda_ = first_lambda_ << large_restarts_;
      }
    }
    startRun(best_z_, sigma);
  }

  // UH-CMA-ES's idea, simplified: from `difference`, two evaluations of one point, and the
  // spread of the samples' fitness, whether the ranking is noise; if so the population grows.
  void measureNoise(const std::vector<double>& fitness, double difference) {
    if (!std::isfinite(difference)) return;
    if (noise_measurements_ == 0 && difference == 0) {
      noise_free_ = true;
      return;
    }
    double sum = 0, squares = 0;
    int finite = 0;
    for (std::size_t k = 0; k < samples_.size(); ++k)
      if (std::isfinite(fitness[k])) {
        sum += fitness[k];
        squares += fitness[k] * fitness[k];
        ++finite;
      }
    if (finite < 2) return;
    const double spread = std::max(0.0, (squares - sum * sum / finite) / (finite - 1));
    const double w = noise_measurements_ == 0 ? 1.0 : kNoiseWeight;
    noise_variance_ = (1 - w) * noise_variance_ + w * 0.5 * difference * difference;
    spread_variance_ = (1 - w) * spread_variance_ + w * spread;
    ++noise_measurements_;
    ++since_growth_;
    const bool noisy = noise_variance_ > noise_ratio_ * noise_ratio_ * spread_variance_;
    if (noisy && since_growth_ >= kGrowthEvery && lambda_ < kMaxGrowth * first_lambda_) {
      lambda_ = std::min(kMaxGrowth * first_lambda_, (3 * lambda_ + 1) / 2);
      setPopulation();
      since_growth_ = 0;
    }
  }

  // Lambda's weights and learning rates (Hansen's defaults for n and lambda).
  void setPopulation() {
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
  }

  void startRun(const VectorXd& mean, double sigma) {
    setPopulation();
    mean_ = mean;
    sigma_ = sigma;
    run_sigma0_ = sigma;
    run_evaluations_ = 0;
    C_ = MatrixXd::Identity(n_, n_);
    B_ = MatrixXd::Identity(n_, n_);
    D_ = VectorXd::Ones(n_);
    p_sigma_ = VectorXd::Zero(n_);
    p_c_ = VectorXd::Zero(n_);
    history_.clear();
    median_history_.clear();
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
    if (!more_criteria_) return false;  // the thesis's runs restart as they always did
    // Hansen's other criteria (tutorial, appendix B.3). TolXUp: the step grew 1e4-fold, the run diverges (sigma0 far too small).
    if (sigma_ * D_.maxCoeff() > 1e4 * run_sigma0_) return true;
    // Stagnation: over the last 120 + 30 n / lambda generations (at least), neither the best nor
    // the median of a generation improved from the first 30% of them to the last 30%.
    const std::size_t stagnation = 120 + std::size_t(std::ceil(30.0 * n_ / lambda_));
    if (history_.size() >= stagnation) {
      const std::size_t k = std::size_t(0.3 * double(history_.size()));
      auto median = [](std::vector<double>::const_iterator a, std::vector<double>::const_iterator b) {
        std::vector<double> v(a, b);
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
        return v[v.size() / 2];
      };
      const bool best_stalled = median(history_.end() - std::ptrdiff_t(k), history_.end()) <=
                                median(history_.begin(), history_.begin() + std::ptrdiff_t(k));
      const bool median_stalled = median(median_history_.end() - std::ptrdiff_t(k), median_history_.end()) <=
                                  median(median_history_.begin(), median_history_.begin() + std::ptrdiff_t(k));
      if (best_stalled && median_stalled) return true;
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
  double tol_x_, noise_ratio_;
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
  std::vector<VectorXd> samples_;  // the last ask()'s samples, in z
  bool evaluate_mean_ = true;
  static constexpr double kNoiseWeight = 0.2;  // the noise estimates follow the last five or so generations
  static constexpr int kGrowthEvery = 10, kMaxGrowth = 4;
  bool noise_free_ = false;
  int noise_measurements_ = 0, since_growth_ = 0, first_lambda_ = 0;
  double noise_variance_ = 0, spread_variance_ = 0;
  std::vector<double> history_, median_history_;  // of this run's generations: the best and the median fitness
  bool more_criteria_ = true;  // Hansen's other criteria and the flat-fitness step; not with thesis = true
  double run_sigma0_ = 1;
  int run_generation_ = 0, generation_ = 0, restarts_ = 0;
  enum class Regime { None, Ipop, Bipop } regime_ = Regime::Ipop;
  bool small_run_ = false;  // BIPOP: this run is the small regime's (the first is the large one's)
  long run_evaluations_ = 0, small_evaluations_ = 0, large_evaluations_ = 0;
  int large_restarts_ = 0, small_runs_ = 0;
  bool started_ = false;
  double best_fitness_ = -std::numeric_limits<double>::infinity();
  VectorXd best_z_;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(Cmaes, "cmaes", "1.1.0",
                            "CMA-ES with IPOP or BIPOP restarts (Hansen's tutorial), in each parameter's step units")
