# SimRip — software renderer: plain-value drawings through a pinhole camera into cv::Mat images.
add_library(simrip_render
  drawing.cpp
  camera.cpp
  check.cpp
  screen_rect.cpp
  render.cpp
  shadow_map.cpp
  shadow_reach.cpp
)
target_include_directories(simrip_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_render PUBLIC Eigen3::Eigen opencv_core PRIVATE opencv_imgproc)
