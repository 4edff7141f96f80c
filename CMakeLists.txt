cmake_minimum_required(VERSION 3.22)
project(covis VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CovisCompilerOptions)
include(CovisModules)

# Real test data lives outside the repository (DEVELOPERS.md); tests read it through this path.
set(COVIS_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the real test data (oxford-graf, kitti07-mini, pcl, ...); the environment variable COVIS_DATA_DIR overrides it at run time")

option(COVIS_BUILD_TESTS "Build the test suite" ON)
option(COVIS_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
# The Verilator twin of the PL (sim/): --accel sim, `covis cosim`, the demo's hardware check. A board build (ARM)
# switches it off and needs no Verilator; the library, drivers, pipelines and CLI build the same.
option(COVIS_WITH_TWIN "Build the Verilator twin of the programmable logic" ON)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d videoio)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(COVIS_WITH_TWIN)
  find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Threads REQUIRED)

# Generated sources (register headers, register blocks) land here.
set(COVIS_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${COVIS_GENERATED_DIR})

if(COVIS_BUILD_TESTS AND NOT COVIS_WITH_TWIN)
  # The board's (ARM) build: the suites that run on the twin (cosimulation, --accel sim, the RTL harnesses) are
  # left out; everything else (golden models, HLS C-simulation, drivers on fakes, pipelines, CLI) is built.
  message(STATUS "COVIS_WITH_TWIN=OFF: the suites that need the twin are not built")
endif()
if(COVIS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The covis executable comes first so that every module can add its subcommand to it.
add_subdirectory(sw/cli)
add_subdirectory(hw)
add_subdirectory(hls)
add_subdirectory(sw)
add_subdirectory(drivers)
add_subdirectory(sim)
if(COVIS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(COVIS_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
