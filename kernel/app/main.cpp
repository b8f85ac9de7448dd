// skillforge: the kernel executable. Exit codes: 0 success, 2 bad input, 1 failure at run time,
// 130 an optimization interrupted (Ctrl-C, SIGTERM) with its files written.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/crash_report.hpp"
#include "core/nearest_name.hpp"
#include "skillforge/error.hpp"
#include "skillforge/version.hpp"

int main(int argc, char** argv) {
  skillforge::kernel::installCrashReport();
  CLI::App app{"SkillForge: optimize and plan soccer skills for simulated NAO humanoids"};
  app.set_version_flag("--version", std::string("skillforge (SDK ") + SKILLFORGE_SDK_VERSION_STRING +
                                        ", ABI " + SKILLFORGE_STRINGIFY(SKILLFORGE_ABI_VERSION) + ")");
  app.require_subcommand(1);
  int exit_code = 0;
  skillforge::cli::addPluginsCommand(app, exit_code);
  skillforge::cli::addCheckCommand(app, exit_code);
  skillforge::cli::addOptimizeCommand(app, exit_code);
  skillforge::cli::addRunCommand(app, exit_code);
  skillforge::cli::addPlanCommand(app, exit_code);
  skillforge::cli::addFidelityCommand(app, exit_code);
  skillforge::cli::addViewCommand(app, exit_code);
  skillforge::cli::addCalibrateCommand(app, exit_code);
  skillforge::cli::addCompareCommand(app, exit_code);

  try {
    // A misspelt command is named, with the nearest one (CLI11 would say "A subcommand is required").
    if (argc > 1 && argv[1][0] != '-') {
      std::vector<std::string> names;
      for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(command->get_name());
      if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
        const std::string near = skillforge::kernel::nearestName(argv[1], names);
        throw skillforge::InputError(std::string("unknown command '") + argv[1] + "'" +
                                     (near.empty() ? "" : "; did you mean '" + near + "'?") +
                                     " (commands: " + skillforge::kernel::joinNames(names) + ")");
      }
    }
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "skillforge: error: " << e.what() << " (see skillforge --help)\n";
    return 2;
  } catch (const skillforge::InputError& e) {
    std::cerr << "skillforge: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "skillforge: failed: " << e.what() << '\n';
    return 1;
  }
  return exit_code;
}
