# shoulder: the inverse controller moving the full default shoulder (free clavicle and scapula,
# soft glenohumeral joint) with its generated surface muscles; see README.md.
add_executable(shoulder main.cpp)
target_link_libraries(shoulder PRIVATE ShellMuscle::controllers ShellMuscle::bodies shellmuscle_example_cli)
target_compile_definitions(shoulder PRIVATE
    SHELLMUSCLE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
