// skillforge compare CONFIG --simulator FILE [--simulator FILE2] [--behaviour FILE] [--seed N] [--out DIR] [--json]:
// the config's experiments on two simulators, side by side, to see whether a behaviour holds on
// the other one (the official server) before a match (docs/fidelity.md).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "experiment/trace_writer.hpp"
#include "experiment_options.hpp"
#include "report/path_overlay.hpp"
#include "tools/simulator_comparison.hpp"

namespace skillforge::cli {
namespace {
namespace fs = std::filesystem;
using kernel::Side;

std::string number(double v, int decimals, bool sign = false) {
  if (!std::isfinite(v)) return "-";
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0;  // no "-0.00" for a rounding error
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << (sign ? std::showpos : std::noshowpos) << v;
  return s.str();
}

std::string yesNo(double v) { return v != 0 ? "yes" : "no"; }

void row(std::ostream& out, const std::string& label, const std::string& a, const std::string& b,
         const std::string& difference, const std::string& note = "") {
  std::ostringstream line;
  line << "  " << std::left << std::setw(26) << label << std::right << std::setw(12) << a << std::setw(12) << b
       << std::setw(12) << difference << (note.empty() ? "" : "   " + note);
  std::string text = line.str();
  text.erase(text.find_last_not_of(' ') + 1);
  out << text << '\n';
}

// The rows an experiment and the mean share; a mean has rates where an experiment has yes or no.
void printRows(std::ostream& out, const kernel::SideNumbers& a, const kernel::SideNumbers& b,
               const kernel::Differences& d, bool of_mean) {
  row(out, "ball distance (m)", number(a.ball_distance_m, 3), number(b.ball_distance_m, 3), number(d.ball_distance_m, 3, true));
  row(out, "ball direction (deg)", number(a.ball_direction_deg, 1), number(b.ball_direction_deg, 1),
      number(d.ball_direction_deg, 1, true));
  if (of_mean) {
    row(out, "fall rate", number(a.fell, 2), number(b.fell, 2), "");
    row(out, "falls agree (share)", "", "", number(d.falls_agree, 2));
  } else {
    row(out, "fell", yesNo(a.fell), yesNo(b.fell), "");
    row(out, "falls agree", "", "", yesNo(d.falls_agree));
  }
  row(out, "agent displacement x (m)", number(a.agent_dx_m, 3), number(b.agent_dx_m, 3), number(d.agent_dx_m, 3, true));
  row(out, "agent displacement y (m)", number(a.agent_dy_m, 3), number(b.agent_dy_m, 3), number(d.agent_dy_m, 3, true));
  row(out, "agent turn (deg)", number(a.agent_turn_deg, 1), number(b.agent_turn_deg, 1), number(d.agent_turn_deg, 1, true));
  row(out, "behaviour duration (s)", number(a.behaviour_duration_s, 2), number(b.behaviour_duration_s, 2),
      number(d.behaviour_duration_s, 2, true));
  const std::size_t worst = d.worstJoint();
  const std::string worst_note = std::isfinite(d.joint_angle_rms_per_joint_deg[worst])
      ? "worst " + std::string(kJoints[worst].name) + " (" + std::string(kJoints[worst].alias) + ") " +
            number(d.joint_angle_rms_per_joint_deg[worst], 2)
      : "";
  row(out, "joint angles RMS (deg)", "", "", number(d.joint_angle_rms_deg, 2), worst_note);
  row(out, "torso height RMS (m)", "", "", number(d.torso_height_rms_m, 4));
}

void printText(const kernel::ComparisonReport& r, const std::string& behaviour, std::ostream& out) {
  const std::size_t n = r.experiments.size();
  out << "compare " << behaviour << " (" << r.config << "), seed " << r.seed << ", " << n
      << (n == 1 ? " experiment" : " experiments") << " on each of\n"
      << "  A = " << r.a.label() << "\n  B = " << r.b.label() << "\n";
  for (const auto& e : r.experiments) {
    out << '\n' << std::left << std::setw(28) << "experiment " + std::to_string(e.index) << std::right << std::setw(12)
        << "A" << std::setw(12) << "B" << std::setw(12) << "B - A" << "   (seed " << e.seed << ")\n";
    if (!e.a.failure.empty()) out << "  A FAILED: " << e.a.failure << '\n';
    if (!e.b.failure.empty()) out << "  B FAILED: " << e.b.failure << '\n';
    printRows(out, kernel::SideNumbers::of(e.a), kernel::SideNumbers::of(e.b), e.difference, false);
    row(out, "cycles (compared)", std::to_string(e.cycles_a), std::to_string(e.cycles_b),
        std::to_string(e.difference.cycles_compared));
  }
  const kernel::ComparisonMean m = r.mean();
  out << '\n';
  if (m.experiments == 0) {
    out << "mean: no experiment ran to its end on both sides\n";
    return;
  }
  const std::string title = "mean of " + std::to_string(m.experiments) +
                            (static_cast<std::size_t>(m.experiments) == n ? "" : " complete") +
                            (m.experiments == 1 ? " experiment" : " experiments");
  out << std::left << std::setw(28) << title << std::right << std::setw(12) << "A" << std::setw(12) << "B"
      << std::setw(12) << "B - A" << '\n';
  printRows(out, m.a, m.b, m.difference, true);
}

// --out DIR: what it writes while the experiments run, and after.
kernel::SimulatorComparison::Hooks outputHooks(const fs::path& dir, const kernel::SimulatorComparison& comparison) {
  kernel::SimulatorComparison::Hooks hooks;
  // Every cycle of each side, as `run --trace` writes it: a recording of that simulator.
  hooks.observe = [dir](Side side, int k) -> kernel::CycleObserver {
    const std::string name = std::string(side == Side::A ? "a" : "b") + ".exp" + std::to_string(k) + ".csv";
    auto writer = std::make_shared<kernel::TraceWriter>(dir / name);
    return [writer, observe = writer->observer()](const Simulator& s, const Perception& p, const GroundTruth& g,
                                                   const JointVelocities& c) { observe(s, p, g, c); };
  };
  hooks.compared = [dir, &comparison](int k, const kernel::ExperimentRecording& a, const kernel::ExperimentRecording& b) {
    kernel::writePathOverlay(dir / ("paths.exp" + std::to_string(k) + ".svg"),
                             comparison.behaviourName() + ", experiment " + std::to_string(k),
                             {{"A", comparison.simulator(Side::A).label(), &a.truth},
                              {"B", comparison.simulator(Side::B).label(), &b.truth}});
  };
  return hooks;
}

}  // namespace

void addCompareCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("compare", "Run a run config's experiments on two simulators and compare them side by side");
  struct Args {
    std::string config, out, behaviour;
    std::vector<std::string> simulators;
    bool json = false;
    std::optional<std::uint64_t> seed;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("CONFIG", args->config, "the run config")->required();
  addSimulatorsOption(*cmd, args->simulators);
  addBehaviourOption(*cmd, args->behaviour, "compare this behaviour file");
  addSeedOption(*cmd, args->seed);
  cmd->add_option("--out", args->out,
                  "write here: paths.exp<k>.svg (both sides' paths from above), a.exp<k>.csv and b.exp<k>.csv "
                  "(every cycle, as run --trace writes it) and report.json");
  cmd->add_flag("--json", args->json, "print the report as one JSON object");
  cmd->callback([args, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    kernel::SimulatorComparison comparison(args->config, registry, args->seed, args->simulators,
                                           behaviourReplacement(args->behaviour));
    const fs::path out = args->out;
    kernel::SimulatorComparison::Hooks hooks;
    if (!out.empty()) {
      std::error_code error;
      fs::create_directories(out, error);
      if (error) throw InputError(out.string() + ": cannot create the output folder: " + error.message());
      comparison.setDiagnosticsDir(out);  // a simulator that fails leaves its server's log there
      hooks = outputHooks(out, comparison);
    }
    const kernel::ComparisonReport report = comparison.run(hooks);
    const nlohmann::ordered_json json = kernel::toJson(report);
    if (!out.empty()) {
      std::ofstream file(out / "report.json");
      if (!(file << json.dump(2) << '\n')) throw InputError((out / "report.json").string() + ": cannot write the report");
    }
    if (args->json) std::cout << json.dump(2) << '\n';
    else printText(report, comparison.behaviourName(), std::cout);
    exit_code = report.anyFailed() ? 1 : 0;
  });
}

}  // namespace skillforge::cli
