# Core: B-spline geometry, shell mechanics, materials, textures, equilibrium solver, and the
# Simbody force subsystem of surface muscles. Geometry and mechanics use Eigen only (no Simbody
# include in their headers), so they can be tested without a skeleton; only ShellMuscle*.h and
# their sources use Simbody.
shellmuscle_add_library(shellmuscle
    PUBLIC_DEPENDS Eigen3::Eigen Threads::Threads SimTKsimbody SimTKmath SimTKcommon
    PRIVATE_DEPENDS PNG::PNG)
