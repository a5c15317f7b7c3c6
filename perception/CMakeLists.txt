# SimRip — perception coupled to the mental model: the vision pipeline on a frame, the 3-D
# Objecter's decisions as observations, the head's pose from the sensed joint angles.
# Never links plant/: the same code serves a real robot's ingested frames.
add_library(simrip_perception
  colour_names.cpp
  vision.cpp
  hand_motion.cpp
  cover.cpp
  objecter_3d.cpp
  perception.cpp
)
target_include_directories(simrip_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_perception PUBLIC simrip_sensing simrip_world simrip_robot)
