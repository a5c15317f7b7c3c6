cmake_minimum_required(VERSION 3.25)
project(simrip VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# The sanitizer build (scripts/test, its own build directory, clang): every library and test
# carries AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage hooks, so one
# build runs the tests under the sanitizers and feeds the fuzz targets that tests/fuzz adds.
option(SIMRIP_FUZZ "Build with ASan, UBSan and libFuzzer, and the fuzz targets (clang)" OFF)
if(SIMRIP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SIMRIP_FUZZ needs clang for libFuzzer: configure with CXX=clang++-16")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # libstdc++ 12 offers std::expected only when __cpp_concepts announces all of C++20's
  # concepts; clang 16 implements them (P0848) but announces that only from clang 19.
  if(CMAKE_CXX_COMPILER_VERSION VERSION_LESS 19)
    add_compile_options(-D__cpp_concepts=202002L -Wno-macro-redefined)
  endif()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(SQLite3 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# Debian splits OpenCV by module, and only libopencv-dev (some 200 packages with Qt and VTK)
# ships OpenCVConfig.cmake; the few modules SimRip uses are found one by one instead.
# imgcodecs decodes ingested PNG/JPEG frames; objdetect runs opencv-data's Haar face cascade;
# calib3d undistorts a calibrated real camera's frames (initUndistortRectifyMap).
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs objdetect calib3d)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  add_library(opencv_${module} UNKNOWN IMPORTED)
  set_target_properties(opencv_${module} PROPERTIES
    IMPORTED_LOCATION ${OPENCV_${module}_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${OPENCV_INCLUDE_DIR})
endforeach()
# The stock frontal face cascade (opencv-data), the default of sensing's FaceDetector.
find_file(SIMRIP_FACE_CASCADE haarcascade_frontalface_default.xml
  PATHS /usr/share/opencv4/haarcascades /usr/share/opencv/haarcascades REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

add_subdirectory(render)
add_subdirectory(sensing)
add_subdirectory(robot)
add_subdirectory(world)
add_subdirectory(scripted)
add_subdirectory(perception)
add_subdirectory(database)
add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(schema)
add_subdirectory(query)
add_subdirectory(recorder)
add_subdirectory(ports)
add_subdirectory(tabletop)
add_subdirectory(evaluation)
add_subdirectory(web)
add_subdirectory(server)
add_subdirectory(soak)
add_subdirectory(analysis)
add_subdirectory(clients/language)
add_subdirectory(app)

enable_testing()
include(GoogleTest)
add_subdirectory(tests)
add_subdirectory(bench)
