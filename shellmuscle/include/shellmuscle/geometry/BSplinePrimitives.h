#pragma once
/// @file
/// Exact NURBS patches of simple shapes, used by the shell benchmarks and tests.

#include <shellmuscle/geometry/BSplineSurface.h>

namespace shellmuscle {

/// Flat rectangle [0, lengthX] x [0, lengthY] in the z = 0 plane, degree (p, q), one element;
/// refine with BSplineSurface::refine. Units of the lengths (m). Parameter domain [0, 1]^2 with
/// x = lengthX u, y = lengthY v; the normal is +z.
BSplineSurface makeRectangle(double lengthX, double lengthY, int degreeU, int degreeV);

/// Exact cylinder patch of radius R about the x axis: u along the axis x in [0, length], v along
/// the arc from angle angleStart to angleEnd (rad, measured from +y towards +z; at most pi/2 per
/// rational quadratic segment, more segments are used for larger arcs). Degree (1 along u is
/// elevated to) degreeAxial >= 1, degree 2 along the arc. Parameter domain [0, 1]^2. Since u runs
/// along +x and v towards increasing angle, the normal x_u cross x_v points towards the axis.
/// @throws shellmuscle::Error for non-positive sizes, an empty or more than full-turn arc, or a
/// degree outside 1..kMaxBSplineDegree
BSplineSurface makeCylinderPatch(double radius, double length, double angleStart, double angleEnd,
                                 int degreeAxial = 2);

/// Exact sphere patch of radius R centred at the origin, as a surface of revolution about z:
/// u along the meridian from polar angle polarStart to polarEnd (rad from +z, 0 is the north
/// pole; a pole gives a degenerate edge), v along longitude from azimuthStart to azimuthEnd (rad
/// from +x towards +y). Degree 2 in both directions, rational, parameter domain [0, 1]^2; the
/// normal x_u cross x_v points outwards (away from the centre).
/// @throws shellmuscle::Error for a non-positive radius, a polar range outside [0, pi] or an
/// empty range
BSplineSurface makeSpherePatch(double radius, double polarStart, double polarEnd,
                               double azimuthStart, double azimuthEnd);

}  // namespace shellmuscle
