# A research project that uses an installed ShellMuscle, as a user would.
cmake_minimum_required(VERSION 3.16)
project(ShellMuscleConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ShellMuscle REQUIRED CONFIG)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ShellMuscle::shellmuscle ShellMuscle::bodies
                                       ShellMuscle::controllers)
