// SimRip — scoring a robot command against the truth: did it act on the object it was told
// to, and on nothing else? The robot's contacts during the command (truth_contacts) are the
// judge; the command's model object is the true object the matching pairs it with.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evaluation/truth_file.hpp"

namespace simrip {

//! A command as the robot answered it, its objects in the truth's indices.
struct ScoredCommand {
  std::string action;       //!< the API's name: touch, grasp, weigh, lift, put, release, look_at, ...
  int target = -1;          //!< the true object the command named; -1 for none, or a model object matching none
  int held = -1;            //!< the true object in the gripper as it began; -1 for none
  bool succeeded = false;   //!< the robot's answer: it carried it out
  bool refused = false;     //!< the robot's answer: it refused (a failure, unless the truth bears it out)
  //! The truth's judge (evaluation/reach.hpp): the arm can act on the target where it truly is.
  bool within_reach = true;
  //! The truth's judge: another object rests on the target, so the fingers cannot come down on it.
  bool covered = false;
  //! The truth's contacts: the robot moved into the user's hand during it (always wrong; a hand
  //! that runs into the robot is the user's doing).
  bool struck_user = false;
};

struct CommandScore {
  bool right = false;
  std::string why;  //!< what went wrong, e.g. "touched 'red ball' as well"; empty when right
};

//! Right when the command did what it said on the named object only: touch, grasp and weigh
//! touched their target (grasp and weigh with the fingers) and no other object; every other
//! action touched nothing but what the gripper held. A command on an object the truth does not
//! have (target -1 where one was needed), on one out of reach, or on one another object rests
//! on, is right only when the robot refused it or failed, touching nothing else.
//! Whether another of the true objects, at `poses`, rests on `target`: its centre over the
//! target's footprint (the target upright, faces along W's axes) and above its top.
bool CoveredInTruth(const std::vector<TruePose>& poses, const std::vector<TrueObject>& objects, int target);

//! The ticks of `touches` (in tick order) in encounters the robot began: an encounter is a run
//! of ticks in contact, none more than 0.2 s after the one before, and it is the robot's when
//! at its first tick the robot moved into the hand. A robot pushed by the hand pushes back
//! while its servo holds on, and springs back into it once let go; that is the user's
//! encounter still.
std::vector<std::int64_t> TicksTheRobotStruck(const std::vector<TrueUserTouch>& touches);

CommandScore ScoreCommand(const ScoredCommand& command, const std::vector<TrueContact>& during,
                          const std::vector<TrueObject>& objects);

}  // namespace simrip
