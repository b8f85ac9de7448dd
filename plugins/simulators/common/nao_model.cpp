#include "nao_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace skillforge::nao {
namespace {

constexpr double kHalfSqrt2 = 0.70710678118654752;

// Hinge axes, here in the robot frame (SimSpark's rsg names them in its frame, see the header).
constexpr V3 kPitch{0, -1, 0};  // rsg (1, 0, 0): positive swings a leg forward, lifts a toe
constexpr V3 kRoll{1, 0, 0};    // rsg (0, 1, 0): positive tilts a leg to the left
constexpr V3 kYaw{0, 0, 1};
constexpr V3 kArmYaw{1, 0, 0};  // along the forward-pointing arm of the zero pose

std::size_t joint(std::string_view name) { return *jointIndex(name); }

std::vector<NaoBody> makeBodies() {
  std::vector<NaoBody> b;
  b.push_back({"torso", -1, std::nullopt, 1.2171, {0, 0, 0}, {}, {}, Shape::Box, {0.1, 0.1, 0.18}});
  b.push_back({"neck", 0, joint("hj1"), 0.05, {0, 0, 0.09}, {0, 0, 0.09}, kYaw, Shape::None, {}, 0.015});
  b.push_back({"head", 1, joint("hj2"), 0.35, {0, 0, 0.155}, {0, 0, 0.15}, kPitch, Shape::Sphere, {}, 0.065});

  for (const int side : {+1, -1}) {  // left (+y), then right
    const double s = side;
    const char* const arm[4] = {side > 0 ? "laj1" : "raj1", side > 0 ? "laj2" : "raj2",
                                side > 0 ? "laj3" : "raj3", side > 0 ? "laj4" : "raj4"};
    const int shoulder = static_cast<int>(b.size());
    b.push_back({side > 0 ? "lshoulder" : "rshoulder", 0, joint(arm[0]), 0.07, {0, 0.098 * s, 0.075},
                 {0, 0.098 * s, 0.075}, kPitch, Shape::None, {}, 0.01});
    b.push_back({side > 0 ? "lupperarm" : "rupperarm", shoulder, joint(arm[1]), 0.15, {0.02, 0.108 * s, 0.075},
                 {0, 0.098 * s, 0.075}, kYaw, Shape::Box, {0.08, 0.07, 0.06}});
    b.push_back({side > 0 ? "lelbow" : "relbow", shoulder + 1, joint(arm[2]), 0.035, {0.09, 0.098 * s, 0.084},
                 {0.09, 0.098 * s, 0.084}, kArmYaw, Shape::None, {}, 0.01});
    b.push_back({side > 0 ? "llowerarm" : "rlowerarm", shoulder + 2, joint(arm[3]), 0.2, {0.14, 0.098 * s, 0.084},
                 {0.09, 0.098 * s, 0.084}, kYaw, Shape::Box, {0.11, 0.05, 0.05}});
  }

  for (const int side : {+1, -1}) {
    const double s = side;
    const bool left = side > 0;
    auto leg = [&](int k) { return joint(std::string(left ? "llj" : "rlj") + std::to_string(k)); };
    // Hip yaw-pitch turns about an axis 45 degrees between down and the side: rsg (-1, 0, -1)/sqrt 2
    // on the left, (-1, 0, 1)/sqrt 2 on the right. So its -90..1 deg turn a toe outward.
    const V3 hip_yaw_pitch{0, kHalfSqrt2, left ? -kHalfSqrt2 : kHalfSqrt2};
    const int hip1 = static_cast<int>(b.size());
    const V3 hip{-0.01, 0.055 * s, -0.115};
    b.push_back({left ? "lhip1" : "rhip1", 0, leg(1), 0.09, hip, hip, hip_yaw_pitch, Shape::None, {}, 0.01});
    b.push_back({left ? "lhip2" : "rhip2", hip1, leg(2), 0.125, hip, hip, kRoll, Shape::None, {}, 0.01});
    b.push_back({left ? "lthigh" : "rthigh", hip1 + 1, leg(3), 0.275, {0, 0.055 * s, -0.155}, hip, kPitch,
                 Shape::Box, {0.07, 0.07, 0.14}});
    b.push_back({left ? "lshank" : "rshank", hip1 + 2, leg(4), 0.225, {0.005, 0.055 * s, -0.28},
                 {-0.005, 0.055 * s, -0.235}, kPitch, Shape::Box, {0.07, 0.08, 0.11}});
    const V3 ankle{-0.005, 0.055 * s, -0.335};
    b.push_back({left ? "lankle" : "rankle", hip1 + 3, leg(5), 0.125, ankle, ankle, kPitch, Shape::None, {}, 0.01});
    b.push_back({left ? "lfoot" : "rfoot", hip1 + 4, leg(6), 0.2, {0.025, 0.055 * s, -0.375}, ankle, kRoll,
                 Shape::Box, {0.16, 0.08, 0.02}});
  }
  return b;
}

}  // namespace

const std::vector<NaoBody>& naoBodies() {
  static const std::vector<NaoBody> bodies = makeBodies();
  return bodies;
}

std::size_t bodyOfJoint(std::size_t joint) {
  const auto& bodies = naoBodies();
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].joint == joint) return i;
  throw std::logic_error("no NAO body for joint " + std::to_string(joint));
}

std::size_t bodyNamed(std::string_view name) {
  const auto& bodies = naoBodies();
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return i;
  throw std::logic_error("no NAO body named " + std::string(name));
}

std::vector<BodyModel> naoBodyModels() {
  std::vector<BodyModel> models;
  for (const NaoBody& body : naoBodies()) {
    BodyModel model{std::string(body.name), {}};
    if (body.shape == Shape::Box)
      model.shapes.push_back({BodyShape::Kind::Box, {body.box_size_m.x, body.box_size_m.y, body.box_size_m.z}, {}});
    else
      model.shapes.push_back({BodyShape::Kind::Sphere, {body.sphere_radius_m, 0, 0}, {}});
    models.push_back(std::move(model));
  }
  return models;
}

double naoTotalMass_kg() {
  double total = 0;
  for (const auto& body : naoBodies()) total += body.mass_kg;
  return total;
}

}  // namespace skillforge::nao
