# vseeds_io_tests: the volume loader suite. It has its own CMakeLists because the round-trip
# fixtures are written with the format libraries' own writers (teem, nifticlib, GDCM, OIIO).
file(GLOB _io_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*_helpers.cpp)
add_executable(vseeds_io_tests ${_io_test_sources})
find_library(VSEEDS_TEEM_LIBRARY teem REQUIRED)
find_path(VSEEDS_TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)
find_library(VSEEDS_NIFTI2_LIBRARY nifti2 REQUIRED)
find_path(VSEEDS_NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
set(GDCM_SKIP_USE_VTK ON)
find_package(GDCM REQUIRED)
target_include_directories(vseeds_io_tests SYSTEM PRIVATE ${VSEEDS_TEEM_INCLUDE_DIR} ${VSEEDS_NIFTI_INCLUDE_DIR} ${GDCM_INCLUDE_DIRS})
target_include_directories(vseeds_io_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vseeds_io_tests PRIVATE vseeds_core vseeds_warnings GTest::gtest_main
                      ${VSEEDS_TEEM_LIBRARY} ${VSEEDS_NIFTI2_LIBRARY} gdcmMSFF OpenImageIO::OpenImageIO ZLIB::ZLIB)
# Where tests/io/fetch_real_data.sh puts the real NIfTI unless VSEEDS_REAL_DATA_DIR says otherwise.
set(VSEEDS_REAL_DATA_DIR "${CMAKE_BINARY_DIR}/real-data" CACHE PATH
    "Folder tests/io/fetch_real_data.sh downloads real volumes into")
target_compile_definitions(vseeds_io_tests PRIVATE
  VSEEDS_SHARED_DATA="${VSEEDS_SHARED_DATA}"
  VSEEDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VSEEDS_BINARY_DIR="${PROJECT_BINARY_DIR}"
  VSEEDS_REAL_DATA_DIR="${VSEEDS_REAL_DATA_DIR}")
gtest_discover_tests(vseeds_io_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS io)
