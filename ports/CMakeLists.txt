# SimRip — simrip_ports: the interfaces where the HTTP server hands work to the program that
# serves it (a robot command, a real robot's frame). Headers only, below both the server and
# the recorders that implement them.
add_library(simrip_ports INTERFACE)
target_include_directories(simrip_ports INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(simrip_ports INTERFACE simrip_world)
