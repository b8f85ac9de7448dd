#include "server_installation.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include <skillforge/error.hpp>

namespace skillforge::simspark {
namespace {

namespace fs = std::filesystem;

const char* const kInstallHint =
    "install rcssserver3d (or give its path in serverCommand), or connect to a running server with server = \"connect\"";

// rcssserver3d's own default prefix, and the one ../shared/rcssserver3d/install.sh uses: looked
// in after PATH, so a server installed there needs no PATH change.
const char* const kUsualFolders[] = {"/usr/local/bin", "/opt/rcssserver3d/bin"};

fs::path onPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0 ? fs::absolute(program) : fs::path();
  const char* path = std::getenv("PATH");
  std::vector<std::string> folders;
  std::stringstream list(path ? path : "");
  for (std::string folder; std::getline(list, folder, ':');) folders.push_back(folder.empty() ? "." : folder);
  folders.insert(folders.end(), std::begin(kUsualFolders), std::end(kUsualFolders));
  for (const std::string& folder : folders) {
    const fs::path candidate = fs::path(folder) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return fs::absolute(candidate);
  }
  return {};
}

// <prefix>/share/<folder>/<name>, else the first <name> anywhere under <prefix>/share.
fs::path installedFile(const fs::path& prefix, const char* folder, const char* name) {
  const fs::path share = prefix / "share";
  if (const fs::path direct = share / folder / name; fs::is_regular_file(direct)) return direct;
  std::vector<fs::path> found;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(share, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->path().filename() == name && it->is_regular_file(ec)) found.push_back(it->path());
  if (found.empty())
    throw InputError("simspark: the server installed at " + prefix.string() + " has no " + name + " under " +
                     share.string() + " (an incomplete installation?); reinstall rcssserver3d, or give a folder with " +
                     "spark.rb, rcssserver3d.rb and naosoccersim.rb as serverSettings");
  std::sort(found.begin(), found.end());
  return found.front();
}

// A line SkillForge changes: the first line of `file` whose text, after leading blanks, starts
// with `key` (not followed by more of a name) becomes `line`.
struct Change {
  const char* file;
  const char* key;
  const char* line;
};
constexpr Change kChanges[] = {
    {"spark.rb", "$agentSyncMode", "$agentSyncMode = true"},  // one cycle per agent (syn)
    {"spark.rb", "$serverMultiThreadedMode", "$serverMultiThreadedMode = false"},  // crashes with a monitor
    {"spark.rb", "$monitorStep", "$monitorStep = 0.02"},  // a monitor message (and command read) per cycle
    {"rcssserver3d.rb", "$enableRealTimeMode", "$enableRealTimeMode = false"},  // as fast as the agent allows
    {"naosoccersim.rb", "addSoccerVar('BeamNoiseXY'", "addSoccerVar('BeamNoiseXY', 0.0)"},
    {"naosoccersim.rb", "addSoccerVar('BeamNoiseAngle'", "addSoccerVar('BeamNoiseAngle', 0.0)"},
};

bool startsWithKey(const std::string& line, const std::string& key) {
  const std::size_t start = line.find_first_not_of(" \t");
  if (start == std::string::npos || line.compare(start, key.size(), key) != 0) return false;
  const std::size_t after = start + key.size();
  if (after == line.size()) return true;
  const char c = line[after];
  return !(std::isalnum(static_cast<unsigned char>(c)) || c == '_');
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("simspark: cannot read " + file.string());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `text` of the settings file called `name` (read from `path`) with SkillForge's changes.
std::string changed(const std::string& text, const std::string& name, const fs::path& path) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (const Change& change : kChanges) {
    if (name != change.file) continue;
    const auto it = std::find_if(lines.begin(), lines.end(), [&](const std::string& l) { return startsWithKey(l, change.key); });
    if (it == lines.end())
      throw InputError("simspark: " + path.string() + " has no " + change.key +
                       " line to change; it is not an rcssserver3d 0.7 " + name + " (SkillForge needs that setting)");
    *it = change.line;
  }
  std::string out;
  for (const std::string& line : lines) out += line + '\n';
  return out;
}

fs::path sourceOf(const ServerInstallation& server, const fs::path& settings_dir, const std::string& name) {
  if (!settings_dir.empty()) return settings_dir / name;
  return installedFile(server.prefix, name == "spark.rb" ? "simspark" : "rcssserver3d", name.c_str());
}

}  // namespace

ServerInstallation findServer(const std::string& command) {
  std::stringstream words(command);
  std::string program;
  words >> program;
  if (program.empty()) throw InputError("simspark: serverCommand is empty; " + std::string(kInstallHint));
  ServerInstallation server;
  server.program = onPath(program);
  if (server.program.empty())
    throw InputError("simspark: " + program + " is not installed (" +
                     (program.find('/') != std::string::npos ? "no such executable"
                                                              : "not on PATH, nor in /usr/local/bin or /opt/rcssserver3d/bin") +
                     "): " + kInstallHint);
  std::error_code ec;
  const fs::path real = fs::canonical(server.program, ec);
  server.prefix = (ec ? server.program : real).parent_path().parent_path();
  return server;
}

void checkServerSettings(const ServerInstallation& server, const fs::path& settings_dir) {
  if (!settings_dir.empty()) {
    if (!fs::is_directory(settings_dir))
      throw InputError("simspark: serverSettings '" + settings_dir.string() + "' is not a folder");
    for (const char* name : kSettingsFiles)
      if (!fs::is_regular_file(settings_dir / name))
        throw InputError("simspark: serverSettings '" + settings_dir.string() + "' has no " + name +
                         "; put a copy of the installed one there (from " + (server.prefix / "share").string() +
                         "), or leave serverSettings out to use the installed settings");
  }
  for (const char* name : kSettingsFiles) {
    const fs::path path = sourceOf(server, settings_dir, name);
    changed(readText(path), name, path);
  }
}

void writeServerSettings(const ServerInstallation& server, const fs::path& settings_dir, const fs::path& dest) {
  checkServerSettings(server, settings_dir);
  std::error_code ec;
  fs::create_directories(dest, ec);
  if (!settings_dir.empty()) fs::copy(settings_dir, dest, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
  if (ec) throw RuntimeError("simspark: cannot write the server's settings into " + dest.string() + ": " + ec.message());
  for (const char* name : kSettingsFiles) {
    const fs::path path = sourceOf(server, settings_dir, name);
    std::ofstream out(dest / name, std::ios::trunc);
    out << changed(readText(path), name, path);
    if (!out) throw RuntimeError("simspark: cannot write " + (dest / name).string());
  }
}

}  // namespace skillforge::simspark
