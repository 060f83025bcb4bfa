#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>

#include <cmath>
#include <string>
#include <vector>

namespace shellmuscle {

namespace {

constexpr double kPi = 3.14159265358979323846;

void checkDegree(int degree, const char* where, const char* which) {
    if (degree < 1 || degree > kMaxBSplineDegree)
        throw Error(std::string(where) + ": " + which + " degree " + std::to_string(degree) +
                    " is outside 1.." + std::to_string(kMaxBSplineDegree));
}

void checkPositive(double value, const char* where, const char* what) {
    if (!(value > 0.0) || !std::isfinite(value))
        throw Error(std::string(where) + ": " + what + " must be positive and finite, got " +
                    std::to_string(value));
}

/// Exact rational quadratic arc of the unit circle from angle start to end (rad), as
/// ceil(|end - start| / (pi/2)) segments joined by double knots on the parameter domain [0, 1].
/// Point k is (cos, sin) scaled by 1/cos(half-angle) for the middle point of each segment.
struct UnitArc {
    KnotVector knots;
    std::vector<Eigen::Vector2d> points;
    std::vector<double> weights;
};

UnitArc makeUnitArc(double start, double end, const char* where, const char* what) {
    if (!std::isfinite(start) || !std::isfinite(end) || !(end > start))
        throw Error(std::string(where) + ": the " + what + " range [" + std::to_string(start) +
                    ", " + std::to_string(end) + "] rad must be finite and increasing");
    const double sweep = end - start;
    if (sweep > 2.0 * kPi * (1.0 + 1e-12))
        throw Error(std::string(where) + ": the " + what + " range " + std::to_string(sweep) +
                    " rad is more than a full turn");
    // A small tolerance keeps a sweep of exactly pi/2 (up to round-off) in one segment.
    const int numSegments = std::max(1, static_cast<int>(std::ceil(sweep / (0.5 * kPi) - 1e-9)));
    const double halfAngle = 0.5 * sweep / numSegments;
    const double midWeight = std::cos(halfAngle);

    std::vector<double> knots = {0.0, 0.0, 0.0};
    UnitArc arc{KnotVector::openUniform(2, 1), {}, {}};
    for (int s = 0; s < numSegments; ++s) {
        const double a0 = start + 2.0 * halfAngle * s;
        const double am = a0 + halfAngle;
        arc.points.emplace_back(std::cos(a0), std::sin(a0));
        arc.weights.push_back(1.0);
        arc.points.emplace_back(std::cos(am) / midWeight, std::sin(am) / midWeight);
        arc.weights.push_back(midWeight);
        if (s + 1 < numSegments) {
            const double knot = static_cast<double>(s + 1) / numSegments;
            knots.push_back(knot);
            knots.push_back(knot);
        }
    }
    arc.points.emplace_back(std::cos(end), std::sin(end));
    arc.weights.push_back(1.0);
    // cos(pi/2) and sin(pi) are 1e-16, not 0: snap them so that poles and quarter arcs are exact
    // (a pole's control points then coincide exactly).
    for (Eigen::Vector2d& point : arc.points)
        for (int c = 0; c < 2; ++c)
            if (std::abs(point[c]) < 1e-15)
                point[c] = 0.0;
    knots.insert(knots.end(), {1.0, 1.0, 1.0});
    arc.knots = KnotVector(2, std::move(knots));
    return arc;
}

}  // namespace

BSplineSurface makeRectangle(double lengthX, double lengthY, int degreeU, int degreeV) {
    const char* where = "makeRectangle";
    checkPositive(lengthX, where, "lengthX");
    checkPositive(lengthY, where, "lengthY");
    checkDegree(degreeU, where, "u");
    checkDegree(degreeV, where, "v");
    KnotVector ku = KnotVector::openUniform(degreeU, 1);
    KnotVector kv = KnotVector::openUniform(degreeV, 1);
    // Control points at the Greville abscissae reproduce the linear map x = lengthX * u exactly.
    const std::vector<double> gu = ku.getGrevilleAbscissae(), gv = kv.getGrevilleAbscissae();
    const int nu = ku.getNumBasis(), nv = kv.getNumBasis();
    Eigen::Matrix3Xd P(3, nu * nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i)
            P.col(i + nu * j) << lengthX * gu[i], lengthY * gv[j], 0.0;
    return BSplineSurface(std::move(ku), std::move(kv), std::move(P));
}

BSplineSurface makeCylinderPatch(double radius, double length, double angleStart, double angleEnd,
                                 int degreeAxial) {
    const char* where = "makeCylinderPatch";
    checkPositive(radius, where, "radius");
    checkPositive(length, where, "length");
    checkDegree(degreeAxial, where, "axial");
    const UnitArc arc = makeUnitArc(angleStart, angleEnd, where, "angle");
    // The straight axial direction is linear; placing its control points at the Greville
    // abscissae of the degree-elevated single element is the exact elevation.
    KnotVector ku = KnotVector::openUniform(degreeAxial, 1);
    const std::vector<double> gu = ku.getGrevilleAbscissae();
    const int nu = ku.getNumBasis(), nv = static_cast<int>(arc.points.size());
    Eigen::Matrix3Xd P(3, nu * nv);
    Eigen::VectorXd w(nu * nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            P.col(i + nu * j) << length * gu[i], radius * arc.points[j].x(),
                radius * arc.points[j].y();
            w[i + nu * j] = arc.weights[j];
        }
    return BSplineSurface(std::move(ku), arc.knots, std::move(P), std::move(w));
}

BSplineSurface makeSpherePatch(double radius, double polarStart, double polarEnd,
                               double azimuthStart, double azimuthEnd) {
    const char* where = "makeSpherePatch";
    checkPositive(radius, where, "radius");
    if (!(polarStart >= 0.0) || !(polarEnd <= kPi * (1.0 + 1e-12)))
        throw Error(std::string(where) + ": the polar range [" + std::to_string(polarStart) + ", " +
                    std::to_string(polarEnd) + "] rad must lie within [0, pi]");
    // The meridian is an arc in the (rho, z) half plane: rho = R sin(phi), z = R cos(phi),
    // i.e. the unit arc (cos t, sin t) with t = pi/2 - phi run backwards; build it directly in
    // phi so that u increases with the polar angle.
    const UnitArc meridian = makeUnitArc(polarStart, polarEnd, where, "polar");
    const UnitArc azimuth = makeUnitArc(azimuthStart, azimuthEnd, where, "azimuth");
    const int nu = static_cast<int>(meridian.points.size());
    const int nv = static_cast<int>(azimuth.points.size());
    Eigen::Matrix3Xd P(3, nu * nv);
    Eigen::VectorXd w(nu * nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            // Meridian point (cos phi, sin phi) scaled: z = R cos, rho = R sin. A pole has
            // rho = 0, so its whole row of control points coincides.
            const double z = radius * meridian.points[i].x();
            const double rho = radius * meridian.points[i].y();
            P.col(i + nu * j) << rho * azimuth.points[j].x(), rho * azimuth.points[j].y(), z;
            w[i + nu * j] = meridian.weights[i] * azimuth.weights[j];
        }
    return BSplineSurface(meridian.knots, azimuth.knots, std::move(P), std::move(w));
}

}  // namespace shellmuscle
