# vseeds_explorer_core: the explorer's logic that needs no window (render worker, load job, seed
# and scene edits, replay scripts, recent files, the UI state). Built even without the UI, so
# its tests run in every build, the sanitizer ones included; it must never see ImGui, GLFW or GL.
file(GLOB VSEEDS_EXPLORER_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vseeds_explorer_core STATIC ${VSEEDS_EXPLORER_CORE_SOURCES})
target_link_libraries(vseeds_explorer_core PUBLIC vseeds_core PRIVATE vseeds_warnings)

get_target_property(_session_libs vseeds_explorer_core LINK_LIBRARIES)
foreach(_lib IN LISTS _session_libs)
  if(_lib MATCHES "glfw|imgui|IMGUI|GLFW|OpenGL|GL$|GLEW")
    message(FATAL_ERROR "vseeds_explorer_core must not link ${_lib}: it is the GL-free part of the explorer")
  endif()
endforeach()
