#include <shellmuscle/Error.h>
#include <shellmuscle/generation/MuscleInitialPath.h>
#include <shellmuscle/generation/Polyline.h>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

namespace {

// Samples per polyline segment of the smooth curve through the guide points.
constexpr int kGuideSamplesPerSegment = 40;

// `iterations` of smoothing and push-out along the distance gradient of the path grid
// (column a + nA b) from `start` (MusclePathPush::Gradient).
Eigen::Matrix3Xd pushAlongGradient(const MuscleBoneSet& bones,
                                   const MuscleGeneratorOptions& options,
                                   const Eigen::Matrix3Xd& start, int nA, int nB,
                                   const std::vector<int>& guideIndex,
                                   const std::vector<std::string>& contactBones, int iterations) {
    Eigen::Matrix3Xd grid = start;
    Eigen::Matrix3Xd smoothed = grid;
    const double c = options.pathClearance_m;
    for (int it = 0; it < iterations; ++it) {
        // Laplacian smoothing (Jacobi, so the result does not depend on the visiting order)
        for (int b = 0; b < nB; ++b)
            for (int a = 1; a + 1 < nA; ++a) {
                if (!guideIndex.empty() && a == guideIndex[b])
                    continue;  // the guide points stay (they are only pushed out of bone)
                Eigen::Vector3d mean = grid.col(a - 1 + nA * b) + grid.col(a + 1 + nA * b);
                int count = 2;
                // across only between the two side paths: smoothing a side path towards its
                // one inner neighbour would narrow the sheet at every iteration
                if (b > 0 && b + 1 < nB) {
                    mean += grid.col(a + nA * (b - 1)) + grid.col(a + nA * (b + 1));
                    count += 2;
                }
                mean /= count;
                smoothed.col(a + nA * b) =
                    grid.col(a + nA * b) + options.pathSmoothing * (mean - grid.col(a + nA * b));
            }
        grid = smoothed;
        // push out of every contact bone along the distance gradient
        for (int b = 0; b < nB; ++b)
            for (int a = 1; a + 1 < nA; ++a) {
                Eigen::Vector3d x = grid.col(a + nA * b);
                for (const auto& name : contactBones) {
                    const MuscleGeneratorBone& bone = bones.getBone(name);
                    const ContactQuery q =
                        bone.surface->findSignedDistance(bone.X_GB.inverse() * x);
                    if (q.distance_m < c)
                        x += (c - q.distance_m) * (bone.X_GB.linear() * q.n_B);
                }
                grid.col(a + nA * b) = x;
            }
        smoothed = grid;
    }
    return grid;
}

// The path grid lowered onto the bones from outside (MusclePathPush::LoweredFromOutside), from
// the straight lines `lines` (same layout).
Eigen::Matrix3Xd lowerOntoBones(const MuscleBoneSet& bones, const MuscleGeneratorOptions& options,
                                const Eigen::Matrix3Xd& lines, int nA, int nB,
                                const std::vector<int>& guideIndex,
                                const std::vector<std::string>& contactBones) {
    const int n = nA * nB;
    // unit normal of the ruled sheet through the lines (central differences, one-sided at the
    // sides and the ends)
    Eigen::Matrix3Xd normal(3, n);
    for (int b = 0; b < nB; ++b)
        for (int a = 0; a < nA; ++a) {
            const int a0 = std::clamp(a - 1, 0, nA - 2), b0 = std::max(0, b - 1),
                      b1 = std::min(nB - 1, b + 1);
            const Eigen::Vector3d along = lines.col(a0 + 1 + nA * b) - lines.col(a0 + nA * b);
            const Eigen::Vector3d across = lines.col(a + nA * b1) - lines.col(a + nA * b0);
            const Eigen::Vector3d nrm = along.cross(across);
            if (!(nrm.norm() > 1e-12 * along.squaredNorm()))
                throw Error(
                    "MuscleGenerator: the straight lines between the attachments are "
                    "degenerate (the attachment curves run along the line of action)");
            normal.col(a + nA * b) = nrm.normalized();
        }
    const double c = options.pathClearance_m;
    // the side of the sheet the bones are left on: where most of the depth inside them points
    double vote = 0;
    for (int b = 0; b < nB; ++b)
        for (int a = 1; a + 1 < nA; ++a) {
            const int i = a + nA * b;
            for (const auto& name : contactBones) {
                const MuscleGeneratorBone& bone = bones.getBone(name);
                const ContactQuery q = bone.surface->findSignedDistance(
                    bone.X_GB.inverse() * Eigen::Vector3d(lines.col(i)));
                if (q.distance_m < c)
                    vote += (c - q.distance_m) * (bone.X_GB.linear() * q.n_B).dot(normal.col(i));
            }
        }
    const double side = vote < 0 ? -1.0 : 1.0;
    // lift profile sin(pi t) along each line (0 at the attachments)
    Eigen::VectorXd profile(n);
    for (int b = 0; b < nB; ++b)
        for (int a = 0; a < nA; ++a)
            profile(a + nA * b) = std::sin(M_PI * a / (nA - 1));
    const auto lifted = [&](double height_m) {
        Eigen::Matrix3Xd x = lines;
        for (int i = 0; i < n; ++i)
            x.col(i) += side * height_m * profile(i) * normal.col(i);
        return x;
    };
    const auto clearsBones = [&](const Eigen::Matrix3Xd& x) {
        for (int b = 0; b < nB; ++b)
            for (int a = 1; a + 1 < nA; ++a)
                if (bones.findSignedDistance(x.col(a + nA * b), contactBones) < c)
                    return false;
        return true;
    };
    // the lowest arc of 5, 10, 20, 40 or 80 mm that clears every bone
    double height_m = 5e-3;
    while (height_m < 0.08 && !clearsBones(lifted(height_m)))
        height_m *= 2;
    // lowered in steps of at most half the clearance; each step pushes the points it brought
    // into a bone back out along the distance gradient, which near the surface of a bone
    // approached from outside points back to that side
    const int steps = static_cast<int>(std::ceil(height_m / (0.5 * c)));
    Eigen::Matrix3Xd x = lifted(height_m);
    for (int k = 0; k < steps; ++k) {
        for (int b = 0; b < nB; ++b)
            for (int a = 1; a + 1 < nA; ++a) {
                const int i = a + nA * b;
                x.col(i) -= side * (height_m / steps) * profile(i) * normal.col(i);
            }
        // one iteration of smoothing and push-out
        x = pushAlongGradient(bones, options, x, nA, nB, guideIndex, contactBones, 1);
    }
    return pushAlongGradient(bones, options, x, nA, nB, guideIndex, contactBones,
                             options.pathIterations);
}

}  // namespace

MuscleInitialPath::MuscleInitialPath(const MuscleBoneSet& bones,
                                     const MuscleGeneratorOptions& options,
                                     const MuscleSegmentDefinition& def,
                                     const Eigen::Matrix3Xd& origin_G,
                                     const Eigen::Matrix3Xd& insertion_G, int numAlong,
                                     int numAcross, const std::vector<std::string>& contactBones)
    : m_numAlong(numAlong), m_numAcross(numAcross) {
    const int nA = numAlong, nB = numAcross;
    m_origin_G = Polyline::resample(origin_G, nB);
    m_insertion_G = Polyline::resample(insertion_G, nB);
    if (def.guide.p_B_m.cols() > 0) {
        if (!def.guide.p_B_m.allFinite())
            throw Error("MuscleGenerator: muscle '" + def.name + "': non-finite guide point");
        const Eigen::Matrix3Xd g_G = bones.getBone(def.guide.bone).X_GB * def.guide.p_B_m;
        m_guide_G =
            Polyline::resample(Polyline::calcSmoothCurveThrough(g_G, kGuideSamplesPerSegment), nB);
        // the guide runs across in the sense of the origin curve as used
        const Eigen::Matrix3Xd& O = m_origin_G;
        if ((m_guide_G.col(0) - O.col(0)).norm() + (m_guide_G.col(nB - 1) - O.col(nB - 1)).norm() >
            (m_guide_G.col(0) - O.col(nB - 1)).norm() + (m_guide_G.col(nB - 1) - O.col(0)).norm())
            m_guide_G = m_guide_G.rowwise().reverse().eval();
    }
    const Eigen::Matrix3Xd lines =
        makeGuidedLines(m_origin_G, m_guide_G, m_insertion_G, nA, &m_guideIndex);
    if (options.pathPush == MusclePathPush::LoweredFromOutside) {
        m_grid_G = lowerOntoBones(bones, options, lines, nA, nB, m_guideIndex, contactBones);
        m_push = MusclePathPush::LoweredFromOutside;
    } else {
        m_grid_G = pushAlongGradient(bones, options, lines, nA, nB, m_guideIndex, contactBones,
                                     options.pathIterations);
        m_push = MusclePathPush::Gradient;
    }
}

Eigen::Matrix3Xd MuscleInitialPath::makeGuidedLines(const Eigen::Matrix3Xd& origin,
                                                    const Eigen::Matrix3Xd& guide,
                                                    const Eigen::Matrix3Xd& insertion, int nA,
                                                    std::vector<int>* guideIndex) {
    const int nB = static_cast<int>(origin.cols());
    if (nA < 3 || insertion.cols() != nB || (guide.cols() != 0 && guide.cols() != nB))
        throw Error(
            "MuscleInitialPath::makeGuidedLines: origin, guide and insertion need the same "
            "number of points and nA >= 3");
    if (guideIndex)
        guideIndex->clear();
    Eigen::Matrix3Xd grid(3, nA * nB);
    for (int b = 0; b < nB; ++b) {
        const Eigen::Vector3d o = origin.col(b), i = insertion.col(b);
        if (guide.cols() == 0) {
            for (int a = 0; a < nA; ++a) {
                const double t = double(a) / (nA - 1);
                grid.col(a + nA * b) = (1 - t) * o + t * i;
            }
            continue;
        }
        const Eigen::Vector3d g = guide.col(b), d = i - o;
        const double t = d.squaredNorm() > 0 ? (g - o).dot(d) / d.squaredNorm() : 0.5;
        const int ag = std::clamp(static_cast<int>(std::lround(t * (nA - 1))), 1, nA - 2);
        if (guideIndex)
            guideIndex->push_back(ag);
        for (int a = 0; a <= ag; ++a)
            grid.col(a + nA * b) = o + (double(a) / ag) * (g - o);
        for (int a = ag + 1; a < nA; ++a)
            grid.col(a + nA * b) = g + (double(a - ag) / (nA - 1 - ag)) * (i - g);
    }
    return grid;
}

}  // namespace shellmuscle
