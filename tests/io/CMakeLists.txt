# vseeds_io_tests: the volume loader suite. It has its own CMakeLists because the round-trip
# fixtures are written with the format libraries' own writers (teem, nifticlib, GDCM, OIIO).
file(GLOB _io_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*_helpers.cpp)
# big_*_test.cpp: volumes of hundreds of MB, in their own binary with the CTest label "big" so
# that sanitizer runs (scripts/sanitize.sh) can leave them out.
list(FILTER _io_test_sources EXCLUDE REGEX "/big_[^/]*_test\\.cpp$")
file(GLOB _io_big_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/big_*_test.cpp)
add_executable(vseeds_io_tests ${_io_test_sources})
target_include_directories(vseeds_io_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vseeds_io_tests PRIVATE vseeds_core vseeds_volume_libs vseeds_warnings GTest::gtest_main)
# Where tests/io/fetch_real_data.sh puts the real NIfTI unless VSEEDS_REAL_DATA_DIR says otherwise.
set(VSEEDS_REAL_DATA_DIR "${CMAKE_BINARY_DIR}/real-data" CACHE PATH
    "Folder tests/io/fetch_real_data.sh downloads real volumes into")
target_compile_definitions(vseeds_io_tests PRIVATE
  VSEEDS_SHARED_DATA="${VSEEDS_SHARED_DATA}"
  VSEEDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VSEEDS_BINARY_DIR="${PROJECT_BINARY_DIR}"
  VSEEDS_REAL_DATA_DIR="${VSEEDS_REAL_DATA_DIR}")
gtest_discover_tests(vseeds_io_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS io)

add_executable(vseeds_io_big_tests ${_io_big_test_sources} ${CMAKE_CURRENT_SOURCE_DIR}/io_test_helpers.cpp)
target_include_directories(vseeds_io_big_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vseeds_io_big_tests PRIVATE vseeds_core vseeds_volume_libs vseeds_warnings GTest::gtest_main)
gtest_discover_tests(vseeds_io_big_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "io;big")
