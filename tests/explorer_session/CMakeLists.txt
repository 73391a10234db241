# The explorer's GL-free core (ui/session) without a window: the render worker's hand-off, seed
# edits, replay scripts. Its own CMakeLists.txt because it links vseeds_explorer_core, which
# the generic suites in tests/CMakeLists.txt do not.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*_helpers.cpp)
add_executable(vseeds_explorer_session_tests ${_sources})
target_link_libraries(vseeds_explorer_session_tests PRIVATE vseeds_explorer_core vseeds_warnings GTest::gtest_main)
target_include_directories(vseeds_explorer_session_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
gtest_discover_tests(vseeds_explorer_session_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS explorer_session)
