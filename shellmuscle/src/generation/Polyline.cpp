#include <shellmuscle/Error.h>
#include <shellmuscle/generation/Polyline.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace shellmuscle {

Eigen::Matrix3Xd Polyline::resample(const Eigen::Matrix3Xd& polyline, int count) {
    if (polyline.cols() == 0)
        throw Error("Polyline::resample: empty polyline");
    if (count < 1)
        throw Error("Polyline::resample: count must be >= 1");
    const int n = static_cast<int>(polyline.cols());
    std::vector<double> s(n, 0.0);
    for (int i = 1; i < n; ++i)
        s[i] = s[i - 1] + (polyline.col(i) - polyline.col(i - 1)).norm();
    Eigen::Matrix3Xd out(3, count);
    if (n == 1 || s.back() <= 0) {
        for (int k = 0; k < count; ++k)
            out.col(k) = polyline.col(0);
        return out;
    }
    int seg = 0;
    for (int k = 0; k < count; ++k) {
        const double target = count == 1 ? 0.0 : s.back() * k / (count - 1);
        while (seg < n - 2 && s[seg + 1] < target)
            ++seg;
        const double len = s[seg + 1] - s[seg];
        const double t = len > 0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
        out.col(k) = (1 - t) * polyline.col(seg) + t * polyline.col(seg + 1);
    }
    out.col(0) = polyline.col(0);
    out.col(count - 1) = polyline.col(n - 1);
    return out;
}

double Polyline::calcDistance(const Eigen::Vector3d& p, const Eigen::Matrix3Xd& line) {
    if (line.cols() == 0)
        return 1e300;
    double best = (p - line.col(0)).norm();
    for (int i = 0; i + 1 < line.cols(); ++i) {
        const Eigen::Vector3d a = line.col(i), ab = line.col(i + 1) - a;
        const double l2 = ab.squaredNorm();
        const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, (p - a - t * ab).norm());
    }
    return best;
}

Eigen::Matrix3Xd Polyline::calcSmoothCurveThrough(const Eigen::Matrix3Xd& p, int perSegment) {
    const int n = static_cast<int>(p.cols());
    if (n < 3)
        return p;
    auto point = [&](int i) -> Eigen::Vector3d {
        if (i < 0)
            return 2 * p.col(0) - p.col(1);
        if (i >= n)
            return 2 * p.col(n - 1) - p.col(n - 2);
        return p.col(i);
    };
    Eigen::Matrix3Xd out(3, (n - 1) * perSegment + 1);
    int k = 0;
    for (int i = 0; i + 1 < n; ++i) {
        const Eigen::Vector3d P0 = point(i - 1), P1 = point(i), P2 = point(i + 1),
                              P3 = point(i + 2);
        const double t0 = 0, t1 = t0 + std::sqrt((P1 - P0).norm()),
                     t2 = t1 + std::sqrt((P2 - P1).norm()), t3 = t2 + std::sqrt((P3 - P2).norm());
        for (int j = 0; j < perSegment; ++j) {
            const double t = t1 + (t2 - t1) * double(j) / perSegment;
            const Eigen::Vector3d A1 = ((t1 - t) * P0 + (t - t0) * P1) / (t1 - t0);
            const Eigen::Vector3d A2 = ((t2 - t) * P1 + (t - t1) * P2) / (t2 - t1);
            const Eigen::Vector3d A3 = ((t3 - t) * P2 + (t - t2) * P3) / (t3 - t2);
            const Eigen::Vector3d B1 = ((t2 - t) * A1 + (t - t0) * A2) / (t2 - t0);
            const Eigen::Vector3d B2 = ((t3 - t) * A2 + (t - t1) * A3) / (t3 - t1);
            out.col(k++) = ((t2 - t) * B1 + (t - t1) * B2) / (t2 - t1);
        }
    }
    out.col(k) = p.col(n - 1);
    return out;
}

}  // namespace shellmuscle
