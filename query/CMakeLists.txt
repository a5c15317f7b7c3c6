add_library(simrip_query
  episode_clock.cpp
  object_views.cpp
  state_reconstructor.cpp
  episode_queries.cpp
)
target_link_libraries(simrip_query PUBLIC simrip_world simrip_schema)
