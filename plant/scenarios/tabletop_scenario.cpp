// SimRip — running a scenario: the robot's queue of procedures and the plant, step by step.
#include "plant/scenarios/tabletop_scenario.hpp"

#include <cmath>
#include <utility>

namespace simrip {

PlantConfig TabletopScenario::ConfigFor(std::uint64_t seed, const JointVector& initial_pose) {
  PlantConfig config;
  config.seed = seed;
  config.initial_angles = initial_pose;
  return config;
}

TabletopScenario::TabletopScenario(std::uint64_t seed, const JointVector& initial_pose)
    : plant_(ConfigFor(seed, initial_pose)),
      controller_(plant_.config().arm, plant_.sensors()),
      skills_(controller_),
      // A fixed odd constant keeps the layout's stream apart from the noise's, seeded alike.
      layout_random_(seed ^ 0x9E3779B97F4A7C15ull) {}

TabletopScenario::~TabletopScenario() = default;

void TabletopScenario::QueueRobot(std::function<std::unique_ptr<Procedure>(Skills&)> make) {
  queue_.push_back(std::move(make));
}

void TabletopScenario::QueueRobotPause(double seconds) {
  QueueRobot([this, seconds](Skills&) {
    Phase hold{"hold", [this] {
                 controller_.Hold();
                 return std::string();
               },
               [seconds](const Proprioception&, double t) {
                 return t + kControlPeriodSeconds >= seconds ? PhaseResult::Next() : PhaseResult::Continue();
               }};
    return std::make_unique<Procedure>(controller_, "pause", std::vector<Phase>{hold});
  });
}

bool TabletopScenario::TryRun(std::function<std::unique_ptr<Procedure>(Skills&)> make,
                              std::function<void(const RobotRecord&)> done) {
  if (robot_busy()) return false;
  procedure_ = make(skills_);
  on_done_ = std::move(done);
  return true;
}

double TabletopScenario::Jitter(double amplitude) {
  return std::uniform_real_distribution<double>(-amplitude, amplitude)(layout_random_);
}

void TabletopScenario::Step() {
  OnStep();
  if (!procedure_ && !queue_.empty()) {
    procedure_ = queue_.front()(skills_);
    queue_.pop_front();
  }
  ActuatorCommand command;
  if (procedure_) {
    command = procedure_->Tick(plant_.sensors());
    if (procedure_->done()) {
      log_.push_back({procedure_->name(), *procedure_->outcome(), steps_});
      procedure_.reset();
      if (auto done = std::exchange(on_done_, nullptr)) done(log_.back());
    }
  } else {
    command = controller_.Tick(plant_.sensors());
  }
  plant_.Step(command);
  ++steps_;
}

void TabletopScenario::RunUntil(double seconds) {
  const auto end = static_cast<std::int64_t>(std::llround(seconds / kControlPeriodSeconds));
  while (steps_ < end) Step();
}

}  // namespace simrip
