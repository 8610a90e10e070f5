// The embedded simulator's world: rcssserver3d 0.7.3's NAO on ODE, as the server builds, steps
// and senses it. What follows the server, and where (SimSpark / rcssserver3d sources):
//
// World (oxygen PhysicsServer / odeworld): gravity (0, 0, -9.81), world CFM 1e-5, ERP left at
//   ODE's 0.2, contact surface layer 0.001, auto-disable on with ODE's defaults (set before the
//   bodies are created, so every body inherits it), one dWorldStep of 0.02 s per cycle. The
//   server hands these over as float; the float values are used here.
// Collision (oxygen Space::HandleCollide): at most 4 contacts per geom pair (dCollide), nothing
//   between bodies of the same robot (its Space disables inner collision), the robot's collider
//   is the "direct" one, so its handler creates the contact joint, attached (robot body, ground).
// Surfaces (ContactJointHandler::CalcSurfaceParam): the robot's handler and the field's mixed:
//   mu = mu1/2 + mu2/2 (both dInfinity), and for soft ERP, soft CFM, bounce and slip the mean
//   where both handlers set the mode, else the value of the one that does. The field's handler
//   (soccer.rsg) sets soft ERP 0.2 and slip (its two-argument setContactSlip is rejected, so
//   the default 5e-3 stays) but not the soft-CFM mode; robot 0.6 / 1e-4 / 5e-3. Result:
//   soft ERP 0.4, soft CFM 1e-4, slip 5e-3, no bounce, unbounded friction (FACTS.md).
// Drag (DragController): force -0.01 v and torque -0.01 w on every body before each step.
// Hinges (hingejoint.rsg, HingeJoint, HingeEffector::Realize): FMax 10, CFM 1e-8, stop CFM 1e-8,
//   stop ERP 0.8, fudge 1e-5, bounce 1, stops from the model; a speed command is clamped to the
//   joint's max speed, set as the ODE motor velocity only while the angle is strictly inside the
//   stops (otherwise dropped: the old velocity stays), and wakes the child body if non-zero. The
//   command is a float on the server; so is the comparison of the angle (degrees) with the stops.
// Latency: the command answering the perception stamped t drives the step t+0.02 -> t+0.04.
// Perceptors (perceptors.hpp; the camera in vision.hpp): the accelerometer sampled in
//   PrePhysicsUpdate, before the step; the FRP contacts gathered during collision; every
//   perceptor written after the step and the self-collision rule.
// Beam (BeamEffector): noise uniform +-0.05 m, +-10 deg, then the Referee's rule (when, the
//   clamping, the right team's mirror, the angle) and MoveAndRotateAgent.
// Move (SoccerBase::MoveAndRotateAgent): every body rotated about the torso centre by
//   RotZ(angle) * R_torso^-1, torso centre put at the target, velocities zeroed.
// Ball (ball.rsg): 0.026 kg sphere of radius 0.042, drag 0.018 / 0.00004 with the stillness
//   decelerator (factor 1.5, base 3), contact handler bounce 0.8 (from 0.8 m/s), slip 4, soft
//   ERP 0.5, soft CFM 0.05, mixed with the other surface as above.
// Init (InitEffector, GameStateAspect): the Referee's (referee.hpp: sides, numbers, the robot
//   type limits, start slots), then MoveAndRotateAgent to the slot it gives.
// Self-collision (SoccerRuleAspect::AutomaticSimpleReferee, AnalyseSelfCollisionFouls,
//   UpdateSelfCollisions; BoxCollider::CheckCollisions; docs/self_collision.md): after the
//   step and the game clock, unless the game is paused (BeforeKickOff, Goal_Left/Right; GameOver
//   is not), every pair of box colliders of each robot on a team, arms included, is tested, except
//   where the later box (scene order) names the earlier in addNotCollideWithColliderName. The test
//   is the server's, in float: tolerance 0.04 on each of the 15 axes, not normalised, so boxes
//   with a parallel pair of axes never collide (the sagittal arm swing of arms_type0_k10 never
//   does). A colliding pair freezes each joint on the two boxes' addSCFreezeJointEffName lists
//   not frozen in the last 3 s: 1 s of commands realized as speed 0, then 2 s of immunity. The
//   timing and the pause are the Referee's (per team, uniform number and joint, in float game
//   time); the geometry is here.
#include "strider/sim/world.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <ode/ode.h>

#include "strider/common/frames.hpp"
#include "strider/common/units.hpp"
#include "strider/protocol/effector_reader.hpp"
#include "strider/protocol/perception_writer.hpp"
#include "strider/sim/referee.hpp"
#include "strider/sim/vision.hpp"

#include "perceptors.hpp"

namespace strider::sim {
namespace {

using robot::BodyId;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kStep_s = kCycle_s;
// The server's values pass through single precision.
const double kGravityZ_m_s2 = static_cast<double>(static_cast<float>(-kGravity_m_s2));
const double kWorldCfm = static_cast<double>(1e-5f);
const double kSurfaceLayer_m = static_cast<double>(0.001f);
constexpr int kMaxContactsPerPair = 4;
constexpr std::size_t kMaxWorldContacts = 512;
// naosoccersim.rb's BeamNoiseXY and BeamNoiseAngle.
constexpr double kBeamNoiseXY_m = 0.05;
constexpr double kBeamNoiseAngle_deg = 10.0;
const Vec3 kCreationTorso_m(0.0, -1.0, 1.5);  // nao_hetero.rsg $TorsoInit
// ball.rsg: the ball's body, drag (with the "stillness" decelerator) and contact handler.
constexpr double kBallMass_kg = 0.026;
constexpr float kBallLinearDrag = 0.018f;
constexpr float kBallAngularDrag = 0.00004f;
constexpr float kBallStillnessFactor = 1.5f;
constexpr float kBallStillnessBase = 3.0f;

// The server's scene-graph order of a robot's bodies (nao_hetero.rsg: torso, neck and head,
// right arm, left arm, right leg, left leg; the toe after its foot). Bodies, joints and
// colliders are created in this order, as the server does.
constexpr std::array<BodyId, robot::kBodyCount> kSceneOrder{
    BodyId::Torso,     BodyId::Neck,      BodyId::Head,
    BodyId::RShoulder, BodyId::RUpperArm, BodyId::RElbow, BodyId::RLowerArm,
    BodyId::LShoulder, BodyId::LUpperArm, BodyId::LElbow, BodyId::LLowerArm,
    BodyId::RHip1,     BodyId::RHip2,     BodyId::RThigh, BodyId::RShank, BodyId::RAnkle, BodyId::RFoot, BodyId::RToe,
    BodyId::LHip1,     BodyId::LHip2,     BodyId::LThigh, BodyId::LShank, BodyId::LAnkle, BodyId::LFoot, BodyId::LToe,
};

// ODE reports internal errors (a NaN state, seen with the fast solver on this model) through
// its handlers and aborts when they return; these throw instead, so the caller can recover.
[[noreturn]] void throw_ode_error(int num, const char* msg, va_list ap) {
  std::array<char, 512> text{};
  std::vsnprintf(text.data(), text.size(), msg, ap);
  throw SimulationError("ODE error " + std::to_string(num) + ": " + text.data());
}

// ODE is initialised once per process; each thread that uses it gets its own data.
void ensure_ode() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(throw_ode_error);
    dSetDebugHandler(throw_ode_error);
  });
  thread_local const bool allocated = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  (void)allocated;
}

Mat3 rot_z(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}

void set_rotation(dBodyID b, const Mat3& m) {
  dMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[4 * i + j] = m(i, j);
    r[4 * i + 3] = 0.0;
  }
  dBodySetRotation(b, r);
}

// A model vector (Strider axes) in SimSpark's body axes, where the server builds the robot.
Vec3 ss(const Vec3& v_robot) { return to_simspark_body(v_robot); }

// A contact surface as the server's handlers hold it (the values in float).
struct Surface {
  bool soft_erp_mode = false;
  float soft_erp = 0.0f;
  bool soft_cfm_mode = false;
  float soft_cfm = 0.0f;
  bool bounce_mode = false;
  float bounce = 0.0f;
  float bounce_vel = 0.0f;
  bool slip_mode = false;
  float slip = 0.0f;
};

Surface surface_from_model(const robot::ContactSurface& s) {
  return {s.soft_erp_mode, static_cast<float>(s.soft_erp), s.soft_cfm_mode,
          static_cast<float>(s.soft_cfm), s.bounce_mode, static_cast<float>(s.bounce_value),
          static_cast<float>(s.min_bounce_vel_m_s), s.slip_mode, static_cast<float>(s.slip)};
}

// soccer.rsg's field plane handler (see the header comment for the slip and soft CFM).
Surface field_surface() {
  Surface s;
  s.soft_erp_mode = true;
  s.soft_erp = 0.2f;
  s.soft_cfm_mode = false;
  s.soft_cfm = 0.01f;
  s.bounce_mode = false;
  s.slip_mode = true;
  s.slip = static_cast<float>(5e-3);
  return s;
}

// ball.rsg's ContactJointHandler.
Surface ball_surface() {
  Surface s;
  s.bounce_mode = true;
  s.bounce = 0.8f;
  s.bounce_vel = 0.8f;
  s.slip_mode = true;
  s.slip = 4.0f;
  s.soft_erp_mode = true;
  s.soft_erp = 0.5f;
  s.soft_cfm_mode = true;
  s.soft_cfm = 0.05f;
  return s;
}

float mix(float a, bool has_a, float b, bool has_b) {
  if (has_a && has_b) return (a + b) / 2.0f;
  return has_a ? a : b;
}

dSurfaceParameters mix_surfaces(const Surface& a, const Surface& b) {
  dSurfaceParameters p{};
  p.mode = 0;
  p.mu = dInfinity;
  if (a.soft_cfm_mode || b.soft_cfm_mode) {
    p.soft_cfm = mix(a.soft_cfm, a.soft_cfm_mode, b.soft_cfm, b.soft_cfm_mode);
    p.mode |= dContactSoftCFM;
  }
  if (a.soft_erp_mode || b.soft_erp_mode) {
    p.soft_erp = mix(a.soft_erp, a.soft_erp_mode, b.soft_erp, b.soft_erp_mode);
    p.mode |= dContactSoftERP;
  }
  if (a.bounce_mode || b.bounce_mode) {
    p.bounce = mix(a.bounce, a.bounce_mode, b.bounce, b.bounce_mode);
    p.bounce_vel = mix(a.bounce_vel, a.bounce_mode, b.bounce_vel, b.bounce_mode);
    p.mode |= dContactBounce;
  }
  if (a.slip_mode || b.slip_mode) {
    p.slip1 = p.slip2 = mix(a.slip, a.slip_mode, b.slip, b.slip_mode);
    p.mode |= dContactSlip1 | dContactSlip2;
  }
  return p;
}

struct ColliderSim {
  dGeomID geom = nullptr;
  BodyId body = BodyId::Torso;
  std::optional<protocol::FootSensor> frp;  // a touch-perceptor collider feeds this FRP
  bool box = false;
  Eigen::Vector3f half_extent_ss = Eigen::Vector3f::Zero();  // boxes, SimSpark body axes (float)
  std::string name;
  std::vector<std::string> not_collide_with;
  JointArray<bool> freeze{};
  Surface surface;
};

struct Actions {
  JointArray<float> speed{};
  JointArray<bool> has{};
  std::optional<protocol::BeamRequest> beam;
  std::optional<protocol::SayText> say;
};

Actions actions_from(const protocol::EffectorCommand& c) {
  Actions a;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    a.has[i] = c.send_hinge[i];
    a.speed[i] = static_cast<float>(c.hinge_speed_rad_s[i]);  // the server parses a float
  }
  a.beam = c.beam;
  a.say = c.say;
  return a;
}

struct ContactRecord {
  std::size_t robot = 0;
  BodyId body = BodyId::Torso;
  Vec3 pos = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
  double depth = 0.0;
  std::size_t joint = 0;  // index of the contact joint's feedback
  bool on_body2 = false;  // the robot body is ODE's body2 of the joint (robot-robot contacts)
};

}  // namespace

struct RobotSim {
  robot::RobotModel model;
  dSpaceID space = nullptr;
  std::array<dBodyID, robot::kBodyCount> body{};
  std::array<dJointID, kJointCount> hinge{};
  std::array<float, kJointCount> lo_stop{};  // as the server holds them (float rad)
  std::array<float, kJointCount> hi_stop{};
  std::array<float, kJointCount> max_speed{};
  std::vector<ColliderSim> colliders;
  std::vector<std::pair<std::size_t, std::size_t>> self_pairs;  // box pairs the SC rule checks
  std::vector<SelfCollisionPair> self_collisions;  // found by the last check (capacity reserved)
  Actions incoming;
  Actions pending;
  bool has_incoming = false;
  bool has_pending = false;
  AccelerometerState accelerometer;
  std::array<FrpAccumulator, protocol::kFootSensorCount> frp{};
  std::array<bool, protocol::kFootSensorCount> has_frp{};
  JointArray<bool> joint_disabled{};  // HingeEffector disabled by the self-collision rule
  std::optional<protocol::TeamSide> side;
  protocol::TeamName team;
  int unum = 0;
  bool announce = false;
  Camera camera;
  protocol::Perception perception;
  RobotTruth truth;
  bool truth_dirty = true;

  RobotSim(const robot::RobotModel& m, bool vision_noise, std::uint64_t seed)
      : model(m), camera(vision_noise, seed) {}
};

struct World::Impl {
  WorldOptions options;
  dWorldID world = nullptr;
  // Each world steps with its own (self-threaded) job list: ODE's default implementation is one
  // object shared by every world of the process, which breaks when worlds step on two threads.
  dThreadingImplementationID threading = nullptr;
  dGeomID ground = nullptr;
  dJointGroupID contact_group = nullptr;
  Surface field = field_surface();
  Surface ball_handler = ball_surface();
  dBodyID ball_body = nullptr;
  dGeomID ball_geom = nullptr;
  std::vector<std::unique_ptr<RobotSim>> robots;
  std::array<dJointFeedback, kMaxWorldContacts> feedback{};
  std::size_t joint_count = 0;  // contact joints this step (= feedback slots used)
  std::array<ContactRecord, 2 * kMaxWorldContacts> contacts{};
  std::size_t contact_count = 0;
  std::array<dContact, kMaxContactsPerPair> scratch{};
  protocol::PlayMode play_mode = protocol::PlayMode::BeforeKickOff;
  double game_time = 0.0;
  // GameStateAspect::mTime as the server keeps it (float, += 0.02f a cycle): the rule's clock.
  float game_time_f = 0.0f;
  int score_left = 0;
  int score_right = 0;
  std::uint64_t cycle = 0;
  NoiseSource beam_rng;
  Referee referee;
  std::array<Said, kMaxRobots> said{};
  std::size_t said_count = 0;
  std::array<VisiblePlayer, kMaxRobots> visible_players{};
  std::array<Speaker, kMaxRobots> speakers{};
  protocol::EffectorReader reader;
  protocol::PerceptionWriter writer;

  explicit Impl(const WorldOptions& o) : options(o), beam_rng(o.seed ^ 0x5EEDBEA3ULL) {
    ensure_ode();
    world = dWorldCreate();
    threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading), threading);
    dWorldSetGravity(world, 0.0, 0.0, kGravityZ_m_s2);
    dWorldSetCFM(world, kWorldCfm);
    dWorldSetContactSurfaceLayer(world, kSurfaceLayer_m);
    dWorldSetAutoDisableFlag(world, o.auto_disable ? 1 : 0);
    dWorldSetQuickStepNumIterations(world, o.quickstep_iterations);
    ground = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);
    contact_group = dJointGroupCreate(0);
    // The ball is part of the field scene, created before any robot.
    ball_body = dBodyCreate(world);
    dMass m;
    dMassSetSphereTotal(&m, static_cast<float>(kBallMass_kg), static_cast<float>(kBallRadius_m));
    dBodySetMass(ball_body, &m);
    dBodySetPosition(ball_body, 0.0, 0.0, kBallRadius_m);
    ball_geom = dCreateSphere(nullptr, static_cast<float>(kBallRadius_m));
    dGeomSetBody(ball_geom, ball_body);
  }

  Vec3 ball_position() const { return to_vec(dBodyGetPosition(ball_body)); }

  void ball_drag() {
    const Vec3 v = to_vec(dBodyGetLinearVel(ball_body));
    const Vec3 w = to_vec(dBodyGetAngularVel(ball_body));
    Vec3 f = -kBallLinearDrag * v;
    Vec3 t = -kBallAngularDrag * w;
    // DragController's decelerator: an extra drag that fades with speed, base^-|v|.
    f -= v * std::pow(kBallStillnessBase, -v.norm()) * kBallStillnessFactor * kBallLinearDrag;
    t -= w * std::pow(kBallStillnessBase, -w.norm()) * kBallStillnessFactor * kBallAngularDrag;
    dBodyAddForce(ball_body, f.x(), f.y(), f.z());
    dBodyAddTorque(ball_body, t.x(), t.y(), t.z());
  }

  void remove_robot(RobotIndex index_of) {
    RobotSim& r = robot_at(index_of);
    if (r.side && r.unum > 0) referee.release(*r.side, r.unum, r.model.type.type);
    for (dJointID j : r.hinge)
      if (j) dJointDestroy(j);
    for (dBodyID b : r.body)
      if (b) dBodyDestroy(b);
    dSpaceDestroy(r.space);
    robots.erase(robots.begin() + static_cast<std::ptrdiff_t>(index_of));
  }

  ~Impl() {
    for (auto& r : robots) dSpaceDestroy(r->space);  // destroys the robot's geoms
    dGeomDestroy(ground);
    dGeomDestroy(ball_geom);
    dJointGroupDestroy(contact_group);
    dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
    dWorldDestroy(world);  // bodies and joints
    dThreadingFreeImplementation(threading);
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  RobotSim& robot_at(RobotIndex r) {
    if (r >= robots.size()) throw std::out_of_range("strider::sim::World: no robot " + std::to_string(r));
    return *robots[r];
  }
  const RobotSim& robot_at(RobotIndex r) const {
    if (r >= robots.size()) throw std::out_of_range("strider::sim::World: no robot " + std::to_string(r));
    return *robots[r];
  }

  // ---- building ------------------------------------------------------------------------------
  RobotIndex add_robot(const robot::RobotModel& model) {
    if (robots.size() >= kMaxRobots)
      throw std::length_error("strider::sim::World: at most " + std::to_string(kMaxRobots) + " robots");
    ensure_ode();
    const std::uint64_t seed = options.seed * 0x9E3779B97F4A7C15ULL + robots.size() + 1;
    auto sim = std::make_unique<RobotSim>(model, options.vision_noise, seed);
    RobotSim& r = *sim;
    r.space = dSimpleSpaceCreate(nullptr);
    dSpaceSetCleanup(r.space, 1);

    for (BodyId id : kSceneOrder) {
      if (!model.has(id)) continue;
      const robot::Body& b = model.body(id);
      dBodyID body = dBodyCreate(world);
      dMass m;
      std::visit(
          [&](const auto& shape) {
            using S = std::decay_t<decltype(shape)>;
            if constexpr (std::is_same_v<S, robot::BoxShape>) {
              const Vec3 s = ss(shape.size_m).cwiseAbs();
              dMassSetBoxTotal(&m, static_cast<float>(b.mass_kg), static_cast<float>(s.x()),
                               static_cast<float>(s.y()), static_cast<float>(s.z()));
            } else if constexpr (std::is_same_v<S, robot::SphereShape>) {
              dMassSetSphereTotal(&m, static_cast<float>(b.mass_kg), static_cast<float>(shape.radius_m));
            } else {
              dMassSetCapsuleTotal(&m, static_cast<float>(b.mass_kg), 3, static_cast<float>(shape.radius_m),
                                   static_cast<float>(shape.length_m));
            }
          },
          b.mass_shape);
      dBodySetMass(body, &m);
      const Vec3 p = kCreationTorso_m + ss(b.torso_p_body_m);
      dBodySetPosition(body, p.x(), p.y(), p.z());
      r.body[index(id)] = body;

      // The hinge that attaches this body to its parent (the HingeJoint node lives in the child).
      if (const auto j = robot::parent_joint(id); j && model.has(*j)) {
        const robot::Hinge& h = model.hinge(*j);
        dJointID joint = dJointCreateHinge(world, nullptr);
        dJointAttach(joint, body, r.body[index(h.parent)]);
        const Vec3 a = kCreationTorso_m + ss(h.torso_p_anchor_m);
        dJointSetHingeAnchor(joint, a.x(), a.y(), a.z());
        const Vec3 axis = ss(h.axis);
        dJointSetHingeAxis(joint, axis.x(), axis.y(), axis.z());
        dJointSetHingeParam(joint, dParamFMax, static_cast<float>(h.dynamics.max_motor_force_n_m));
        dJointSetHingeParam(joint, dParamCFM, static_cast<float>(h.dynamics.cfm));
        dJointSetHingeParam(joint, dParamStopCFM, static_cast<float>(h.dynamics.stop_cfm));
        dJointSetHingeParam(joint, dParamStopERP, static_cast<float>(h.dynamics.stop_erp));
        dJointSetHingeParam(joint, dParamFudgeFactor, static_cast<float>(h.dynamics.fudge_factor));
        dJointSetHingeParam(joint, dParamBounce, static_cast<float>(h.dynamics.bounce));
        const auto ji = strider::index(*j);
        r.lo_stop[ji] = static_cast<float>(h.lower_rad);
        r.hi_stop[ji] = static_cast<float>(h.upper_rad);
        r.max_speed[ji] = static_cast<float>(h.max_speed_rad_s);
        dJointSetHingeParam(joint, dParamLoStop, r.lo_stop[ji]);
        dJointSetHingeParam(joint, dParamHiStop, r.hi_stop[ji]);
        r.hinge[ji] = joint;
      }

      // Its colliders.
      for (const robot::Collider& c : model.colliders) {
        if (c.body != id) continue;
        ColliderSim cs;
        cs.body = id;
        cs.name = c.name;
        cs.not_collide_with = c.not_collide_with;
        cs.surface = surface_from_model(c.surface);
        for (JointId fj : c.self_collision_freeze) cs.freeze[strider::index(fj)] = true;
        std::visit(
            [&](const auto& shape) {
              using S = std::decay_t<decltype(shape)>;
              if constexpr (std::is_same_v<S, robot::BoxShape>) {
                const Vec3 s = ss(shape.size_m).cwiseAbs();
                cs.geom = dCreateBox(r.space, static_cast<float>(s.x()), static_cast<float>(s.y()),
                                     static_cast<float>(s.z()));
                cs.box = true;
                cs.half_extent_ss = s.cast<float>() * 0.5f;  // GetBoxLengths * 0.5, in float
              } else if constexpr (std::is_same_v<S, robot::SphereShape>) {
                cs.geom = dCreateSphere(r.space, static_cast<float>(shape.radius_m));
              } else {
                cs.geom = dCreateCapsule(r.space, static_cast<float>(shape.radius_m),
                                         static_cast<float>(shape.length_m));
              }
            },
            c.shape);
        dGeomSetBody(cs.geom, body);
        if (c.handler == robot::ContactHandlerKind::TouchPerceptor) {
          for (const auto& fs : model.sensors.force) {
            if (fs.body != id) continue;
            for (std::size_t k = 0; k < protocol::kFootSensorCount; ++k)
              if (protocol::kFootSensorNames[k] == fs.name) cs.frp = static_cast<protocol::FootSensor>(k);
          }
        }
        r.colliders.push_back(std::move(cs));
      }
    }
    for (const auto& fs : model.sensors.force)
      for (std::size_t k = 0; k < protocol::kFootSensorCount; ++k)
        if (protocol::kFootSensorNames[k] == fs.name) r.has_frp[k] = true;

    // Box pairs for the self-collision rule (SRA:1028-1038): every pair of BoxColliders in scene
    // order, named or not (the arms' are unnamed), except where the later box's
    // addNotCollideWithColliderName set holds the earlier one's name (one direction only). Types
    // 0-3: 11 boxes, 49 pairs; type 4: 13 boxes, 70 pairs.
    for (std::size_t a = 0; a < r.colliders.size(); ++a) {
      for (std::size_t b = a + 1; b < r.colliders.size(); ++b) {
        const auto& ca = r.colliders[a];
        const auto& cb = r.colliders[b];
        if (!ca.box || !cb.box) continue;
        if (!ca.name.empty() &&
            std::find(cb.not_collide_with.begin(), cb.not_collide_with.end(), ca.name) != cb.not_collide_with.end())
          continue;
        r.self_pairs.emplace_back(a, b);
      }
    }
    r.self_collisions.reserve(r.self_pairs.size());

    robots.push_back(std::move(sim));
    const RobotIndex index_of = robots.size() - 1;
    fill_speakers();
    sense(index_of, false);
    return index_of;
  }

  // ---- poses --------------------------------------------------------------------------------
  Vec3 torso_position(const RobotSim& r) const { return to_vec(dBodyGetPosition(r.body[index(BodyId::Torso)])); }
  Mat3 torso_rotation(const RobotSim& r) const { return to_mat(dBodyGetRotation(r.body[index(BodyId::Torso)])); }

  template <typename F>
  void for_each_body(RobotSim& r, F&& f) {
    for (BodyId id : kSceneOrder)
      if (r.model.has(id)) f(id, r.body[index(id)]);
  }

  void move_and_rotate(RobotSim& r, const Vec3& target, double angle_rad) {
    const Vec3 agent = torso_position(r);
    const Mat3 m = rot_z(angle_rad) * torso_rotation(r).transpose();
    for_each_body(r, [&](BodyId, dBodyID b) {
      const Vec3 p = target + m * (to_vec(dBodyGetPosition(b)) - agent);
      const Mat3 rb = m * to_mat(dBodyGetRotation(b));
      dBodySetPosition(b, p.x(), p.y(), p.z());
      dBodySetLinearVel(b, 0.0, 0.0, 0.0);
      dBodySetAngularVel(b, 0.0, 0.0, 0.0);
      set_rotation(b, rb);
    });
    r.truth_dirty = true;
  }

  void move(RobotSim& r, const Vec3& target) {
    const Vec3 agent = torso_position(r);
    for_each_body(r, [&](BodyId, dBodyID b) {
      const Vec3 p = target + (to_vec(dBodyGetPosition(b)) - agent);
      dBodySetPosition(b, p.x(), p.y(), p.z());
      dBodySetLinearVel(b, 0.0, 0.0, 0.0);
      dBodySetAngularVel(b, 0.0, 0.0, 0.0);
    });
    r.truth_dirty = true;
  }

  void reset_zero_pose(RobotSim& r, const Vec3& torso, double yaw_rad) {
    // SimSpark's torso axes have y forward: heading 0 (+x) is RotZ(-90 deg).
    const Mat3 rot = rot_z(yaw_rad - std::numbers::pi / 2.0);
    for_each_body(r, [&](BodyId id, dBodyID b) {
      const Vec3 p = torso + rot * ss(r.model.body(id).torso_p_body_m);
      dBodySetPosition(b, p.x(), p.y(), p.z());
      set_rotation(b, rot);
      dBodySetLinearVel(b, 0.0, 0.0, 0.0);
      dBodySetAngularVel(b, 0.0, 0.0, 0.0);
      dBodySetForce(b, 0.0, 0.0, 0.0);
      dBodySetTorque(b, 0.0, 0.0, 0.0);
      dBodyEnable(b);
    });
    for (std::size_t j = 0; j < kJointCount; ++j)
      if (r.hinge[j]) dJointSetHingeParam(r.hinge[j], dParamVel, 0.0);
    r.has_incoming = r.has_pending = false;
    r.accelerometer = AccelerometerState{};
    // A fresh start (Strider's episode reset, not a server operation): no freeze, no memory.
    r.joint_disabled.fill(false);
    referee.forget_self_collisions(r.side, r.unum);
    r.truth_dirty = true;
  }

  // InitEffector: a refused robot keeps no team and no number and goes to where the referee
  // says (high above the centre); an admitted one announces both in its next perception.
  const Admission& apply_admission(RobotSim& r, const Admission& a) {
    if (a.admitted) {
      r.side = a.side;
      r.team.assign(referee.team_name(*a.side));
      r.unum = a.unum;
      r.announce = true;
    }
    move_and_rotate(r, a.world_p_torso_m, deg_to_rad(a.init_angle_deg));
    return a;
  }

  // ---- one cycle ----------------------------------------------------------------------------
  // GameStateAspect::UpdateTime: the game clock runs outside BeforeKickOff and GameOver.
  bool game_running() const {
    return play_mode != protocol::PlayMode::BeforeKickOff && play_mode != protocol::PlayMode::GameOver;
  }
  double now() const { return static_cast<double>(cycle) * kStep_s; }

  void realize_hinges(RobotSim& r, const Actions& a) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (!a.has[j] || !r.hinge[j]) continue;
      const float commanded = a.speed[j];
      const float max_speed = r.max_speed[j];
      float v = commanded > 0 ? std::min(commanded, max_speed) : std::max(commanded, -max_speed);
      if (r.joint_disabled[j]) v = 0.0f;  // HingeEffector::Realize: a disabled effector's speed is 0
      const float angle_deg = static_cast<float>(rad_to_deg(dJointGetHingeAngle(r.hinge[j])));
      if (angle_deg < r.hi_stop[j] * 180.0 / std::numbers::pi && angle_deg > r.lo_stop[j] * 180.0 / std::numbers::pi)
        dJointSetHingeParam(r.hinge[j], dParamVel, v);
      if (commanded != 0.0f) {
        dBodyID child = dJointGetBody(r.hinge[j], 0);
        if (child && !dBodyIsEnabled(child)) dBodyEnable(child);
      }
    }
  }

  void realize_beam(RobotSim& r, const protocol::BeamRequest& beam) {
    if (!Referee::beam_allowed(play_mode)) return;
    double x = beam.x_m;
    double y = beam.y_m;
    double angle_deg = rad_to_deg(beam.rot_rad);
    if (options.beam_noise) {
      x += kBeamNoiseXY_m * beam_rng.uniform(-1.0, 1.0);
      y += kBeamNoiseXY_m * beam_rng.uniform(-1.0, 1.0);
      angle_deg += kBeamNoiseAngle_deg * beam_rng.uniform(-1.0, 1.0);
    }
    if (const auto t = Referee::beam_target(r.side, x, y, angle_deg))
      move_and_rotate(r, t->world_p_torso_m, deg_to_rad(t->move_angle_deg));
  }

  void pre_physics() {
    said_count = 0;
    // Actions (ActAgent): the command that answered the previous perception.
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotSim& r = *robots[i];
      if (r.has_pending) {
        realize_hinges(r, r.pending);
        if (r.pending.say && said_count < said.size()) said[said_count++] = {i, *r.pending.say};
      }
    }
    // PrePhysicsUpdate, in scene order: the ball's drag (field scene); per robot the torso's
    // drag, the accelerometer, the beam, then the other bodies' drag (which therefore sees the
    // velocities a beam zeroed).
    ball_drag();
    for (auto& rp : robots) {
      RobotSim& r = *rp;
      dBodyID torso = r.body[index(BodyId::Torso)];
      add_drag(r, BodyId::Torso, torso);
      accelerometer_sample(torso, kStep_s, Vec3(0.0, 0.0, kGravityZ_m_s2), r.accelerometer);
      if (r.has_pending && r.pending.beam) realize_beam(r, *r.pending.beam);
      for_each_body(r, [&](BodyId id, dBodyID b) {
        if (id != BodyId::Torso) add_drag(r, id, b);
      });
      for (auto& f : r.frp) f.clear();
      // The command that answered this cycle's perception is next.
      r.pending = r.incoming;
      r.has_pending = r.has_incoming;
      r.has_incoming = false;
    }
  }

  void add_drag(const RobotSim& r, BodyId id, dBodyID b) {
    const robot::Body& body = r.model.body(id);
    const float ld = static_cast<float>(body.linear_drag);
    const float ad = static_cast<float>(body.angular_drag);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    if (ld > 0) dBodyAddForce(b, -ld * v[0], -ld * v[1], -ld * v[2]);
    if (ad > 0) dBodyAddTorque(b, -ad * w[0], -ad * w[1], -ad * w[2]);
  }

  void add_contact(std::size_t robot_index, const ColliderSim& c, dContact& contact, const Surface& other,
                   dBodyID other_body) {
    if (joint_count >= kMaxWorldContacts) return;
    RobotSim& r = *robots[robot_index];
    contact.surface = mix_surfaces(c.surface, other);
    dJointID j = dJointCreateContact(world, contact_group, &contact);
    dJointAttach(j, r.body[index(c.body)], other_body);
    dJointFeedback* fb = &feedback[joint_count];
    *fb = dJointFeedback{};
    dJointSetFeedback(j, fb);
    contacts[contact_count++] = {robot_index, c.body, to_vec(contact.geom.pos), to_vec(contact.geom.normal),
                                 contact.geom.depth, joint_count, false};
    if (c.frp) r.frp[static_cast<std::size_t>(*c.frp)].add(contact.geom.pos, fb);
    ++joint_count;
  }

  void collide() {
    contact_count = 0;
    joint_count = 0;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotSim& r = *robots[i];
      for (const ColliderSim& c : r.colliders) {
        const int n = dCollide(c.geom, ground, kMaxContactsPerPair, &scratch[0].geom, sizeof(dContact));
        for (int k = 0; k < n; ++k) add_contact(i, c, scratch[static_cast<std::size_t>(k)], field, nullptr);
      }
    }
    // The ball against the ground, and every robot collider against the ball (the robot's
    // collider is the direct one).
    {
      const int n = dCollide(ball_geom, ground, kMaxContactsPerPair, &scratch[0].geom, sizeof(dContact));
      for (int k = 0; k < n && joint_count < kMaxWorldContacts; ++k) {
        dContact& c = scratch[static_cast<std::size_t>(k)];
        c.surface = mix_surfaces(ball_handler, field);
        dJointID j = dJointCreateContact(world, contact_group, &c);
        dJointAttach(j, ball_body, nullptr);
        dJointSetFeedback(j, &feedback[joint_count++]);
      }
    }
    for (std::size_t i = 0; i < robots.size(); ++i) {
      for (const ColliderSim& c : robots[i]->colliders) {
        const int n = dCollide(c.geom, ball_geom, kMaxContactsPerPair, &scratch[0].geom, sizeof(dContact));
        for (int k = 0; k < n; ++k) add_contact(i, c, scratch[static_cast<std::size_t>(k)], ball_handler, ball_body);
      }
    }
    // Robot against robot: the first robot's collider is the direct one.
    for (std::size_t i = 0; i < robots.size(); ++i) {
      for (std::size_t k = i + 1; k < robots.size(); ++k) {
        RobotSim& a = *robots[i];
        RobotSim& b = *robots[k];
        for (const ColliderSim& ca : a.colliders) {
          for (const ColliderSim& cb : b.colliders) {
            const int n = dCollide(ca.geom, cb.geom, kMaxContactsPerPair, &scratch[0].geom, sizeof(dContact));
            for (int m = 0; m < n; ++m) {
              const std::size_t before = contact_count;
              add_contact(i, ca, scratch[static_cast<std::size_t>(m)], cb.surface, b.body[index(cb.body)]);
              if (contact_count > before) {
                // The other robot's side of the same joint (ground truth only).
                ContactRecord other = contacts[before];
                other.robot = k;
                other.body = cb.body;
                other.on_body2 = true;
                contacts[contact_count++] = other;
              }
            }
          }
        }
      }
    }
  }

  // A box collider as the rule sees it: its body's pose after the step, in float (the server
  // tests the Transform copies of the ODE poses, RigidBody::SynchronizeParent).
  SelfCollisionBox rule_box(const RobotSim& r, const ColliderSim& c) const {
    dBodyID b = r.body[index(c.body)];
    return {to_vec(dBodyGetPosition(b)).cast<float>(), to_mat(dBodyGetRotation(b)).cast<float>(), c.half_extent_ss};
  }

  // The self-collision rule: which boxes collide is this world's geometry, what follows is the
  // referee's (Referee::self_collision_cycle). Nothing is tested while the game is paused.
  void self_collision_rule() {
    referee.update_pause(play_mode);
    const float now_s = game_time_f;
    for (auto& rp : robots) {
      RobotSim& r = *rp;
      r.self_collisions.clear();
      if (!Referee::checks(r.side, r.unum)) continue;
      JointArray<bool> hit{};
      if (!referee.paused()) {
        for (const auto& [a, b] : r.self_pairs) {
          const ColliderSim& ca = r.colliders[a];
          const ColliderSim& cb = r.colliders[b];
          if (!self_collision_boxes_collide(rule_box(r, ca), rule_box(r, cb))) continue;
          r.self_collisions.push_back({ca.body, cb.body});
          for (std::size_t j = 0; j < kJointCount; ++j) hit[j] = hit[j] || ca.freeze[j] || cb.freeze[j];
        }
      }
      referee.self_collision_cycle(r.side, r.unum, hit, now_s, r.joint_disabled);
    }
  }

  void step() {
    ensure_ode();
    pre_physics();
    collide();
    if (options.fast) {
      dWorldQuickStep(world, kStep_s);
      check_divergence();
    } else {
      dWorldStep(world, kStep_s);
    }
    ++cycle;
    if (game_running()) {
      game_time += kStep_s;
      game_time_f += static_cast<float>(kStep_s);
    }
    self_collision_rule();
    const bool see = options.vision && cycle % 3 == 0;
    fill_visible_players();
    fill_speakers();
    for (std::size_t i = 0; i < robots.size(); ++i) sense(i, see);
    dJointGroupEmpty(contact_group);
  }

  // The iterative solver can blow this model up; stop at the first absurd velocity, before ODE
  // itself trips over a NaN quaternion inside a step (which would leave its job memory behind).
  void check_divergence() {
    constexpr double kMaxSpeed_m_s = 100.0;
    constexpr double kMaxRate_rad_s = 5000.0;
    for (const auto& r : robots) {
      for (std::size_t k = 0; k < r->model.body_count(); ++k) {
        const Vec3 v = to_vec(dBodyGetLinearVel(r->body[k]));
        const Vec3 w = to_vec(dBodyGetAngularVel(r->body[k]));
        if (!v.allFinite() || !w.allFinite() || v.norm() > kMaxSpeed_m_s || w.norm() > kMaxRate_rad_s) {
          dJointGroupEmpty(contact_group);
          throw SimulationError("strider::sim::World: the fast solver diverged (body speed " +
                                std::to_string(v.norm()) + " m/s, rate " + std::to_string(w.norm()) + " rad/s)");
        }
      }
    }
  }

  void bare_step() {
    ensure_ode();
    collide();
    dWorldStep(world, kStep_s);
    dJointGroupEmpty(contact_group);
    contact_count = 0;
    joint_count = 0;
    for (auto& r : robots) {
      for (auto& f : r->frp) f.clear();
      r->truth_dirty = true;
    }
  }

  // ---- perceptors ---------------------------------------------------------------------------
  void fill_visible_players() {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RobotSim& r = *robots[i];
      VisiblePlayer& p = visible_players[i];
      p.team = r.team;
      p.unum = r.unum;
      constexpr std::array<BodyId, protocol::kBodyPartCount> parts{BodyId::Head, BodyId::RLowerArm, BodyId::LLowerArm,
                                                                   BodyId::RFoot, BodyId::LFoot};
      for (std::size_t k = 0; k < parts.size(); ++k) p.world_p_part_m[k] = to_vec(dBodyGetPosition(r.body[index(parts[k])]));
    }
  }

  void fill_speakers() {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RobotSim& r = *robots[i];
      speakers[i] = {&r.team, r.side, r.body[index(BodyId::Head)]};
    }
  }

  // One perception, perceptor by perceptor (perceptors.hpp); the camera every third cycle.
  void sense(std::size_t i, bool see) {
    RobotSim& r = *robots[i];
    protocol::Perception& p = r.perception;
    game_state_perceptor({now(), game_time, play_mode, score_left, score_right}, r.announce, r.unum, r.side, p);
    r.announce = false;

    gyro_rate_perceptor(r.body[index(BodyId::Torso)], p);
    accelerometer_perceptor(r.accelerometer, p);
    hinge_perceptors(r.hinge, p);
    for (std::size_t k = 0; k < protocol::kFootSensorCount; ++k)
      force_resistance_perceptor(r.has_frp[k], r.body[index(kFrpBody[k])], r.frp[k], p.foot[k]);

    if (see) {
      dBodyID head = r.body[index(BodyId::Head)];
      CameraPose cam{to_vec(dBodyGetPosition(head)), to_mat(dBodyGetRotation(head))};
      std::size_t n = 0;
      std::array<VisiblePlayer, kMaxRobots> seen_players{};
      for (std::size_t o = 0; o < robots.size(); ++o)
        if (!robots[o]->team.empty()) seen_players[n++] = visible_players[o];
      r.camera.sense(cam, ball_position(), std::span<const VisiblePlayer>(seen_players.data(), n), p.vision);
    } else {
      p.vision.present = false;
    }

    hear_perceptor(i, std::span<const Said>(said.data(), said_count),
                   std::span<const Speaker>(speakers.data(), robots.size()), game_time, p);
    r.truth_dirty = true;
  }

  const RobotTruth& truth(const RobotSim& rc) const {
    RobotSim& r = const_cast<RobotSim&>(rc);
    if (!r.truth_dirty) return r.truth;
    RobotTruth& t = r.truth;
    t.body_count = r.model.body_count();
    double mass = 0.0;
    t.world_p_com_m.setZero();
    for (std::size_t k = 0; k < r.model.body_count(); ++k) {
      dBodyID b = r.body[k];
      BodyState& s = t.body[k];
      s.world_p_m = to_vec(dBodyGetPosition(b));
      s.world_R_simspark = to_mat(dBodyGetRotation(b));
      s.world_R_body = s.world_R_simspark * simspark_R_robot();
      s.world_v_m_s = to_vec(dBodyGetLinearVel(b));
      s.world_w_rad_s = to_vec(dBodyGetAngularVel(b));
      s.enabled = dBodyIsEnabled(b) != 0;
      const double m = r.model.bodies[k].mass_kg;
      t.world_p_com_m += m * s.world_p_m;
      mass += m;
    }
    t.world_p_com_m /= mass;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (!r.hinge[j]) continue;
      t.joint_angle_rad[j] = dJointGetHingeAngle(r.hinge[j]);
      t.joint_rate_rad_s[j] = dJointGetHingeAngleRate(r.hinge[j]);
    }
    t.contact_count = 0;
    std::size_t self_index = 0;
    for (std::size_t i = 0; i < robots.size(); ++i)
      if (robots[i].get() == &r) self_index = i;
    for (std::size_t c = 0; c < contact_count && t.contact_count < t.contact.size(); ++c) {
      if (contacts[c].robot != self_index) continue;
      ContactState& cs = t.contact[t.contact_count++];
      cs.body = contacts[c].body;
      cs.world_p_m = contacts[c].pos;
      cs.world_normal = contacts[c].on_body2 ? Vec3(-contacts[c].normal) : contacts[c].normal;
      cs.depth_m = contacts[c].depth;
      const dJointFeedback& fb = feedback[contacts[c].joint];
      cs.world_force_n = contacts[c].on_body2 ? to_vec(fb.f2) : to_vec(fb.f1);
    }
    r.truth_dirty = false;
    return t;
  }
};

// ---- the self-collision rule's box test -------------------------------------------------------

namespace {

// salt's Vector3f operations, in their order of evaluation (float throughout).
using Vec3f = Eigen::Vector3f;
float dot3(const Vec3f& a, const Vec3f& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }
Vec3f cross3(const Vec3f& a, const Vec3f& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x()};
}

// BoxCollider::CheckSeparatingPlane (boxcollider.cpp:94-110).
bool separating(const Vec3f& d, const Vec3f& axis, const SelfCollisionBox& a, const SelfCollisionBox& b, float tol) {
  float reach = 0.0f;
  for (int i = 0; i < 3; ++i) reach += std::fabs(dot3(Vec3f(a.world_R_box.col(i) * a.half_extent_m[i]), axis));
  for (int i = 0; i < 3; ++i) reach += std::fabs(dot3(Vec3f(b.world_R_box.col(i) * b.half_extent_m[i]), axis));
  return std::fabs(dot3(d, axis)) + tol > reach;
}

}  // namespace

bool self_collision_boxes_collide(const SelfCollisionBox& a, const SelfCollisionBox& b, float tolerance_m) {
  const Vec3f d = b.world_p_m - a.world_p_m;
  for (int i = 0; i < 3; ++i)
    if (separating(d, a.world_R_box.col(i), a, b, tolerance_m)) return false;
  for (int k = 0; k < 3; ++k)
    if (separating(d, b.world_R_box.col(k), a, b, tolerance_m)) return false;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      if (separating(d, cross3(a.world_R_box.col(i), b.world_R_box.col(k)), a, b, tolerance_m)) return false;
  return true;
}

// ---- World ----------------------------------------------------------------------------------

World::World(WorldOptions options) : impl_(std::make_unique<Impl>(options)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const WorldOptions& World::options() const { return impl_->options; }

RobotIndex World::add_robot(const robot::RobotModel& model) { return impl_->add_robot(model); }
std::size_t World::robot_count() const { return impl_->robots.size(); }
const robot::RobotModel& World::model(RobotIndex r) const { return impl_->robot_at(r).model; }
int World::robot_type(RobotIndex r) const { return impl_->robot_at(r).model.type.type; }

int World::init_robot(RobotIndex ri, protocol::TeamSide side, std::string_view team_name, int unum) {
  RobotSim& r = impl_->robot_at(ri);
  return impl_->apply_admission(r, impl_->referee.admit_on_side(side, team_name, unum, r.model.type.type)).unum;
}

Admission World::init_robot(RobotIndex ri, std::string_view team_name, int unum) {
  RobotSim& r = impl_->robot_at(ri);
  return impl_->apply_admission(r, impl_->referee.admit(team_name, unum, r.model.type.type));
}

const Referee& World::referee() const { return impl_->referee; }

std::optional<protocol::TeamSide> World::team_side(RobotIndex r) const { return impl_->robot_at(r).side; }
int World::unum(RobotIndex r) const { return impl_->robot_at(r).unum; }

void World::reset_zero_pose(RobotIndex r, const Eigen::Vector3d& world_p_torso_m, double yaw_rad) {
  impl_->reset_zero_pose(impl_->robot_at(r), world_p_torso_m, yaw_rad);
}
void World::move_agent_pos(RobotIndex r, const Eigen::Vector3d& world_p_torso_m) {
  impl_->move(impl_->robot_at(r), world_p_torso_m);
}
void World::move_agent(RobotIndex r, const Eigen::Vector3d& world_p_torso_m, double ang_deg) {
  impl_->move_and_rotate(impl_->robot_at(r), world_p_torso_m, deg_to_rad(ang_deg));
}

void World::set_command(RobotIndex ri, const protocol::EffectorCommand& command) {
  RobotSim& r = impl_->robot_at(ri);
  r.incoming = actions_from(command);
  r.has_incoming = true;
}

bool World::set_command_text(RobotIndex r, std::string_view agent_message) {
  protocol::EffectorCommand cmd;
  protocol::EffectorReadCounters counters;
  if (impl_->reader.read(agent_message, cmd, counters)) return false;
  set_command(r, cmd);
  return true;
}

void World::set_pending_command(RobotIndex ri, const protocol::EffectorCommand& command) {
  RobotSim& r = impl_->robot_at(ri);
  r.pending = actions_from(command);
  r.has_pending = true;
}

bool World::set_pending_command_text(RobotIndex r, std::string_view agent_message) {
  protocol::EffectorCommand cmd;
  protocol::EffectorReadCounters counters;
  if (impl_->reader.read(agent_message, cmd, counters)) return false;
  set_pending_command(r, cmd);
  return true;
}

void World::apply_force(RobotIndex ri, robot::BodyId body, const Eigen::Vector3d& f) {
  RobotSim& r = impl_->robot_at(ri);
  dBodyID b = r.body.at(index(body));
  if (!b) throw std::out_of_range("strider::sim::World::apply_force: the robot has no such body");
  dBodyEnable(b);
  dBodyAddForce(b, f.x(), f.y(), f.z());
}

void World::apply_force_at(RobotIndex ri, robot::BodyId body, const Eigen::Vector3d& f, const Eigen::Vector3d& p) {
  RobotSim& r = impl_->robot_at(ri);
  dBodyID b = r.body.at(index(body));
  if (!b) throw std::out_of_range("strider::sim::World::apply_force_at: the robot has no such body");
  dBodyEnable(b);
  dBodyAddForceAtPos(b, f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
}

void World::apply_impulse(RobotIndex r, robot::BodyId body, const Eigen::Vector3d& j) {
  apply_force(r, body, j / kStep_s);
}

void World::set_play_mode(protocol::PlayMode mode) { impl_->play_mode = mode; }
protocol::PlayMode World::play_mode() const { return impl_->play_mode; }
void World::set_game_time(double t) {
  impl_->game_time = t;
  impl_->game_time_f = static_cast<float>(t);
}
double World::game_time_s() const { return impl_->game_time; }
void World::set_score(int left, int right) {
  impl_->score_left = left;
  impl_->score_right = right;
}
double World::sim_time_s() const { return impl_->now(); }
std::uint64_t World::cycle() const { return impl_->cycle; }
void World::set_cycle(std::uint64_t c) { impl_->cycle = c; }
void World::set_ball(const Eigen::Vector3d& p) {
  dBodyID b = impl_->ball_body;
  dBodySetPosition(b, p.x(), p.y(), p.z());
  dBodySetLinearVel(b, 0.0, 0.0, 0.0);
  dBodySetAngularVel(b, 0.0, 0.0, 0.0);
  dBodyEnable(b);
}
void World::set_ball_velocity(const Eigen::Vector3d& v) {
  dBodySetLinearVel(impl_->ball_body, v.x(), v.y(), v.z());
  dBodyEnable(impl_->ball_body);
}
Eigen::Vector3d World::ball() const { return impl_->ball_position(); }
Eigen::Vector3d World::ball_velocity() const { return to_vec(dBodyGetLinearVel(impl_->ball_body)); }
void World::remove_robot(RobotIndex r) { impl_->remove_robot(r); }

void World::step() { impl_->step(); }

const protocol::Perception& World::perception(RobotIndex r) const { return impl_->robot_at(r).perception; }

std::string_view World::perception_text(RobotIndex r) {
  std::string_view text;
  if (impl_->writer.write(impl_->robot_at(r).perception, text)) return {};
  return text;
}

const RobotTruth& World::truth(RobotIndex r) const { return impl_->truth(impl_->robot_at(r)); }

bool World::frozen(RobotIndex ri) const {
  const RobotSim& r = impl_->robot_at(ri);
  for (std::size_t k = 0; k < r.model.body_count(); ++k)
    if (dBodyIsEnabled(r.body[k])) return false;
  return true;
}

double World::joint_freeze_s(RobotIndex ri, JointId j) const {
  const RobotSim& r = impl_->robot_at(ri);
  const auto last = impl_->referee.last_frozen_s(r.side, r.unum, j);
  if (!r.joint_disabled[strider::index(j)] || !last) return 0.0;
  return std::max(0.0f, kSelfCollisionFrozen_s - (impl_->game_time_f - *last));
}

double World::joint_freeze_immunity_s(RobotIndex ri, JointId j) const {
  const RobotSim& r = impl_->robot_at(ri);
  const auto last = impl_->referee.last_frozen_s(r.side, r.unum, j);
  if (!last) return 0.0;
  return std::max(0.0f, kSelfCollisionFrozen_s + kSelfCollisionThaw_s - (impl_->game_time_f - *last));
}

std::span<const SelfCollisionPair> World::self_collisions(RobotIndex r) const {
  return impl_->robot_at(r).self_collisions;
}

void bare_ode_step(World& world) { world.impl_->bare_step(); }

}  // namespace strider::sim
