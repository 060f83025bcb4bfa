# The core: B-spline geometry, shell mechanics, materials, fields (textures), shell-bone contact,
# automatic generation and surface output. Eigen only: it builds, tests and installs without
# Simbody (tests/consumer_core checks an installed copy).
shellmuscle_add_library(shellmuscle
    LAYERS geometry material shell fields contact muscle generation io
    PUBLIC_DEPENDS Eigen3::Eigen Threads::Threads
    PRIVATE_DEPENDS PNG::PNG
    INSTALL_HEADERS)
# The Simbody force subsystem that applies surface muscles to the bones of a multibody system.
shellmuscle_add_library(simbody
    LAYERS simbody
    PUBLIC_DEPENDS ShellMuscle::shellmuscle SimTKsimbody SimTKmath SimTKcommon)
