#include "soak/pushed_off.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Geometry>

namespace simrip {
namespace {

constexpr std::int64_t kSampleTicks = 10;  //!< the truth samples poses at 10 Hz
constexpr double kRestMetres = 0.005;
constexpr double kRestRadians = std::numbers::pi / 180.0;
constexpr double kImageMargin = 0.1;

bool AtRest(const Eigen::Isometry3d& before, const Eigen::Isometry3d& now) {
  const double turned = Eigen::AngleAxisd(before.linear().transpose() * now.linear()).angle();
  return (now.translation() - before.translation()).norm() < kRestMetres && std::abs(turned) < kRestRadians;
}

}  // namespace

std::int64_t FirstLookAt(TruthFile& truth, const TruthScene& scene, const Eigen::Vector3d& point, std::int64_t from,
                         std::int64_t to) {
  std::optional<Eigen::Isometry3d> previous;
  for (std::int64_t tick = (from + kSampleTicks - 1) / kSampleTicks * kSampleTicks; tick <= to; tick += kSampleTicks) {
    const std::optional<TrueRobot> robot = truth.RobotAt(tick);
    if (!robot) continue;
    const Eigen::Isometry3d X_WC = TrueCameraPose(scene, *robot);
    if (previous && AtRest(*previous, X_WC) && InImage(scene, X_WC, point, kImageMargin)) return tick;
    previous = X_WC;
  }
  return -1;
}

}  // namespace simrip
