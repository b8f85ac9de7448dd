#include "report/run_report.hpp"

#include <sstream>

#include "core/file_text.hpp"
#include "report/markup.hpp"
#include "report/viewer_page.hpp"

namespace skillforge::kernel {
namespace {

std::string number(const nlohmann::ordered_json& v, int digits = 4) {
  if (!v.is_number()) return "-";
  std::ostringstream out;
  out.precision(digits);
  out << v.get<double>();
  return out.str();
}

// The member, or null: summary.json's members depend on the run (no validation, no behaviour).
const nlohmann::ordered_json& member(const nlohmann::ordered_json& j, const char* key) {
  static const nlohmann::ordered_json none;
  if (!j.is_object()) return none;
  const auto it = j.find(key);
  return it == j.end() ? none : *it;
}

std::string text(const nlohmann::ordered_json& j) { return j.is_null() ? "-" : j.is_string() ? j.get<std::string>() : j.dump(); }

std::string row(const std::string& name, const std::string& value) {
  return "<tr><td>" + escapeMarkup(name) + "</td><td><b>" + escapeMarkup(value) + "</b></td></tr>\n";
}

}  // namespace

void writeRunReport(const std::filesystem::path& run_dir, const std::vector<Replay>& replays) {
  const auto summary = nlohmann::ordered_json::parse(readFileText(run_dir / "summary.json"));
  const auto& best = member(summary, "best");
  std::string table = "<table class=\"summary\">\n";
  table += row("algorithm", text(member(member(summary, "algorithm"), "name")) + ", seed " + text(member(summary, "seed")));
  table += row("evaluations", text(member(summary, "evaluations")) + " (" + text(member(summary, "stop_reason")) + ")");
  table += row("initial fitness", number(member(summary, "initial_fitness")));
  if (best.is_object()) {
    table += row("best fitness", number(member(best, "fitness")) + " at iteration " + text(member(best, "iteration")));
    const auto& b = member(summary, "best_behaviour");
    if (b.is_object()) {
      table += row("best: ball distance", number(member(b, "ball_distance_m"), 3) + " m");
      table += row("best: behaviour duration", number(member(b, "behaviour_duration_s"), 3) + " s");
      table += row("best: fell", number(member(b, "fell_fraction"), 2) + " of its experiments");
    }
  }
  const auto& v = member(summary, "validation");
  if (v.is_object())
    table += row("validated (" + text(member(v, "experiments")) + " fresh experiments)",
                 "initial " + number(member(member(v, "initial"), "fitness")) + ", best " +
                     number(member(member(v, "best"), "fitness")));
  table += row("simulated / wall time", number(member(summary, "simulated_time_s"), 4) + " s / " +
                                            number(member(summary, "wall_time_s"), 3) + " s");
  table += "</table>\n";
  const std::string chart = readFileText(run_dir / "fitness.svg");
  std::vector<PageReplay> pages;
  for (const Replay& r : replays) pages.push_back({r.title, replayJson(r)});
  writeViewerPage(run_dir / "report.html", "SkillForge run: " + text(member(summary, "name")),
                  table + "<div class=\"chart\">" + chart + "</div>\n", pages);
}

}  // namespace skillforge::kernel
