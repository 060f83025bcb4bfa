#pragma once
// Test helper: a smooth, doubly curved rational B-spline surface on given knot vectors, whose
// control points and weights follow a few sines and cosines of their indices, so that the
// rational quotient rule and every derivative are exercised. Core only (no Simbody).

#include <shellmuscle/geometry/BSplineSurface.h>

#include <cmath>

namespace shellmuscle::test {

// Control point (i, j) = (stepU i + bendV j^2, stepV j - shear i j, amplitude sin(fu i + fv j)),
// weight 1 + weightAmplitude cos(wu i - wv j).
struct WavyShape {
    double stepU, bendV, stepV, shear, amplitude, fu, fv;
    double weightAmplitude, wu, wv;
};

inline BSplineSurface makeWavySurface(const KnotVector& ku, const KnotVector& kv,
                                      const WavyShape& c) {
    const int nu = ku.getNumBasis(), nv = kv.getNumBasis();
    Eigen::Matrix3Xd P(3, nu * nv);
    Eigen::VectorXd w(nu * nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const int k = i + nu * j;
            P.col(k) << c.stepU * i + c.bendV * j * j, c.stepV * j - c.shear * i * j,
                c.amplitude * std::sin(c.fu * i + c.fv * j);
            w[k] = 1.0 + c.weightAmplitude * std::cos(c.wu * i - c.wv * j);
        }
    return BSplineSurface(ku, kv, P, w);
}

}  // namespace shellmuscle::test
