// The self-contained HTML page that plays replays: `skillforge view` writes one for a replay file,
// an optimization writes report.html with two. The viewer's script (three.js included) is the
// bundle built from kernel/viewer, read from beside the executable and inlined, so the page
// needs no network and no other file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace skillforge::kernel {

struct PageReplay {
  std::string heading;
  std::string replay_json;  // as replayJson() or a replay file holds it
};

// Where the viewer bundle is: share/skillforge/viewer/viewer.js beside bin/.
std::filesystem::path viewerBundlePath();

// `intro_html` goes above the replays (a report's summary). Throws InputError when the bundle is
// missing (the viewer was not built) or the page cannot be written.
void writeViewerPage(const std::filesystem::path& file, const std::string& title, const std::string& intro_html,
                     const std::vector<PageReplay>& replays);

}  // namespace skillforge::kernel
