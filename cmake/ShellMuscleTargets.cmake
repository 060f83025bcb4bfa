# shellmuscle_add_library(<name> LAYERS <layer...> [PUBLIC_DEPENDS <targets...>]
#                         [PRIVATE_DEPENDS <targets...>] [INSTALL_HEADERS])
# One library of a top-level folder: the sources of the named layers (src/<layer>/*.cpp). The
# folder's include/ is the public include directory; INSTALL_HEADERS installs it (once per folder).
# Each library is exported into its own export set, ShellMuscle<name>Targets, so that a consumer
# can ask ShellMuscleConfig for some components only (the core without Simbody, say).
function(shellmuscle_add_library name)
    cmake_parse_arguments(ARG "INSTALL_HEADERS" "" "LAYERS;PUBLIC_DEPENDS;PRIVATE_DEPENDS" ${ARGN})
    set(sources)
    set(headers)
    foreach(layer ${ARG_LAYERS})
        file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
        file(GLOB layer_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.h)
        list(APPEND sources ${layer_sources})
        list(APPEND headers ${layer_headers})
    endforeach()
    if(NOT sources)
        message(FATAL_ERROR "shellmuscle_add_library(${name}): no sources in layers ${ARG_LAYERS}")
    endif()
    add_library(${name} ${sources} ${headers})
    add_library(ShellMuscle::${name} ALIAS ${name})
    if(name STREQUAL "shellmuscle")
        set_target_properties(${name} PROPERTIES OUTPUT_NAME shellmuscle EXPORT_NAME ${name})
    else()
        set_target_properties(${name} PROPERTIES OUTPUT_NAME shellmuscle_${name}
                                                 EXPORT_NAME ${name})
    endif()
    target_include_directories(${name}
        PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
    target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
    install(TARGETS ${name} EXPORT ShellMuscle${name}Targets
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    if(ARG_INSTALL_HEADERS)
        install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/
                DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    endif()
    set_property(GLOBAL APPEND PROPERTY SHELLMUSCLE_EXPORTED_TARGETS ${name})
endfunction()
