#include "report/frame_strip.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {

struct V {
  double x = 0, y = 0, z = 0;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(double s, V a) { return {s * a.x, s * a.y, s * a.z}; }
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V fromVec(const Vec3& v) { return {v.x, v.y, v.z}; }

V rotate(const Pose& q, V v) {  // v' = q v q*
  const V u{q.qx, q.qy, q.qz};
  const V t = 2.0 * cross(u, v);
  return v + q.qw * t + cross(u, t);
}

// The camera: screen right, screen up, and the direction toward the viewer.
struct Camera {
  V right, up, toward;
};
Camera cameraFor(StripView view) {
  switch (view) {
    case StripView::Side: return {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}};   // from the robot's right
    case StripView::Front: return {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}};   // facing the robot
    case StripView::Top: return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  }
  return {};
}

struct Polygon {
  std::vector<V> points;  // world
  double depth = 0;       // along `toward`: larger is nearer
  double shade = 1;
  std::string colour;
};

std::string rgb(double shade, int r, int g, int b) {
  const auto c = [&](int v) { return std::clamp(static_cast<int>(std::lround(v * shade)), 0, 255); };
  std::ostringstream out;
  out << "rgb(" << c(r) << ',' << c(g) << ',' << c(b) << ')';
  return out.str();
}

// The faces of one box, those that face the camera, shaded by a light from above and behind the viewer.
void boxFaces(const Pose& pose, const BodyShape& shape, const Camera& cam, std::vector<Polygon>& out) {
  const V h{shape.size_m.x / 2, shape.size_m.y / 2, shape.size_m.z / 2};
  const V centre = fromVec(pose.position_m) + rotate(pose, fromVec(shape.centre_m));
  const std::array<V, 3> axis = {rotate(pose, {1, 0, 0}), rotate(pose, {0, 1, 0}), rotate(pose, {0, 0, 1})};
  const std::array<double, 3> half = {h.x, h.y, h.z};
  const V light = (1.0 / std::sqrt(3.0)) * (cam.toward + cam.up + 0.5 * cam.right);
  for (int a = 0; a < 3; ++a)
    for (const double sign : {-1.0, 1.0}) {
      const V normal = sign * axis[a];
      if (dot(normal, cam.toward) <= 1e-9) continue;  // faces away
      const V face_centre = centre + (sign * half[a]) * axis[a];
      const V e1 = half[(a + 1) % 3] * axis[(a + 1) % 3], e2 = half[(a + 2) % 3] * axis[(a + 2) % 3];
      Polygon p{{face_centre - e1 - e2, face_centre + e1 - e2, face_centre + e1 + e2, face_centre - e1 + e2},
                dot(face_centre, cam.toward), 0.45 + 0.55 * std::max(0.0, dot(normal, light)), ""};
      p.colour = rgb(p.shade, 70, 120, 225);
      out.push_back(std::move(p));
    }
}

// How much the robot moved from one frame to the next (sum over bodies, metres).
double motion(const ReplayFrame& a, const ReplayFrame& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.bodies.size() && i < b.bodies.size(); ++i) {
    const Vec3 &p = a.bodies[i].position_m, &q = b.bodies[i].position_m;
    m += std::abs(p.x - q.x) + std::abs(p.y - q.y) + std::abs(p.z - q.z);
  }
  return m;
}

}  // namespace

StripView stripViewFromName(const std::string& name) {
  if (name == "front") return StripView::Front;
  if (name == "top") return StripView::Top;
  return StripView::Side;
}

void writeFrameStrip(const Replay& replay, const std::filesystem::path& file, int frames, StripView view,
                     std::optional<std::pair<double, double>> window_s) {
  if (replay.bodies.empty() || replay.frames.empty() || replay.frames.front().bodies.empty())
    throw InputError(file.string() + ": the replay has no bodies to draw (was it recorded from a simulator?)");
  const std::size_t first = replay.segments.empty() ? 0 : replay.segments.front().first_frame;
  const std::size_t end = replay.segments.size() > 1 ? replay.segments[1].first_frame : replay.frames.size();
  // The stills span the frames where the robot really moves: more than a tenth of its fastest
  // motion per cycle (sway and sensor-noise corrections stay below that).
  double fastest = 0;
  for (std::size_t f = first; f + 1 < end; ++f) fastest = std::max(fastest, motion(replay.frames[f], replay.frames[f + 1]));
  const double moving = std::max(0.001 * static_cast<double>(replay.bodies.size()), 0.1 * fastest);
  std::size_t from = first, to = end - 1;
  while (from + 1 < end && motion(replay.frames[from], replay.frames[from + 1]) < moving) ++from;
  while (to > from && motion(replay.frames[to - 1], replay.frames[to]) < moving) --to;
  if (window_s) {
    from = first;
    while (from < end && replay.frames[from].time_s < window_s->first) ++from;
    to = from;
    while (to + 1 < end && replay.frames[to + 1].time_s <= window_s->second) ++to;
    if (from >= end || replay.frames[from].time_s > window_s->second)
    {
      std::ostringstream message;
      message << file.string() << ": no frame between " << window_s->first << " and " << window_s->second
              << " s (the replay's first segment ends at " << replay.frames[end - 1].time_s << " s)";
      throw InputError(message.str());
    }
  }
  std::vector<std::size_t> chosen;
  for (int k = 0; k < frames; ++k)
    chosen.push_back(frames == 1 ? from : from + (to - from) * static_cast<std::size_t>(k) / static_cast<std::size_t>(frames - 1));

  const Camera cam = cameraFor(view);
  const auto u = [&](V p) { return dot(p, cam.right); };
  const auto v = [&](V p) { return dot(p, cam.up); };
  // One window for every still: the robot's extent over the chosen frames, with a margin.
  double u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
  for (std::size_t f : chosen)
    for (const Pose& p : replay.frames[f].bodies) {
      const V c = fromVec(p.position_m);
      u_lo = std::min(u_lo, u(c)), u_hi = std::max(u_hi, u(c)), v_lo = std::min(v_lo, v(c)), v_hi = std::max(v_hi, v(c));
    }
  const double margin = 0.15;
  u_lo -= margin, u_hi += margin, v_lo -= margin, v_hi += margin;
  if (view != StripView::Top) v_lo = std::min(v_lo, -0.03);  // the ground is in the picture
  const double scale = 300.0 / std::max(u_hi - u_lo, v_hi - v_lo);  // pixels per metre
  const double panel_w = (u_hi - u_lo) * scale, panel_h = (v_hi - v_lo) * scale + 22, gap = 8;
  const auto sx = [&](V p, double left) { return left + (u(p) - u_lo) * scale; };
  const auto sy = [&](V p) { return (v_hi - v(p)) * scale; };

  std::ostringstream svg;
  svg.precision(5);
  const double width = chosen.size() * (panel_w + gap) - gap;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << panel_h
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const ReplayFrame& f = replay.frames[chosen[k]];
    const double left = k * (panel_w + gap);
    svg << "<g><clipPath id=\"c" << k << "\"><rect x=\"" << left << "\" y=\"0\" width=\"" << panel_w << "\" height=\""
        << panel_h - 22 << "\"/></clipPath>\n<g clip-path=\"url(#c" << k << ")\">\n";
    svg << "<rect x=\"" << left << "\" y=\"0\" width=\"" << panel_w << "\" height=\"" << panel_h - 22
        << "\" fill=\"#eef3f7\"/>\n";
    if (view != StripView::Top)
      svg << "<rect x=\"" << left << "\" y=\"" << sy({0, 0, 0}) << "\" width=\"" << panel_w << "\" height=\""
          << panel_h << "\" fill=\"#7fb77f\"/>\n";
    std::vector<Polygon> polygons;
    for (std::size_t b = 0; b < f.bodies.size() && b < replay.bodies.size(); ++b)
      for (const BodyShape& shape : replay.bodies[b].shapes) {
        if (shape.kind == BodyShape::Kind::Box) {
          boxFaces(f.bodies[b], shape, cam, polygons);
        } else {
          const V c = fromVec(f.bodies[b].position_m) + rotate(f.bodies[b], fromVec(shape.centre_m));
          polygons.push_back({{c, {shape.size_m.x, 0, 0}}, dot(c, cam.toward), 1, "sphere"});
        }
      }
    const V ball = fromVec(f.ball_m);
    polygons.push_back({{ball, {kBallRadius_m, 0, 0}}, dot(ball, cam.toward), 1, "ball"});
    std::stable_sort(polygons.begin(), polygons.end(), [](const Polygon& a, const Polygon& b) { return a.depth < b.depth; });
    for (const Polygon& p : polygons) {
      if (p.colour == "sphere" || p.colour == "ball") {
        const bool is_ball = p.colour == "ball";
        svg << "<circle cx=\"" << sx(p.points[0], left) << "\" cy=\"" << sy(p.points[0]) << "\" r=\""
            << std::max(1.0, p.points[1].x * scale) << "\" fill=\"" << (is_ball ? "#ff7a1a" : "rgb(60,100,200)")
            << "\"/>\n";
        continue;
      }
      svg << "<polygon points=\"";
      for (const V& q : p.points) svg << sx(q, left) << ',' << sy(q) << ' ';
      svg << "\" fill=\"" << p.colour << "\" stroke=\"rgb(35,60,120)\" stroke-width=\"0.5\"/>\n";
    }
    svg << "</g>\n<text x=\"" << left + panel_w / 2 << "\" y=\"" << panel_h - 6 << "\" text-anchor=\"middle\">t = "
        << std::fixed << std::setprecision(2) << f.time_s << " s</text></g>\n";
    svg << std::defaultfloat << std::setprecision(5);
  }
  svg << "</svg>\n";
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write the strip (does the folder exist?)");
  out << svg.str();
}

}  // namespace skillforge::kernel
