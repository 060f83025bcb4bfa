# Every dependency is a Debian 12 package (scripts/setup-debian.sh installs them).
# Versions and quirks: see docs/build.md.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody 3.7 REQUIRED CONFIG)
include(ShellMuscleSimbodyFlags)
# libccd 2.1 ships a config that calls itself 2.0, so no version is requested.
find_package(ccd REQUIRED CONFIG)
# assimp 5.2.5 ships a config that calls itself 5.2.4.
find_package(assimp REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(tinyxml2 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
# Command lines of the examples and of shellmuscle-verify (header-only).
find_package(CLI11 2.1 REQUIRED CONFIG)
# Plots and pictures of the shellmuscle command (PLplot with its cairo drivers: pngcairo,
# svgcairo).
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
# The Python module of the shellmuscle command's library (pybind11) and its pytest suite.
# Debian's interpreter by default: its python3-numpy and python3-pytest are the ones the module
# and its tests use (a python3 earlier on PATH, e.g. pyenv's, may lack them).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
find_package(pybind11 2.6 CONFIG REQUIRED)
