# Bones, meshes, contact queries, joints and ligaments, the shoulder model builder and importers.
shellmuscle_add_library(bodies
    PUBLIC_DEPENDS ShellMuscle::shellmuscle Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon
    PRIVATE_DEPENDS assimp::assimp ccd tinyxml2::tinyxml2 ZLIB::ZLIB nlohmann_json::nlohmann_json)
# Where loadDefaultShoulderModel() looks for assets/ after $SHELLMUSCLE_ASSETS_DIR: the source tree,
# then the installation (see cmake/ShellMuscleInstall.cmake).
target_compile_definitions(bodies PRIVATE
    SHELLMUSCLE_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
    SHELLMUSCLE_INSTALL_ASSETS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/shellmuscle/assets")
