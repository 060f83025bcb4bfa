# A research project that uses only the installed core (B-splines and shells): it asks for the
# shellmuscle component alone and must build without Simbody's headers on its include path.
cmake_minimum_required(VERSION 3.16)
project(ShellMuscleCoreConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ShellMuscle REQUIRED CONFIG COMPONENTS shellmuscle)
if(TARGET ShellMuscle::simbody OR TARGET SimTKcommon)
    message(FATAL_ERROR "asking for the core component loaded Simbody")
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ShellMuscle::shellmuscle)
