// skillforge view REPLAY [--out PAGE.html] [--strip STRIP.svg [--frames N] [--between A,B] [--from side|front|top]]:
// a recorded replay as a page that plays it in a browser, offline, and as still frames for documents.
#include <iostream>

#include "commands.hpp"
#include "report/frame_strip.hpp"
#include "report/replay.hpp"
#include "report/viewer_page.hpp"

namespace skillforge::cli {

void addViewCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("view", "Write a page that plays a recorded replay (and, optionally, a strip of stills)");
  struct Args {
    std::string replay, out, strip, view = "side";
    int frames = 6;
    std::vector<double> between;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("REPLAY", args->replay, "a replay from skillforge run --record or skillforge plan --record")->required();
  cmd->add_option("--out", args->out, "the page to write (default: the replay's name with .html)");
  cmd->add_option("--strip", args->strip, "also draw still frames side by side into this SVG file");
  cmd->add_option("--frames", args->frames, "how many stills in the strip")->check(CLI::Range(1, 50));
  cmd->add_option("--between", args->between, "the strip's stills from A to B seconds: A,B (default: where the robot moves)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--from", args->view, "the strip's point of view: side, front or top")
      ->check(CLI::IsMember({"side", "front", "top"}));
  cmd->callback([args, &exit_code] {
    const kernel::Replay replay = kernel::readReplay(args->replay);  // refuses what is not a replay, saying why
    std::filesystem::path out = args->out;
    if (out.empty()) {
      out = args->replay;  // kick.replay.json -> kick.replay.html
      if (out.extension() == ".json") out.replace_extension(".html");
      else out += ".html";
    }
    kernel::writeViewerPage(out, "SkillForge replay: " + std::filesystem::path(args->replay).filename().string(), "",
                            {{replay.title, kernel::replayJson(replay)}});
    std::cout << "page: " << out.string() << " (" << replay.frames.size() << " frames)\n";
    if (!args->strip.empty()) {
      std::optional<std::pair<double, double>> window;
      if (args->between.size() == 2) window = std::pair{args->between[0], args->between[1]};
      kernel::writeFrameStrip(replay, args->strip, args->frames, kernel::stripViewFromName(args->view), window);
      std::cout << "strip: " << args->strip << '\n';
    }
    exit_code = 0;
  });
}

}  // namespace skillforge::cli
