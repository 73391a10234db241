# vseeds_labels_tests: the label map suite. It has its own CMakeLists because its fixtures are
# written with teem and nifticlib through the loader tests' writers (tests/io's helpers).
file(GLOB _labels_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*_helpers.cpp)
set(_io_helpers ${PROJECT_SOURCE_DIR}/tests/io/io_test_helpers.cpp
    ${PROJECT_SOURCE_DIR}/tests/io/oriented_fixture_helpers.cpp
    ${PROJECT_SOURCE_DIR}/tests/io/dicom_slice_writer_helpers.cpp)
add_executable(vseeds_labels_tests ${_labels_test_sources} ${_io_helpers})
target_include_directories(vseeds_labels_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/tests/io)
target_link_libraries(vseeds_labels_tests PRIVATE vseeds_core vseeds_volume_libs vseeds_warnings GTest::gtest_main)
# Where tests/labels/fetch_atlas_data.sh puts mricron-data's template and atlas (the same cache
# folder as tests/io's real data).
set(VSEEDS_REAL_DATA_DIR "${CMAKE_BINARY_DIR}/real-data" CACHE PATH
    "Folder tests/io/fetch_real_data.sh downloads real volumes into")
target_compile_definitions(vseeds_labels_tests PRIVATE
  VSEEDS_REAL_DATA_DIR="${VSEEDS_REAL_DATA_DIR}"
  VSEEDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(vseeds_labels_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS labels)
