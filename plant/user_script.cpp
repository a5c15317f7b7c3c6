// SimRip — the user's script: motions in order, each sampled at the end of every 5 ms step.
#include "plant/user_script.hpp"

#include <algorithm>
#include <cmath>

#include "robot/body_io.hpp"

namespace simrip {
namespace {

double Smooth(double t, double duration) {
  if (duration <= 0.0) return 1.0;
  const double s = std::clamp(t / duration, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

std::int64_t Steps(double seconds) { return std::llround(seconds / kControlPeriodSeconds); }

}  // namespace

Eigen::Vector3d HandBehindBall(const UserSpec& spec, const Eigen::Vector3d& centre, double radius, double yaw,
                               double gap, double above) {
  // The fingers' inner face is the palm's −x edge; the ball's centre sits radius + gap past it.
  const double ahead = spec.palm_size.x() / 2.0 - radius - gap;
  return centre + Eigen::Vector3d(ahead * std::cos(yaw), ahead * std::sin(yaw), radius + spec.palm_size.z() / 2.0 + above);
}

UserScript::UserScript(const UserSpec& spec)
    : spec_(spec), start_(spec.hand_rest), start_yaw_(spec.hand_yaw), target_(spec.hand_rest), yaw_(spec.hand_yaw),
      seat_from_(spec.seat_y), seat_to_(spec.seat_y), seat_now_(spec.seat_y) {}

UserScript& UserScript::MoveHand(const Eigen::Vector3d& point, double duration, std::optional<double> yaw) {
  Motion m;
  m.kind = Kind::kMove;
  m.point = point;
  m.yaw = yaw;
  m.duration = duration;
  queue_.push_back(m);
  return *this;
}

UserScript& UserScript::Press(double force, double duration) {
  Motion m;
  m.kind = Kind::kPress;
  m.duration = duration;
  m.force = force;
  queue_.push_back(m);
  return *this;
}

UserScript& UserScript::Drag(const std::vector<Eigen::Vector2d>& path, double speed) {
  Motion m;
  m.kind = Kind::kDrag;
  m.path = path;
  m.force = speed;
  queue_.push_back(m);
  return *this;
}

UserScript& UserScript::Lift(double height, double duration) {
  Motion m;
  m.kind = Kind::kLift;
  m.point = Eigen::Vector3d(0.0, 0.0, height);
  m.duration = duration;
  queue_.push_back(m);
  return *this;
}

UserScript& UserScript::Wait(double duration) {
  Motion m;
  m.kind = Kind::kWait;
  m.duration = duration;
  queue_.push_back(m);
  return *this;
}

void UserScript::MoveSeat(double y, double duration) {
  seat_from_ = seat_now_;
  seat_to_ = y;
  seat_steps_ = 0;
  seat_total_ = Steps(duration);
}

bool UserScript::idle() const { return queue_.empty() && seat_steps_ >= seat_total_; }

void UserScript::Begin(Motion& m, const Eigen::Vector3d& hand_W) {
  if (m.kind == Kind::kLift) {
    // Pressing leaves the servo's height stale: rise from where the hand really is.
    target_.z() = hand_W.z();
    press_.reset();
  }
  if (m.kind == Kind::kPress) press_ = m.force;
  start_ = target_;
  start_yaw_ = yaw_;
  if (m.kind == Kind::kDrag) {
    m.path.insert(m.path.begin(), target_.head<2>());
    for (std::size_t i = 1; i < m.path.size(); ++i) m.length += (m.path[i] - m.path[i - 1]).norm();
    m.duration = m.force > 0.0 ? m.length / m.force : 0.0;
  }
  motion_steps_ = 0;
  begun_ = true;
}

Eigen::Vector3d UserScript::Sample(const Motion& m, double t) const {
  const double s = Smooth(t, m.duration);
  switch (m.kind) {
    case Kind::kMove:
      return start_ + s * (m.point - start_);
    case Kind::kLift:
      return start_ + s * m.point;
    case Kind::kDrag: {
      double along = s * m.length;
      for (std::size_t i = 1; i < m.path.size(); ++i) {
        const double piece = (m.path[i] - m.path[i - 1]).norm();
        if (along <= piece || i + 1 == m.path.size()) {
          const Eigen::Vector2d xy = m.path[i - 1] + (piece > 0.0 ? std::min(along / piece, 1.0) : 1.0) * (m.path[i] - m.path[i - 1]);
          return Eigen::Vector3d(xy.x(), xy.y(), start_.z());
        }
        along -= piece;
      }
      return start_;
    }
    case Kind::kPress:
    case Kind::kWait:
      return start_;
  }
  return start_;
}

UserCommand UserScript::Next(const Eigen::Vector3d& hand_W) {
  while (!queue_.empty()) {
    if (!begun_) Begin(queue_.front(), hand_W);
    if (motion_steps_ < Steps(queue_.front().duration)) break;
    queue_.pop_front();
    begun_ = false;
  }
  const Eigen::Vector3d before = target_;
  if (!queue_.empty()) {
    const Motion& m = queue_.front();
    ++motion_steps_;
    const double t = static_cast<double>(motion_steps_) * kControlPeriodSeconds;
    target_ = Sample(m, t);
    if (m.yaw) yaw_ = start_yaw_ + Smooth(t, m.duration) * (*m.yaw - start_yaw_);
  }
  if (seat_steps_ < seat_total_) {
    ++seat_steps_;
    const double s = Smooth(static_cast<double>(seat_steps_), static_cast<double>(seat_total_));
    seat_now_ = seat_from_ + s * (seat_to_ - seat_from_);
  }
  UserCommand command;
  command.head_W = Eigen::Vector3d(spec_.head_x, seat_now_, spec_.head_z);
  command.hand = {target_, (target_ - before) / kControlPeriodSeconds, yaw_, press_};
  return command;
}

}  // namespace simrip
