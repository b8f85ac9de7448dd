#include "run_recorder.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "skillforge/error.hpp"
#include "svg_chart.hpp"

namespace skillforge::kernel {
namespace fs = std::filesystem;

std::string exactNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

namespace {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += (c == '"') ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

nlohmann::ordered_json jsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(exactNumber(v));
}

}  // namespace

RunRecorder::RunRecorder(fs::path run_dir, const SearchSpace& space)
    : dir_(std::move(run_dir)), space_(space) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_empty(dir_, ec))
    throw InputError(dir_.string() + ": the run directory exists and is not empty; choose another "
                                     "--out or remove it (results are never overwritten)");
  fs::create_directories(dir_, ec);
  if (ec) throw InputError(dir_.string() + ": cannot create the run directory: " + ec.message());
  csv_.open(dir_ / "evaluations.csv");
  if (!csv_) throw InputError((dir_ / "evaluations.csv").string() + ": cannot write");
}

void RunRecorder::record(std::uint64_t evaluation, std::uint64_t iteration, const ParameterVector& x,
                         const Evaluation& result) {
  if (count_ == 0) {
    csv_ << "evaluation,iteration,fitness,failure";
    for (const auto& p : space_) csv_ << ',' << csvField(p.name);
    for (const auto& [name, value] : result.data) {
      data_columns_.push_back(name);
      csv_ << ',' << csvField(name);
    }
    csv_ << '\n';
  }
  const bool failed = !result.failure.empty();
  csv_ << evaluation << ',' << iteration << ',' << (failed ? "" : exactNumber(result.fitness)) << ','
       << csvField(result.failure);
  for (double v : x) csv_ << ',' << exactNumber(v);
  for (const auto& column : data_columns_) {
    csv_ << ',';
    for (const auto& [name, value] : result.data)
      if (name == column) { csv_ << exactNumber(value); break; }
  }
  csv_ << '\n';
  csv_.flush();

  ++count_;
  if (failed) {
    ++failures_;
  } else if (!best_.any || result.fitness > best_.fitness) {
    best_ = {true, evaluation, result.fitness, x, result.data};
  }
  eval_index_.push_back(static_cast<double>(evaluation));
  eval_fitness_.push_back(failed ? NAN : result.fitness);
  best_fitness_.push_back(best_.any ? best_.fitness : NAN);
}

void RunRecorder::finish(nlohmann::ordered_json summary, const std::string& chart_title) {
  summary["evaluations"] = count_;
  summary["failed_evaluations"] = failures_;
  if (best_.any) {
    nlohmann::ordered_json params = nlohmann::ordered_json::object(), data = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < space_.size() && i < best_.parameters.size(); ++i)
      params[space_[i].name] = best_.parameters[i];
    for (const auto& [name, value] : best_.data) data[name] = jsonNumber(value);
    summary["best"] = {{"fitness", best_.fitness}, {"evaluation", best_.evaluation},
                       {"parameters", params}, {"data", data}};
  } else {
    summary["best"] = nullptr;
  }
  std::ofstream(dir_ / "summary.json") << summary.dump(2) << '\n';

  Chart chart;
  chart.title = chart_title;
  chart.x_label = "evaluation";
  chart.y_label = "fitness (higher is better)";
  chart.series.push_back({"each evaluation", "#7aa6d6", true, eval_index_, eval_fitness_});
  chart.series.push_back({"best so far", "#d62728", false, eval_index_, best_fitness_});
  // The y axis spans the best-so-far curve: early wild points sit on the bottom edge.
  for (double b : best_fitness_)
    if (std::isfinite(b)) { chart.y_min = b; break; }
  std::ofstream(dir_ / "fitness.svg") << renderSvg(chart);
}

}  // namespace skillforge::kernel
