# vseeds-server's tests: the server runs as a subprocess on port 0 and the tests speak to it
# through the client library (app/server/client.h).
add_executable(vseeds_server_tests server_process.cpp server_test_helpers.cpp server_render_test.cpp server_refusal_test.cpp
  server_query_test.cpp)
target_link_libraries(vseeds_server_tests PRIVATE vseeds_server vseeds_warnings GTest::gtest_main)
add_dependencies(vseeds_server_tests vseeds-server)
target_compile_definitions(vseeds_server_tests PRIVATE VSEEDS_SERVER_BINARY="$<TARGET_FILE:vseeds-server>")
gtest_discover_tests(vseeds_server_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS server TIMEOUT 120)
