cmake_minimum_required(VERSION 3.16)
project(ShellMuscle VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user asks otherwise: the solvers are far too slow in Debug for the test suite.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SHELLMUSCLE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHELLMUSCLE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SHELLMUSCLE_BUILD_EXAMPLES "Build the example programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(ShellMuscleDependencies)
include(ShellMuscleSanitizers)
include(ShellMuscleTargets)

# Before any add_subdirectory: tests declared in examples/ (verify suites, example smoke runs)
# are only registered with ctest if testing is enabled when their directory is processed.
if(SHELLMUSCLE_BUILD_TESTS)
    enable_testing()
endif()

add_subdirectory(shellmuscle)
add_subdirectory(bodies)
add_subdirectory(controllers)
if(SHELLMUSCLE_BUILD_EXAMPLES OR SHELLMUSCLE_BUILD_TESTS)
    add_subdirectory(tests/support)
    # The command-line helpers (CLI11) of the examples and of shellmuscle-verify.
    add_library(shellmuscle_example_cli INTERFACE)
    target_include_directories(shellmuscle_example_cli INTERFACE
                               ${PROJECT_SOURCE_DIR}/examples/common)
    target_link_libraries(shellmuscle_example_cli INTERFACE CLI11::CLI11)
endif()
if(SHELLMUSCLE_BUILD_EXAMPLES)
    add_subdirectory(examples)
    # the shellmuscle command (uses the examples' command-line helpers)
    add_subdirectory(controllers/app)
endif()
if(SHELLMUSCLE_BUILD_TESTS)
    add_subdirectory(tests)
endif()

include(ShellMuscleInstall)
