// Builds against the installed package and evaluates a B-spline basis: proves headers, library and
// exported targets are complete.
#include <shellmuscle/BSplineBasis.h>
#include <shellmuscle/KnotVector.h>

#include <cmath>
#include <iostream>

int main() {
    const shellmuscle::KnotVector knots = shellmuscle::KnotVector::openUniform(2, 4);
    const shellmuscle::BSplineBasis basis(knots);
    double sum = 0;
    for (double value : basis.evaluateAll(0.37, 0))
        sum += value;
    std::cout << "partition of unity: " << sum << "\n";
    return std::abs(sum - 1.0) < 1e-12 ? 0 : 1;
}
