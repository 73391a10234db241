# Test suites: every folder tests/NAME/ holding *_test.cpp becomes one GoogleTest binary,
# vseeds_NAME_tests, registered with CTest. Folders with their own CMakeLists.txt add themselves.
find_package(GTest REQUIRED)
include(GoogleTest)

set(VSEEDS_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of real volumes (tests that need it skip where it is absent)")

file(GLOB _suites LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir IN LISTS _suites)
  if(NOT IS_DIRECTORY ${_dir})
    continue()
  endif()
  get_filename_component(_name ${_dir} NAME)
  if(EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
    continue()
  endif()
  file(GLOB _sources CONFIGURE_DEPENDS ${_dir}/*_test.cpp ${_dir}/*_helpers.cpp)
  if(NOT _sources)
    continue()
  endif()
  set(_target vseeds_${_name}_tests)
  add_executable(${_target} ${_sources})
  target_link_libraries(${_target} PRIVATE vseeds_core vseeds_warnings GTest::gtest_main)
  target_include_directories(${_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${_target} PRIVATE
    VSEEDS_SHARED_DATA="${VSEEDS_SHARED_DATA}"
    VSEEDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VSEEDS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${_name})
endforeach()

# core/ must know nothing of the UI: no UI header may be included anywhere under it.
add_test(NAME core_includes_no_ui_headers
         COMMAND sh -c "! grep -rnE '#include *[<\"](GLFW|imgui|GL/|glad|backends/)' core/"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
