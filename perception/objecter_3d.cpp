#include "perception/objecter_3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "perception/colour_names.hpp"
#include "perception/hand_motion.hpp"
#include "sensing/assignment.hpp"

namespace simrip {
namespace {

//! Two measurements this close in time give a velocity; a longer gap (the object was out of
//! sight, or cut by the border) says nothing of how it moves now.
constexpr Tick kMaxVelocityGap = 15;

//! An object whose centre the model has this far above its resting height stands on another
//! (or is in the air: falling, or held): vision may read it at that height, metres.
constexpr double kRaised = 0.01;

//! How far into the table an object is seated, metres: more than rounding, and about what the
//! contact's softness lets a 0.5 kg token sink at rest, so the contact pushes it out at well
//! under a millimetre a second.
constexpr double kSeatDepth = 5e-6;

//! A velocity is corrected only when it differs from the model's by more than this, m/s, so
//! a resting object is not woken by every frame.
constexpr double kVelocityTolerance = 0.02;

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 ToVec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

double SizeOf(const ObjectProperties& properties) {
  return properties.shape == Shape::kBall ? 2.0 * properties.radius : properties.size[0];
}

//! The radius of a sphere holding the whole object.
double BoundingRadius(const ObjectProperties& properties) {
  return properties.shape == Shape::kBall ? properties.radius : 0.5 * ToEigen(properties.size).norm();
}

//! The radius of the largest disc inside the object's footprint on the table, about its centre.
double FootprintInnerRadius(const ObjectProperties& properties) {
  return properties.shape == Shape::kBall ? properties.radius : 0.5 * std::min(properties.size[0], properties.size[1]);
}

Observation About(ObservationKind kind, ObjectId id) {
  Observation observation;
  observation.kind = kind;
  observation.object = id;
  return observation;
}

Observation UnseenAs(ObjectId id, ObjectStatus status) {
  Observation observation = About(ObservationKind::kUnseen, id);
  observation.unseen_status = status;
  return observation;
}

}  // namespace

ObjectProperties PropertiesOf(const ObjectPercept& percept) {
  ObjectProperties properties;
  properties.shape = percept.shape;
  properties.color = percept.color;
  if (percept.shape == Shape::kBall) {
    properties.radius = percept.size / 2.0;
  } else {
    properties.size = {percept.size, percept.size, percept.size};
  }
  return properties;
}

double RestingHeight(const ObjectProperties& properties) {
  return properties.shape == Shape::kBall ? properties.radius : properties.size[2] / 2.0;
}

double SeatedHeight(const ObjectProperties& properties) { return RestingHeight(properties) - kSeatDepth; }

ObjectPercept RaisedAlongRay(const ObjectPercept& percept, const Eigen::Vector3d& eye_W, double centre_height) {
  const double drop = percept.p_W.z() - eye_W.z();
  const double ratio = std::abs(drop) < 1e-9 ? 0.0 : (centre_height - eye_W.z()) / drop;
  if (ratio <= 0.0) return percept;
  ObjectPercept raised = percept;
  raised.p_W = eye_W + ratio * (percept.p_W - eye_W);
  raised.size = ratio * percept.size;  // the same angle, seen that much nearer
  return raised;
}

Objecter3D::Objecter3D(const WorldModel& model, const Objecter3DConfig& config) : model_(model), config_(config) {}

double Objecter3D::Cost(const ObjectState& object, const Eigen::Vector3d& lab, const ObjectPercept& percept,
                        Tick tick) const {
  const Eigen::Vector3d predicted = ToEigen(object.body.position);
  // The tight spread holds while the object is being measured, or rests where it was last
  // seen: nothing the model knows of has moved it since (knocked away unseen, it is looked for
  // once its place is seen empty: Reidentify). One that moved unseen, or was seen only in
  // part, may be far from where the model has it.
  const auto track = tracks_.find(object.id);
  const bool measured = track != tracks_.end() && track->second.last_measured >= 0 &&
                        tick - track->second.last_measured <= kMaxVelocityGap;
  const bool resting_where_seen = track != tracks_.end() && track->second.sighted &&
                                  (predicted - *track->second.sighted).head<2>().norm() <= config_.still_distance;
  double position_sd = measured || resting_where_seen ? config_.track_sd : config_.reidentify_sd;
  // The visible part's centroid lies up to a radius from the object's centre.
  if (percept.partly_hidden) position_sd += BoundingRadius(object.properties);
  const double position = (percept.p_W - predicted).head<2>().norm() / position_sd;
  return position * position + AppearanceCost(object, lab, percept);
}

ObjectPercept Objecter3D::ReadingFor(const ObjectState& object, const Eigen::Vector3d& lab,
                                     const ObjectPercept& percept, const render::Camera& camera, Tick tick) const {
  ObjectPercept on_table = percept;
  on_table.p_W.z() = SeatedHeight(object.properties);
  const double height = object.body.position[2];
  if (height - RestingHeight(object.properties) <= kRaised) return on_table;
  const ObjectPercept raised = RaisedAlongRay(percept, camera.X_WC.translation(), height);
  return Cost(object, lab, raised, tick) < Cost(object, lab, on_table, tick) ? raised : on_table;
}

double Objecter3D::AppearanceCost(const ObjectState& object, const Eigen::Vector3d& lab,
                                  const ObjectPercept& percept) const {
  const Eigen::Vector2d chroma(percept.lab[1] - 128.0, percept.lab[2] - 128.0);
  const double colour = (chroma - ChromaAtLightness(lab, percept.lab[0])).norm() / config_.colour_sd;
  double cost = colour * colour;
  if (!percept.partly_hidden) {
    const double size = std::log(percept.size / SizeOf(object.properties)) / config_.log_size_sd;
    cost += size * size + (percept.shape == object.properties.shape ? 0.0 : config_.shape_penalty);
  }
  return cost;
}

void Objecter3D::Reidentify(const FramePercepts& frame, const WorldState& belief,
                            const std::vector<const ObjectState*>& alive, const std::vector<Eigen::Vector3d>& lab_of,
                            Tick tick, std::vector<int>& object_of, std::vector<bool>& matched) {
  const auto window = static_cast<Tick>(std::llround(config_.hand_disturbed_seconds / model_.dt_seconds()));
  for (std::size_t i = 0; i < frame.objects.size(); ++i) {
    const ObjectPercept& percept = frame.objects[i];
    if (object_of[i] >= 0 || !Instantiable(percept)) continue;
    int best = -1;
    double best_cost = config_.knock_appearance_gate;
    for (std::size_t j = 0; j < alive.size(); ++j) {
      const ObjectState& object = *alive[j];
      if (matched[j] || belief.held == object.id) continue;
      const double moved = (percept.p_W - ToEigen(object.body.position)).head<2>().norm();
      // Lost: the camera should see it where the model has it, and nothing is there.
      const bool lost = PredictedInSight(frame.camera, object) && PlaceEmpty(object, frame.objects);
      const Tick under_hand = tracks_.contains(object.id) ? tracks_.at(object.id).under_hand : -1;
      const bool shoved = under_hand >= 0 && tick - under_hand <= window;
      if (!shoved && (moved > config_.knock_radius || !lost)) continue;
      const double cost = AppearanceCost(object, lab_of[j], percept);
      if (cost < best_cost) {
        best_cost = cost;
        best = static_cast<int>(j);
      }
    }
    if (best < 0) continue;
    object_of[i] = best;
    matched[best] = true;
    tracks_[alive[best]->id].last_measured = -1;  // a jump, not a velocity
  }
}

bool Objecter3D::MayBeHiddenInPart(std::size_t i, const FramePercepts& frame, const std::vector<int>& object_of,
                                   const std::vector<const ObjectState*>& alive) {
  const int cut_from = frame.objects[i].cut_from;
  if (cut_from == 0) return false;
  const Eigen::Vector3d eye = frame.camera.X_WC.translation();
  const double distance = (ToEigen(alive[object_of[i]]->body.position) - eye).norm();
  for (std::size_t k = 0; k < frame.objects.size(); ++k) {
    if (k == i || frame.objects[k].cut_from != cut_from) continue;
    if (object_of[k] < 0 || (ToEigen(alive[object_of[k]]->body.position) - eye).norm() < distance) return true;
  }
  return false;
}

bool Objecter3D::BearsAnother(const ObjectState& object, const std::vector<const ObjectState*>& alive) {
  const Eigen::Vector3d centre = ToEigen(object.body.position);
  const double top = centre.z() + RestingHeight(object.properties);
  const double reach = FootprintInnerRadius(object.properties);
  return std::any_of(alive.begin(), alive.end(), [&](const ObjectState* other) {
    const Eigen::Vector3d above = ToEigen(other->body.position);
    return other != &object && above.z() > top && (above - centre).head<2>().norm() < reach;
  });
}

bool Objecter3D::PredictedInSight(const render::Camera& camera, const ObjectState& object) const {
  const Eigen::Vector3d p_C = camera.X_WC.inverse() * ToEigen(object.body.position);
  if (p_C.z() <= render::kNearDepth) return false;
  const auto& k = camera.intrinsics;
  const double u = k.fx * p_C.x() / p_C.z() + k.cx;
  const double v = k.fy * p_C.y() / p_C.z() + k.cy;
  const double r = k.fx * BoundingRadius(object.properties) / p_C.z() + config_.view_margin_px;
  return u - r >= 0.0 && v - r >= 0.0 && u + r <= k.width - 1.0 && v + r <= k.height - 1.0;
}

void Objecter3D::Seen(const ObjectState& object, const ObjectPercept& percept, const render::Camera& camera,
                      Tick tick, std::vector<Observation>& out) {
  Track& track = tracks_[object.id];
  track.missed_in_sight = 0;
  Observation seen = About(ObservationKind::kUpdate, object.id);
  // A region much smaller than its object is part of it, hidden by something the vision
  // does not know as skin (the hand's fingertips, the robot's fingers).
  const double size_change = std::fabs(std::log(percept.size / SizeOf(object.properties)));
  if (percept.partly_hidden || size_change > config_.whole_size_change) {
    // Seen, but its centroid is not its centre: the model carries it on with its last
    // velocity, or with the hand that hides part of it.
    track.last_measured = -1;
    if (UnderHand(camera, object)) {
      CarryWithHand(object, seen);
    } else {
      track.grip = {};
    }
    out.push_back(seen);
    return;
  }
  track.grip = {};
  const Eigen::Vector3d p_W = percept.p_W;
  const Eigen::Vector3d predicted = ToEigen(object.body.position);
  if ((p_W - predicted).norm() > config_.still_distance) seen.position = ToVec3(p_W);
  if (track.last_measured >= 0 && tick - track.last_measured <= kMaxVelocityGap) {
    const double elapsed = static_cast<double>(tick - track.last_measured) * model_.dt_seconds();
    Eigen::Vector3d velocity = (p_W - track.last_p_W) / elapsed;
    velocity.z() = 0.0;
    if ((p_W - track.last_p_W).norm() <= config_.still_distance) velocity.setZero();
    if (seen.position || (velocity - ToEigen(object.body.linear_velocity)).norm() > kVelocityTolerance) {
      seen.velocity = ToVec3(velocity);
    }
  }
  track.last_p_W = p_W;
  track.sighted = p_W;
  track.last_measured = tick;
  out.push_back(seen);
}

void Objecter3D::Missed(const ObjectState& object, const render::Camera& camera, const FrameCover& cover,
                        bool evidence, std::vector<Observation>& out) {
  Track& track = tracks_[object.id];
  track.last_measured = -1;
  Observation unseen = UnseenAs(object.id, ObjectStatus::kOccluded);
  if (UnderHand(camera, object)) {
    // Not missing: the hand hides it, and where the hand goes the object goes.
    if (CarryWithHand(object, unseen) || object.status != ObjectStatus::kOccluded) out.push_back(unseen);
    return;
  }
  track.grip = {};
  if (!PredictedInSight(camera, object)) {
    track.missed_in_sight = 0;
    if (object.status != ObjectStatus::kOutOfView) {
      out.push_back(UnseenAs(object.id, ObjectStatus::kOutOfView));
    }
    return;
  }
  // Hidden, or looked for from a camera still moving or learning its view: not missing.
  const bool counts = evidence && !cover.Covered(object.id);
  const Eigen::Vector3d believed = ToEigen(object.body.position);
  if (counts && track.sighted && (believed - *track.sighted).head<2>().norm() > config_.drift_back) {
    // Moved by the model's physics alone and not there: back to where it was seen, to be
    // looked for there.
    unseen.position = ToVec3({track.sighted->x(), track.sighted->y(), believed.z()});
    unseen.velocity = Vec3{0.0, 0.0, 0.0};
    out.push_back(unseen);
    return;
  }
  if (counts && ++track.missed_in_sight >= config_.disappear_after) {
    out.push_back(About(ObservationKind::kRemove, object.id));
    tracks_.erase(object.id);
  } else if (object.status != ObjectStatus::kOccluded) {
    out.push_back(unseen);
  }
}

bool Objecter3D::PlaceEmpty(const ObjectState& object, const std::vector<ObjectPercept>& percepts) {
  const ObjectProperties& p = object.properties;
  const double reach = p.shape == Shape::kBall ? p.radius : 0.5 * std::hypot(p.size[0], p.size[1]);
  const Eigen::Vector2d at(object.body.position[0], object.body.position[1]);
  return std::none_of(percepts.begin(), percepts.end(), [&](const ObjectPercept& percept) {
    return (percept.p_W.head<2>() - at).norm() < reach + percept.size / 2.0;
  });
}

bool Objecter3D::UnderHand(const render::Camera& camera, const ObjectState& object) const {
  if (!hand_box_) return false;
  const auto uv = render::Project(camera, ToEigen(object.body.position));
  if (!uv) return false;
  const cv::Rect& box = *hand_box_;
  return uv->x() >= box.x && uv->y() >= box.y && uv->x() < box.x + box.width && uv->y() < box.y + box.height;
}

bool Objecter3D::CarryWithHand(const ObjectState& object, Observation& observation) {
  if (!hand_shift_) return false;
  Grip& grip = tracks_[object.id].grip;
  if (grip.let_go) return false;
  const double shift = hand_shift_->norm();
  // A hand sweeping over an object is not holding it: only one that came to rest on it is.
  if (!grip.held) {
    grip.held = shift <= config_.hand_still_distance;
    return false;
  }
  if (shift <= config_.still_distance) {
    // A hand that stops after a pull lets go: what it does next (lifting off, which the
    // image cannot tell from a push away) leaves the object where it stopped.
    const bool let_go = grip.pulled >= config_.min_pull;
    grip = {.held = !let_go, .carried = std::nullopt, .pulled = 0.0, .let_go = let_go};
    if (ToEigen(object.body.linear_velocity).norm() <= kVelocityTolerance) return false;
    observation.velocity = Vec3{};  // the hand stopped, and the object with it
    return true;
  }
  // From where the last carry put it: the model has since moved it on by that carry's
  // velocity, which would count the hand's motion twice.
  Eigen::Vector3d p_W = (grip.carried ? *grip.carried : ToEigen(object.body.position)) + *hand_shift_;
  p_W.z() = SeatedHeight(object.properties);
  grip.carried = p_W;
  grip.pulled += shift;
  observation.position = ToVec3(p_W);
  observation.velocity = ToVec3(*hand_shift_ / hand_elapsed_);
  observation.by_hand = true;
  return true;
}

void Objecter3D::FollowHand(const FramePercepts& frame, Tick tick) {
  hand_shift_.reset();
  hand_box_.reset();
  if (!frame.hand) {
    last_hand_.reset();
    return;
  }
  hand_box_ = frame.hand->box;
  const HandSighting now{*frame.hand, frame.camera};
  if (last_hand_ && tick - last_hand_tick_ <= kMaxVelocityGap) {
    hand_shift_ = HandShift(*last_hand_, now);
    hand_elapsed_ = static_cast<double>(tick - last_hand_tick_) * model_.dt_seconds();
  }
  last_hand_ = now;
  last_hand_tick_ = tick;
}

bool Objecter3D::Instantiable(const ObjectPercept& percept) const {
  return percept.confirmed && !percept.partly_hidden && percept.size >= config_.min_size &&
         percept.size <= config_.max_size && std::fabs(percept.p_W.x()) <= model_.table_size[0] / 2.0 &&
         std::fabs(percept.p_W.y()) <= model_.table_size[1] / 2.0;
}

void Objecter3D::Instantiate(const std::vector<ObjectPercept>& percepts, const std::vector<int>& object_of,
                             const std::vector<const ObjectState*>& alive, const std::vector<bool>& matched,
                             const FrameCover& cover, ObjectId next_id, Tick tick, std::vector<Observation>& out) {
  std::set<ObjectId> missed;
  for (std::size_t j = 0; j < alive.size(); ++j) {
    if (!matched[j]) missed.insert(alive[j]->id);
  }
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    if (object_of[i] >= 0 || !Instantiable(percepts[i])) continue;
    // Two objects resting on the table cannot be closer, centre to centre, than the larger's
    // inner radius. A percept there is an object the model has, seen in another guise (a
    // block whose outline read round in this frame: another shape, and a size read for that
    // shape), not a new one: made, it would stand inside that object, and the world would push
    // it off, out of view, to be made again from the next such frame.
    const ObjectProperties properties = PropertiesOf(percepts[i]);
    const bool inside_known = std::any_of(alive.begin(), alive.end(), [&](const ObjectState* object) {
      const double reach = std::max(FootprintInnerRadius(object->properties), FootprintInnerRadius(properties));
      return (percepts[i].p_W - ToEigen(object->body.position)).head<2>().norm() < reach;
    });
    if (inside_known) continue;
    // Nor is one whose centroid lies, in the image, on an object missed in this frame: that
    // object merged with a neighbour it touches in the image into one region, which matched
    // neither (its centroid's ray may meet the table far from both).
    const auto under = cover.ObjectsAt(percepts[i].p_W);
    if (std::any_of(under.begin(), under.end(), [&](ObjectId id) { return missed.contains(id); })) continue;
    Eigen::Vector3d p_W = percepts[i].p_W;
    p_W.z() = SeatedHeight(properties);
    Observation appear = About(ObservationKind::kAppear, 0);
    appear.properties = properties;
    appear.position = ToVec3(p_W);
    Track& track = tracks_[next_id++];
    track.last_p_W = p_W;
    track.sighted = p_W;
    track.last_measured = tick;
    out.push_back(appear);
  }
}

std::vector<Observation> Objecter3D::Update(const FramePercepts& frame, const WorldState& belief, Tick tick) {
  FollowHand(frame, tick);
  if (frame.head_moving || frame.background_learned) {
    unsettled_frames_ = config_.settle_frames;
  } else if (unsettled_frames_ > 0) {
    --unsettled_frames_;
  }
  std::vector<Observation> out;
  std::vector<const ObjectState*> alive;
  for (const ObjectState& object : belief.objects) {
    if (object.status == ObjectStatus::kGone) continue;
    // The model's own physics carried it off the table's edge: it has left the tabletop.
    if (object.body.position[2] < -config_.fallen_depth) {
      out.push_back(About(ObservationKind::kRemove, object.id));
      tracks_.erase(object.id);
      continue;
    }
    alive.push_back(&object);
    // Where the hand carries it is where it is known to be, set down included.
    if (belief.held == object.id) tracks_[object.id].sighted = ToEigen(object.body.position);
  }
  const auto& percepts = frame.objects;
  std::vector<Eigen::Vector3d> lab_of;  // each object's colour in Lab, once per frame, not per pair
  for (const ObjectState* object : alive) lab_of.push_back(LabOfRgb(object->properties.color.rgb));
  Eigen::MatrixXd cost(percepts.size(), alive.size());
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    for (std::size_t j = 0; j < alive.size(); ++j) {
      const double c = Cost(*alive[j], lab_of[j], ReadingFor(*alive[j], lab_of[j], percepts[i], frame.camera, tick), tick);
      cost(i, j) = c <= config_.gate ? c : std::numeric_limits<double>::infinity();
    }
  }
  std::vector<int> object_of(percepts.size(), -1);
  std::vector<bool> matched(alive.size(), false);
  if (!percepts.empty() && !alive.empty()) {
    for (const auto& [i, j] : sensing::GatedAssignment(cost, config_.gate)) {
      object_of[i] = j;
      matched[j] = true;
    }
  }

  for (const ObjectState* object : alive) {
    if (UnderHand(frame.camera, *object)) tracks_[object->id].under_hand = tick;
  }
  Reidentify(frame, belief, alive, lab_of, tick, object_of, matched);
  const FrameCover cover(frame.camera, model_, belief, hand_box_, config_.cover_margin_px);
  for (std::size_t j = 0; j < alive.size(); ++j) {
    if (!matched[j]) Missed(*alive[j], frame.camera, cover, unsettled_frames_ == 0 && PlaceEmpty(*alive[j], percepts), out);
  }
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    if (object_of[i] < 0) continue;
    const int j = object_of[i];
    ObjectPercept reading = ReadingFor(*alive[j], lab_of[j], percepts[i], frame.camera, tick);
    if (MayBeHiddenInPart(i, frame, object_of, alive) || BearsAnother(*alive[j], alive)) reading.partly_hidden = true;
    Seen(*alive[j], reading, frame.camera, tick, out);
  }
  Instantiate(percepts, object_of, alive, matched, cover, belief.next_id, tick, out);
  return out;
}

}  // namespace simrip
