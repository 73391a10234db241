# Thin executables over vseeds_core: the headless renderer (and, with the UI, the explorer).
add_executable(vseeds-render vseeds_render.cpp render_cli.cpp slice_output.cpp)
target_link_libraries(vseeds-render PRIVATE vseeds_core vseeds_warnings CLI11::CLI11)
add_subdirectory(bench)
