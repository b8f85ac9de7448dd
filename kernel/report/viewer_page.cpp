#include "report/viewer_page.hpp"

#include <fstream>
#include <sstream>

#include "core/file_text.hpp"
#include "report/markup.hpp"
#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {

constexpr const char* kStyle = R"css(
body { font-family: system-ui, sans-serif; margin: 16px; color: #1d2733; background: #f6f8fa; }
h1 { font-size: 20px; margin: 0 0 12px; }
h2 { font-size: 15px; margin: 0 0 6px; }
.replays { display: flex; flex-wrap: wrap; gap: 16px; }
section.replay { flex: 1 1 560px; min-width: 360px; background: white; border-radius: 8px; padding: 10px;
                 box-shadow: 0 1px 3px rgba(0,0,0,.15); }
.canvas-box { width: 100%; height: 420px; }
.canvas-box canvas { width: 100%; height: 100%; display: block; border-radius: 4px; cursor: grab; }
.controls { display: flex; align-items: center; gap: 8px; margin-top: 8px; }
.controls .scrub { flex: 1; }
.controls .time { font-variant-numeric: tabular-nums; min-width: 120px; text-align: right; }
.hint { color: #5a6775; font-size: 12px; margin-top: 4px; }
table.summary { border-collapse: collapse; margin-bottom: 12px; }
table.summary td { padding: 2px 10px 2px 0; }
)css";

// JSON inside <script>: "</" would end the element early; "<\/" is the same JSON string.
std::string forScriptElement(std::string json) {
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.insert(at + 1, "\\");
  return json;
}

}  // namespace

std::filesystem::path viewerBundlePath() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return (exe.parent_path() / SKILLFORGE_VIEWER_RELDIR / "viewer.js").lexically_normal();
}

void writeViewerPage(const std::filesystem::path& file, const std::string& title, const std::string& intro_html,
                     const std::vector<PageReplay>& replays) {
  const std::filesystem::path bundle = viewerBundlePath();
  if (!replays.empty() && !std::filesystem::exists(bundle))
    throw InputError("the replay viewer was not built (" + bundle.string() +
                     " is missing): run scripts/install-deps.sh, then build again");
  std::ostringstream page;
  page << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" << escapeMarkup(title)
       << "</title>\n<style>" << kStyle << "</style></head>\n<body>\n<h1>" << escapeMarkup(title) << "</h1>\n"
       << intro_html << "\n<div class=\"replays\">\n";
  for (const PageReplay& r : replays) {
    page << "<section class=\"replay\"><h2>" << escapeMarkup(r.heading) << "</h2>\n<div class=\"canvas-box\"></div>\n"
         << "<div class=\"controls\"><button class=\"play\" type=\"button\">Play</button>"
         << "<select class=\"speed\" title=\"speed\"><option value=\"0.25\">0.25x</option><option value=\"0.5\">0.5x"
            "</option><option value=\"1\" selected>1x</option><option value=\"2\">2x</option><option value=\"4\">4x"
            "</option></select>"
         << "<input class=\"scrub\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" title=\"frame\">"
         << "<span class=\"time\"></span><select class=\"segment\" title=\"experiment\"></select></div>\n"
         << "<div class=\"hint\">drag: orbit, right-drag: pan, wheel: zoom</div>\n"
         << "<script type=\"application/json\" class=\"replay-data\">" << forScriptElement(r.replay_json)
         << "</script></section>\n";
  }
  page << "</div>\n";
  if (!replays.empty()) page << "<script>" << readFileText(bundle) << "</script>\n";
  page << "</body></html>\n";
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError(file.string() + ": cannot write the page (does the folder exist?)");
  out << page.str();
  if (!out) throw InputError(file.string() + ": writing the page failed (disk full?)");
}

}  // namespace skillforge::kernel
