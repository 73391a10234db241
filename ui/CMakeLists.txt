# The explorer, vseeds: Dear ImGui panes over vseeds_core in a GLFW window (OpenGL 3.3 core).
find_package(OpenGL REQUIRED)
# Debian's libimgui.a carries the GLFW and OpenGL3 backends; stb is its font rasteriser.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui stb)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

# Shaders are embedded at build time rather than read at run time: the binary then works from
# any folder (build tree, install, tests) with no search path to get wrong, and a shader edit
# still rebuilds because the header depends on the files.
file(GLOB VSEEDS_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(VSEEDS_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.h)
add_custom_command(
  OUTPUT ${VSEEDS_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUT=${VSEEDS_SHADER_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${VSEEDS_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders")

# Every ui/*.cpp is part of the explorer, including the map makers other people write here.
file(GLOB VSEEDS_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vseeds ${PROJECT_SOURCE_DIR}/app/vseeds_main.cpp ${VSEEDS_UI_SOURCES} ${VSEEDS_SHADER_HEADER})
target_include_directories(vseeds PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(vseeds PRIVATE GLFW_INCLUDE_NONE
                           VSEEDS_FONT_PATH="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
target_link_libraries(vseeds PRIVATE vseeds_core vseeds_warnings PkgConfig::IMGUI PkgConfig::GLFW OpenGL::GL
                      CLI11::CLI11)
