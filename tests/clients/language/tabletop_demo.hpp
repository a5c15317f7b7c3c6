// SimRip tests — a `simrip demo` tabletop for the language client to talk to, and the plant's
// truth beside it to check what the robot really did. The client sees only the server's URL;
// the truth file is read by the tests alone.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tests/cli/child_process.hpp"
#include "tests/temp_folder.hpp"

namespace simrip::language_testing {

using TruePoint = std::array<double, 3>;

class TabletopDemo {
 public:
  //! Starts `simrip demo --lock-step` with `scenario_args` (e.g. --scenario grounding --seed 3)
  //! and lets time pass until the episode reaches `settled` s, past the scene's script: the
  //! robot then acts in lock-step, never paced by the clock. Throws std::runtime_error when it
  //! does not start.
  TabletopDemo(const std::vector<std::string>& scenario_args, double settled);
  ~TabletopDemo();

  const std::string& url() const { return url_; }
  //! Lets `seconds` of episode time pass (a wait command), returning once they have.
  void LetTimePass(double seconds) const;
  std::uint16_t port() const { return port_; }

  //! The truth file's latest committed tick (it commits once per episode second).
  std::int64_t TruthTick() const;
  //! Waits until the truth file holds `tick` (the truth commits lag the model by up to 1 s).
  void WaitForTruth(std::int64_t tick) const;
  //! The scene name of the true object nearest to `model_position` at `tick`, in the table
  //! plane; empty when none lies within 4 cm.
  std::string TrueNameAt(const std::array<double, 3>& model_position, std::int64_t tick) const;
  //! The true object's centre at `tick`.
  TruePoint TruePosition(const std::string& name, std::int64_t tick) const;
  //! The names of the objects any part of the robot touched in [from, to].
  std::set<std::string> RobotTouched(std::int64_t from, std::int64_t to) const;
  //! The true object's mass, kg.
  double TrueMass(const std::string& name) const;
  //! The names of every true object.
  std::vector<std::string> TrueNames() const;

 private:
  testing::TempFolder folder_{"simrip-language"};
  std::unique_ptr<testing::ChildProcess> demo_;
  std::string url_;
  std::uint16_t port_ = 0;
  std::string truth_path_;
};

}  // namespace simrip::language_testing
