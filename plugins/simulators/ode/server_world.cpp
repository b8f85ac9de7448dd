#include "server_world.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <skillforge/joints.hpp>

#include "simspark_frame.hpp"

namespace skillforge::ode_twin {
namespace {

constexpr float kStep_s = 0.02f;
constexpr float kGravity = -9.81f;
const Vec3f kInitPosition{-14.2f, 9.2f, 0.4f};  // the left team's first player (GameStateAspect)
constexpr float kInitYaw_deg = -90;
constexpr int kCyclesAfterInit = 4;  // the init's and the handshake's, then the connection's two (server_session.cpp)

// A contact handler's surface (ContactJointHandlerImp), its values as the rsg left them (float).
struct Surface {
  int mode = 0;
  float soft_erp = 0, soft_cfm = 0, bounce = 0, bounce_vel = 0, slip = 0;
};
const Surface kRobotSurface{dContactSoftERP | dContactSoftCFM | dContactSlip1 | dContactSlip2, 0.6f, 1e-4f, 0.001f, 10.0f, 5e-3f};
const Surface kFieldSurface{dContactSoftERP | dContactSlip1 | dContactSlip2, 0.2f, 0.01f, 0.8f, 2.0f, float(0.005)};
const Surface kBallSurface{dContactBounce | dContactSoftERP | dContactSoftCFM | dContactSlip1 | dContactSlip2, 0.5f, 0.05f, 0.8f, 0.8f, 0.6f};
const Surface kDefaultSurface{dContactBounce, 0, 0, 0.8f, 2.0f, float(0.005)};

// The server's rounding of every number it prints: percepts with 2 decimals, monitor transforms
// with 6 significant digits (what an agent and a trainer read).
double printed(double v, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return std::strtod(text, nullptr);
}
double asPercept(float v) { return printed(v, "%.2f"); }
double asMonitor(float v) { return printed(v, "%g"); }

float mix(float mine, float theirs, int n) { return n == 1 ? mine : n == 2 ? theirs : n == 3 ? (mine + theirs) / 2.0f : 0.0f; }

// CalcSurfaceParamInternal: a bit either side has is set, with that side's value or the mean.
dSurfaceParameters mixed(const Surface& mine, const Surface& theirs) {
  dSurfaceParameters s{};
  s.mu = dInfinity;  // 0.5 mu1 + 0.5 mu2 of two infinite ones: no Coulomb limit
  const auto n = [&](int bit) { return ((mine.mode & bit) ? 1 : 0) + ((theirs.mode & bit) ? 2 : 0); };
  if (const int k = n(dContactSoftCFM)) s.soft_cfm = mix(mine.soft_cfm, theirs.soft_cfm, k), s.mode |= dContactSoftCFM;
  if (const int k = n(dContactSoftERP)) s.soft_erp = mix(mine.soft_erp, theirs.soft_erp, k), s.mode |= dContactSoftERP;
  if (const int k = n(dContactBounce)) {
    s.bounce = mix(mine.bounce, theirs.bounce, k);
    s.bounce_vel = mix(mine.bounce_vel, theirs.bounce_vel, k);
    s.mode |= dContactBounce;
  }
  if (const int k = n(dContactSlip1)) s.slip1 = mix(mine.slip, theirs.slip, k), s.mode |= dContactSlip1;
  if (const int k = n(dContactSlip2)) s.slip2 = mix(mine.slip, theirs.slip, k), s.mode |= dContactSlip2;
  return s;
}

Vec3f vec3f(const std::array<double, 3>& v) { return {float(v[0]), float(v[1]), float(v[2])}; }

void setBox(dMass& m, double mass, float x, float y, float z) { dMassSetBoxTotal(&m, float(mass), x, y, z); }

}  // namespace

// What a geom is to the contact handlers: its surface, and whether it has a handler at all.
struct ServerWorld::Geom {
  const Surface* surface = nullptr;  // null: no ContactJointHandler (the goals' sensor boxes)
  int foot = -1;                     // 0 left, 1 right: a foot with a force perceptor
};

ServerWorld::ServerWorld() {
  dAllocateODEDataForThread(dAllocateMaskAll);
  world_ = dWorldCreate();
  // A threading implementation of its own (single-threaded, as the server's): ODE's default one
  // is shared by every world, and two simulators stepping on two threads corrupted it.
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, 0, 0, kGravity);
  dWorldSetCFM(world_, 1e-5f);
  dWorldSetAutoDisableFlag(world_, 1);  // before any body: every body gets the flag (spark.rb)
  dWorldSetContactSurfaceLayer(world_, 0.001f);
  root_ = dHashSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  for (std::size_t j = 0; j < kJointCount; ++j)
    for (std::size_t h = 0; h < serverHinges().size(); ++h)
      if (serverHinges()[h].effector == kJoints[j].effector) hinge_of_joint_[j] = h;
  makeField();
  makeRobot();
  frozen_at_s_.fill(-1000);
  // The scene's cycle: the robot falls from its spawn point; then the init puts it at the team's
  // position, where it stands through the handshake; PlayOn comes with the monitor.
  cycle(JointVelocities{});
  init_move_ = AgentMove{kInitPosition, kInitYaw_deg};
  for (int k = 0; k < kCyclesAfterInit; ++k) {
    play_on_ = k >= 3;  // the monitor, accepted in the third cycle, has its PlayOn read in the fourth
    cycle(JointVelocities{});
  }
}

ServerWorld::~ServerWorld() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(root_);  // and every geom and sub-space in it (cleanup on)
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
  for (Geom* g : geoms_) delete g;
}

void ServerWorld::makeField() {
  const auto add = [&](dGeomID geom, const Surface* surface) {
    Geom* g = new Geom{surface, -1};
    geoms_.push_back(g);
    dGeomSetData(geom, g);
  };
  add(dCreatePlane(root_, 0, 0, 1, 0), &kFieldSurface);
  // The goals (soccer.rsg, goal.rsg): a space each, 0.4 m up at x = -+15.3, facing the field: a
  // sensor box (no contact handler), two posts, a back plate and a top plate.
  for (const float side : {-1.0f, 1.0f}) {
    const dSpaceID goal = dHashSpaceCreate(root_);
    const float x = side * 15.3f;
    const auto box = [&](float lx, float ly, float lz, float px, float py, float pz, const Surface* s) {
      const dGeomID g = dCreateBox(goal, lx, ly, lz);
      dGeomSetPosition(g, x + side * -px, py, pz);
      add(g, s);
    };
    box(0.6f - 0.084f, 2.1f - 0.084f, 0.8f, 0, 0, 0.4f, nullptr);
    box(0.6f, 0.04f, 0.8f, 0, -1.07f, 0.4f, &kDefaultSurface);
    box(0.6f, 0.04f, 0.8f, 0, 1.07f, 0.4f, &kDefaultSurface);
    box(0.04f, 2.1f, 0.8f, -0.28f, 0, 0.4f, &kDefaultSurface);
    box(0.6f, 2.18f, 0.04f, 0, 0, 0.82f, &kDefaultSurface);
  }
  // The walls, half under the ground.
  const auto wall = [&](float lx, float ly, float px, float py) {
    const dGeomID g = dCreateBox(root_, lx, ly, 1);
    dGeomSetPosition(g, px, py, 0);
    add(g, &kDefaultSurface);
  };
  wall(1, 51, -24.99f, 0);
  wall(1, 51, 24.99f, 0);
  wall(50.98f, 1, 0, 25);
  wall(50.98f, 1, 0, -25);
  // The ball, at the centre.
  ball_ = dBodyCreate(world_);
  dMass m;
  dMassSetSphereTotal(&m, float(kBallMass_kg), float(kBallRadius_m));
  dBodySetMass(ball_, &m);
  dBodySetPosition(ball_, 0, 0, float(kBallRadius_m));
  const dGeomID ball = dCreateSphere(root_, float(kBallRadius_m));
  dGeomSetBody(ball, ball_);
  add(ball, &kBallSurface);
}

void ServerWorld::makeRobot() {
  robot_space_ = dHashSpaceCreate(root_);  // inner collision off: the robot never hits itself
  for (const ServerBody& b : serverBodies()) {
    const dBodyID body = dBodyCreate(world_);
    dMass m;
    if (b.mass_shape == Mass::Box) setBox(m, b.mass_kg, float(b.size_m[0]), float(b.size_m[1]), float(b.size_m[2]));
    else if (b.mass_shape == Mass::Sphere) dMassSetSphereTotal(&m, float(b.mass_kg), float(b.size_m[0]));
    else dMassSetCapsuleTotal(&m, float(b.mass_kg), 3, float(b.size_m[0]), float(b.size_m[1]));
    dBodySetMass(body, &m);
    // The rsg writes each part's position as the torso's plus an offset, a short decimal.
    dBodySetPosition(body, float(kSpawnTorso_m[0] + b.pos_m[0]), float(kSpawnTorso_m[1] + b.pos_m[1]),
                     float(kSpawnTorso_m[2] + b.pos_m[2]));
    dGeomID geom = nullptr;
    if (b.collider == Collider::Box) geom = dCreateBox(robot_space_, float(b.size_m[0]), float(b.size_m[1]), float(b.size_m[2]));
    if (b.collider == Collider::Sphere) geom = dCreateSphere(robot_space_, float(b.size_m[0]));
    if (b.collider == Collider::Capsule) geom = dCreateCapsule(robot_space_, float(b.size_m[0]), float(b.size_m[1]));
    if (geom) {
      dGeomSetBody(geom, body);
      Geom* g = new Geom{&kRobotSurface, b.foot ? (b.name[0] == 'l' ? 0 : 1) : -1};
      geoms_.push_back(g);
      dGeomSetData(geom, g);
      if (b.foot) feet_[static_cast<std::size_t>(g->foot)].body = bodies_.size();
    }
    bodies_.push_back(body);
  }
  for (const ServerHinge& h : serverHinges()) {
    const dJointID joint = dJointCreateHinge(world_, nullptr);
    dJointAttach(joint, bodies_[h.child], bodies_[h.parent]);
    // The anchor is the child part's local point through its (float) world transform.
    const dReal* child = dBodyGetPosition(bodies_[h.child]);
    const Vec3f anchor = Vec3f{float(child[0]), float(child[1]), float(child[2])} + vec3f(h.anchor_m);
    dJointSetHingeAnchor(joint, anchor.x, anchor.y, anchor.z);
    dJointSetHingeAxis(joint, float(h.axis[0]), float(h.axis[1]), float(h.axis[2]));
    dJointSetHingeParam(joint, dParamFMax, float(kHingeMaxForce));
    dJointSetHingeParam(joint, dParamCFM, 1e-8f);
    dJointSetHingeParam(joint, dParamStopCFM, 1e-8f);
    dJointSetHingeParam(joint, dParamStopERP, 0.8f);
    dJointSetHingeParam(joint, dParamFudgeFactor, 1e-5f);
    dJointSetHingeParam(joint, dParamBounce, 1.0f);
    dJointSetHingeParam(joint, dParamLoStop, degToRad(float(h.low_deg)));
    dJointSetHingeParam(joint, dParamHiStop, degToRad(float(h.high_deg)));
    hinges_.push_back(joint);
  }
  last_torso_velocity_ = toFloat(dBodyGetLinearVel(bodies_[0]));

  // The rule's boxes: every box collider, in the scene graph's order (the bodies'); an arm's box
  // freezes its arm's joints, a leg's its leg's; a thigh is spared the torso, a shank its thigh,
  // a foot its shank (addNotCollideWithColliderName).
  for (std::size_t i = 0; i < serverBodies().size(); ++i) {
    const ServerBody& b = serverBodies()[i];
    if (b.collider != Collider::Box) continue;
    RuleBox box{i, Vec3f{float(b.size_m[0]), float(b.size_m[1]), float(b.size_m[2])} * 0.5f, {}, -1};
    const std::string_view name = b.name;
    const bool arm = name.find("arm") != std::string_view::npos;
    const bool leg = name.find("thigh") != std::string_view::npos || name.find("shank") != std::string_view::npos ||
                     name.find("foot") != std::string_view::npos;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const std::string_view joint = kJoints[j].name;  // laj3, rlj5
      if ((arm && joint.size() == 4 && joint[0] == name[0] && joint.substr(1, 2) == "aj") ||
          (leg && joint.size() == 4 && joint[0] == name[0] && joint.substr(1, 2) == "lj"))
        box.freezes.push_back(j);
    }
    if (leg && !rule_boxes_.empty())  // the box just before it: the torso or the part above
      box.spared_by_next = name.find("thigh") != std::string_view::npos ? 0 : static_cast<int>(rule_boxes_.size()) - 1;
    rule_boxes_.push_back(std::move(box));
  }
}

namespace {

// The rule on self-collisions (SoccerRuleAspect): a joint frozen for 1 s, then free for 2 s
// before it can be frozen again.
constexpr float kFrozen_s = 1.0f, kThaw_s = 2.0f;

float dot(const Vec3f& a, const Vec3f& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3f cross(const Vec3f& a, const Vec3f& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// BoxCollider::CheckCollisions with its tolerance: no separating plane among the 15 axes, where a
// plane separates when the centres' distance along it plus the tolerance exceeds the boxes'
// extents along it (so they must overlap by more than the tolerance, and an axis pair that is
// exactly parallel gives a zero axis that always "separates").
bool overlapBeyond(const Mat4f& t1, const Vec3f& h1, const Mat4f& t2, const Vec3f& h2, float tolerance) {
  const Vec3f a[3] = {{t1.m[0], t1.m[1], t1.m[2]}, {t1.m[4], t1.m[5], t1.m[6]}, {t1.m[8], t1.m[9], t1.m[10]}};
  const Vec3f b[3] = {{t2.m[0], t2.m[1], t2.m[2]}, {t2.m[4], t2.m[5], t2.m[6]}, {t2.m[8], t2.m[9], t2.m[10]}};
  const Vec3f r = t2.pos() - t1.pos();
  const auto separates = [&](const Vec3f& plane) {
    return std::fabs(dot(r, plane)) + tolerance >
           std::fabs(dot(a[0] * h1.x, plane)) + std::fabs(dot(a[1] * h1.y, plane)) + std::fabs(dot(a[2] * h1.z, plane)) +
               std::fabs(dot(b[0] * h2.x, plane)) + std::fabs(dot(b[1] * h2.y, plane)) + std::fabs(dot(b[2] * h2.z, plane));
  };
  for (int i = 0; i < 3; ++i)
    if (separates(a[i])) return false;
  for (int i = 0; i < 3; ++i)
    if (separates(b[i])) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (separates(cross(a[i], b[j]))) return false;
  return true;
}

}  // namespace

void ServerWorld::analyseSelfCollisions() {
  constexpr float kTolerance_m = 0.04f;
  for (std::size_t i = 0; i < rule_boxes_.size(); ++i)
    for (std::size_t k = i + 1; k < rule_boxes_.size(); ++k) {
      if (rule_boxes_[k].spared_by_next == static_cast<int>(i)) continue;
      const Mat4f t1 = Mat4f::ofBody(bodies_[rule_boxes_[i].body], true), t2 = Mat4f::ofBody(bodies_[rule_boxes_[k].body], true);
      if (!overlapBeyond(t1, rule_boxes_[i].half_extents, t2, rule_boxes_[k].half_extents, kTolerance_m)) continue;
      for (const RuleBox* box : {&rule_boxes_[i], &rule_boxes_[k]})
        for (const std::size_t j : box->freezes)
          if (game_time_s_ - frozen_at_s_[j] > kFrozen_s + kThaw_s) {
            frozen_at_s_[j] = game_time_s_;
            frozen_[j] = true;
          }
    }
}

void ServerWorld::updateSelfCollisions() {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (frozen_at_s_[j] < 0) continue;
    if (game_time_s_ - frozen_at_s_[j] >= kFrozen_s) frozen_[j] = false;
    if (game_time_s_ - frozen_at_s_[j] >= kFrozen_s + kThaw_s) frozen_at_s_[j] = -1000;
  }
}

// HingeEffector::Realize: clamp to the joint's speed, and set the motor only while the joint is
// strictly inside its stops; a command that moves wakes the first body.
void ServerWorld::applyHingeCommands(const JointVelocities& command) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const ServerHinge& h = serverHinges()[hinge_of_joint_[j]];
    const dJointID joint = hinges_[hinge_of_joint_[j]];
    const float given = float(command[j]), limit = float(h.max_speed_rad_s);
    const float v = frozen_[j] ? 0.0f : given > 0 ? std::min(given, limit) : std::max(given, -limit);
    const float angle_deg = radToDeg(dJointGetHingeAngle(joint));
    const float high = float(dJointGetHingeParam(joint, dParamHiStop)), low = float(dJointGetHingeParam(joint, dParamLoStop));
    if (angle_deg < high * 180.0 / M_PI && angle_deg > low * 180.0 / M_PI) dJointSetHingeParam(joint, dParamVel, v);
    if (given != 0 && !dBodyIsEnabled(bodies_[h.child])) dBodyEnable(bodies_[h.child]);
  }
}

void ServerWorld::moveAgent(double x_m, double y_m, double z_m, double rot_deg) {
  agent_move_ = AgentMove{{float(x_m), float(y_m), float(z_m)}, float(rot_deg)};
}

void ServerWorld::moveBall(const Vec3& p, const Vec3& v) {
  ball_move_ = std::make_pair(Vec3f{float(p.x), float(p.y), float(p.z)}, Vec3f{float(v.x), float(v.y), float(v.z)});
}

void ServerWorld::applyTrainerCommands() {
  if (agent_move_) moveAndRotateAgent(agent_move_->pos, agent_move_->rot_deg);
  agent_move_.reset();
  if (ball_move_) {
    const auto& [p, v] = *ball_move_;
    dBodySetPosition(ball_, p.x, p.y, p.z);
    dBodyEnable(ball_);
    dBodySetLinearVel(ball_, v.x, v.y, v.z);
    dBodySetAngularVel(ball_, 0, 0, 0);
    dBodyEnable(ball_);
  }
  ball_move_.reset();
}

// SoccerBase::MoveAndRotateAgent: the whole robot moved rigidly so that its torso stands upright
// at `pos` turned by `angle` (0: the model's forward, +y, along world +y); every velocity zeroed.
void ServerWorld::moveAndRotateAgent(const Vec3f& pos, float angle_deg) {
  const Vec3f torso = toFloat(dBodyGetPosition(bodies_[0]));
  Mat4f undo = Mat4f::ofBody(bodies_[0], false);
  undo.invertRotation();
  const Mat4f turn = Mat4f::rotationZ(degToRad(angle_deg)) * undo;
  for (const dBodyID body : bodies_) {
    const Vec3f p = pos + turn.rotate(toFloat(dBodyGetPosition(body)) - torso);
    const Mat4f rotation = turn * Mat4f::ofBody(body, false);
    dBodySetPosition(body, p.x, p.y, p.z);
    dBodySetLinearVel(body, 0, 0, 0);
    dBodySetAngularVel(body, 0, 0, 0);
    dMatrix3 r;
    rotation.toOde(r);
    dBodySetRotation(body, r);
  }
}

// PrePhysicsUpdate: the force perceptors forget their contacts, every body gets its drag (0.01
// per m/s and per rad/s; the ball's spin 0.00005), the accelerometer samples (one step behind).
void ServerWorld::prePhysics() {
  for (Foot& f : feet_) f.contacts.clear();
  const auto drag = [](dBodyID body, float linear, float angular) {
    const Vec3f f = toFloat(dBodyGetLinearVel(body)) * linear * -1.0f;
    dBodyAddForce(body, f.x, f.y, f.z);
    const Vec3f t = toFloat(dBodyGetAngularVel(body)) * angular * -1.0f;
    dBodyAddTorque(body, t.x, t.y, t.z);
  };
  drag(ball_, 0.01f, 0.00005f);
  for (const dBodyID body : bodies_) drag(body, 0.01f, 0.01f);
  const Vec3f v = toFloat(dBodyGetLinearVel(bodies_[0]));
  Vec3f a = (v - last_torso_velocity_) / kStep_s;
  last_torso_velocity_ = v;
  a = a - Vec3f{0, 0, kGravity};
  Mat4f inverse = Mat4f::ofBody(bodies_[0], false);
  inverse.invertRotation();
  acceleration_ = inverse * a;
}

void ServerWorld::nearCallback(void* data, dGeomID o1, dGeomID o2) { static_cast<ServerWorld*>(data)->collide(o1, o2); }

// Space::HandleCollide: a space against anything collides their insides (a robot's own
// insides not); two geoms of bodies joined by a hinge do not collide; up to 4 contacts a pair,
// each a joint made by the first geom's handler with both surfaces mixed.
void ServerWorld::collide(dGeomID o1, dGeomID o2) {
  if (dGeomIsSpace(o1) || dGeomIsSpace(o2)) {
    dSpaceCollide2(o1, o2, this, &ServerWorld::nearCallback);
    for (dGeomID s : {o1, o2})
      if (dGeomIsSpace(s) && reinterpret_cast<dSpaceID>(s) != robot_space_)
        dSpaceCollide(reinterpret_cast<dSpaceID>(s), this, &ServerWorld::nearCallback);
    return;
  }
  const dBodyID b1 = dGeomGetBody(o1), b2 = dGeomGetBody(o2);
  if (b1 && b2 && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;
  const Geom* g1 = static_cast<const Geom*>(dGeomGetData(o1));
  const Geom* g2 = static_cast<const Geom*>(dGeomGetData(o2));
  dContact contact[4];
  const int n = dCollide(o1, o2, 4, &contact[0].geom, sizeof(dContact));
  if (n == 0 || !g1->surface || !g2->surface || (!b1 && !b2)) return;
  for (int i = 0; i < n; ++i) {
    contact[i].surface = mixed(*g1->surface, *g2->surface);
    const dJointID joint = dJointCreateContact(world_, contacts_, &contact[i]);
    dJointAttach(joint, b1, b2);
    if (g1->foot >= 0) {  // the foot's TouchPerceptorHandler made it: its force perceptor sees it
      Foot& foot = feet_[static_cast<std::size_t>(g1->foot)];
      foot.contacts.push_front(FootContact{contact[i].geom, dJointFeedback{}});
      dJointSetFeedback(joint, &foot.contacts.front().feedback);
    }
  }
}

void ServerWorld::cycle(const JointVelocities& command) {
  dAllocateODEDataForThread(dAllocateMaskAll);  // this thread's collision data (an executor's threads come and go)
  applyHingeCommands(command);
  applyTrainerCommands();
  sent_ = built_;
  if (init_move_) moveAndRotateAgent(init_move_->pos, init_move_->rot_deg);  // the init effector, before the drag
  init_move_.reset();
  prePhysics();
  dSpaceCollide(root_, this, &ServerWorld::nearCallback);
  dWorldStep(world_, kStep_s);
  dJointGroupEmpty(contacts_);
  if (!play_on_) {  // BeforeKickOff: the ball back at the centre after every step
    dBodySetPosition(ball_, 0, 0, float(kBallRadius_m));
    dBodySetLinearVel(ball_, 0, 0, 0);
    dBodySetAngularVel(ball_, 0, 0, 0);
    dBodyEnable(ball_);
  } else {  // the game runs: its clock, and the rule on self-collisions
    game_time_s_ += kStep_s;
    analyseSelfCollisions();
    updateSelfCollisions();
  }
  built_ = buildPercept();
}

Perception ServerWorld::buildPercept() {
  Perception p;
  for (std::size_t j = 0; j < kJointCount; ++j) p.joint_angle_deg[j] = asPercept(radToDeg(dJointGetHingeAngle(hinges_[hinge_of_joint_[j]])));
  Mat4f inverse = Mat4f::ofBody(bodies_[0], false);
  inverse.invertRotation();
  const Vec3f w = inverse * toFloat(dBodyGetAngularVel(bodies_[0]));
  p.gyro_deg_s = {asPercept(radToDeg(w.x)), asPercept(radToDeg(w.y)), asPercept(radToDeg(w.z))};
  p.accel_m_s2 = {asPercept(acceleration_.x), asPercept(acceleration_.y), asPercept(acceleration_.z)};
  for (std::size_t side = 0; side < 2; ++side) {
    Foot& foot = feet_[side];
    FootPressure& out = side == 0 ? p.left_foot : p.right_foot;
    if (foot.contacts.empty()) {
      foot.last_center = foot.last_force = Vec3f{};
      continue;
    }
    Vec3f force, center;
    float sum = 0;
    for (const FootContact& c : foot.contacts) {
      const Vec3f f = toFloat(c.feedback.f1);
      force += f;
      const float length = f.length();
      center += toFloat(c.where.pos) * length;
      sum += length;
    }
    if (sum != 0) {  // zero when the body is disabled: the last values are sent again
      Mat4f inverse_foot = Mat4f::ofBody(bodies_[foot.body], true);
      inverse_foot.invertRotation();
      foot.last_center = inverse_foot * (center / sum);
      foot.last_force = inverse_foot.rotate(force);
    }
    out.in_contact = true;
    out.point_m = {asPercept(foot.last_center.x), asPercept(foot.last_center.y), asPercept(foot.last_center.z)};
    out.force_n = {asPercept(foot.last_force.x), asPercept(foot.last_force.y), asPercept(foot.last_force.z)};
  }
  return p;
}

GroundTruth ServerWorld::groundTruth() const {
  GroundTruth t;
  const auto position = [](dBodyID body) {
    const dReal* p = dBodyGetPosition(body);
    return Vec3{asMonitor(float(p[0])), asMonitor(float(p[1])), asMonitor(float(p[2]))};
  };
  const Mat4f torso = Mat4f::ofBody(bodies_[0], false);
  t.torso_position_m = position(bodies_[0]);
  // The torso's +y is the robot's forward, +z its up (as the simspark plugin reads them).
  t.torso_heading_deg = std::atan2(asMonitor(torso.m[5]), asMonitor(torso.m[4])) * 180 / M_PI;
  t.torso_up = {asMonitor(torso.m[8]), asMonitor(torso.m[9]), asMonitor(torso.m[10])};
  t.fallen = t.torso_up.z < 0.6 || t.torso_position_m.z < 0.25;
  t.ball_position_m = position(ball_);
  t.left_foot_m = position(bodies_[feet_[0].body]);
  t.right_foot_m = position(bodies_[feet_[1].body]);
  return t;
}

std::vector<Pose> ServerWorld::bodyPoses() const {
  static const char* const monitor_order[] = {
      "torso", "neck", "head", "rshoulder", "rupperarm", "relbow", "rlowerarm", "lshoulder", "lupperarm", "lelbow",
      "llowerarm", "rhip1", "rhip2", "rthigh", "rshank", "rankle", "rfoot", "lhip1", "lhip2", "lthigh", "lshank",
      "lankle", "lfoot"};
  std::vector<Pose> poses;
  for (const char* name : monitor_order)
    for (std::size_t i = 0; i < serverBodies().size(); ++i)
      if (serverBodies()[i].name == name) {
        const Mat4f m = Mat4f::ofBody(bodies_[i], true);
        const double x[3] = {m.m[0], m.m[1], m.m[2]}, y[3] = {m.m[4], m.m[5], m.m[6]}, z[3] = {m.m[8], m.m[9], m.m[10]};
        poses.push_back(nao::poseFromSimSparkAxes(x, y, z, {m.m[12], m.m[13], m.m[14]}));
      }
  return poses;
}

bool ServerWorld::finite() const {
  const auto ok = [](dBodyID body) {
    const dReal* p = dBodyGetPosition(body);
    const dReal* v = dBodyGetLinearVel(body);
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p[k]) || !std::isfinite(v[k]) || std::abs(p[k]) > 1000 || std::abs(v[k]) > 1000) return false;
    return true;
  };
  for (const dBodyID body : bodies_)
    if (!ok(body)) return false;
  return ok(ball_);
}

}  // namespace skillforge::ode_twin
