# SimRip — tests of the software renderer: ray tests, camera model, input checks, render loop.
set(SIMRIP_TEST_LIBS simrip_render)
simrip_test(simrip_render_tests
  drawing_test.cpp
  camera_test.cpp
  check_test.cpp
  intersect_test.cpp
  screen_rect_test.cpp
  render_test.cpp
  shadow_test.cpp
  highlight_test.cpp
)
