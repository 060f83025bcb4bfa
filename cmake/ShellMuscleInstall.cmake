include(CMakePackageConfigHelpers)
set(SHELLMUSCLE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ShellMuscle)
# One export file per library (component), so that find_package(ShellMuscle COMPONENTS shellmuscle)
# needs Eigen only.
get_property(shellmuscle_exported GLOBAL PROPERTY SHELLMUSCLE_EXPORTED_TARGETS)
foreach(component ${shellmuscle_exported})
    install(EXPORT ShellMuscle${component}Targets NAMESPACE ShellMuscle::
            DESTINATION ${SHELLMUSCLE_CMAKE_DIR})
endforeach()
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/ShellMuscleConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/ShellMuscleConfig.cmake INSTALL_DESTINATION ${SHELLMUSCLE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ShellMuscleConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ShellMuscleConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ShellMuscleConfigVersion.cmake
              ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ShellMuscleSimbodyFlags.cmake
        DESTINATION ${SHELLMUSCLE_CMAKE_DIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shellmuscle/assets)
