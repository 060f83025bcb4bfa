# shellmuscle_add_library(<name> DEPENDS <targets...>)
# One library per top-level folder: every src/*.cpp of the folder, public headers in include/.
function(shellmuscle_add_library name)
    cmake_parse_arguments(ARG "" "" "PUBLIC_DEPENDS;PRIVATE_DEPENDS" ${ARGN})
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
    file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.h)
    if(NOT sources)
        # A folder whose code is still all headers is an interface library until it has sources.
        add_library(${name} INTERFACE)
        add_library(ShellMuscle::${name} ALIAS ${name})
        target_include_directories(${name} INTERFACE
            $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
        target_link_libraries(${name} INTERFACE ${ARG_PUBLIC_DEPENDS})
        install(TARGETS ${name} EXPORT ShellMuscleTargets)
        if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
            install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
        endif()
        return()
    endif()
    add_library(${name} ${sources} ${headers})
    add_library(ShellMuscle::${name} ALIAS ${name})
    set_target_properties(${name} PROPERTIES OUTPUT_NAME shellmuscle_${name}
                                             EXPORT_NAME ${name})
    if(name STREQUAL "shellmuscle")
        set_target_properties(${name} PROPERTIES OUTPUT_NAME shellmuscle)
    endif()
    target_include_directories(${name}
        PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
    target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
    install(TARGETS ${name} EXPORT ShellMuscleTargets
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
