# vseeds_core: the renderer and everything it needs. It must never see GLFW, ImGui or OpenGL.
# Every .cpp below core/, in the concept folders that core/layers.txt orders.
file(GLOB_RECURSE VSEEDS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vseeds_core STATIC ${VSEEDS_CORE_SOURCES})
target_include_directories(vseeds_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(vseeds_core PUBLIC GLM_FORCE_XYZW_ONLY)
# Volume file libraries (core/io): teem (NRRD), nifticlib (NIfTI), GDCM (DICOM), gathered in one
# INTERFACE target that the loader tests link too (they write fixtures with these libraries).
# Debian's TeemConfig.cmake names its build tree and NIFTIConfig.cmake /usr/lib instead of the
# multiarch folder, so both are found by hand.
find_library(VSEEDS_TEEM_LIBRARY teem REQUIRED)
find_path(VSEEDS_TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)
find_library(VSEEDS_NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(VSEEDS_ZNZ_LIBRARY znz REQUIRED)  # nifticlib's plain/gzip file layer, used directly too
find_path(VSEEDS_NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
set(GDCM_SKIP_USE_VTK ON)
find_package(GDCM REQUIRED)
add_library(vseeds_volume_libs INTERFACE)
target_include_directories(vseeds_volume_libs SYSTEM INTERFACE
  ${VSEEDS_TEEM_INCLUDE_DIR} ${VSEEDS_NIFTI_INCLUDE_DIR} ${GDCM_INCLUDE_DIRS})
target_link_libraries(vseeds_volume_libs INTERFACE
  ${VSEEDS_TEEM_LIBRARY} ${VSEEDS_NIFTI2_LIBRARY} ${VSEEDS_ZNZ_LIBRARY} gdcmMSFF OpenImageIO::OpenImageIO ZLIB::ZLIB)
target_link_libraries(vseeds_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json TBB::tbb Threads::Threads
  PRIVATE vseeds_warnings vseeds_volume_libs)

# The boundary is enforced, not hoped for: configuring fails if anyone links a UI library
# into the core, and compiling fails if a core file includes a UI header.
get_target_property(_core_libs vseeds_core LINK_LIBRARIES)
foreach(_lib IN LISTS _core_libs)
  if(_lib MATCHES "glfw|imgui|OpenGL|GL$|GLEW")
    message(FATAL_ERROR "vseeds_core must not link ${_lib}: core/ knows nothing of the UI")
  endif()
endforeach()
target_compile_definitions(vseeds_core PRIVATE VSEEDS_CORE_BUILD)
