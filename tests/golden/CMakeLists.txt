# vseeds_golden_tests: each case of cases.json rendered by the vseeds-render executable and compared with expected/.
# It links no part of vseeds_core: the goldens judge the program as users run it, so moving
# core files around cannot change what the test itself does.
add_executable(vseeds_golden_tests golden_test.cpp)
target_link_libraries(vseeds_golden_tests PRIVATE vseeds_warnings nlohmann_json::nlohmann_json
                      OpenImageIO::OpenImageIO GTest::gtest_main)
target_compile_definitions(vseeds_golden_tests PRIVATE
  VSEEDS_RENDER="$<TARGET_FILE:vseeds-render>"
  VSEEDS_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VSEEDS_SHARED_DATA="${VSEEDS_SHARED_DATA}")
# The test runs the renderer, so building the test must build the renderer too.
add_dependencies(vseeds_golden_tests vseeds-render)
gtest_discover_tests(vseeds_golden_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS golden TIMEOUT 120)
