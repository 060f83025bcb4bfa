#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>
#include <shellmuscle/bodies/mesh/MeshOffsetSurface.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/model/ThoraxEllipsoidStandIn.h>
#include <shellmuscle/bodies/opensim/OpenSimMuscleAttachments.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

namespace shellmuscle {

namespace {

// Path points closer than this (m) do not define a line of action.
constexpr double kMinDirectionLength_m = 1e-3;
// Spacing (m) of the samples of the straight path tested against the bones for contact.
constexpr double kPathSampleSpacing_m = 2e-3;
// Step (m) of the march that finds how far an attachment curve may reach (narrowing).
constexpr double kReachStep_m = 0.5e-3;

std::string formatMillimetres(double value_m) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.1f mm", value_m * 1e3);
    return buffer;
}

// Gaussian-weighted means by arc length s (standard deviation sigma_m, window of three
// deviations) of the points of `curve`. Beyond each end the curve is continued by its point
// reflection through that end (x(-s) = 2 x(0) - x(s)), so the ends stay where they are and a
// corner next to an end is smoothed like any other.
Eigen::Matrix3Xd calcGaussianMeans(const Eigen::Matrix3Xd& curve, const std::vector<double>& s,
                                   double sigma_m) {
    const int n = static_cast<int>(curve.cols());
    const double length = s[n - 1];
    Eigen::Matrix3Xd means = curve;
    for (int k = 1; k + 1 < n; ++k) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        double weights = 0;
        const auto add = [&](double at_m, const Eigen::Vector3d& x) {
            const double t = (at_m - s[k]) / sigma_m;
            if (std::abs(t) > 3)
                return;
            const double w = std::exp(-0.5 * t * t);
            sum += w * x;
            weights += w;
        };
        for (int j = 0; j < n; ++j) {
            add(s[j], curve.col(j));
            if (j > 0)
                add(-s[j], 2 * curve.col(0) - curve.col(j));
            if (j < n - 1)
                add(2 * length - s[j], 2 * curve.col(n - 1) - curve.col(j));
        }
        means.col(k) = sum / weights;
    }
    return means;
}

// Step 7 of the rule. A Gaussian mean alone moves a curve of curvature kappa by about
// sigma^2 kappa / 2 towards its centre (it shortens an arc); twicing, 2 G(x) - G(G(x)), cancels
// that term, so arcs stay where the march put them while corners (short wavelengths, where G is
// small) are still removed. The result is projected onto the surface.
Eigen::Matrix3Xd smoothOnSurface(const Eigen::Matrix3Xd& curve_B, const ContactSurface& surface,
                                 double sigma_m) {
    const int n = static_cast<int>(curve_B.cols());
    std::vector<double> s(n, 0.0);
    for (int k = 1; k < n; ++k)
        s[k] = s[k - 1] + (curve_B.col(k) - curve_B.col(k - 1)).norm();
    const Eigen::Matrix3Xd once = calcGaussianMeans(curve_B, s, sigma_m);
    const Eigen::Matrix3Xd twice = calcGaussianMeans(once, s, sigma_m);
    Eigen::Matrix3Xd smoothed = curve_B;
    for (int k = 1; k + 1 < n; ++k)
        smoothed.col(k) =
            surface.findSignedDistance(Eigen::Vector3d(2 * once.col(k) - twice.col(k))).p_BClosest;
    return smoothed;
}

}  // namespace

OpenSimMuscleAttachmentRule::OpenSimMuscleAttachmentRule(const ShoulderModelDescription& model,
                                                         std::vector<MuscleGeneratorBone> bones,
                                                         const OpenSimAttachmentOptions& options)
    : m_source(model.source.empty() ? model.name : model.source),
      m_paths(model.musclePaths),
      m_options(options),
      m_bones(std::move(bones)) {
    const auto& o = m_options;
    if (!(o.specificTension_Pa > 0) || !(o.crossSectionAspect > 0) || !(o.minWidth_m > 0) ||
        !(o.maxWidth_m >= o.minWidth_m) || !(o.insertionWidthRatio > 0) ||
        !(o.maxProjectionDistance_m > 0) || !(o.contactMargin_m >= 0) || !(o.thickness_m > 0) ||
        !(o.maxNormalTurn_rad > 0) || !(o.curveSmoothingWidth_m >= 0))
        throw Error(
            "OpenSimMuscleAttachmentRule: tension, aspect, widths, ratio, projection "
            "distance, thickness and normal turn must be positive, the curve smoothing width "
            ">= 0 (maxWidth_m >= minWidth_m)");
    if (!(o.maxTendonFraction >= 0 && o.maxTendonFraction <= 0.8))
        throw Error("OpenSimMuscleAttachmentRule: maxTendonFraction must be in [0, 0.8], got " +
                    std::to_string(o.maxTendonFraction));
    if (o.numCurvePoints < 3 || o.numCurvePoints % 2 == 0)
        throw Error("OpenSimMuscleAttachmentRule: numCurvePoints must be odd and >= 3, got " +
                    std::to_string(o.numCurvePoints));
    for (const auto& b : model.bones)
        m_modelBones.insert(b.name);
    for (const auto& b : m_bones)
        m_modelBones.insert(b.name);
}

const MuscleGeneratorBone* OpenSimMuscleAttachmentRule::findBone(const std::string& muscle,
                                                                 const std::string& name) const {
    for (const auto& b : m_bones)
        if (b.name == name)
            return &b;
    if (!m_modelBones.count(name))
        throw Error(m_source + ": muscle path '" + muscle + "' has a point on unknown bone '" +
                    name + "'");
    return nullptr;
}

Eigen::Matrix3Xd OpenSimMuscleAttachmentRule::spreadEnd(
    const std::string& muscle, const std::string& boneName, const Eigen::Vector3d& p_B,
    const Eigen::Vector3d& d_G, const Eigen::Vector3d& other_G, double width_m,
    double* projection_m, double* spreadWidth_m) const {
    const MuscleGeneratorBone* bone = findBone(muscle, boneName);
    if (!bone || !bone->getMeasureSurface())
        throw Error(m_source + ": muscle path '" + muscle + "' ends on bone '" + boneName +
                    "', which has no surface to spread the attachment on");
    const ContactSurface& surface = *bone->getMeasureSurface();
    const ContactQuery q = surface.findSignedDistance(p_B);
    *projection_m = std::abs(q.distance_m);
    if (*projection_m > m_options.maxProjectionDistance_m)
        throw Error(m_source + ": muscle path '" + muscle + "': the attachment point on '" +
                    boneName + "' lies " + formatMillimetres(*projection_m) +
                    " from the bone surface (limit " +
                    formatMillimetres(m_options.maxProjectionDistance_m) + ")");
    const Eigen::Matrix3d R_BG = bone->X_GB.linear().transpose();
    const Eigen::Vector3d d_B = R_BG * d_G, o_B = R_BG * other_G;
    // Tangent across the line of action at a surface point of normal n, continuing `previous`.
    const auto across = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& previous) {
        Eigen::Vector3d a = n.cross(d_B);
        if (a.norm() < 1e-3)
            a = n.cross(o_B);
        if (a.norm() < 1e-3)
            a = n.cross(Eigen::Vector3d::UnitX());
        if (a.norm() < 1e-3)
            a = n.cross(Eigen::Vector3d::UnitY());
        a.normalize();
        if (previous.squaredNorm() > 0 && a.dot(previous) < 0)
            a = -a;
        return a;
    };
    const Eigen::Vector3d centre = q.p_BClosest;
    const Eigen::Vector3d n0 = surface.findSignedDistance(centre).n_B;
    const Eigen::Vector3d a0 = across(n0, Eigen::Vector3d::Zero());
    // narrowing: the arc length each side keeps the normal within maxNormalTurn_rad of n0
    const double minCosine = std::cos(m_options.maxNormalTurn_rad);
    double half_m = 0.5 * width_m;
    for (const int side : {1, -1}) {
        Eigen::Vector3d p = centre, a = side * a0;
        double reach = 0;
        while (reach < half_m) {
            p = surface.findSignedDistance(Eigen::Vector3d(p + kReachStep_m * a)).p_BClosest;
            const Eigen::Vector3d normal = surface.findSignedDistance(p).n_B;
            if (normal.dot(n0) < minCosine)
                break;
            a = across(normal, a);
            reach += kReachStep_m;
        }
        half_m = std::min(half_m, reach);
    }
    half_m = std::max(half_m, 0.5 * std::min(width_m, m_options.minWidth_m));
    *spreadWidth_m = 2 * half_m;

    const int n = m_options.numCurvePoints, half = (n - 1) / 2;
    const double step = *spreadWidth_m / (n - 1);
    Eigen::Matrix3Xd curve(3, n);
    curve.col(half) = centre;
    for (const int side : {1, -1}) {
        Eigen::Vector3d p = centre, a = side * a0;
        for (int k = 1; k <= half; ++k) {
            p = surface.findSignedDistance(Eigen::Vector3d(p + step * a)).p_BClosest;
            a = across(surface.findSignedDistance(p).n_B, a);
            curve.col(half + side * k) = p;
        }
    }
    if (m_options.curveSmoothingWidth_m > 0)
        return smoothOnSurface(curve, surface, m_options.curveSmoothingWidth_m);
    return curve;
}

Eigen::Matrix3Xd OpenSimMuscleAttachmentRule::spreadAlongBone(
    const std::string& muscle, const std::string& boneName, const Eigen::Vector3d& p_B,
    const Eigen::Vector3d& via_G, double maxLength_m, double* length_m) const {
    const MuscleGeneratorBone* bone = findBone(muscle, boneName);
    const ContactSurface& surface = *bone->getMeasureSurface();  // checked by spreadEnd
    const Eigen::Vector3d via_B = bone->X_GB.inverse() * via_G;
    const double segment_m = (via_B - p_B).norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(segment_m / kReachStep_m)));
    // the segment's samples at their closest points on the bone, up to maxLength_m of arc; past
    // the bone's end they all fall on its tip and are dropped as repeats
    std::vector<Eigen::Vector3d> kept{surface.findSignedDistance(p_B).p_BClosest};
    double arc_m = 0;
    for (int k = 1; k <= samples && arc_m < maxLength_m; ++k) {
        const Eigen::Vector3d x = p_B + (via_B - p_B) * (static_cast<double>(k) / samples);
        Eigen::Vector3d p = surface.findSignedDistance(x).p_BClosest;
        double step = (p - kept.back()).norm();
        if (step < 0.5 * kReachStep_m)
            continue;
        if (arc_m + step > maxLength_m) {  // end exactly at maxLength_m
            p = kept.back() + (p - kept.back()) * ((maxLength_m - arc_m) / step);
            step = maxLength_m - arc_m;
        }
        kept.push_back(p);
        arc_m += step;
    }
    if (arc_m < m_options.minWidth_m)
        return {};
    Eigen::Matrix3Xd curve = MuscleGenerator::resamplePolyline(
        Eigen::Map<const Eigen::Matrix3Xd>(kept[0].data(), 3,
                                           static_cast<Eigen::Index>(kept.size())),
        m_options.numCurvePoints);
    for (int k = 0; k < curve.cols(); ++k)
        curve.col(k) = surface.findSignedDistance(Eigen::Vector3d(curve.col(k))).p_BClosest;
    if (m_options.curveSmoothingWidth_m > 0)
        curve = smoothOnSurface(curve, surface, m_options.curveSmoothingWidth_m);
    *length_m = 0;
    for (int k = 0; k + 1 < curve.cols(); ++k)
        *length_m += (curve.col(k + 1) - curve.col(k)).norm();
    return curve;
}

OpenSimMuscleAttachments OpenSimMuscleAttachmentRule::spread(
    const MusclePathDescription& path) const {
    const std::string& name = path.name;
    const auto& points = path.pathPoints;
    if (points.size() < 2)
        throw Error(m_source + ": muscle path '" + name + "' has " + std::to_string(points.size()) +
                    " point(s); at least 2 are needed");
    std::vector<Eigen::Vector3d> p_G;
    std::set<std::string> contact;
    for (const auto& point : points) {
        const MuscleGeneratorBone* bone = findBone(name, point.bone);
        if (!bone)
            throw Error(m_source + ": muscle path '" + name + "' has a point on bone '" +
                        point.bone + "', which has no surface (not among the generator's bones)");
        p_G.push_back(bone->X_GB * point.p_B_m);
        if (bone->surface)
            contact.insert(bone->name);
    }
    const int last = static_cast<int>(points.size()) - 1;
    // line of action: to the first point more than 1 mm away along the path
    const auto direction = [&](int from, int stepSign) {
        for (int k = from + stepSign; k >= 0 && k <= last; k += stepSign) {
            const Eigen::Vector3d d = p_G[k] - p_G[from];
            if (d.norm() > kMinDirectionLength_m)
                return Eigen::Vector3d(d.normalized());
        }
        throw Error(m_source + ": muscle path '" + name +
                    "': origin and insertion coincide (all points within 1 mm)");
    };
    OpenSimMuscleAttachments out;
    out.originDirection_G = direction(0, 1);
    out.insertionDirection_G = direction(last, -1);
    const Eigen::Vector3d span_G = (p_G[last] - p_G[0]).normalized();

    // contact bones: the bones near the straight path
    for (const auto& bone : m_bones) {
        if (!bone.surface || !bone.getMeasureSurface() || contact.count(bone.name))
            continue;
        const Eigen::Isometry3d X_BG = bone.X_GB.inverse();
        bool near = false;
        for (int k = 0; k < last && !near; ++k) {
            const double length = (p_G[k + 1] - p_G[k]).norm();
            const int samples =
                std::max(1, static_cast<int>(std::ceil(length / kPathSampleSpacing_m)));
            for (int s = 0; s <= samples && !near; ++s) {
                const Eigen::Vector3d p =
                    p_G[k] + (p_G[k + 1] - p_G[k]) * (static_cast<double>(s) / samples);
                near = bone.getMeasureSurface()->findSignedDistance(X_BG * p).distance_m <=
                       m_options.contactMargin_m;
            }
        }
        if (near)
            contact.insert(bone.name);
    }

    const auto& o = m_options;
    out.pcsa_m2 = path.maxIsometricForce_N / o.specificTension_Pa;
    const double rawWidth = std::sqrt(std::max(0.0, o.crossSectionAspect * out.pcsa_m2));
    out.originWidth_m = std::clamp(rawWidth, o.minWidth_m, o.maxWidth_m);
    out.widthClamped = out.originWidth_m != rawWidth;
    out.insertionWidth_m = std::max(o.minWidth_m, o.insertionWidthRatio * out.originWidth_m);

    MuscleSegmentDefinition& def = out.definition;
    def.name = name;
    def.thickness_m = o.thickness_m;
    def.pcsa_m2 = out.pcsa_m2;
    // the tendon's share of the musculotendon length at optimal fibre length (step 4b)
    const double fibre_m = path.optimalFiberLength_m * std::cos(path.pennationAngle_rad);
    if (path.tendonSlackLength_m >= 0 && fibre_m > 0)
        def.tendonFraction =
            std::clamp(path.tendonSlackLength_m / (path.tendonSlackLength_m + fibre_m), 0.0,
                       o.maxTendonFraction);
    def.origin.bone = points.front().bone;
    double spread_m = 0;
    def.origin.p_B_m = spreadEnd(name, def.origin.bone, points.front().p_B_m, out.originDirection_G,
                                 span_G, out.originWidth_m, &out.originProjection_m, &spread_m);
    out.originNarrowed = spread_m < out.originWidth_m;
    if (o.originAlongBoneToVia && last >= 2 && points[1].bone != points[0].bone) {
        double along_m = 0;
        Eigen::Matrix3Xd curve = spreadAlongBone(name, def.origin.bone, points.front().p_B_m,
                                                 p_G[1], out.originWidth_m, &along_m);
        if (curve.cols() > 0) {
            def.origin.p_B_m = std::move(curve);
            out.originAlongBone = true;
            out.originNarrowed = false;
            spread_m = along_m;
        }
    }
    out.originWidth_m = spread_m;
    def.insertion.bone = points.back().bone;
    def.insertion.p_B_m =
        spreadEnd(name, def.insertion.bone, points.back().p_B_m, out.insertionDirection_G, -span_G,
                  out.insertionWidth_m, &out.insertionProjection_m, &spread_m);
    out.insertionNarrowed = spread_m < out.insertionWidth_m;
    out.insertionWidth_m = spread_m;
    for (const auto& bone : m_bones)
        if (contact.count(bone.name))
            def.contactBones.push_back(bone.name);
    const bool broadOrigin = out.originWidth_m >= o.broadWidth_m;
    const bool broadInsertion = out.insertionWidth_m >= o.broadWidth_m;
    def.shape = broadOrigin && broadInsertion ? MuscleShape::BroadToBroad
                : broadOrigin                 ? MuscleShape::BroadToNarrow
                                              : MuscleShape::NarrowToNarrow;
    return out;
}

std::vector<OpenSimMuscleAttachments> OpenSimMuscleAttachmentRule::spreadPaths(
    const std::vector<std::string>& names) const {
    std::vector<OpenSimMuscleAttachments> out;
    if (names.empty()) {
        for (const auto& path : m_paths)
            out.push_back(spread(path));
        return out;
    }
    for (const auto& wanted : names) {
        const auto it = std::find_if(m_paths.begin(), m_paths.end(),
                                     [&](const auto& p) { return p.name == wanted; });
        if (it == m_paths.end())
            throw Error(m_source + ": no muscle path '" + wanted + "'");
        out.push_back(spread(*it));
    }
    return out;
}

std::vector<MuscleGeneratorBone> makeImportedMuscleGeneratorBones(
    const ShoulderModelDescription& model, std::vector<std::string>* notes,
    const MeshOffsetOptions& offsetOptions) {
    // a copy with closed meshes, for makeMuscleGeneratorBones
    ShoulderModelDescription usable = model;
    bool thoraxStandIn = false;
    for (auto& b : usable.bones) {
        if (b.mesh.getNumTriangles() == 0 || MeshCheck::calc(b.mesh).isClosedOutwardSurface())
            continue;
        if (b.name == bone::kThorax) {
            b.mesh = TriangleMesh();
            thoraxStandIn = true;
            continue;
        }
        try {
            int dropped = 0;
            b.mesh = makeClosedOffsetSurface(b.mesh, offsetOptions, &dropped);
            if (notes)
                notes->push_back("bone '" + b.name + "': mesh not closed, replaced by its " +
                                 formatMillimetres(offsetOptions.offset_m) +
                                 " closed offset surface (" +
                                 std::to_string(b.mesh.getNumTriangles()) + " triangles, " +
                                 std::to_string(dropped) + " separate piece(s) dropped)");
        } catch (const Error& e) {
            b.mesh = TriangleMesh();
            if (notes)
                notes->push_back("bone '" + b.name +
                                 "' left out of the muscle generation: its mesh is not closed "
                                 "and its offset surface failed: " +
                                 e.what());
        }
    }
    std::vector<MuscleGeneratorBone> bones = makeMuscleGeneratorBones(usable);
    if (thoraxStandIn) {
        const ThoraxEllipsoidStandIn standIn = ThoraxEllipsoidStandIn::calcFromDescription(model);
        MuscleGeneratorBone thorax;
        thorax.name = bone::kThorax;
        thorax.surface = standIn.muscleSurface;
        thorax.exactSurface = standIn.muscleSurface;
        thorax.X_GB = model.getBone(bone::kThorax).X_TB;
        bones.insert(bones.begin(), thorax);
        if (notes)
            notes->push_back(
                "thorax mesh not closed: the muscles touch and are measured against "
                "the ThoraxEllipsoidStandIn muscle surface (ellipsoid scale " +
                std::to_string(standIn.scale) + ", intersected with its copy " +
                formatMillimetres(standIn.muscleShift_m) + " lower; " +
                std::to_string(standIn.muscleBoneVerticesInside) +
                " vertices of other bones inside)");
    }
    return bones;
}

}  // namespace shellmuscle
