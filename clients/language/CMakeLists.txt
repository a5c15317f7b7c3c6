# SimRip — simrip_language: the language-grounding client. It parses what a person types,
# grounds it in what the server remembers and acts through the server; it reaches the server
# only over the HTTP API (api_client), so it links no library of the mental model.
add_library(simrip_language
  tokenizer.cpp
  lexicon.cpp
  parser.cpp
  parser_phrases.cpp
  parser_questions.cpp
  utterance_json.cpp
  api_client.cpp
  colour_regions.cpp
  memory.cpp
  phrases.cpp
  grounder.cpp
  planner.cpp
  executor.cpp
  step_words.cpp
  answers.cpp
  clarify.cpp
  conversation.cpp
)
target_include_directories(simrip_language PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_language PUBLIC nlohmann_json::nlohmann_json Boost::headers Threads::Threads)
