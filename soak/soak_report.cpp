#include "soak/soak_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "soak/quantile.hpp"

namespace simrip {
namespace {

std::string Line(const char* format, double a, double b = 0.0) {
  char text[256];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

std::string Seconds(std::int64_t tick) { return tick < 0 ? "never" : Line("t=%.2f s", static_cast<double>(tick) / 100.0); }

//! Whether the model judged `off` gone by kNoticeSeconds after the robot's look there (or before it).
bool Noticed(const PushedOff& off) {
  return off.gone_tick >= 0 && off.look_tick >= 0 && off.gone_tick - off.look_tick <= std::llround(kNoticeSeconds * 100.0);
}

std::string NoticeLine(const SoakRun& run, const PushedOff& off) {
  return "seed " + std::to_string(run.seed) + ": true object " + std::to_string(off.object) + " off the table at " +
         Seconds(off.off_tick) + (off.model_id.empty() ? ", the model had no object for it"
                                                       : ", model object " + off.model_id + "; the robot looked there at " +
                                                             Seconds(off.look_tick) + ", judged gone at " +
                                                             Seconds(off.gone_tick)) +
         (Noticed(off) ? "" : " (late or never)");
}

}  // namespace

SoakSummary Summarize(const std::vector<SoakRun>& runs) {
  SoakSummary summary;
  std::vector<double> belief, held, placement;
  double episode = 0.0, wall = 0.0;
  for (const SoakRun& run : runs) {
    ++summary.runs;
    belief.insert(belief.end(), run.belief_errors.begin(), run.belief_errors.end());
    held.insert(held.end(), run.held_errors.begin(), run.held_errors.end());
    for (const PushedOff& off : run.pushed_off) {
      ++summary.pushed_off;
      if (Noticed(off)) ++summary.noticed;
      summary.notices.push_back(NoticeLine(run, off));
    }
    for (std::size_t i = 0; i < run.commands.size(); ++i) {
      const CommandRecord& c = run.commands[i];
      ++summary.commands;
      summary.on_table += c.on_table;
      summary.matched += c.matched;
      summary.ghosts += c.ghosts;
      summary.awaiting_look += c.awaiting_look;
      summary.switches += c.switches;
      summary.wrongly_gone += c.wrongly_gone;
      summary.renewed += c.renewed;
      episode += c.episode_seconds;
      wall += c.wall_seconds;
      summary.out_of_reach += c.out_of_reach;
      summary.struck_user += c.user_struck_ticks > 0;
      summary.user_struck_ticks += c.user_struck_ticks;
      summary.touched_by_user += c.user_touch_ticks > 0 && c.user_struck_ticks == 0;
      summary.user_touch_ticks += c.user_touch_ticks;
      summary.placed += c.set_down;
      summary.placement_kept += c.placement_kept;
      summary.placement_refused += !c.placement.empty() && c.answer == "cannot_place";
      if (c.set_down) placement.push_back(c.placement_error);
      if (c.right) {
        ++summary.right;
      } else {
        summary.wrong.push_back("seed " + std::to_string(run.seed) + " #" + std::to_string(i + 1) + " " + c.body + " -> " +
                                c.answer + (c.reason.empty() ? "" : " (" + c.reason + ")") + ": " + c.why);
      }
    }
  }
  summary.placement_median = Quantile(placement, 0.5);
  summary.placement_p95 = Quantile(placement, 0.95);
  summary.belief_median = Quantile(belief, 0.5);
  summary.belief_p95 = Quantile(belief, 0.95);
  summary.held_max = held.empty() ? 0.0 : *std::max_element(held.begin(), held.end());
  if (summary.commands > 0) {
    summary.episode_seconds_per_command = episode / summary.commands;
    summary.wall_seconds_per_command = wall / summary.commands;
  }
  return summary;
}

std::string FormatSummary(const SoakSummary& s) {
  const double matched = s.on_table > 0 ? 100.0 * s.matched / s.on_table : 100.0;
  const double right = s.commands > 0 ? 100.0 * s.right / s.commands : 100.0;
  std::string text = "| measure | value |\n|---|---|\n";
  text += Line("| runs x commands | %.0f x %.0f |\n", s.runs, s.runs > 0 ? static_cast<double>(s.commands) / s.runs : 0.0);
  text += Line("| true objects on the table matched one to one within 3 cm, at every command's end | %.1f%% |\n", matched);
  text += Line("| model objects matching no true object (summed over command ends) | %.0f |\n", s.ghosts);
  text += Line("| of those, for a token off the table before the robot looked there (+2 s), judged below | %.0f |\n",
               s.awaiting_look);
  text += Line("| identity switches | %.0f |\n", s.switches);
  text += Line("| objects judged gone while still on the table, the model left with none for them | %.0f |\n", s.wrongly_gone);
  text += Line("| objects judged gone while still on the table, a newer model object already standing for them | %.0f |\n", s.renewed);
  text += Line("| commands right by the truth (named object only) | %.1f%% |\n", right);
  text += Line("| of all commands, on an object out of the arm's reach (right when failed or refused) | %.0f |\n",
               s.out_of_reach);
  text += Line("| commands during which the robot moved into the user's hand (ticks) | %.0f (%.0f) |\n", s.struck_user,
               s.user_struck_ticks);
  text += Line("| commands during which only the user's hand ran into the robot (ticks of contact in all) | %.0f (%.0f) |\n",
               s.touched_by_user, s.user_touch_ticks);
  text += Line("| puts relative to other objects set down where the placement says (docs/PLACEMENT.md) | %.0f of %.0f |\n",
               s.placement_kept, s.placed);
  text += Line("| their placement error: median / p95 | %.1f / %.1f mm |\n", s.placement_median * 1000, s.placement_p95 * 1000);
  text += Line("| puts relative to other objects refused for want of a spot (cannot_place; counted right) | %.0f |\n",
               s.placement_refused);
  text += Line("| belief error, every object in view: median / p95 | %.1f / %.1f cm |\n", s.belief_median * 100, s.belief_p95 * 100);
  text += Line("| held object, model vs truth, worst | %.1f cm |\n", s.held_max * 100);
  text += Line("| per command: episode time (= wall time at real-time pace) / lock-step wall time | %.2f s / %.2f s |\n",
               s.episode_seconds_per_command, s.wall_seconds_per_command);
  text += Line("| tokens that left the table, judged gone within 2 s of the robot's next look there | %.0f of %.0f |\n",
               s.noticed, s.pushed_off);
  for (const std::string& line : s.notices) text += "- " + line + "\n";
  for (const std::string& line : s.wrong) text += "- " + line + "\n";
  return text;
}

}  // namespace simrip
