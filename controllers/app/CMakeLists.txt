# The shellmuscle command and its library (the run driver, progress, plots, pictures), shared
# with the Python module. PLplot (cairo drivers) draws the plots and pictures.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(shellmuscle_app STATIC ${app_sources})
target_include_directories(shellmuscle_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(shellmuscle_app PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_link_libraries(shellmuscle_app
    PUBLIC ShellMuscle::controllers ShellMuscle::opensim
    PRIVATE PkgConfig::PLPLOT nlohmann_json::nlohmann_json)

# the target name shellmuscle is the core library's; the program is build/bin/shellmuscle
add_executable(shellmuscle_command main.cpp)
set_target_properties(shellmuscle_command PROPERTIES OUTPUT_NAME shellmuscle)
target_link_libraries(shellmuscle_command PRIVATE shellmuscle_app shellmuscle_example_cli)
install(TARGETS shellmuscle_command RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The Python module (pybind11): build/python/shellmuscle*.so; its pytest suite runs in ctest.
pybind11_add_module(shellmuscle_python python/module.cpp)
set_target_properties(shellmuscle_python PROPERTIES OUTPUT_NAME shellmuscle
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(shellmuscle_python PRIVATE shellmuscle_app)
