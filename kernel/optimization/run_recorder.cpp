#include "optimization/run_recorder.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <system_error>

#include "core/csv.hpp"
#include "report/svg_chart.hpp"
#include "skillforge/error.hpp"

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

constexpr const char* kLog = "log.csv";
constexpr int kFixedColumns = 5;  // evaluation, iteration, fitness, best_so_far, failure

double parseNumber(const std::string& text, const fs::path& file, std::size_t line) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
    throw InputError(file.string() + ":" + std::to_string(line) + ": '" + text + "' is not a number; the log is damaged");
  return v;
}

nlohmann::ordered_json jsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(exactNumber(v));
}

// A logged evaluation's simulated time, which the log holds as data: the sum of its experiments'
// (exp<k>.simulation_time_s, the order they were added in) or, with one experiment, its own.
double loggedSimulatedSeconds(const Evaluation& e) {
  double total = 0;
  bool per_experiment = false;
  for (const auto& [name, value] : e.data)
    if (name.rfind("exp", 0) == 0 && name.size() > 18 && name.compare(name.size() - 17, 17, "simulation_time_s") == 0)
      total += value, per_experiment = true;
  if (per_experiment) return total;
  for (const auto& [name, value] : e.data)
    if (name == "simulation_time_s") return value;
  return 0;
}

}  // namespace

RunRecorder::RunRecorder(fs::path run_dir, const SearchSpace& space) : dir_(std::move(run_dir)), space_(space) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_empty(dir_, ec))
    throw InputError(dir_.string() + ": the run directory exists and is not empty; choose another "
                                     "--out, remove it, or --resume it (results are never overwritten)");
  fs::create_directories(dir_, ec);
  if (ec) throw InputError(dir_.string() + ": cannot create the run directory: " + ec.message());
  csv_.open(dir_ / kLog);
  if (!csv_) throw InputError((dir_ / kLog).string() + ": cannot write");
}

RunRecorder RunRecorder::resume(fs::path run_dir, const SearchSpace& space) {
  RunRecorder r;
  r.dir_ = std::move(run_dir);
  r.space_ = space;
  const fs::path file = r.dir_ / kLog;
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read; --resume needs the directory of an earlier run");
  std::string line;
  std::size_t number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<std::string> fields = csvSplit(line);
    if (header.empty()) {
      header = fields;
      r.header_line_ = line;
      if (header.size() < kFixedColumns + space.size())
        throw InputError(file.string() + ":1: not a SkillForge log (too few columns)");
      for (std::size_t i = 0; i < space.size(); ++i)
        if (header[kFixedColumns + i] != space[i].name)
          throw InputError(file.string() + ":1: column '" + header[kFixedColumns + i] + "' is not parameter '" +
                           space[i].name + "': this run optimized something else");
      r.data_columns_.assign(header.begin() + std::ptrdiff_t(kFixedColumns + space.size()), header.end());
      continue;
    }
    if (fields.size() != header.size()) break;  // a line cut short by the interruption
    JournalEntry e;
    e.evaluation = static_cast<std::uint64_t>(parseNumber(fields[0], file, number));
    e.iteration = static_cast<std::uint64_t>(parseNumber(fields[1], file, number));
    e.result.failure = fields[4];
    e.result.fitness = e.result.failure.empty() ? parseNumber(fields[2], file, number) : 0.0;
    for (std::size_t i = 0; i < space.size(); ++i) e.parameters.push_back(parseNumber(fields[kFixedColumns + i], file, number));
    for (std::size_t k = 0; k < r.data_columns_.size(); ++k) {
      const std::string& text = fields[kFixedColumns + space.size() + k];
      if (!text.empty()) e.result.data.emplace_back(r.data_columns_[k], parseNumber(text, file, number));
    }
    e.result.simulated_time_s = loggedSimulatedSeconds(e.result);
    e.line = line;
    r.journal_.push_back(std::move(e));
  }
  return r;
}

void RunRecorder::continueAfter(std::size_t count) {
  // The log keeps the replayed lines as they were written; new rows are appended.
  const fs::path file = dir_ / kLog;
  csv_.open(file, std::ios::trunc);
  if (!csv_) throw InputError(file.string() + ": cannot write");
  if (count > 0) {
    csv_ << header_line_ << '\n';
    for (std::size_t i = 0; i < count && i < journal_.size(); ++i) csv_ << journal_[i].line << '\n';
  } else {
    data_columns_.clear();  // the header comes with the first new row
  }
  journal_.clear();
  csv_.flush();
}

void RunRecorder::writeHeader(const Evaluation& result) {
  csv_ << "evaluation,iteration,fitness,best_so_far,failure";
  for (const auto& p : space_) csv_ << ',' << csvField(p.name);
  for (const auto& [name, value] : result.data) {
    data_columns_.push_back(name);
    csv_ << ',' << csvField(name);
  }
  csv_ << '\n';
}

void RunRecorder::writeRow(std::uint64_t evaluation, std::uint64_t iteration, const ParameterVector& x,
                           const Evaluation& result) {
  const bool failed = !result.failure.empty();
  // best_so_far is the recorder's, updated by record() before this row is written.
  csv_ << evaluation << ',' << iteration << ',' << (failed ? "" : exactNumber(result.fitness)) << ','
       << (best_.any ? exactNumber(best_.fitness) : "") << ',' << csvField(result.failure);
  for (double v : x) csv_ << ',' << exactNumber(v);
  for (const auto& column : data_columns_) {
    csv_ << ',';
    for (const auto& [name, value] : result.data)
      if (name == column) { csv_ << exactNumber(value); break; }
  }
  csv_ << '\n';
}

void RunRecorder::record(std::uint64_t evaluation, std::uint64_t iteration, const ParameterVector& x,
                         const Evaluation& result, bool write) {
  const bool failed = !result.failure.empty();
  if (count_ == 0) first_ = result;
  ++count_;
  if (failed) {
    ++failures_;
  } else if (!best_.any || result.fitness > best_.fitness) {
    best_ = {true, evaluation, iteration, result.fitness, x, result};
  }
  if (write) {
    if (data_columns_.empty() && csv_.tellp() <= 0) writeHeader(result);
    writeRow(evaluation, iteration, x, result);
    csv_.flush();
  }
  eval_iteration_.push_back(static_cast<double>(iteration));
  eval_fitness_.push_back(failed ? NAN : result.fitness);
  best_fitness_.push_back(best_.any ? best_.fitness : NAN);
}

void RunRecorder::finish(nlohmann::ordered_json summary, const std::string& chart_title) {
  summary["evaluations"] = count_;
  summary["failed_evaluations"] = failures_;
  if (count_ > 0)
    summary["initial_fitness"] = first_.failure.empty() ? jsonNumber(first_.fitness) : nlohmann::ordered_json(nullptr);
  if (best_.any) {
    nlohmann::ordered_json params = nlohmann::ordered_json::object(), data = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < space_.size() && i < best_.parameters.size(); ++i)
      params[space_[i].name] = best_.parameters[i];
    for (const auto& [name, value] : best_.result.data)
      if (name.rfind("exp", 0) != 0) data[name] = jsonNumber(value);  // means; each experiment is in the log
    summary["best"] = {{"fitness", best_.fitness}, {"evaluation", best_.evaluation}, {"iteration", best_.iteration},
                       {"parameters", params}, {"data", data}};
  } else {
    summary["best"] = nullptr;
  }
  std::ofstream(dir_ / "summary.json") << summary.dump(2) << '\n';

  Chart chart;
  chart.title = chart_title;
  chart.x_label = "iteration";
  chart.y_label = "fitness (higher is better)";
  chart.series.push_back({"current (each evaluation)", "#1f77b4", true, eval_iteration_, eval_fitness_});
  chart.series.push_back({"best so far", "#d62728", false, eval_iteration_, best_fitness_});
  // The y axis spans the best-so-far curve: early wild points sit on the bottom edge.
  for (double b : best_fitness_)
    if (std::isfinite(b)) { chart.y_min = b; break; }
  std::ofstream(dir_ / "fitness.svg") << renderSvg(chart);
}

}  // namespace skillforge::kernel
