# Bones, meshes, distance queries, joints and ligaments, model descriptions and files, the Simbody
# shoulder skeletons.
shellmuscle_add_library(bodies
    LAYERS mesh distance model forces skeleton scenario
    PUBLIC_DEPENDS ShellMuscle::simbody Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon
    PRIVATE_DEPENDS assimp::assimp ccd ZLIB::ZLIB nlohmann_json::nlohmann_json tinyxml2::tinyxml2
    INSTALL_HEADERS)
# Where loadDefaultShoulderModel() looks for assets/ after $SHELLMUSCLE_ASSETS_DIR: the source tree,
# then the installation (see cmake/ShellMuscleInstall.cmake).
target_compile_definitions(bodies PRIVATE
    SHELLMUSCLE_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
    SHELLMUSCLE_INSTALL_ASSETS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/shellmuscle/assets")
# The OpenSim importer: .osim models, their kinematics and muscles as shellmuscle descriptions.
shellmuscle_add_library(opensim
    LAYERS opensim
    PUBLIC_DEPENDS ShellMuscle::bodies
    PRIVATE_DEPENDS tinyxml2::tinyxml2)
