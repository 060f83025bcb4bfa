# Activation dynamics, motion targets, the Ipopt tracking controller, forward controllers.
shellmuscle_add_library(controllers
    PUBLIC_DEPENDS ShellMuscle::shellmuscle ShellMuscle::bodies
    PRIVATE_DEPENDS PkgConfig::IPOPT)
