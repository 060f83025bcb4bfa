#pragma once
/// @file
/// Polylines of points in 3D (columns of a 3 x n matrix, m): resampling by arc length, the
/// distance of a point to them and a smooth curve through their points.

#include <Eigen/Core>

namespace shellmuscle {

/// Operations on a polyline given as the columns of a 3 x n matrix (m).
class Polyline {
public:
    /// Points at equal arc length along a polyline (first and last kept); a single point is
    /// repeated. @throws shellmuscle::Error if the polyline is empty or count < 1
    static Eigen::Matrix3Xd resample(const Eigen::Matrix3Xd& polyline, int count);
    /// Distance (m) from p to a polyline (a point set of one point: the distance to it; 1e300
    /// for an empty one).
    static double calcDistance(const Eigen::Vector3d& p, const Eigen::Matrix3Xd& line);
    /// A C1 curve through the points of a polyline (centripetal Catmull-Rom, end tangents by
    /// reflection), sampled at `perSegment` points per segment and ending at the last point;
    /// fewer than 3 points are returned as they are. The points of an attachment are corners of
    /// the polyline; a B-spline edge with a few control points cannot follow a corner, so the
    /// curve through them is made smooth first.
    static Eigen::Matrix3Xd calcSmoothCurveThrough(const Eigen::Matrix3Xd& p, int perSegment);
};

}  // namespace shellmuscle
