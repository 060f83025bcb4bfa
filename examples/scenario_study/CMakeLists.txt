# scenario_study: healthy and clinical scenarios through the same activities on the reduced
# default shoulder, run as local processes or a job list, merged into tables; see README.md.
add_executable(scenario_study main.cpp)
target_link_libraries(scenario_study PRIVATE ShellMuscle::controllers ShellMuscle::bodies shellmuscle_example_cli)
target_compile_definitions(scenario_study PRIVATE
    SHELLMUSCLE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

if(SHELLMUSCLE_BUILD_TESTS)
    # Two tiny cases (3 control steps of flexion, healthy and a paralysed infraspinatus): once as
    # local processes (--jobs 2) with the merge, once through the job list run by a shell loop and
    # the separate merge step, as a cluster would run it; both must write the comparison tables.
    set(local_out ${CMAKE_CURRENT_BINARY_DIR}/smoke_study_local)
    set(jobs_out ${CMAKE_CURRENT_BINARY_DIR}/smoke_study_jobs)
    add_test(NAME example.scenario_study_local
             COMMAND sh -c "rm -rf '${local_out}' && '$<TARGET_FILE:scenario_study>' healthy paralysis_isp --trial flexion --end 0.03 --jobs 2 --out '${local_out}' && grep -q '^flexion,paralysis_isp,healthy,infraspinatus,' '${local_out}/tables/activation_difference.csv' && grep -q '^flexion,paralysis_isp,healthy,EM,' '${local_out}/tables/landmark_distance.csv'")
    add_test(NAME example.scenario_study_jobs
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/smoke_jobs.sh $<TARGET_FILE:scenario_study>
                     ${jobs_out})
    set_tests_properties(example.scenario_study_local example.scenario_study_jobs PROPERTIES
        TIMEOUT 600 LABELS slow
        ENVIRONMENT "SHELLMUSCLE_CACHE_DIR=${CMAKE_BINARY_DIR}/muscle_cache"
        FIXTURES_REQUIRED default_muscle_cache)
endif()
