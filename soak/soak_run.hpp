// SimRip — one soak run: a random tabletop recorded in lock-step, a seeded stream of commands
// sent to its robot over /v1/commands, and after each one the model measured against the
// truth with the evaluation library (matching, what the camera could see, the command's score).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "soak/pushed_off.hpp"
#include "soak/random_tabletop.hpp"

namespace simrip {

//! One command and what the truth made of it and of the model after it.
struct CommandRecord {
  std::string action;
  std::string body;       //!< as posted
  int status = 0;         //!< the HTTP answer's
  std::string answer;     //!< "succeeded", "failed", or the refusal's code
  std::string reason;     //!< the robot's, when it failed or refused
  bool right = false;     //!< by the truth's contacts (evaluation/command_score.hpp)
  std::string why;        //!< what was wrong, when not right
  bool out_of_reach = false;  //!< its target, where it truly was, beyond the arm (evaluation/reach.hpp)
  std::string placement;      //!< a put's placement relative to other objects ("next_to", ...), or ""
  bool set_down = false;      //!< such a put succeeded and the truth could judge where it left the object
  bool placement_kept = false;   //!< ... and it lies where the placement says (soak/placement_judge.hpp)
  double placement_error = 0.0;  //!< m, the placement's own measure
  int user_touch_ticks = 0;  //!< ticks during it in which the robot touched the user's hand
  int user_struck_ticks = 0;  //!< of those, ticks in which the robot moved into the hand (TicksTheRobotStruck)
  int on_table = 0;       //!< true objects on the table after it
  int matched = 0;        //!< of those, matched one to one to a model object within 3 cm
  int ghosts = 0;         //!< model objects matching no true object
  //! of those, standing for a token that left the table which the model could not yet have
  //! noticed: the robot had not looked where it was, or had for less than kNoticeSeconds
  int awaiting_look = 0;
  int switches = 0;       //!< model ids now matched to another true object than before
  int wrongly_gone = 0;   //!< true objects on the table whose model object was judged gone, leaving none for them
  int renewed = 0;        //!< true objects on the table whose model object was judged gone, a newer one already matching them
  double episode_seconds = 0.0;  //!< the command's own time in the episode (its procedure)
  double wall_seconds = 0.0;     //!< lock-step wall time, answer and settling included
};

struct SoakRun {
  std::uint64_t seed = 0;
  int tokens = 0;
  std::vector<CommandRecord> commands;
  std::vector<double> belief_errors;  //!< m, every matched object the camera could see, after each command
  std::vector<double> held_errors;    //!< m, the held object's model position against the truth, after each command that left it held
  std::vector<PushedOff> pushed_off;  //!< tokens that left the table (the user's push), and when the model noticed
};

//! Runs `commands` commands on the random tabletop of `seed` laid over `spread`, its episode
//! and truth in `folder`. Throws std::runtime_error when the recording fails or hangs.
SoakRun RunSoak(std::uint64_t seed, int commands, const std::filesystem::path& folder, const TabletopSpread& spread = {});

}  // namespace simrip
