# abduction: the inverse controller moving the reduced default shoulder (seven generated surface
# muscles) through a scapular-plane abduction and the ABD01 trial; see README.md.
add_executable(abduction main.cpp)
target_link_libraries(abduction PRIVATE ShellMuscle::controllers ShellMuscle::bodies)
target_compile_definitions(abduction PRIVATE
    SHELLMUSCLE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# No ctest smoke run yet: with the current default muscles and bone contact the posterior
# deltoid's first solve at rest fails and the program stops with that error (docs/controllers.md,
# "End to end"). Register `abduction --end 0.1 --vtp-frames 1 --no-trc` (with
# SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache, FIXTURES_REQUIRED default_muscle_cache)
# once it runs.
