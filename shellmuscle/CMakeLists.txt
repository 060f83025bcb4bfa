# Core: B-spline geometry, shell mechanics, materials, textures, equilibrium solver.
# Geometry and mechanics use Eigen only, so they can be tested without a skeleton.
shellmuscle_add_library(shellmuscle PUBLIC_DEPENDS Eigen3::Eigen Threads::Threads PRIVATE_DEPENDS PNG::PNG)
