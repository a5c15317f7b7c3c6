#include "world/codec.hpp"

#include "world/byte_stream.hpp"

namespace simrip {
namespace {

// Bumped whenever a layout below changes; decoders refuse other versions.
//! 3: objects carry the weight the robot measured, the state what the gripper holds; 4: objects
//! say whether the user's hand moved them.
constexpr std::uint8_t kStateFormat = 4;
//! 2: kUnseen carries an inferred position and velocity; 3: the robot's acts; 4: observations
//! say whether the user's hand moved the object.
constexpr std::uint8_t kInputFormat = 4;
//! 3: whether steps with objects touching are exact (format 2, which lacks it, read as not).
constexpr std::uint8_t kModelFormat = 4;
constexpr std::uint8_t kModelFormatWithoutWaking = 3;
constexpr std::uint8_t kModelFormatWithoutExactStep = 2;

template <typename T>
void PutOptional(ByteWriter& out, const std::optional<T>& value) {
  out.Put<std::uint8_t>(value.has_value());
  if (value) out.Put(*value);
}

template <typename T>
std::optional<T> GetOptional(ByteReader& in) {
  if (in.Get<std::uint8_t>() == 0) return std::nullopt;
  return in.Get<T>();
}

void PutProperties(ByteWriter& out, const ObjectProperties& p) {
  out.Put(p.shape);
  out.Put(p.radius);
  out.Put(p.size);
  out.PutString(p.color.name);
  out.Put(p.color.rgb);
  out.Put(p.mass);
}

ObjectProperties GetProperties(ByteReader& in) {
  ObjectProperties p;
  p.shape = in.Get<Shape>();
  p.radius = in.Get<double>();
  p.size = in.Get<Vec3>();
  p.color.name = in.GetString();
  p.color.rgb = in.Get<std::array<std::uint8_t, 3>>();
  p.mass = in.Get<double>();
  return p;
}

//! Why a record of another format cannot be read, and what to do.
std::string OtherFormat(const char* what, std::uint8_t found, std::uint8_t known) {
  return std::string(what) + " format " + std::to_string(found) + " is not this SimRip's (" + std::to_string(known) +
         "): the episode was recorded by another version; replay it with that version or record it again";
}

template <typename T>
std::expected<T, std::string> Finish(const ByteReader& in, T value, const char* what) {
  if (in.failed() || !in.at_end()) return std::unexpected(std::string("malformed ") + what);
  return value;
}

}  // namespace

Bytes EncodeState(const WorldState& state) {
  Bytes bytes;
  bytes.reserve(64 + state.objects.size() * 260);
  ByteWriter out(bytes);
  out.Put(kStateFormat);
  out.Put(state.tick);
  out.Put<std::uint64_t>(state.rng_seed);
  out.Put(state.next_id);
  out.Put(static_cast<std::uint32_t>(state.objects.size()));
  for (const ObjectState& object : state.objects) {
    out.Put(object.id);
    PutProperties(out, object.properties);
    out.Put(object.status);
    out.Put(object.first_seen);
    out.Put(object.last_seen);
    out.Put<std::uint8_t>(object.moving);
    out.Put<std::uint8_t>(object.carried);
    out.Put<std::uint8_t>(object.asleep);
    out.Put(object.rest_ticks);
    out.Put(object.body);
    PutOptional(out, object.weight);
  }
  PutOptional(out, state.robot);
  PutOptional(out, state.user_head);
  PutOptional(out, state.user_head_at_last_move);
  PutOptional(out, state.held);
  out.Put(static_cast<std::uint32_t>(state.contacts.size()));
  for (const auto& [a, b] : state.contacts) {
    out.Put(a);
    out.Put(b);
  }
  return bytes;
}

std::expected<WorldState, std::string> DecodeState(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes);
  if (const auto format = in.Get<std::uint8_t>(); format != kStateFormat) {
    return std::unexpected(OtherFormat("world state", format, kStateFormat));
  }
  WorldState state;
  state.tick = in.Get<Tick>();
  state.rng_seed = static_cast<unsigned long>(in.Get<std::uint64_t>());
  state.next_id = in.Get<ObjectId>();
  const std::uint32_t count = in.GetCount(sizeof(BodyState));
  state.objects.resize(count);
  for (ObjectState& object : state.objects) {
    object.id = in.Get<ObjectId>();
    object.properties = GetProperties(in);
    object.status = in.Get<ObjectStatus>();
    object.first_seen = in.Get<Tick>();
    object.last_seen = in.Get<Tick>();
    object.moving = in.Get<std::uint8_t>() != 0;
    object.carried = in.Get<std::uint8_t>() != 0;
    object.asleep = in.Get<std::uint8_t>() != 0;
    object.rest_ticks = in.Get<std::int32_t>();
    object.body = in.Get<BodyState>();
    object.weight = GetOptional<double>(in);
  }
  state.robot = GetOptional<RobotReading>(in);
  state.user_head = GetOptional<Vec3>(in);
  state.user_head_at_last_move = GetOptional<Vec3>(in);
  state.held = GetOptional<ObjectId>(in);
  const std::uint32_t contacts = in.GetCount(2 * sizeof(ObjectId));
  state.contacts.resize(contacts);
  for (auto& [a, b] : state.contacts) {
    a = in.Get<ObjectId>();
    b = in.Get<ObjectId>();
  }
  return Finish(in, std::move(state), "world state");
}

Bytes EncodeInput(const TickInput& input) {
  Bytes bytes;
  ByteWriter out(bytes);
  out.Put(kInputFormat);
  PutOptional(out, input.robot);
  PutOptional(out, input.user_head);
  out.Put(static_cast<std::uint32_t>(input.observations.size()));
  for (const Observation& o : input.observations) {
    out.Put(o.kind);
    switch (o.kind) {
      case ObservationKind::kAppear:
        PutProperties(out, o.properties);
        PutOptional(out, o.position);
        PutOptional(out, o.velocity);
        break;
      case ObservationKind::kUpdate:
        out.Put(o.object);
        PutOptional(out, o.position);
        PutOptional(out, o.velocity);
        out.Put<std::uint8_t>(o.by_hand);
        break;
      case ObservationKind::kUnseen:
        out.Put(o.object);
        out.Put(o.unseen_status);
        PutOptional(out, o.position);
        PutOptional(out, o.velocity);
        out.Put<std::uint8_t>(o.by_hand);
        break;
      case ObservationKind::kRemove:
        out.Put(o.object);
        break;
    }
  }
  // Field by field, as the observations are: a struct's padding bytes are not data.
  out.Put(static_cast<std::uint32_t>(input.acts.size()));
  for (const RobotAct& act : input.acts) {
    out.Put(act.kind);
    out.Put(act.object);
    out.Put(act.value);
  }
  return bytes;
}

std::expected<TickInput, std::string> DecodeInput(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes);
  if (const auto format = in.Get<std::uint8_t>(); format != kInputFormat) {
    return std::unexpected(OtherFormat("tick input", format, kInputFormat));
  }
  TickInput input;
  input.robot = GetOptional<RobotReading>(in);
  input.user_head = GetOptional<Vec3>(in);
  const std::uint32_t count = in.GetCount(2);
  input.observations.resize(count);
  for (Observation& o : input.observations) {
    o.kind = in.Get<ObservationKind>();
    switch (o.kind) {
      case ObservationKind::kAppear:
        o.properties = GetProperties(in);
        o.position = GetOptional<Vec3>(in);
        o.velocity = GetOptional<Vec3>(in);
        break;
      case ObservationKind::kUpdate:
        o.object = in.Get<ObjectId>();
        o.position = GetOptional<Vec3>(in);
        o.velocity = GetOptional<Vec3>(in);
        o.by_hand = in.Get<std::uint8_t>() != 0;
        break;
      case ObservationKind::kUnseen:
        o.object = in.Get<ObjectId>();
        o.unseen_status = in.Get<ObjectStatus>();
        o.position = GetOptional<Vec3>(in);
        o.velocity = GetOptional<Vec3>(in);
        o.by_hand = in.Get<std::uint8_t>() != 0;
        break;
      case ObservationKind::kRemove:
        o.object = in.Get<ObjectId>();
        break;
      default:
        return std::unexpected("unknown observation kind");
    }
  }
  const std::uint32_t acts = in.GetCount(sizeof(RobotActKind) + sizeof(ObjectId) + sizeof(double));
  input.acts.resize(acts);
  for (RobotAct& act : input.acts) {
    act.kind = in.Get<RobotActKind>();
    if (act.kind > RobotActKind::kWeighed) return std::unexpected("unknown robot act kind");
    act.object = in.Get<ObjectId>();
    act.value = in.Get<double>();
  }
  return Finish(in, std::move(input), "tick input");
}

Bytes EncodeModel(const WorldModel& model) {
  Bytes bytes;
  ByteWriter out(bytes);
  out.Put(kModelFormat);
  out.Put<std::int64_t>(model.dt.count());
  // Every remaining field is a plain number or array of them, written in declaration order.
  out.Put(model.gravity);
  out.Put(model.table_size);
  out.Put(model.floor_z);
  out.Put(model.friction);
  out.Put(model.bounce);
  out.Put(model.bounce_min_speed);
  out.Put(model.soft_erp);
  out.Put(model.soft_cfm);
  out.Put(model.rolling_friction);
  out.Put(model.linear_damping);
  out.Put(model.angular_damping);
  out.Put(model.solver_iterations);
  out.Put(model.sleep_speed);
  out.Put(model.sleep_spin);
  out.Put(model.sleep_ticks);
  out.Put(model.robot_base);
  out.Put(model.link_lengths);
  out.Put(model.link_radius);
  out.Put(model.head_size);
  out.Put(model.user_head_radius);
  out.Put(model.moving_start_speed);
  out.Put(model.moving_stop_speed);
  out.Put(model.collision_min_speed);
  out.Put(model.user_moved_distance);
  out.Put<std::uint8_t>(model.exact_step_on_contact);
  out.Put<std::uint8_t>(model.wake_touched_sleepers);
  return bytes;
}

std::expected<WorldModel, std::string> DecodeModel(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes);
  const auto format = in.Get<std::uint8_t>();
  if (format != kModelFormat && format != kModelFormatWithoutWaking && format != kModelFormatWithoutExactStep) {
    return std::unexpected(OtherFormat("world model", format, kModelFormat));
  }
  WorldModel model;
  model.dt = std::chrono::nanoseconds(in.Get<std::int64_t>());
  model.gravity = in.Get<double>();
  model.table_size = in.Get<Vec3>();
  model.floor_z = in.Get<double>();
  model.friction = in.Get<double>();
  model.bounce = in.Get<double>();
  model.bounce_min_speed = in.Get<double>();
  model.soft_erp = in.Get<double>();
  model.soft_cfm = in.Get<double>();
  model.rolling_friction = in.Get<double>();
  model.linear_damping = in.Get<double>();
  model.angular_damping = in.Get<double>();
  model.solver_iterations = in.Get<int>();
  model.sleep_speed = in.Get<double>();
  model.sleep_spin = in.Get<double>();
  model.sleep_ticks = in.Get<int>();
  model.robot_base = in.Get<Vec3>();
  model.link_lengths = in.Get<std::array<double, kJointCount>>();
  model.link_radius = in.Get<double>();
  model.head_size = in.Get<Vec3>();
  model.user_head_radius = in.Get<double>();
  model.moving_start_speed = in.Get<double>();
  model.moving_stop_speed = in.Get<double>();
  model.collision_min_speed = in.Get<double>();
  model.user_moved_distance = in.Get<double>();
  model.exact_step_on_contact = format >= kModelFormatWithoutWaking && in.Get<std::uint8_t>() != 0;
  model.wake_touched_sleepers = format >= kModelFormat && in.Get<std::uint8_t>() != 0;
  if (!in.failed() && model.dt.count() <= 0) return std::unexpected("world model with dt <= 0");
  return Finish(in, std::move(model), "world model");
}

}  // namespace simrip
