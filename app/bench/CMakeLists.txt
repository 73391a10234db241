# vseeds-bench: the speed and accuracy harness (core/README.md, Accuracy and budgets); its CTest smoke run.
add_executable(vseeds-bench vseeds_bench.cpp bench_scenes.cpp bench_timing.cpp bench_paths.cpp bench_sweep.cpp
                            bench_vtk.cpp bench_report.cpp bench_plot.cpp bench_plan.cpp bench_memory.cpp bench_big.cpp
                            bench_child.cpp bench_mpi.cpp bench_remote.cpp)
# The remote case drives the explorer's workers (local and remote: GL-free libraries).
target_link_libraries(vseeds-bench PRIVATE vseeds_remote vseeds_explorer_core vseeds_core vseeds_warnings CLI11::CLI11)
add_dependencies(vseeds-bench vseeds-render vseeds-server)  # the big-volume and remote cases run them as children
# Its display stage uploads into a texture as the explorer does, where the explorer is built.
if(TARGET vseeds_ui)
  find_package(OpenGL REQUIRED)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  target_sources(vseeds-bench PRIVATE bench_display.cpp)
  target_link_libraries(vseeds-bench PRIVATE vseeds_ui PkgConfig::GLFW OpenGL::GL)
  target_compile_definitions(vseeds-bench PRIVATE GLFW_INCLUDE_NONE)
else()
  target_sources(vseeds-bench PRIVATE bench_no_display.cpp)
endif()
if(TARGET vseeds_server_mpi)
  set(VSEEDS_BENCH_SERVER_MPI true)
else()
  set(VSEEDS_BENCH_SERVER_MPI false)
endif()
target_compile_definitions(vseeds-bench PRIVATE
  VSEEDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VSEEDS_RENDER_EXE="$<TARGET_FILE:vseeds-render>"
  VSEEDS_SERVER_EXE="$<TARGET_FILE:vseeds-server>"
  VSEEDS_SERVER_MPI=${VSEEDS_BENCH_SERVER_MPI}
  VSEEDS_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VSEEDS_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")

if(BUILD_TESTING OR VSEEDS_BUILD_TESTS)
  # app/ is configured before the top level calls enable_testing(), so a test added here would
  # never reach a CTestTestfile; deferring the calls to the end of the top directory registers
  # the smoke test there, after testing is enabled.
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL
    add_test NAME vseeds_bench_smoke
             COMMAND vseeds-bench --quick --smoke --no-assets --out ${CMAKE_CURRENT_BINARY_DIR}/smoke-out)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL
    set_tests_properties vseeds_bench_smoke PROPERTIES TIMEOUT 120 LABELS bench)
  # The remote case's harness on a tiny scene, one process and two ranks: servers started and
  # stopped, the paths asserted, the report written (its figures are not checked).
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL
    add_test NAME vseeds_bench_remote_smoke
             COMMAND vseeds-bench --remote --remote-volume 32 --remote-image 64 --remote-edits 1
                     --out ${CMAKE_CURRENT_BINARY_DIR}/remote-smoke-out)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL
    set_tests_properties vseeds_bench_remote_smoke PROPERTIES TIMEOUT 180 LABELS "bench;server" PROCESSORS 2)
endif()
