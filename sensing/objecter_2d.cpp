// SimRip — the 2-D Objecter: gated minimum-cost matching, then the database's bookkeeping.
#include "sensing/objecter_2d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sensing/assignment.hpp"

namespace simrip::sensing {
namespace {

void Check(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("ObjecterConfig: ") + what);
}

double Squared(double x) { return x * x; }

}  // namespace

Objecter::Objecter(const ObjecterConfig& config) : config_(config) {
  Check(config.position_sd_px > 0.0 && config.log_area_sd > 0.0, "spreads must be positive");
  Check(config.colour_sd[0] > 0.0 && config.colour_sd[1] > 0.0 && config.colour_sd[2] > 0.0,
        "colour spreads must be positive");
  Check(config.gate > 0.0 && std::isfinite(config.gate), "the gate must be positive and finite");
  Check(config.appearance_rate > 0.0 && config.appearance_rate <= 1.0, "the appearance rate must be in (0, 1]");
  Check(config.max_missed >= 1 && config.confirm_after >= 1, "frame counts must be at least 1");
}

double Objecter::Cost(const VisualObject& object, const RegionFeatures& region) const {
  const double position_variance = Squared(config_.position_sd_px) * (1.0 + object.missed_in_a_row);
  double cost = Squared(cv::norm(region.region.centroid - object.centroid)) / position_variance;
  cost += Squared(std::log(region.region.area / object.area) / config_.log_area_sd);
  for (int k = 0; k < 3; ++k) cost += Squared((region.mean_lab[k] - object.mean_lab[k]) / config_.colour_sd[k]);
  return cost;
}

ObjecterUpdate Objecter::Update(const std::vector<RegionFeatures>& regions) {
  for (const RegionFeatures& region : regions) {
    if (region.region.area <= 0) throw std::invalid_argument("Objecter::Update: a region has no area");
  }
  Eigen::MatrixXd cost(objects_.size(), regions.size());
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    for (std::size_t j = 0; j < regions.size(); ++j) cost(i, j) = Cost(objects_[i], regions[j]);
  }
  ObjecterUpdate update;
  update.ids.assign(regions.size(), 0);
  std::vector<bool> seen(objects_.size(), false);
  const double rate = config_.appearance_rate;
  for (const auto& [i, j] : GatedAssignment(cost, config_.gate)) {
    VisualObject& object = objects_[i];
    const RegionFeatures& region = regions[j];
    seen[i] = true;
    update.ids[j] = object.id;
    object.centroid = region.region.centroid;
    object.area += rate * (region.region.area - object.area);
    object.mean_lab += rate * (region.mean_lab - object.mean_lab);
    object.shape = region.shape;
    ++object.frames_seen;
    ++object.seen_in_a_row;
    object.missed_in_a_row = 0;
    object.last_seen_frame = frames_;
  }
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (seen[i]) continue;
    objects_[i].seen_in_a_row = 0;
    if (++objects_[i].missed_in_a_row >= config_.max_missed) update.deleted.push_back(objects_[i].id);
  }
  std::erase_if(objects_, [&](const VisualObject& o) { return o.missed_in_a_row >= config_.max_missed; });
  for (std::size_t j = 0; j < regions.size(); ++j) {
    if (update.ids[j] != 0) continue;
    const RegionFeatures& region = regions[j];
    VisualObject object;
    object.id = next_id_++;
    object.centroid = region.region.centroid;
    object.area = region.region.area;
    object.mean_lab = region.mean_lab;
    object.shape = region.shape;
    object.frames_seen = object.seen_in_a_row = 1;
    object.first_frame = object.last_seen_frame = frames_;
    update.ids[j] = object.id;
    update.added.push_back(object.id);
    objects_.push_back(object);
  }
  for (VisualObject& object : objects_) {
    if (!object.confirmed && object.seen_in_a_row >= config_.confirm_after) {
      object.confirmed = true;
      update.confirmed.push_back(object.id);
    }
  }
  ++frames_;
  return update;
}

const VisualObject* Objecter::Find(int id) const {
  const auto it = std::lower_bound(objects_.begin(), objects_.end(), id,
                                   [](const VisualObject& o, int value) { return o.id < value; });
  return it != objects_.end() && it->id == id ? &*it : nullptr;
}

}  // namespace simrip::sensing
