// Builds against the installed package, evaluates a B-spline basis and builds the Simbody shoulder
// skeleton: proves headers, libraries, exported targets and the Simbody compile flags (see
// cmake/ShellMuscleSimbodyFlags.cmake) are complete.
#include <shellmuscle/bodies/model/PrimitiveShoulderDescription.h>
#include <shellmuscle/bodies/skeleton/ShoulderModel.h>
#include <shellmuscle/controllers/inverse/ActivationQpSolver.h>
#include <shellmuscle/geometry/BSplineBasis.h>
#include <shellmuscle/geometry/KnotVector.h>

#include <cmath>
#include <iostream>

int main() {
    const shellmuscle::KnotVector knots = shellmuscle::KnotVector::openUniform(2, 4);
    const shellmuscle::BSplineBasis basis(knots);
    double sum = 0;
    for (double value : basis.calcAll(0.37, 0))
        sum += value;
    std::cout << "partition of unity: " << sum << "\n";

    // a Simbody State made by consumer code (crashes if NDEBUG disagrees with the library)
    shellmuscle::ShoulderModel model(shellmuscle::makePrimitiveShoulderDescription(),
                                     shellmuscle::makePrimitiveShoulderContactSurfaces());
    SimTK::State state = model.initializeState();
    model.getSystem().realize(state, SimTK::Stage::Acceleration);
    std::cout << "shoulder skeleton: " << state.getNU() << " mobilities\n";

    // the controllers library links Ipopt privately: a solve proves the link line is complete
    shellmuscle::ActivationQpProblem qp;
    qp.A = Eigen::MatrixXd::Identity(2, 2);
    qp.d = Eigen::Vector2d(0.25, 2.0);
    qp.rowWeights = Eigen::Vector2d::Ones();
    qp.lower = Eigen::Vector2d::Zero();
    qp.upper = Eigen::Vector2d::Ones();
    shellmuscle::ActivationQpSolver solver;
    const Eigen::VectorXd a = solver.solve(qp).activations;
    std::cout << "activation QP: " << a.transpose() << "\n";
    const bool qpOk = std::abs(a[0] - 0.25) < 1e-6 && std::abs(a[1] - 1.0) < 1e-6;
    return std::abs(sum - 1.0) < 1e-12 && state.getNU() == 13 && qpOk ? 0 : 1;
}
