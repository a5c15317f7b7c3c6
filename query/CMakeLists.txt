add_library(simrip_query
  episode_clock.cpp
  object_views.cpp
  state_reconstructor.cpp
  episode_queries.cpp
  viewer.cpp
  relations.cpp
  mental_drawing.cpp
  what_if.cpp
  episode_catalog.cpp
  episode_library.cpp
  episode_folder.cpp
)
target_link_libraries(simrip_query PUBLIC simrip_world simrip_schema simrip_render simrip_robot opencv_imgcodecs)
