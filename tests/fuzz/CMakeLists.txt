# SimRip — libFuzzer targets (clang; the top-level option SIMRIP_FUZZ instruments every library).
# scripts/test runs simrip_handler_fuzz for a bounded time over the seed corpus in corpus/, with
# the API's tokens in handler.dict.
add_executable(simrip_handler_fuzz handler_fuzz.cpp ${PROJECT_SOURCE_DIR}/tests/server/fake_query_service.cpp)
target_link_libraries(simrip_handler_fuzz PRIVATE simrip_server)
target_link_options(simrip_handler_fuzz PRIVATE -fsanitize=fuzzer)

# simrip_parser_fuzz: the language client's parser over arbitrary utterances (parser.dict).
add_executable(simrip_parser_fuzz parser_fuzz.cpp)
target_link_libraries(simrip_parser_fuzz PRIVATE simrip_language)
target_link_options(simrip_parser_fuzz PRIVATE -fsanitize=fuzzer)
