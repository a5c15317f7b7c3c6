// SimRip tests — utterances over a scripted scene, each with what it must pick out, plan or
// answer, named by the plant's truth (the scene's names, never the model's ids), and for
// what the robot does, a check of the plant's truth afterwards.
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "clients/language/api_client.hpp"
#include "clients/language/conversation.hpp"
#include "tests/clients/language/tabletop_demo.hpp"
#include "tests/clients/language/truth_names.hpp"

namespace simrip::language_testing {

using language::Reply;
using Status = language::Reply::Status;

//! A running scene, the client talking to it, and the truth's names for the model's ids.
struct SceneUnderTest {
  SceneUnderTest(const std::vector<std::string>& scenario_args, double settled)
      : demo(scenario_args, settled), api(demo.url()), names(demo, api) {}
  TabletopDemo demo;
  language::ApiClient api;
  TruthNames names;
};

struct UtteranceCase {
  UtteranceCase(std::string utterance, Status status, std::vector<std::string> about, std::string says = {},
                bool any_order = false, std::function<void(SceneUnderTest&, const Reply&)> truth = {})
      : utterance(std::move(utterance)), status(status), about(std::move(about)), says(std::move(says)),
        any_order(any_order), truth(std::move(truth)) {}
  //! A command on any one of `candidates` ("touch a blue block": whichever the model names first).
  static UtteranceCase OneOf(std::string utterance, Status status, std::vector<std::string> candidates) {
    UtteranceCase c(std::move(utterance), status, std::move(candidates));
    c.one_of = true;
    return c;
  }
  std::string utterance;
  Status status;
  //! The true names the reply is about, in order: for commands the objects the plan acts on
  //! (each once), for questions the answer's referents. Empty: the reply is about nothing.
  std::vector<std::string> about;
  std::string says;  //!< a part of the English answer ("" for no check)
  bool any_order = false;  //!< `about` as a set ("all the balls")
  bool one_of = false;     //!< the reply is about exactly one of `about`
  //! A further check, against the plant's truth after the robot acted.
  std::function<void(SceneUnderTest&, const Reply&)> truth;
};

//! The true names a reply is about, as UtteranceCase::about counts them.
inline std::vector<std::string> AboutOf(const SceneUnderTest& scene, const Reply& reply) {
  if (reply.json.contains("plan")) return scene.names.Of(reply.json["plan"]);
  if (reply.json.contains("referents") && reply.json["referents"].is_array() &&
      (reply.json["referents"].empty() || reply.json["referents"][0].is_string())) {
    return scene.names.OfIds(reply.json["referents"]);
  }
  return {};
}

//! Says each case in turn in one conversation and checks its reply.
inline void RunCases(SceneUnderTest& scene, language::Conversation& conversation, const std::vector<UtteranceCase>& cases) {
  for (const UtteranceCase& c : cases) {
    SCOPED_TRACE("\"" + c.utterance + "\"");
    const Reply reply = conversation.Say(c.utterance);
    EXPECT_EQ(language::StatusName(reply.status), language::StatusName(c.status)) << reply.english << "\n" << reply.json.dump();
    std::vector<std::string> about = AboutOf(scene, reply), expected = c.about;
    if (c.any_order) {
      std::sort(about.begin(), about.end());
      std::sort(expected.begin(), expected.end());
    }
    if (c.one_of) {
      EXPECT_EQ(about.size(), 1u) << reply.english;
      EXPECT_TRUE(about.size() == 1 && std::ranges::find(expected, about[0]) != expected.end()) << reply.english;
    } else {
      EXPECT_EQ(about, expected) << reply.english << "\n" << reply.json.dump();
    }
    if (!c.says.empty()) {
      EXPECT_NE(reply.english.find(c.says), std::string::npos) << reply.english;
    }
    if (c.truth) c.truth(scene, reply);
  }
}

}  // namespace simrip::language_testing
