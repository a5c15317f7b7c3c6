add_library(simrip_control
  min_jerk.cpp
  arm_controller.cpp
  gesture.cpp
  grip_room.cpp
  hand_watch.cpp
  head_room.cpp
  procedure.cpp
  procedures.cpp
  skills_room.cpp
)
target_include_directories(simrip_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_control PUBLIC simrip_robot)
