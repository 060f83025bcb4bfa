# libFuzzer targets, one per file reader (SHELLMUSCLE_BUILD_FUZZERS, clang; see
# cmake/ShellMuscleSanitizers.cmake and scripts/fuzz.sh), and in every build their replay
# programs fuzz_replay_<name> (ReplayMain.cpp), which run the seeds and regressions/<name>/ (the
# inputs of crashes found, kept as regression tests) through the same code. Each target fuzz_<name> starts from the
# seeds of seeds/<name>/ and, where they exist, the files of that format in ../shared/data and in
# the embedded default model, gathered into the build folder (the third-party files are read
# there, never copied into the repository).
set(SHELLMUSCLE_FUZZ_SMOKE_SECONDS 15 CACHE STRING
    "Seconds each fuzz.<target> ctest fuzzes (the smoke run of CI)")

set(shared ${PROJECT_SOURCE_DIR}/../shared/data)
set(model ${PROJECT_SOURCE_DIR}/assets/default_model)
# the globs of each target's starting files beside the repository's seeds
set(fuzz_trc_globs ${shared}/*.trc)
set(fuzz_marker_csv_globs)
set(fuzz_excitation_csv_globs)
set(fuzz_osim_globs ${shared}/*.osim)
set(fuzz_vtp_globs ${shared}/*.vtp)
set(fuzz_ply_globs)
set(fuzz_obj_globs ${model}/*.obj)
set(fuzz_model_json_globs ${model}/model.json)
set(fuzz_muscle_json_globs ${model}/muscles.json)
set(fuzz_png_globs)
set(fuzz_mot_globs ${shared}/*.mot ${shared}/*.sto)
# MeshLoader's assimp path: the project's OBJ seeds and the model's bones, and STL seeds of its own
set(fuzz_mesh_obj_globs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/obj/*.obj ${model}/*.obj)
set(fuzz_mesh_stl_globs)
# larger files make slow inputs; the readers' paths are all reached from the smaller ones (the
# OpenSim models are all about 330 kB)
set(fuzz_max_seed_bytes 120000)
set(fuzz_osim_max_seed_bytes 400000)
set(fuzz_mot_max_seed_bytes 400000)

# the library each reader is in, the least each target links
set(fuzz_png_library ShellMuscle::shellmuscle)
foreach(name vtp ply obj mesh_obj mesh_stl model_json muscle_json)
    set(fuzz_${name}_library ShellMuscle::bodies)
endforeach()
set(fuzz_osim_library ShellMuscle::opensim)
foreach(name trc marker_csv excitation_csv mot)
    set(fuzz_${name}_library ShellMuscle::controllers)
endforeach()

set(fuzz_targets trc marker_csv excitation_csv mot osim vtp ply obj mesh_obj mesh_stl model_json
                 muscle_json png)
foreach(name ${fuzz_targets})
    set(replay fuzz_replay_${name})
    add_executable(${replay} ${name}.cpp ReplayMain.cpp)
    target_link_libraries(${replay} PRIVATE ${fuzz_${name}_library})
    # obj.cpp reads the bodies library's private OBJ reader
    target_include_directories(${replay} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${PROJECT_SOURCE_DIR}/bodies/src)

    set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
    file(MAKE_DIRECTORY ${seeds} ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    file(GLOB repository_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}/*)
    set(data_seeds)
    foreach(pattern ${fuzz_${name}_globs})
        get_filename_component(folder ${pattern} DIRECTORY)
        get_filename_component(leaf ${pattern} NAME)
        file(GLOB_RECURSE found ${folder}/${leaf})
        list(APPEND data_seeds ${found})
    endforeach()
    set(max_bytes ${fuzz_max_seed_bytes})
    if(DEFINED fuzz_${name}_max_seed_bytes)
        set(max_bytes ${fuzz_${name}_max_seed_bytes})
    endif()
    foreach(file ${repository_seeds} ${data_seeds})
        file(SIZE ${file} bytes)
        if(bytes LESS_EQUAL max_bytes)
            file(COPY ${file} DESTINATION ${seeds})
        endif()
    endforeach()

    set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set(replayed ${seeds})
    if(EXISTS ${regressions})
        list(APPEND replayed ${regressions})
    endif()
    add_test(NAME fuzz_replay.${name} COMMAND ${replay} ${replayed})
    # the suppressions of leaks in Debian's libraries, for the instrumented build
    set(fuzz_environment "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp")
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS unit TIMEOUT ${SHELLMUSCLE_UNIT_TIMEOUT}
                         ENVIRONMENT "${fuzz_environment}")
    if(NOT SHELLMUSCLE_BUILD_FUZZERS)
        continue()
    endif()

    set(target fuzz_${name})
    add_executable(${target} ${name}.cpp)
    target_link_libraries(${target} PRIVATE ${fuzz_${name}_library})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${PROJECT_SOURCE_DIR}/bodies/src)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)

    # The smoke run: fuzzes the corpus for the budget; a crash, leak, timeout (10 s for one
    # input) or out-of-memory (2 GB) fails the test and leaves the input in the build folder.
    add_test(NAME fuzz.${name}
             COMMAND ${target} -max_total_time=${SHELLMUSCLE_FUZZ_SMOKE_SECONDS} -timeout=10
                     -rss_limit_mb=2048 -print_final_stats=1
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${target}-
                     ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name} ${seeds})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300
                         ENVIRONMENT "${fuzz_environment}")
endforeach()
# every fuzz target and nothing else (scripts/test.sh --fuzz-smoke builds only these)
if(SHELLMUSCLE_BUILD_FUZZERS)
    list(TRANSFORM fuzz_targets PREPEND fuzz_ OUTPUT_VARIABLE fuzz_target_names)
    add_custom_target(fuzz_targets DEPENDS ${fuzz_target_names})
endif()
