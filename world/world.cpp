#include "world/world.hpp"

#include <algorithm>
#include <cmath>

#include <ode/ode.h>

#include "world/body_state.hpp"
#include "world/contact_pass.hpp"
#include "robot/kinematics.hpp"
#include "world/held_object.hpp"
#include "world/ode_runtime.hpp"
#include "world/self_image.hpp"

namespace simrip {
namespace {

struct TrackedObject {
  ObjectState state;
  dBodyID body = nullptr;  //!< null once gone
  dGeomID geom = nullptr;
};

Eigen::Vector3d ToEigen(const dReal* v) { return {v[0], v[1], v[2]}; }

double Norm(const dReal* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

double Distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

//! Poses a kinematic body at `centre`/`rotation`, moving at the velocity that brought it there
//! from `centre_before`/`rotation_before` in one tick.
void SetKinematicPose(dBodyID body, const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
                      const Eigen::Vector3d& centre_before, const Eigen::Matrix3d& rotation_before, double dt) {
  dBodySetPosition(body, centre.x(), centre.y(), centre.z());
  const Eigen::Quaterniond now(rotation);
  const dQuaternion q = {now.w(), now.x(), now.y(), now.z()};
  dBodySetQuaternion(body, q);
  const Eigen::Vector3d v = (centre - centre_before) / dt;
  const Eigen::AngleAxisd turn(now * Eigen::Quaterniond(rotation_before).conjugate());
  const Eigen::Vector3d w = turn.axis() * (turn.angle() / dt);
  dBodySetLinearVel(body, v.x(), v.y(), v.z());
  dBodySetAngularVel(body, w.x(), w.y(), w.z());
}

//! Sets a sensed velocity. A ball seen moving on the table rolls: its spin is set to match
//! (ω = ẑ × v / r), or the solver's friction would spend a third of its speed making it roll.
void SetSensedVelocity(dBodyID body, const ObjectProperties& properties, const Vec3& v) {
  dBodySetLinearVel(body, v[0], v[1], v[2]);
  if (properties.shape == Shape::kBall && properties.radius > 0.0) {
    dBodySetAngularVel(body, -v[1] / properties.radius, v[0] / properties.radius, 0.0);
  }
}

}  // namespace

struct World::Impl {
  WorldModel model;
  ArmModel arm;  //!< the self-image's kinematics
  dThreadingImplementationID threading = nullptr;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contact_group = nullptr;
  std::array<dBodyID, kJointCount> links{};
  dBodyID head = nullptr;
  dBodyID user = nullptr;
  dGeomID user_geom = nullptr;

  WorldState scalars;                  //!< everything but the objects, which live below
  std::vector<TrackedObject> objects;  //!< creation order
  //! What the gripper let go of during the current step, to be set down; empty between steps.
  std::optional<ObjectId> let_go;

  //! The held object, or the one let go this step, where the gripper has carried it.
  struct Carry {
    TrackedObject* object = nullptr;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    bool let_go = false;
  };

  explicit Impl(const WorldModel& m) : model(m), arm(SelfImageArm(m)) {
    EnsureOdeReady();
    world = dWorldCreate();
    threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                         threading);
    dWorldSetGravity(world, 0, 0, model.gravity);
    dWorldSetQuickStepNumIterations(world, model.solver_iterations);
    dWorldSetAutoDisableFlag(world, 0);  // its counters cannot be saved, so exact restore needs it off
    dWorldSetLinearDamping(world, model.linear_damping);
    dWorldSetAngularDamping(world, model.angular_damping);
    space = dHashSpaceCreate(nullptr);
    contact_group = dJointGroupCreate(0);

    dGeomID table = dCreateBox(space, model.table_size[0], model.table_size[1], model.table_size[2]);
    dGeomSetPosition(table, 0, 0, -model.table_size[2] / 2.0);
    TagGeom(table, GeomKey::kTable);
    TagGeom(dCreatePlane(space, 0, 0, 1, model.floor_z), GeomKey::kFloor);

    for (int i = 0; i < kJointCount; ++i) {
      links[i] = CreateKinematic(dCreateCylinder(space, model.link_radius, model.link_lengths[i]),
                                 GeomKey::kFirstLink + i);
    }
    const auto& h = model.head_size;
    head = CreateKinematic(dCreateBox(space, h[0], h[1], h[2]), GeomKey::kHead);
    user_geom = dCreateSphere(space, model.user_head_radius);
    user = CreateKinematic(user_geom, GeomKey::kUser);
    dGeomDisable(user_geom);  // until a user is sensed
    PoseSelfImage(RobotReading{}, RobotReading{});
  }

  ~Impl() {
    dJointGroupDestroy(contact_group);
    dSpaceDestroy(space);  // destroys the geoms it holds
    dWorldDestroy(world);
    dThreadingFreeImplementation(threading);
  }

  dBodyID CreateKinematic(dGeomID geom, std::uint64_t key) {
    dBodyID body = dBodyCreate(world);
    dBodySetKinematic(body);
    dGeomSetBody(geom, body);
    TagGeom(geom, key);
    return body;
  }

  void CreateBodyFor(TrackedObject& object) {
    const ObjectProperties& p = object.state.properties;
    dMass mass;
    if (p.shape == Shape::kBall) {
      object.geom = dCreateSphere(space, p.radius);
      dMassSetSphereTotal(&mass, p.mass, p.radius);
    } else {
      object.geom = dCreateBox(space, p.size[0], p.size[1], p.size[2]);
      dMassSetBoxTotal(&mass, p.mass, p.size[0], p.size[1], p.size[2]);
    }
    object.body = dBodyCreate(world);
    dBodySetMass(object.body, &mass);
    dGeomSetBody(object.geom, object.body);
    TagGeom(object.geom, GeomKey::ForObject(object.state.id));
  }

  void DestroyBodyOf(TrackedObject& object) {
    object.state.body = ReadBody(object.body);
    dGeomDestroy(object.geom);
    dBodyDestroy(object.body);
    object.geom = nullptr;
    object.body = nullptr;
  }

  TrackedObject* Find(ObjectId id) {
    auto it = std::lower_bound(objects.begin(), objects.end(), id,
                               [](const TrackedObject& o, ObjectId key) { return o.state.id < key; });
    return (it != objects.end() && it->state.id == id) ? &*it : nullptr;
  }

  void PoseSelfImage(const RobotReading& before, const RobotReading& now) {
    const double dt = model.dt_seconds();
    const ArmFrames then = ForwardKinematics(arm, SensedAngles(before));
    const ArmFrames pose = ForwardKinematics(arm, SensedAngles(now));
    for (int i = 0; i < kJointCount; ++i) {
      SetKinematicPose(links[i], pose.link_centre_W[i], pose.X_WL[i].linear(), then.link_centre_W[i],
                       then.X_WL[i].linear(), dt);
    }
    SetKinematicPose(head, pose.X_WH.translation(), pose.X_WH.linear(), then.X_WH.translation(),
                     then.X_WH.linear(), dt);
  }

  void PoseUser(const std::optional<Vec3>& before, const Vec3& now, Tick tick, std::vector<Event>& events) {
    dGeomEnable(user_geom);
    const Vec3 from = before.value_or(now);
    const double dt = model.dt_seconds();
    dBodySetPosition(user, now[0], now[1], now[2]);
    dBodySetLinearVel(user, (now[0] - from[0]) / dt, (now[1] - from[1]) / dt, (now[2] - from[2]) / dt);
    auto& anchor = scalars.user_head_at_last_move;
    if (!anchor) {
      anchor = now;
    } else if (Distance(*anchor, now) > model.user_moved_distance) {
      anchor = now;
      events.push_back({tick, EventType::kUserMoved, 0, 0});
    }
  }

  void Apply(const Observation& o, Tick tick, std::vector<Event>& events) {
    if (o.kind == ObservationKind::kAppear) {
      TrackedObject object;
      object.state.id = scalars.next_id++;
      object.state.properties = o.properties;
      object.state.first_seen = object.state.last_seen = tick;
      CreateBodyFor(object);
      const Vec3 p = o.position.value_or(Vec3{});
      const Vec3 v = o.velocity.value_or(Vec3{});
      dBodySetPosition(object.body, p[0], p[1], p[2]);
      SetSensedVelocity(object.body, object.state.properties, v);
      events.push_back({tick, EventType::kAppeared, object.state.id, 0});
      objects.push_back(std::move(object));
      return;
    }
    TrackedObject* object = Find(o.object);
    if (object == nullptr || object->body == nullptr) return;  // sensing spoke of no live object
    ObjectState& s = object->state;
    // The gripper, not vision, says where a held object is; nor can a hand carry it.
    if (scalars.held == s.id) {
      ApplyToHeld(*object, o, tick, events);
      return;
    }
    if (o.by_hand && (o.position || o.velocity) && !s.carried) {
      s.carried = true;
      events.push_back({tick, EventType::kMovedByUser, s.id, 0});
    }
    switch (o.kind) {
      case ObservationKind::kUpdate:
        Correct(*object, o);
        if (s.status == ObjectStatus::kOutOfView) events.push_back({tick, EventType::kEnteredView, s.id, 0});
        s.status = ObjectStatus::kVisible;
        s.last_seen = tick;
        break;
      case ObservationKind::kUnseen:
        Correct(*object, o);
        // Out of view and occluded turn into each other as the head moves; gone is kRemove's.
        if (s.status == o.unseen_status || o.unseen_status == ObjectStatus::kVisible ||
            o.unseen_status == ObjectStatus::kGone) {
          break;
        }
        s.status = o.unseen_status;
        events.push_back({tick, s.status == ObjectStatus::kOccluded ? EventType::kOccluded : EventType::kLeftView,
                          s.id, 0});
        break;
      case ObservationKind::kRemove:
        DestroyBodyOf(*object);
        s.status = ObjectStatus::kGone;
        events.push_back({tick, EventType::kDisappeared, s.id, 0});
        break;
      case ObservationKind::kAppear:
        break;
    }
  }

  //! A sighting of the held object keeps it seen; a miss leaves it occluded, in the fingers,
  //! never out of view or gone.
  void ApplyToHeld(TrackedObject& object, const Observation& o, Tick tick, std::vector<Event>& events) {
    ObjectState& s = object.state;
    if (o.kind == ObservationKind::kUpdate) {
      s.status = ObjectStatus::kVisible;  // never out of view while held, so no entered_view
      s.last_seen = tick;
    } else if (o.kind == ObservationKind::kUnseen) {
      Occlude(s, tick, events);
    }
  }

  void Occlude(ObjectState& s, Tick tick, std::vector<Event>& events) {
    if (s.status == ObjectStatus::kOccluded) return;
    s.status = ObjectStatus::kOccluded;
    events.push_back({tick, EventType::kOccluded, s.id, 0});
  }

  //! Notes what a robot procedure did to an object. An act on an object the model has lost
  //! or never had is ignored, as an observation of one is.
  void Apply(const RobotAct& act, Tick tick, std::vector<Event>& events) {
    TrackedObject* object = Find(act.object);
    if (object == nullptr || object->body == nullptr) return;
    EventType type = EventType::kTouched;
    switch (act.kind) {
      case RobotActKind::kTouched: type = EventType::kTouched; break;
      case RobotActKind::kGrasped:
        type = EventType::kGrasped;
        if (scalars.held != act.object) Grasp(*object, tick, events);
        break;
      case RobotActKind::kReleased:
        type = EventType::kReleased;
        if (scalars.held == act.object) LetGo();
        break;
      case RobotActKind::kWeighed:
        type = EventType::kWeighed;
        object->state.weight = act.value;
        break;
    }
    events.push_back({tick, type, act.object, 0});
  }

  //! The held object moves with the gripper, kinematic: neither gravity nor the solver moves it.
  void Grasp(TrackedObject& object, Tick tick, std::vector<Event>& events) {
    // Another held object is let go where it is: the gripper cannot hold two.
    if (TrackedObject* other = scalars.held ? Find(*scalars.held) : nullptr; other != nullptr && other->body) {
      SetDown(*other, ToEigen(dBodyGetPosition(other->body)));
    }
    scalars.held = object.state.id;
    SetHeld(object.body, true);
    dBodyEnable(object.body);
    dBodySetAngularVel(object.body, 0, 0, 0);
    object.state.rest_ticks = 0;
    if (object.state.status == ObjectStatus::kOutOfView) Occlude(object.state, tick, events);
  }

  void LetGo() {
    let_go = scalars.held;
    scalars.held.reset();
  }

  //! A held object is kinematic: the gripper moves it, not gravity or the solver.
  static void SetHeld(dBodyID body, bool held) {
    if ((dBodyIsKinematic(body) != 0) == held) return;
    held ? dBodySetKinematic(body) : dBodySetDynamic(body);
  }

  //! Poses the held object (or the one let go) where the gripper took it, moving at the
  //! gripper's velocity for the solver's contacts.
  Carry CarryHeld(const RobotReading& before, const RobotReading& now) {
    const std::optional<ObjectId> id = scalars.held ? scalars.held : let_go;
    TrackedObject* object = id ? Find(*id) : nullptr;
    if (object == nullptr || object->body == nullptr) return {};
    const Eigen::Vector3d from = ToEigen(dBodyGetPosition(object->body));
    const GraspFrame then = GraspFrameOf(arm, before);
    const GraspFrame grip = GraspFrameOf(arm, now);
    const Eigen::Vector3d to = CarriedCentre(arm, then, grip, from);
    // The gripper's motion only: bringing a grasped object into the fingers is no velocity.
    const Eigen::Vector3d v = (to - CarriedCentre(arm, then, then, from)) / model.dt_seconds();
    dBodySetPosition(object->body, to.x(), to.y(), to.z());
    dBodySetLinearVel(object->body, v.x(), v.y(), v.z());
    return {object, to, v, !scalars.held};
  }

  //! After the solver: the held object stays exactly where the gripper has it, at its speed
  //! (the step moved it on, and damped it); the one let go is set down.
  void FinishCarry(const Carry& carry) {
    if (carry.object == nullptr) return;
    dBodyID body = carry.object->body;
    if (!carry.let_go) {
      dBodySetPosition(body, carry.centre.x(), carry.centre.y(), carry.centre.z());
      dBodySetLinearVel(body, carry.velocity.x(), carry.velocity.y(), carry.velocity.z());
      dBodySetAngularVel(body, 0, 0, 0);
      return;
    }
    SetDown(*carry.object, carry.centre);
  }

  //! Puts an object let go with its centre at `centre` to rest on what lies below, still.
  void SetDown(TrackedObject& object, const Eigen::Vector3d& centre) {
    std::vector<dGeomID> others;
    for (const TrackedObject& other : objects) {
      if (other.geom != nullptr && &other != &object) others.push_back(other.geom);
    }
    const double z = RestingCentreZ(model, others, object.state.properties, centre);
    SetHeld(object.body, false);
    dBodySetPosition(object.body, centre.x(), centre.y(), z);
    dBodySetLinearVel(object.body, 0, 0, 0);
    dBodySetAngularVel(object.body, 0, 0, 0);
    object.state.rest_ticks = 0;
  }

  //! Sets the position and velocity an observation gives; one that gives neither leaves a
  //! resting object asleep.
  void Correct(TrackedObject& object, const Observation& o) {
    if (const auto& p = o.position) dBodySetPosition(object.body, (*p)[0], (*p)[1], (*p)[2]);
    if (const auto& v = o.velocity) SetSensedVelocity(object.body, object.state.properties, *v);
    if (o.position || o.velocity) {
      dBodyEnable(object.body);
      object.state.rest_ticks = 0;
    }
  }

  void NoticeMotion(Tick tick, std::vector<Event>& events) {
    std::vector<TrackedObject*> rested;
    for (TrackedObject& object : objects) {
      if (object.body == nullptr) continue;
      const double speed = Norm(dBodyGetLinearVel(object.body));
      ObjectState& s = object.state;
      if (!dBodyIsKinematic(object.body) && Rested(object.body, speed, s)) rested.push_back(&object);
      if (!s.moving && speed > model.moving_start_speed) {
        s.moving = true;
        events.push_back({tick, EventType::kStartedMoving, s.id, 0});
      } else if (s.moving && speed < model.moving_stop_speed) {
        s.moving = false;
        s.carried = false;  // at rest: the next carry is a new move
        events.push_back({tick, EventType::kStoppedMoving, s.id, 0});
      }
    }
    // Objects that touch sleep together: one asleep beside an awake one would be woken by it.
    std::erase_if(rested, [this](const TrackedObject* object) {
      return model.wake_touched_sleepers && !TouchingOnesRested(object->state.id);
    });
    for (TrackedObject* object : rested) Sleep(*object);
  }

  //! Counts the ticks an awake object has been at rest; whether they are enough to sleep.
  bool Rested(dBodyID body, double speed, ObjectState& s) const {
    if (!dBodyIsEnabled(body)) return false;
    if (speed >= model.sleep_speed || Norm(dBodyGetAngularVel(body)) >= model.sleep_spin) {
      s.rest_ticks = 0;
      return false;
    }
    s.rest_ticks = std::min(s.rest_ticks + 1, model.sleep_ticks);
    return s.rest_ticks >= model.sleep_ticks;
  }

  //! Whether every object touching `id` this tick sleeps, or has rested long enough to.
  bool TouchingOnesRested(ObjectId id) {
    for (const auto& [first, second] : scalars.contacts) {
      if (first != id && second != id) continue;
      const TrackedObject* other = Find(first == id ? second : first);
      if (other == nullptr || other->body == nullptr || !dBodyIsEnabled(other->body)) continue;
      if (dBodyIsKinematic(other->body) || other->state.rest_ticks < model.sleep_ticks) return false;
    }
    return true;
  }

  void Sleep(TrackedObject& object) {
    dBodySetLinearVel(object.body, 0, 0, 0);
    dBodySetAngularVel(object.body, 0, 0, 0);
    dBodyDisable(object.body);
    object.state.rest_ticks = 0;
  }

  void Step(const TickInput& input, std::vector<Event>& events) {
    const Tick tick = scalars.tick + 1;
    const RobotReading before = scalars.robot.value_or(RobotReading{});
    if (input.robot) scalars.robot = input.robot;
    const RobotReading now = scalars.robot.value_or(RobotReading{});
    PoseSelfImage(before, now);
    const std::optional<Vec3> user_before = scalars.user_head;
    if (input.user_head) scalars.user_head = input.user_head;
    if (scalars.user_head) PoseUser(user_before, *scalars.user_head, tick, events);
    for (const Observation& o : input.observations) Apply(o, tick, events);
    for (const RobotAct& act : input.acts) Apply(act, tick, events);
    const Carry carry = CarryHeld(before, now);

    ContactPass contacts(world, space, contact_group, model);
    contacts.Run();
    for (const auto& touch : contacts.object_touches()) {
      const bool new_touch = !std::binary_search(scalars.contacts.begin(), scalars.contacts.end(), touch.pair);
      if (new_touch && touch.normal_speed > model.collision_min_speed) {
        events.push_back({tick, EventType::kCollided, touch.pair.first, touch.pair.second});
      }
    }
    scalars.contacts = contacts.touching_pairs();
    {
      std::lock_guard lock(OdeRandomMutex());
      dRandSetSeed(scalars.rng_seed);
      // The exact solver settles objects touching one another, and costs little while few
      // bodies are awake (the rest sleep out of it); a lone object needs no more than QuickStep.
      if (!model.exact_step_on_contact || scalars.contacts.empty()) {
        dWorldQuickStep(world, model.dt_seconds());
      } else {
        dWorldStep(world, model.dt_seconds());
      }
      scalars.rng_seed = dRandGetSeed();
    }
    dJointGroupEmpty(contact_group);
    FinishCarry(carry);
    let_go.reset();
    NoticeMotion(tick, events);
    scalars.tick = tick;
  }

  WorldState Save() const {
    WorldState state = scalars;
    state.objects.reserve(objects.size());
    for (const TrackedObject& object : objects) {
      state.objects.push_back(object.state);
      if (object.body == nullptr) continue;
      state.objects.back().body = ReadBody(object.body);
      state.objects.back().asleep = !dBodyIsEnabled(object.body);
    }
    return state;
  }

  bool SameBodies(const WorldState& state) const {
    if (state.objects.size() != objects.size()) return false;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const ObjectState& want = state.objects[i];
      const TrackedObject& have = objects[i];
      const bool alive = want.status != ObjectStatus::kGone;
      if (want.id != have.state.id || want.properties != have.state.properties ||
          alive != (have.body != nullptr)) {
        return false;
      }
    }
    return true;
  }

  void Restore(const WorldState& state) {
    if (!SameBodies(state)) {
      // Bodies are rebuilt in creation order so ODE's body list matches the recorded world's.
      for (TrackedObject& object : objects) {
        if (object.body != nullptr) DestroyBodyOf(object);
      }
      objects.clear();
      for (const ObjectState& s : state.objects) {
        TrackedObject object;
        object.state = s;
        if (s.status != ObjectStatus::kGone) CreateBodyFor(object);
        objects.push_back(std::move(object));
      }
    }
    for (std::size_t i = 0; i < objects.size(); ++i) {
      objects[i].state = state.objects[i];
      dBodyID body = objects[i].body;
      if (body == nullptr) continue;
      WriteBody(body, state.objects[i].body);
      state.objects[i].asleep ? dBodyDisable(body) : dBodyEnable(body);
    }
    scalars = state;
    scalars.objects.clear();
    for (TrackedObject& object : objects) {
      if (object.body != nullptr) SetHeld(object.body, scalars.held == object.state.id);
    }
    if (!scalars.user_head) dGeomDisable(user_geom);
  }
};

World::World(const WorldModel& model) : impl_(std::make_unique<Impl>(model)) {}

World::World(const WorldModel& model, const WorldState& state) : World(model) { Restore(state); }

World::~World() = default;

void World::Step(const TickInput& input, std::vector<Event>& events) { impl_->Step(input, events); }

WorldState World::Save() const { return impl_->Save(); }

void World::Restore(const WorldState& state) { impl_->Restore(state); }

Tick World::tick() const { return impl_->scalars.tick; }

const WorldModel& World::model() const { return impl_->model; }

}  // namespace simrip
