#include "server_nao.hpp"

namespace skillforge::ode_twin {
namespace {

// $PI * (351.77 / 180), each evaluation printed with 6 significant digits by the rsg reader
// (1.95428, then 6.13955); the ankles' comes from naorobottypes.rb.
constexpr double kMaxSpeed = 6.13955, kAnkleMaxSpeed = 6.1395;

std::vector<ServerBody> makeBodies() {
  std::vector<ServerBody> b = {
      {"torso", {0, 0, 0}, 1.2171, Mass::Box, {0.1, 0.1, 0.18}, Collider::Box},
      {"neck", {0, 0, 0.09}, 0.05, Mass::Capsule, {0.015, 0.08, 0}, Collider::Capsule},
      {"head", {0, 0, 0.155}, 0.35, Mass::Sphere, {0.065, 0, 0}, Collider::Sphere},
  };
  for (const double lr : {+1.0, -1.0}) {  // right (+x), then left: the rsg's import order
    const char r = lr > 0 ? 'r' : 'l';
    auto name = [&](int k) -> std::string_view {
      static const char* const right[] = {"rshoulder", "rupperarm", "relbow", "rlowerarm"};
      static const char* const left[] = {"lshoulder", "lupperarm", "lelbow", "llowerarm"};
      return r == 'r' ? right[k] : left[k];
    };
    b.push_back({name(0), {lr * 0.098, 0, 0.075}, 0.07, Mass::Sphere, {0.01, 0, 0}, Collider::None});
    b.push_back({name(1), {lr * 0.108, 0.02, 0.075}, 0.15, Mass::Box, {0.07, 0.08, 0.06}, Collider::Box});
    b.push_back({name(2), {lr * 0.098, 0.09, 0.084}, 0.035, Mass::Sphere, {0.01, 0, 0}, Collider::None});
    b.push_back({name(3), {lr * 0.098, 0.14, 0.084}, 0.2, Mass::Box, {0.05, 0.11, 0.05}, Collider::Box});
  }
  for (const double lr : {+1.0, -1.0}) {
    static const char* const right[] = {"rhip1", "rhip2", "rthigh", "rshank", "rankle", "rfoot"};
    static const char* const left[] = {"lhip1", "lhip2", "lthigh", "lshank", "lankle", "lfoot"};
    const char* const* n = lr > 0 ? right : left;
    b.push_back({n[0], {lr * 0.055, -0.01, -0.115}, 0.09, Mass::Sphere, {0.01, 0, 0}, Collider::None});
    b.push_back({n[1], {lr * 0.055, -0.01, -0.115}, 0.125, Mass::Sphere, {0.01, 0, 0}, Collider::None});
    b.push_back({n[2], {lr * 0.055, 0, -0.155}, 0.275, Mass::Box, {0.07, 0.07, 0.14}, Collider::Box});
    b.push_back({n[3], {lr * 0.055, 0.005, -0.28}, 0.225, Mass::Box, {0.08, 0.07, 0.11}, Collider::Box});
    b.push_back({n[4], {lr * 0.055, -0.005, -0.335}, 0.125, Mass::Sphere, {0.01, 0, 0}, Collider::None});
    b.push_back({n[5], {lr * 0.055, 0.025, -0.375}, 0.2, Mass::Box, {0.08, 0.16, 0.02}, Collider::Box, true});
  }
  return b;
}

std::vector<ServerHinge> makeHinges() {
  std::vector<ServerHinge> h = {
      {"he1", 1, 0, {0, 0, 0}, {0, 0, 1}, -120, 120, kMaxSpeed},
      {"he2", 2, 1, {0, 0, -0.005}, {1, 0, 0}, -45, 45, kMaxSpeed},
  };
  // The rsg's left/right limits: min = (r + l) / 2 + LR (r - l) / 2 with LR = +1 on the right.
  for (const double lr : {+1.0, -1.0}) {
    const std::size_t s = lr > 0 ? 3 : 7;  // the shoulder's index
    const bool right = lr > 0;
    static const std::array<const char*, 4> re = {"rae1", "rae2", "rae3", "rae4"}, le = {"lae1", "lae2", "lae3", "lae4"};
    const auto& eff = right ? re : le;
    h.push_back({eff[0], s, 0, {0, 0, 0}, {1, 0, 0}, -120, 120, kMaxSpeed});
    h.push_back({eff[1], s + 1, s, {-lr * 0.01, -0.02, 0}, {0, 0, 1}, right ? -95.0 : -1.0, right ? 1.0 : 95.0, kMaxSpeed});
    h.push_back({eff[2], s + 2, s + 1, {0, 0, 0}, {0, 1, 0}, -120, 120, kMaxSpeed});
    h.push_back({eff[3], s + 3, s + 2, {0, -0.05, 0}, {0, 0, 1}, right ? -1.0 : -90.0, right ? 90.0 : 1.0, kMaxSpeed});
  }
  for (const double lr : {+1.0, -1.0}) {
    const std::size_t s = lr > 0 ? 11 : 17;  // hip1's index
    const bool right = lr > 0;
    static const std::array<const char*, 6> re = {"rle1", "rle2", "rle3", "rle4", "rle5", "rle6"},
                                             le = {"lle1", "lle2", "lle3", "lle4", "lle5", "lle6"};
    const auto& eff = right ? re : le;
    h.push_back({eff[0], s, 0, {0, 0, 0}, {-0.7071, 0, lr * 0.7071}, -90, 1, kMaxSpeed});
    h.push_back({eff[1], s + 1, s, {0, 0, 0}, {0, 1, 0}, right ? -45.0 : -25.0, right ? 25.0 : 45.0, kMaxSpeed});
    h.push_back({eff[2], s + 2, s + 1, {0, -0.01, 0.04}, {1, 0, 0}, -25, 100, kMaxSpeed});
    h.push_back({eff[3], s + 3, s + 2, {0, -0.01, 0.045}, {1, 0, 0}, -130, 1, kMaxSpeed});
    h.push_back({eff[4], s + 4, s + 3, {0, 0, 0}, {1, 0, 0}, -45, 75, kAnkleMaxSpeed});
    h.push_back({eff[5], s + 5, s + 4, {0, -0.03, 0.035}, {0, 1, 0}, right ? -25.0 : -45.0, right ? 45.0 : 25.0, kAnkleMaxSpeed});
  }
  return h;
}

}  // namespace

const std::vector<ServerBody>& serverBodies() {
  static const std::vector<ServerBody> bodies = makeBodies();
  return bodies;
}

const std::vector<ServerHinge>& serverHinges() {
  static const std::vector<ServerHinge> hinges = makeHinges();
  return hinges;
}

}  // namespace skillforge::ode_twin
