// Where an installed rcssserver3d keeps its settings, found from the server command itself, and
// the sync-mode settings SkillForge runs it with. No settings need to be written by hand:
//  - the server is the command's first word: a path, or a program on PATH (then in /usr/local/bin
//    and /opt/rcssserver3d/bin, where it is usually installed); its install prefix is the folder
//    above the one it is in (symbolic links followed: /usr/local/bin/rcssserver3d -> /opt/x/bin);
//  - spark.rb lies under <prefix>/share/simspark, rcssserver3d.rb and naosoccersim.rb under
//    <prefix>/share/rcssserver3d (any depth below <prefix>/share is searched);
//  - the settings a server of SkillForge's needs are changed in copies of them (those of the
//    official captures): sync mode, one server thread, a monitor message per cycle, no real-time
//    timer, no beam noise (SkillForge moves the robot with the trainer, which the server's beam
//    noise does not touch; beamNoise is the plugin's own).
#pragma once

#include <filesystem>
#include <string>

namespace skillforge::simspark {

struct ServerInstallation {
  std::filesystem::path program;  // the server executable, absolute
  std::filesystem::path prefix;   // its install prefix, where its settings files are looked for
};

// Throws InputError (one line: what is missing, where it was looked for, what to do) when the
// command is not installed.
ServerInstallation findServer(const std::string& command);

// The three settings files a user's folder must hold, when one is given as serverSettings.
inline constexpr const char* kSettingsFiles[] = {"spark.rb", "rcssserver3d.rb", "naosoccersim.rb"};

// Checks that `settings_dir` (empty: none) is a folder with the three files, or else that the
// installation has them, and that every file has the lines SkillForge changes. Throws
// InputError naming the file.
void checkServerSettings(const ServerInstallation& server, const std::filesystem::path& settings_dir);

// Writes the settings into `dest` (made if absent): every file of `settings_dir` (empty: none),
// else the installed ones, with SkillForge's changes. Throws InputError as checkServerSettings,
// RuntimeError when `dest` cannot be written.
void writeServerSettings(const ServerInstallation& server, const std::filesystem::path& settings_dir,
                         const std::filesystem::path& dest);

}  // namespace skillforge::simspark
