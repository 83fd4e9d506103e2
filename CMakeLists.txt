cmake_minimum_required(VERSION 3.25)
project(vibwalk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(VIBWALK_WERROR "Treat compiler warnings as errors" OFF)
option(VIBWALK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VIBWALK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(VIBWALK_BUILD_GUI "Build the GLFW + Dear ImGui window (vibwalk)" ON)
option(VIBWALK_BUILD_PYTHON "Build the Python module (import vibwalk; pybind11)" ON)

# Every library also goes into the Python extension (a shared object) and the fuzz
# targets, so all code is position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings for our own targets only (dependencies are included as system headers).
add_library(vibwalk_warnings INTERFACE)
target_compile_options(vibwalk_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(VIBWALK_WERROR)
  target_compile_options(vibwalk_warnings INTERFACE -Werror)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Double-precision Bullet; IMPORTED_TARGET makes its include dirs SYSTEM (no warnings).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Threads REQUIRED)

# Where the program finds its models, scenarios and shaders when run from the build tree.
set(VIBWALK_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# Version information (git commit) for provenance in outputs.
execute_process(
  COMMAND git -C "${CMAKE_CURRENT_SOURCE_DIR}" rev-parse --short=12 HEAD
  OUTPUT_VARIABLE VIBWALK_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT VIBWALK_GIT_COMMIT)
  set(VIBWALK_GIT_COMMIT "unknown")
endif()

add_subdirectory(src/io)
add_subdirectory(src/model)
add_subdirectory(src/muscle)
add_subdirectory(src/physics)
add_subdirectory(src/sim)
add_subdirectory(src/sim/control)
add_subdirectory(src/sim/measures)
add_subdirectory(src/setup)
add_subdirectory(src/runner)
add_subdirectory(src/render)
add_subdirectory(src/frames)
add_subdirectory(src/cli)
if(VIBWALK_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()
if(VIBWALK_BUILD_GUI)
  add_subdirectory(src/app)
endif()

# The core library: model, muscle, physics, sim. No GL.
add_library(vibwalk_core INTERFACE)
target_link_libraries(vibwalk_core INTERFACE vibwalk_model vibwalk_muscle vibwalk_physics vibwalk_sim)

if(VIBWALK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(VIBWALK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
