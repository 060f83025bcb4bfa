# Actuator models and activation dynamics, motion input and targets, the Ipopt tracking
# controller, forward controllers and the control loop they share.
shellmuscle_add_library(controllers
    LAYERS actuators motion inverse forward loop activities study
    PUBLIC_DEPENDS ShellMuscle::bodies
    PRIVATE_DEPENDS PkgConfig::IPOPT
    INSTALL_HEADERS)
