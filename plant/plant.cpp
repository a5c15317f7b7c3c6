// SimRip — the plant: Ripley built from the arm model as eight ODE bodies on seven hinges
// (plus a fixed head joint and two finger sliders), stepped exactly (dWorldStep) every 5 ms.
#include "plant/plant.hpp"

#include <algorithm>
#include <mutex>
#include <random>

#include <ode/ode.h>

#include "plant/grip_weld.hpp"
#include "plant/plant_contacts.hpp"
#include "plant/user_body.hpp"
#include "robot/kinematics.hpp"
#include "world/ode_runtime.hpp"

namespace simrip {
namespace {

constexpr int kArmBodies = kArmJoints + 1;  // seven links and the head
constexpr double kStopMargin = 0.05;        //!< rad: the hard stops lie just past the model's limits
constexpr double kFingerServoTime = 0.02;   //!< s: an opening finger closes its error at 1/this, up to its speed

void SetPose(dBodyID body, const Eigen::Isometry3d& X) {
  dBodySetPosition(body, X.translation().x(), X.translation().y(), X.translation().z());
  const Eigen::Matrix3d& R = X.linear();
  dMatrix3 m = {R(0, 0), R(0, 1), R(0, 2), 0, R(1, 0), R(1, 1), R(1, 2), 0, R(2, 0), R(2, 1), R(2, 2), 0};
  dBodySetRotation(body, m);
  dBodySetLinearVel(body, 0, 0, 0);
  dBodySetAngularVel(body, 0, 0, 0);
}

Eigen::Isometry3d PoseOf(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  const dReal* r = dBodyGetRotation(body);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  X.linear() << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return X;
}

}  // namespace

struct Plant::Impl {
  PlantConfig config;
  dThreadingImplementationID threading = nullptr;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  std::array<dBodyID, kArmBodies> arm{};  //!< links 0..6, then the head
  std::array<dJointID, kArmJoints> hinges{};
  std::array<dBodyID, 2> fingers{};       //!< +y side of the head, then −y
  std::array<dJointID, 2> sliders{};
  std::vector<PlantObjectSpec> specs;
  std::vector<dBodyID> objects;
  std::unique_ptr<PlantContacts> contacts;
  std::unique_ptr<GripWeld> grip;
  unsigned long rng_seed = 0;  //!< ODE's global generator state, owned by this world
  std::mt19937_64 noise;
  Proprioception sensed;
  std::array<double, 2> finger_forces{0.0, 0.0};
  std::vector<PlantContact> contact_log;
  std::vector<std::size_t> touching;  //!< contact_log's spells that went on in the latest step
  std::vector<UserTouch> user_touches;
  UserScript user;
  std::unique_ptr<UserBody> user_body;

  explicit Impl(const PlantConfig& c) : config(c), noise(c.seed), user(c.user) {
    EnsureOdeReady();
    world = dWorldCreate();
    threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading), threading);
    dWorldSetGravity(world, 0, 0, -config.arm.gravity);
    dWorldSetAutoDisableFlag(world, 0);
    // Stiff joints: the exact solver takes a tiny CFM, and joint sag would be torque the
    // model cannot predict (gravity compensation must hold the arm still).
    dWorldSetCFM(world, 1e-9);
    space = dHashSpaceCreate(nullptr);
    contacts = std::make_unique<PlantContacts>(world, space, config);
    grip = std::make_unique<GripWeld>(world, config.finger_friction);
    dGeomID table = dCreateBox(space, config.table_size.x(), config.table_size.y(), config.table_size.z());
    dGeomSetPosition(table, 0, 0, -config.table_size.z() / 2.0);
    TagGeom(table, PlantKey::kTable);
    TagGeom(dCreatePlane(space, 0, 0, 1, config.floor_z), PlantKey::kFloor);
    BuildArm();
    PoseArm(config.initial_angles);
    user_body = std::make_unique<UserBody>(world, space, config.user, config.arm.gravity);
    Sense(ActuatorCommand{});
  }

  ~Impl() {
    grip.reset();
    contacts.reset();
    dSpaceDestroy(space);
    dWorldDestroy(world);
    dThreadingFreeImplementation(threading);
  }

  dBodyID MakeBody(dGeomID geom, const dMass& mass, std::uint64_t key, const Eigen::Isometry3d& pose) {
    dBodyID body = dBodyCreate(world);
    dBodySetMass(body, &mass);
    dGeomSetBody(geom, body);
    TagGeom(geom, key);
    SetPose(body, pose);
    return body;
  }

  //! Joints are built with the arm straight up (every angle zero), so hinge angles read as q.
  void BuildArm() {
    const ArmModel& m = config.arm;
    const ArmFrames f = ForwardKinematics(m, JointVector::Zero());
    for (int i = 0; i < kArmJoints; ++i) {
      const LinkSpec& l = m.links[i];
      dMass mass;
      dMassSetCylinderTotal(&mass, l.mass, 3, l.radius, l.length);
      Eigen::Isometry3d centre = f.X_WL[i];
      centre.translation() = f.link_centre_W[i];
      arm[i] = MakeBody(dCreateCylinder(space, l.radius, l.length), mass, PlantKey::kFirstArm + i, centre);
      hinges[i] = dJointCreateHinge(world, nullptr);
      // Body 1 is the child: ODE adds +τ to it and −τ to the parent (or to the world).
      dJointAttach(hinges[i], arm[i], i == 0 ? nullptr : arm[i - 1]);
      const Eigen::Vector3d anchor = f.X_WL[i].translation();
      const Eigen::Vector3d axis = f.axis_W[i];
      dJointSetHingeAnchor(hinges[i], anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(hinges[i], axis.x(), axis.y(), axis.z());
      dJointSetHingeParam(hinges[i], dParamLoStop, m.joints[i].min_angle - kStopMargin);
      dJointSetHingeParam(hinges[i], dParamHiStop, m.joints[i].max_angle + kStopMargin);
    }
    const Eigen::Vector3d& h = m.head_size;
    dMass head_mass;
    dMassSetBoxTotal(&head_mass, m.head_mass, h.x(), h.y(), h.z());
    arm[kArmJoints] = MakeBody(dCreateBox(space, h.x(), h.y(), h.z()), head_mass, PlantKey::kFirstArm + kArmJoints, f.X_WH);
    dJointID fixed = dJointCreateFixed(world, nullptr);
    dJointAttach(fixed, arm[kArmJoints], arm[kArmJoints - 1]);
    dJointSetFixed(fixed);
    const GripperSpec& g = m.gripper;
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      Eigen::Isometry3d pose = f.X_WH;
      pose.translate(Eigen::Vector3d(0.0, sign * m.FingerCentreSpacing(g.max_opening) / 2.0, m.GraspOffset()));
      dMass mass;
      dMassSetBoxTotal(&mass, g.finger_mass, g.finger_size.x(), g.finger_size.y(), g.finger_size.z());
      fingers[side] = MakeBody(dCreateBox(space, g.finger_size.x(), g.finger_size.y(), g.finger_size.z()), mass,
                               PlantKey::kFirstFinger + side, pose);
      sliders[side] = dJointCreateSlider(world, nullptr);
      dJointAttach(sliders[side], fingers[side], arm[kArmJoints]);
      // Along the axis toward the other finger: position 0 is fully open, + closes.
      const Eigen::Vector3d axis = f.X_WH.linear() * Eigen::Vector3d(0.0, -sign, 0.0);
      dJointSetSliderAxis(sliders[side], axis.x(), axis.y(), axis.z());
      dJointSetSliderParam(sliders[side], dParamLoStop, 0.0);
      dJointSetSliderParam(sliders[side], dParamHiStop, (g.max_opening - g.min_opening) / 2.0);
    }
  }

  void PoseArm(const JointVector& q) {
    const ArmModel& m = config.arm;
    const ArmFrames f = ForwardKinematics(m, q);
    for (int i = 0; i < kArmJoints; ++i) {
      Eigen::Isometry3d centre = f.X_WL[i];
      centre.translation() = f.link_centre_W[i];
      SetPose(arm[i], centre);
    }
    SetPose(arm[kArmJoints], f.X_WH);
    for (int side = 0; side < 2; ++side) {
      Eigen::Isometry3d pose = f.X_WH;
      const double sign = side == 0 ? 1.0 : -1.0;
      pose.translate(Eigen::Vector3d(0.0, sign * m.FingerCentreSpacing(m.gripper.max_opening) / 2.0, m.GraspOffset()));
      SetPose(fingers[side], pose);
    }
  }

  PlantObjectIndex AddObject(const PlantObjectSpec& spec) {
    const auto index = static_cast<PlantObjectIndex>(objects.size());
    dMass mass;
    dGeomID geom = nullptr;
    if (spec.shape == PlantShape::kBall) {
      geom = dCreateSphere(space, spec.size.x() / 2.0);
      dMassSetSphereTotal(&mass, spec.mass, spec.size.x() / 2.0);
    } else {
      geom = dCreateBox(space, spec.size.x(), spec.size.y(), spec.size.z());
      dMassSetBoxTotal(&mass, spec.mass, spec.size.x(), spec.size.y(), spec.size.z());
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = spec.position;
    pose.linear() = spec.orientation.normalized().toRotationMatrix();
    objects.push_back(MakeBody(geom, mass, PlantKey::kFirstObject + index, pose));
    dBodySetLinearVel(objects.back(), spec.velocity.x(), spec.velocity.y(), spec.velocity.z());
    specs.push_back(spec);
    return index;
  }

  double Gaussian(double sigma) { return sigma > 0.0 ? std::normal_distribution<double>(0.0, sigma)(noise) : 0.0; }

  double TrueOpening() const {
    const Eigen::Isometry3d X_WH = PoseOf(arm[kArmJoints]);
    const double left = (X_WH.inverse() * PoseOf(fingers[0]).translation()).y();
    const double right = (X_WH.inverse() * PoseOf(fingers[1]).translation()).y();
    return left - right - config.arm.gripper.finger_size.y();
  }

  void Sense(const ActuatorCommand& applied) {
    for (int i = 0; i < kArmJoints; ++i) {
      sensed.joint_angles[i] = dJointGetHingeAngle(hinges[i]) + Gaussian(config.joint_angle_noise);
      sensed.joint_torques[i] = applied.torque[i] + Gaussian(config.joint_torque_noise);
    }
    sensed.gripper_opening = TrueOpening() + Gaussian(config.gripper_noise);
    sensed.gripper_pressure = std::min(finger_forces[0], finger_forces[1]);
  }

  void Step(const ActuatorCommand& command) {
    ActuatorCommand applied;
    for (int i = 0; i < kArmJoints; ++i) {
      const double limit = config.arm.joints[i].max_torque;
      applied.torque[i] = std::clamp(command.torque[i], -limit, limit);
      dJointAddHingeTorque(hinges[i], applied.torque[i]);
    }
    applied.gripper_force = std::clamp(command.gripper_force, -config.arm.gripper.max_force, config.arm.gripper.max_force);
    applied.gripper_open_to = command.gripper_open_to;
    DriveFingers(applied.gripper_force, applied.gripper_open_to);
    user_body->Drive(user.Next(user_body->hand_pose().translation()));
    contacts->Collide();
    {
      std::lock_guard lock(OdeRandomMutex());
      dRandSetSeed(rng_seed);
      dWorldStep(world, kControlPeriodSeconds);
      rng_seed = dRandGetSeed();
    }
    const std::vector<FingerLoad> loads = contacts->FingerLoadsAndClear();
    finger_forces = {0.0, 0.0};
    for (const FingerLoad& load : loads) finger_forces[load.finger] += load.force;
    grip->Update(loads, applied.gripper_force, arm[kArmJoints], objects);
    contacts->SetWelded(grip->held());
    ++sensed.tick;
    LogTouches();
    Sense(applied);
  }

  //! The parallel gripper: a speed-bounded drive of at most `force` per finger (+ closes; when
  //! opening, a servo to the gap `open_to`), and the link that holds both fingers equally far in
  //! (without it, a held object floats between two equal pushes and slides in the fingers
  //! whenever the hand accelerates).
  void DriveFingers(double force, double open_to) {
    const GripperSpec& g = config.arm.gripper;
    const std::array<double, 2> in{dJointGetSliderPosition(sliders[0]), dJointGetSliderPosition(sliders[1])};
    const std::array<double, 2> rate{dJointGetSliderPositionRate(sliders[0]), dJointGetSliderPositionRate(sliders[1])};
    // Each finger's slider position for the gap (0 is fully open, + closes).
    const double open_in = std::max(0.0, (g.max_opening - std::max(open_to, g.min_opening)) / 2.0);
    for (int side = 0; side < 2; ++side) {
      const int other = 1 - side;
      const double speed = force >= 0.0 ? g.speed : std::clamp((open_in - in[side]) / kFingerServoTime, -g.speed, g.speed);
      dJointSetSliderParam(sliders[side], dParamVel, speed);
      dJointSetSliderParam(sliders[side], dParamFMax, std::abs(force));
      dJointAddSliderForce(sliders[side],
                           g.link_stiffness * (in[other] - in[side]) + g.link_damping * (rate[other] - rate[side]));
    }
  }

  //! Extends the spells that go on into this step and starts the others.
  void LogTouches() {
    std::vector<std::size_t> now;
    for (const ObjectTouch& touch : contacts->touches()) {
      const auto spell = std::find_if(touching.begin(), touching.end(), [&](std::size_t i) {
        return contact_log[i].object == touch.object && contact_log[i].part == touch.part;
      });
      if (spell != touching.end()) {
        contact_log[*spell].last_step = sensed.tick;
        now.push_back(*spell);
      } else {
        now.push_back(contact_log.size());
        contact_log.push_back({touch.object, touch.part, sensed.tick, sensed.tick});
      }
    }
    touching = std::move(now);
    for (UserTouch touch : contacts->user_touches()) {
      touch.step = sensed.tick;
      user_touches.push_back(touch);
    }
  }
};

std::string_view ContactPartName(ContactPart part) {
  switch (part) {
    case ContactPart::kFinger: return "finger";
    case ContactPart::kArm: return "arm";
    case ContactPart::kHand: return "hand";
  }
  return "?";
}

Plant::Plant(const PlantConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Plant::~Plant() = default;

PlantObjectIndex Plant::AddObject(const PlantObjectSpec& spec) { return impl_->AddObject(spec); }
void Plant::Step(const ActuatorCommand& command) { impl_->Step(command); }
const Proprioception& Plant::sensors() const { return impl_->sensed; }
const PlantConfig& Plant::config() const { return impl_->config; }
UserScript& Plant::user() { return impl_->user; }
const UserScript& Plant::user() const { return impl_->user; }

void Plant::Push(ArmPart part, const Eigen::Vector3d& force_W, const Eigen::Vector3d& point_W) {
  dBodyAddForceAtPos(impl_->arm[static_cast<int>(part)], force_W.x(), force_W.y(), force_W.z(), point_W.x(),
                     point_W.y(), point_W.z());
}

int PlantTruth::object_count() const { return static_cast<int>(plant_.impl_->objects.size()); }

const PlantObjectSpec& PlantTruth::object_spec(PlantObjectIndex index) const { return plant_.impl_->specs.at(index); }

ObjectTruth PlantTruth::object(PlantObjectIndex index) const {
  dBodyID body = plant_.impl_->objects.at(index);
  const dReal* q = dBodyGetQuaternion(body);
  const dReal* v = dBodyGetLinearVel(body);
  return {PoseOf(body).translation(), Eigen::Quaterniond(q[0], q[1], q[2], q[3]), Eigen::Vector3d(v[0], v[1], v[2])};
}

JointVector PlantTruth::joint_angles() const {
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = dJointGetHingeAngle(plant_.impl_->hinges[i]);
  return q;
}

JointVector PlantTruth::joint_rates() const {
  JointVector rates;
  for (int i = 0; i < kArmJoints; ++i) rates[i] = dJointGetHingeAngleRate(plant_.impl_->hinges[i]);
  return rates;
}

Eigen::Isometry3d PlantTruth::head_pose() const { return PoseOf(plant_.impl_->arm[kArmJoints]); }

Eigen::Isometry3d PlantTruth::camera_pose() const { return head_pose() * plant_.config().arm.camera.X_HC; }

Eigen::Vector3d PlantTruth::grasp_point() const {
  const auto& fingers = plant_.impl_->fingers;
  return (PoseOf(fingers[0]).translation() + PoseOf(fingers[1]).translation()) / 2.0;
}

double PlantTruth::gripper_opening() const { return plant_.impl_->TrueOpening(); }

std::array<double, 2> PlantTruth::finger_forces() const { return plant_.impl_->finger_forces; }

const std::vector<PlantContact>& PlantTruth::contacts() const { return plant_.impl_->contact_log; }
const std::vector<UserTouch>& PlantTruth::user_touches() const { return plant_.impl_->user_touches; }

Eigen::Vector3d PlantTruth::user_head() const { return plant_.impl_->user_body->head(); }

Eigen::Isometry3d PlantTruth::user_hand() const { return plant_.impl_->user_body->hand_pose(); }

Eigen::Vector3d PlantTruth::user_hand_velocity() const { return plant_.impl_->user_body->hand_velocity(); }

}  // namespace simrip
