// SimRip — the soak's measures over its runs, as the table counts them, and as text.
#pragma once

#include <string>
#include <vector>

#include "soak/soak_run.hpp"

namespace simrip {

struct SoakSummary {
  int runs = 0;
  int commands = 0;
  int on_table = 0;       //!< true objects on the table, summed over every command's end
  int matched = 0;        //!< of those, matched one to one within 3 cm
  int ghosts = 0;         //!< model objects matching no true object, summed likewise
  int awaiting_look = 0;  //!< of those, for a token off the table the model could not yet have noticed
  int switches = 0;
  int wrongly_gone = 0;
  int renewed = 0;
  int right = 0;          //!< commands right by the truth
  int out_of_reach = 0;   //!< commands on a target beyond the arm, where it truly was
  int struck_user = 0;    //!< commands during which the robot moved into the user's hand
  int user_struck_ticks = 0;  //!< the ticks it did, summed
  int touched_by_user = 0;    //!< commands during which the user's hand ran into the robot, and no more
  int user_touch_ticks = 0;   //!< ticks the robot and the user's hand touched at all, summed
  int placed = 0;         //!< puts relative to other objects the truth judged where they left the object
  int placement_kept = 0; //!< of those, lying where the placement says
  int placement_refused = 0;  //!< puts relative to others refused for want of a spot (cannot_place)
  double placement_median = 0.0, placement_p95 = 0.0;  //!< m, the placements' own error
  double belief_median = 0.0, belief_p95 = 0.0;  //!< m
  double held_max = 0.0;                          //!< m
  double episode_seconds_per_command = 0.0;      //!< the procedure's own time: wall time at real-time pace
  double wall_seconds_per_command = 0.0;         //!< in lock-step, flat out
  std::vector<std::string> wrong;  //!< one line per command that was not right
  int pushed_off = 0;              //!< tokens that left the table
  int noticed = 0;                 //!< of those, judged gone within kNoticeSeconds of the robot's next look there
  std::vector<std::string> notices;  //!< one line per token that left the table
};

SoakSummary Summarize(const std::vector<SoakRun>& runs);

//! The measures as a Markdown table, then the commands that were not right.
std::string FormatSummary(const SoakSummary& summary);

}  // namespace simrip
