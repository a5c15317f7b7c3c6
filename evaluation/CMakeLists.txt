# SimRip — simrip_evaluation: the mental model measured against the truth, for tests, soaks and
# benchmarks only. Reads truth files (the only reader besides the plant that writes them),
# matches true objects to model objects one to one, decides what the camera could see and
# scores robot commands by the truth's contacts, with a wide search for the arm's reach.
add_library(simrip_evaluation
  truth_file.cpp
  matching.cpp
  visibility.cpp
  command_score.cpp
  reach.cpp
)
target_include_directories(simrip_evaluation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_evaluation PUBLIC simrip_control simrip_database simrip_plant simrip_render simrip_robot simrip_sensing)
