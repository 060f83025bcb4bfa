# Debian's Simbody 3.7 is built without NDEBUG, and some of its inline classes change layout with
# NDEBUG (e.g. SimTK::CacheEntryInfo in StateImpl.h has debug-only members). Code that includes
# Simbody headers with NDEBUG defined (every Release build) then disagrees with the library about
# object sizes and crashes in State handling. So every target using Simbody compiles with NDEBUG
# undefined again; EIGEN_NO_DEBUG keeps Eigen's asserts off, as in the rest of a Release build.
# Included after find_package(Simbody) here and by ShellMuscleConfig.cmake for consumers.
if(TARGET SimTKcommon)
    get_target_property(_shellmuscle_simtk_opts SimTKcommon INTERFACE_COMPILE_OPTIONS)
    if(NOT _shellmuscle_simtk_opts OR NOT "-UNDEBUG" IN_LIST _shellmuscle_simtk_opts)
        set_property(TARGET SimTKcommon APPEND PROPERTY INTERFACE_COMPILE_OPTIONS
                     "$<$<COMPILE_LANGUAGE:CXX>:-UNDEBUG>")
        set_property(TARGET SimTKcommon APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS
                     "$<$<NOT:$<CONFIG:Debug>>:EIGEN_NO_DEBUG>")
    endif()
    unset(_shellmuscle_simtk_opts)
endif()
