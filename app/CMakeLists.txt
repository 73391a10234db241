# Thin executables over vseeds_core: the headless renderer, the render server (and, with the
# UI, the explorer).
# How a program opens its scene and reports a render, shared by vseeds-render and vseeds-server,
# and vseeds-render's scene and output options (also taken by tests/server's vseeds_server_render).
add_library(vseeds_app_scene STATIC scene_source.cpp render_stats_json.cpp render_options.cpp rank_labels.cpp)
target_link_libraries(vseeds_app_scene PUBLIC vseeds_core CLI11::CLI11 PRIVATE vseeds_warnings)
add_executable(vseeds-render vseeds_render.cpp render_cli.cpp slice_output.cpp)
target_link_libraries(vseeds-render PRIVATE vseeds_app_scene vseeds_core vseeds_warnings CLI11::CLI11)
# Data-parallel rendering under mpirun (app/mpi), where MPI is installed; without it
# vseeds-render and vseeds-server build and run as the one-process programs they always are.
option(VSEEDS_MPI "Build vseeds-render's data-parallel mode when MPI is found" ON)
if(VSEEDS_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  add_subdirectory(mpi)
  target_link_libraries(vseeds-render PRIVATE vseeds_mpi)
  target_compile_definitions(vseeds-render PRIVATE VSEEDS_WITH_MPI)
endif()
add_subdirectory(server)
add_executable(vseeds-server vseeds_server.cpp)
target_link_libraries(vseeds-server PRIVATE vseeds_server vseeds_warnings CLI11::CLI11)
if(TARGET vseeds_server_mpi)
  target_link_libraries(vseeds-server PRIVATE vseeds_server_mpi)
  target_compile_definitions(vseeds-server PRIVATE VSEEDS_WITH_MPI)
endif()
# Big test volumes without holding them in memory: a phantom written to a raw file in slabs.
add_executable(vseeds-phantom vseeds_phantom.cpp)
target_link_libraries(vseeds-phantom PRIVATE vseeds_core vseeds_warnings CLI11::CLI11)
if(TARGET vseeds_ui)
  add_executable(vseeds vseeds_main.cpp)
  target_link_libraries(vseeds PRIVATE vseeds_ui vseeds_warnings CLI11::CLI11)
  # At build/ui/vseeds, where scripts/run.sh, the README and the UI tests find it.
  set_target_properties(vseeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/ui)
endif()
add_subdirectory(bench)
