# UI smoke tests: the real vseeds binary under Xvfb, driven by replayed input (ui/replay.h),
# checked through its state dump and screenshots. Built only with the explorer.
if(NOT TARGET vseeds)
  return()
endif()
find_program(VSEEDS_XVFB_RUN xvfb-run)
if(NOT VSEEDS_XVFB_RUN)
  message(WARNING "xvfb-run not found (package xvfb): the explorer's UI tests are not built")
  return()
endif()
add_executable(vseeds_ui_tests ui_test.cpp explorer_edits_test.cpp file_browser_test.cpp views_ui_test.cpp
               input_quit_test.cpp status_line_test.cpp maps_ui_test.cpp cut_ui_test.cpp volume_facts_ui_test.cpp
               labels_ui_test.cpp ui_test_helpers.cpp dicom_fixture.cpp ../io/dicom_slice_writer_helpers.cpp)
target_sources(vseeds_ui_tests PRIVATE seed_maps_ui_test.cpp)
# The explorer over a connection: a vseeds-server subprocess, as the server's tests start it.
target_sources(vseeds_ui_tests PRIVATE remote_ui_test.cpp remote_session_ui_test.cpp remote_faults_ui_test.cpp
               remote_ui_helpers.cpp)
target_include_directories(vseeds_ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../server)
target_compile_definitions(vseeds_ui_tests PRIVATE VSEEDS_SERVER_BINARY="$<TARGET_FILE:vseeds-server>")
# vseeds-render makes the picture a session saved while connected should show.
target_compile_definitions(vseeds_ui_tests PRIVATE VSEEDS_RENDER_BINARY="$<TARGET_FILE:vseeds-render>")
add_dependencies(vseeds_ui_tests vseeds-server vseeds-render)
target_link_libraries(vseeds_ui_tests PRIVATE vseeds_core vseeds_volume_libs vseeds_remote vseeds_server_process vseeds_warnings GTest::gtest_main)
target_include_directories(vseeds_ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(vseeds_ui_tests PRIVATE
  VSEEDS_EXPLORER="$<TARGET_FILE:vseeds>" VSEEDS_XVFB_RUN="${VSEEDS_XVFB_RUN}"
  VSEEDS_UI_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(vseeds_ui_tests vseeds)
# One X server at a time: xvfb-run -a can hand two simultaneous starts the same display.
gtest_discover_tests(vseeds_ui_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ui RESOURCE_LOCK xvfb TIMEOUT 120)
