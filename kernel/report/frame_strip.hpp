// Still frames of a replay side by side in one SVG, for documents (like the thesis's figures 3.5
// and 3.8): an orthographic drawing of every body's shapes and the ball, from the side, the front
// or above. The stills span the part of the first segment where the robot moves.
#pragma once

#include <filesystem>
#include <optional>
#include <utility>
#include <string>

#include "report/replay.hpp"

namespace skillforge::kernel {

enum class StripView { Side, Front, Top };

StripView stripViewFromName(const std::string& name);  // "side" | "front" | "top"

// `window_s` (from, to), when given, replaces the choice of the moving part: stills from `from`
// to `to` seconds of replay time. Throws InputError when the file cannot be written, the replay
// has no bodies to draw, or the window holds no frame.
void writeFrameStrip(const Replay& replay, const std::filesystem::path& file, int frames, StripView view,
                     std::optional<std::pair<double, double>> window_s = std::nullopt);

}  // namespace skillforge::kernel
