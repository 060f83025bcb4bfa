# Bones, meshes, contact queries, joints and ligaments, the shoulder model builder and importers.
shellmuscle_add_library(bodies
    PUBLIC_DEPENDS ShellMuscle::shellmuscle Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon
    PRIVATE_DEPENDS assimp::assimp ccd tinyxml2::tinyxml2 ZLIB::ZLIB nlohmann_json::nlohmann_json)
