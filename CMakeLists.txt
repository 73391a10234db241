# VolumeSeeds: an interactive volume explorer after Ma, Cohen & Painter, "Volume Seeds" (1991).
cmake_minimum_required(VERSION 3.25)
project(VolumeSeeds VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A compiler cache, where installed, lets the three builds of a test run (plain, ASan, TSan) and
# every worktree of the project reuse what was compiled before; it never changes an object.
find_program(VSEEDS_CCACHE ccache)
if(VSEEDS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # Paths below the source folder are hashed relative to it, so a fresh clone elsewhere (CI's)
  # hits what this one compiled.
  set(_vseeds_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      CCACHE_NOHASHDIR=true ${VSEEDS_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${_vseeds_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_vseeds_launcher})
endif()

option(VSEEDS_STRICT "Treat warnings as errors (CI turns this on)" OFF)
option(VSEEDS_BUILD_UI "Build the Dear ImGui explorer (needs GLFW, OpenGL, ImGui)" ON)
option(VSEEDS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VSEEDS_NATIVE "Compile for this machine's CPU (-march=native): the renderer's sample loops vectorise with its vector units" ON)
set(VSEEDS_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address;undefined' or 'thread'")

# vseeds_warnings: an INTERFACE target with the project's warning flags (errors with VSEEDS_STRICT).
add_library(vseeds_warnings INTERFACE)
target_compile_options(vseeds_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                       -Wno-missing-field-initializers
                       # GCC 12 reports false -Wrestrict overlaps inside std::string
                       # concatenation at -O2 and above (GCC bug 105651).
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(VSEEDS_STRICT)
  target_compile_options(vseeds_warnings INTERFACE -Werror)
endif()

# The project is built where it runs (scripts/setup.sh), so it may use every instruction the
# CPU has; the compositing loops are written for the vectoriser and gain most from gathers.
if(VSEEDS_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native VSEEDS_HAS_MARCH_NATIVE)
  if(VSEEDS_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()
# Nothing here reads floating-point exception flags; without this GCC keeps every float
# comparison a branch (it might trap) and vectorises none of the compositing loops.
add_compile_options(-fno-trapping-math)
# Nor does anything read errno after a maths call; with errno kept, std::sqrt is a scalar
# instruction plus a branch to the library for negative inputs, and no loop that takes a square
# root (the opacity correction for half-voxel steps) vectorises.
add_compile_options(-fno-math-errno)

# VSEEDS_SANITIZE (e.g. "address;undefined" or "thread") applies to every target in the build.
if(VSEEDS_SANITIZE)
  list(JOIN VSEEDS_SANITIZE "," _vseeds_san)
  add_compile_options(-fsanitize=${_vseeds_san} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${_vseeds_san})
  # A sanitizer's report must reach stderr: core/util/held_stderr.h then holds nothing back.
  add_compile_definitions(VSEEDS_SANITIZED)
  if("undefined" IN_LIST VSEEDS_SANITIZE)
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# Debian's OpenImageIO CMake config names /usr/include/opencv4 even without OpenCV installed,
# which CMake rejects; its pkg-config file is correct, so the project uses that.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_library(OpenImageIO::OpenImageIO ALIAS PkgConfig::OIIO)
find_package(ZLIB REQUIRED)

add_subdirectory(core)
# ui/ before app/: app/ builds the explorer executable when ui/ made its library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(VSEEDS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
