# vseeds-server as a subprocess (server_process.*) and its ranks under mpirun (rank_process.*): linked by the server's tests, the data-parallel
# server tests, the remote worker's tests and vseeds_server_render.
add_library(vseeds_server_process STATIC server_process.cpp rank_process.cpp)
target_link_libraries(vseeds_server_process PUBLIC nlohmann_json::nlohmann_json GTest::gtest PRIVATE vseeds_warnings)
target_include_directories(vseeds_server_process PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(vseeds_server_process PRIVATE VSEEDS_SERVER_BINARY="$<TARGET_FILE:vseeds-server>"
  VSEEDS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(vseeds_server_process vseeds-server)

# vseeds-server's tests: the server runs as a subprocess on port 0 and the tests speak to it
# through the client library (app/server/client.h).
add_executable(vseeds_server_tests server_test_helpers.cpp server_render_test.cpp server_refusal_test.cpp
  server_query_test.cpp server_files_test.cpp server_idle_test.cpp server_timing_test.cpp
  server_priority_test.cpp)
target_link_libraries(vseeds_server_tests PRIVATE vseeds_server vseeds_server_process vseeds_warnings GTest::gtest_main)
target_compile_definitions(vseeds_server_tests PRIVATE VSEEDS_SERVER_BINARY="$<TARGET_FILE:vseeds-server>")
gtest_discover_tests(vseeds_server_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS server TIMEOUT 120)

# vseeds-render's command line served by vseeds-server (at VSEEDS_MPI_NP ranks under mpirun, or
# one process): the golden suite runs it in place of vseeds-render (tests/mpi, tests/golden).
add_executable(vseeds_server_render server_render.cpp)
target_link_libraries(vseeds_server_render PRIVATE vseeds_server vseeds_server_process vseeds_warnings CLI11::CLI11)
target_include_directories(vseeds_server_render PRIVATE ${PROJECT_SOURCE_DIR})
# Every golden case through the one-process server (tests/mpi runs them under mpirun at 1 to 4 ranks).
add_test(NAME server_golden COMMAND $<TARGET_FILE:vseeds_golden_tests>)
set_tests_properties(server_golden PROPERTIES LABELS server TIMEOUT 300
  ENVIRONMENT "VSEEDS_GOLDEN_RENDER=$<TARGET_FILE:vseeds_server_render>;VSEEDS_GOLDEN_SERVER=1")
add_dependencies(vseeds_golden_tests vseeds_server_render)
