# SimRip — perception on camera images: colour models, regions, features, the 2-D Objecter,
# table-plane projection, the user's head from skin colour and from the Haar face cascade.
# Never links plant/: sensing must work on a real robot's frames.
add_library(simrip_sensing
  lab.cpp
  background_colours.cpp
  exposure.cpp
  regions.cpp
  region_features.cpp
  colour_models.cpp
  colour_split.cpp
  table_projection.cpp
  assignment.cpp
  objecter_2d.cpp
  user_head.cpp
  face_detector.cpp
  frame_decode.cpp
)
target_include_directories(simrip_sensing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_sensing PUBLIC simrip_render Eigen3::Eigen opencv_core opencv_imgproc opencv_objdetect opencv_imgcodecs)
target_compile_definitions(simrip_sensing PRIVATE SIMRIP_FACE_CASCADE="${SIMRIP_FACE_CASCADE}")
