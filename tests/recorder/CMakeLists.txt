set(SIMRIP_TEST_LIBS simrip_recorder simrip_tabletop simrip_query SQLite::SQLite3)
simrip_test(simrip_recorder_tests
  recorder_test.cpp
  crash_safety_test.cpp
  ingest_source_test.cpp
  camera_calibration_test.cpp
)
target_link_libraries(simrip_recorder_tests PRIVATE opencv_calib3d)
add_dependencies(simrip_recorder_tests simrip)
target_compile_definitions(simrip_recorder_tests PRIVATE SIMRIP_EXECUTABLE="$<TARGET_FILE:simrip>")
