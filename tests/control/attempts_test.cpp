// SimRip — Attempts: a phase that runs tries of phases in turn until one goes through.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "control/procedure.hpp"

namespace simrip {
namespace {

//! A phase that logs its start and, after `ticks` ticks, ends as `ends` says.
Phase Scripted(const std::string& name, int ticks, PhaseResult ends, std::vector<std::string>& log,
               std::string start_failure = {}) {
  return {name,
          [name, &log, start_failure] {
            log.push_back(name);
            return start_failure;
          },
          [ticks, ends](const Proprioception&, double t) {
            return t + 1e-9 >= ticks * kControlPeriodSeconds ? ends : PhaseResult::Continue();
          }};
}

//! Starts `phase` and ticks it until it ends; the result and the ticks it took.
std::pair<PhaseResult, int> RunToEnd(Phase& phase) {
  const std::string failure = phase.start();
  if (!failure.empty()) return {PhaseResult::Fail(failure), 0};
  for (int tick = 0; tick < 1000; ++tick) {
    const PhaseResult r = phase.tick(Proprioception{}, tick * kControlPeriodSeconds);
    if (r.kind != PhaseResult::kContinue) return {r, tick + 1};
  }
  return {PhaseResult::Continue(), 1000};
}

TEST(AttemptsTest, AFirstTryThatGoesThroughIsTheOnlyOne) {
  std::vector<std::string> log;
  Phase phase = Attempts("descend", {{Scripted("a", 3, PhaseResult::Next(), log), Scripted("b", 2, PhaseResult::Next(), log)},
                                     {Scripted("c", 1, PhaseResult::Next(), log)}});
  const auto [result, ticks] = RunToEnd(phase);
  EXPECT_EQ(result.kind, PhaseResult::kNext);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(ticks, 3 + 2 + 1) << "each inner phase counts its own time from its start";
}

TEST(AttemptsTest, AFailedTryGivesWayToTheNextFromItsFirstPhase) {
  std::vector<std::string> log;
  Phase phase = Attempts("descend", {{Scripted("a", 2, PhaseResult::Next(), log), Scripted("b", 2, PhaseResult::Fail("blocked"), log)},
                                     {Scripted("c", 1, PhaseResult::Next(), log), Scripted("d", 1, PhaseResult::Next(), log)}});
  const auto [result, ticks] = RunToEnd(phase);
  EXPECT_EQ(result.kind, PhaseResult::kNext);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b", "c", "d"}));
}

TEST(AttemptsTest, WhenEveryTryFailsTheLastOnesFailureIsTold) {
  std::vector<std::string> log;
  Phase phase = Attempts("descend", {{Scripted("a", 1, PhaseResult::Fail("blocked"), log)},
                                     {Scripted("b", 1, PhaseResult::Next(), log), Scripted("c", 1, PhaseResult::Fail("stuck"), log)}});
  const auto [result, ticks] = RunToEnd(phase);
  EXPECT_EQ(result.kind, PhaseResult::kFail);
  EXPECT_EQ(result.reason, "try 2 of 2: c: stuck");
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b", "c"}));
  // Run again, it starts over from the first try.
  log.clear();
  EXPECT_EQ(RunToEnd(phase).first.kind, PhaseResult::kFail);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b", "c"}));
}

TEST(AttemptsTest, APhaseThatCannotStartFailsItsTry) {
  std::vector<std::string> log;
  Phase phase = Attempts("descend", {{Scripted("a", 1, PhaseResult::Next(), log, "no solution")},
                                     {Scripted("b", 1, PhaseResult::Next(), log)}});
  EXPECT_EQ(RunToEnd(phase).first.kind, PhaseResult::kNext);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b"}));
  Phase hopeless = Attempts("descend", {{Scripted("a", 1, PhaseResult::Next(), log, "no solution")},
                                        {Scripted("b", 1, PhaseResult::Next(), log, "out of reach")}});
  const auto [result, ticks] = RunToEnd(hopeless);
  EXPECT_EQ(result.kind, PhaseResult::kFail);
  EXPECT_EQ(result.reason, "try 2 of 2: b: out of reach");
}

}  // namespace
}  // namespace simrip
