# SimRip — simrip_recorder: steps the mental model and stores every tick, and ingests a real
# robot's frames. Links neither the plant nor the controller: this is the real-robot path.
add_library(simrip_recorder
  recorder.cpp
  episode_meta.cpp
  ingest_source.cpp
  camera_calibration.cpp
)
target_link_libraries(simrip_recorder PUBLIC simrip_world simrip_perception simrip_schema PRIVATE opencv_calib3d)
target_compile_definitions(simrip_recorder PRIVATE SIMRIP_VERSION="${PROJECT_VERSION}")
