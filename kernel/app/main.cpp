// skillforge: the kernel executable. Exit codes: 0 success, 2 bad input, 1 failure at run time.
#include <iostream>

#include "commands.hpp"
#include "skillforge/error.hpp"
#include "skillforge/version.hpp"

int main(int argc, char** argv) {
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
