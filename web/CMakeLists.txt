# SimRip — simrip_web: the inspector page's static files (web/*.html, *.js, *.css), compiled into
# the server so the page works from the binary alone, with no network and no install step.
file(GLOB SIMRIP_WEB_FILES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.html ${CMAKE_CURRENT_SOURCE_DIR}/*.js ${CMAKE_CURRENT_SOURCE_DIR}/*.css)
list(SORT SIMRIP_WEB_FILES)
set(SIMRIP_WEB_ENTRIES "")
foreach(file IN LISTS SIMRIP_WEB_FILES)
  get_filename_component(name "${file}" NAME)
  get_filename_component(extension "${file}" LAST_EXT)
  if(extension STREQUAL ".html")
    set(type "text/html; charset=utf-8")
  elseif(extension STREQUAL ".js")
    set(type "text/javascript; charset=utf-8")
  else()
    set(type "text/css; charset=utf-8")
  endif()
  file(READ "${file}" text)
  string(FIND "${text}" ")simrip_web" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "web/${name} contains the raw-string delimiter )simrip_web")
  endif()
  # An edited file re-runs the configure step, so the server never keeps an old page.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  string(APPEND SIMRIP_WEB_ENTRIES "    {\"${name}\", \"${type}\", R\"simrip_web(${text})simrip_web\"},\n")
endforeach()
configure_file(web_assets.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp" @ONLY)

add_library(simrip_web "${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp")
target_include_directories(simrip_web PUBLIC ${PROJECT_SOURCE_DIR})
