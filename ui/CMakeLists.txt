# The explorer's libraries: vseeds_explorer_core (ui/session, no GL, always built), vseeds_remote
# (ui/remote, no GL, always built: vseeds-server needs its frames) and, with
# VSEEDS_BUILD_UI, vseeds_ui: Dear ImGui panes in a GLFW window (OpenGL 3.3 core). The vseeds
# executable over them is built in app/.
add_subdirectory(session)
# The explorer as a client of vseeds-server, and the protocol's frames (the server links them).
add_subdirectory(remote)
if(NOT VSEEDS_BUILD_UI)
  return()
endif()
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
add_library(vseeds_ui STATIC ${VSEEDS_UI_SOURCES} ${VSEEDS_SHADER_HEADER})
target_include_directories(vseeds_ui PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(vseeds_ui PRIVATE GLFW_INCLUDE_NONE
                           VSEEDS_FONT_PATH="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
target_link_libraries(vseeds_ui PUBLIC vseeds_explorer_core vseeds_remote PkgConfig::IMGUI
                      PRIVATE vseeds_warnings PkgConfig::GLFW OpenGL::GL)
