// Builds against the installed package, evaluates a B-spline basis and builds the Simbody shoulder
// skeleton: proves headers, libraries, exported targets and the Simbody compile flags (see
// cmake/ShellMuscleSimbodyFlags.cmake) are complete.
#include <shellmuscle/BSplineBasis.h>
#include <shellmuscle/KnotVector.h>
#include <shellmuscle/bodies/PrimitiveShoulderDescription.h>
#include <shellmuscle/bodies/ShoulderModel.h>

#include <cmath>
#include <iostream>

int main() {
    const shellmuscle::KnotVector knots = shellmuscle::KnotVector::openUniform(2, 4);
    const shellmuscle::BSplineBasis basis(knots);
    double sum = 0;
    for (double value : basis.evaluateAll(0.37, 0))
        sum += value;
    std::cout << "partition of unity: " << sum << "\n";

    // a Simbody State made by consumer code (crashes if NDEBUG disagrees with the library)
    shellmuscle::ShoulderModel model(shellmuscle::makePrimitiveShoulderDescription(),
                                     shellmuscle::makePrimitiveShoulderContactSurfaces());
    SimTK::State state = model.initializeState();
    model.getSystem().realize(state, SimTK::Stage::Acceleration);
    std::cout << "shoulder skeleton: " << state.getNU() << " mobilities\n";
    return std::abs(sum - 1.0) < 1e-12 && state.getNU() == 13 ? 0 : 1;
}
