# The explorer's RemoteWorker (ui/remote) against a vseeds-server subprocess, compared with the
# local RenderWorker on the same requests. Reuses the server tests' subprocess and the explorer
# session tests' mailbox helpers.
add_executable(vseeds_remote_tests remote_worker_test.cpp remote_questions_test.cpp remote_link_test.cpp
  remote_voxels_test.cpp remote_files_test.cpp
  remote_test_helpers.cpp
  ${PROJECT_SOURCE_DIR}/tests/server/server_test_helpers.cpp
  ${PROJECT_SOURCE_DIR}/tests/explorer_session/worker_test_helpers.cpp)
target_link_libraries(vseeds_remote_tests PRIVATE vseeds_remote vseeds_server_process vseeds_warnings GTest::gtest_main)
target_include_directories(vseeds_remote_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/server
                           ${PROJECT_SOURCE_DIR}/tests/explorer_session)
add_dependencies(vseeds_remote_tests vseeds-server)
target_compile_definitions(vseeds_remote_tests PRIVATE VSEEDS_SERVER_BINARY="$<TARGET_FILE:vseeds-server>")
gtest_discover_tests(vseeds_remote_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS server TIMEOUT 180)
