# SimRip — tests that keep the tree's structure honest: every folder includes and links only
# the layers docs/ARCHITECTURE.md allows it, and nothing cites a document outside the repository.
set(SIMRIP_TEST_LIBS)
simrip_test(simrip_structure_tests
  source_tree.cpp
  layers_test.cpp
  citations_test.cpp
)
target_include_directories(simrip_structure_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(simrip_structure_tests PRIVATE SIMRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# No product function over 80 lines (scripts/long_functions reads the tree as text).
find_package(Python3 3.11 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME NoProductFunctionOver80Lines
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/long_functions --over 80)
endif()
