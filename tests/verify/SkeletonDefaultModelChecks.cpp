// Suite "skeleton": the embedded default model (assets/default_model) as a solid, anatomical
// model.
// - meshes: MeshCheck counts (boundary, non-manifold and inconsistent edges, inward components,
//   self-intersections) are 0 for every bone, and the signed volume is positive;
// - anatomy: dimensions measured on the model (landmark distances, mesh extents, a humeral head
//   radius fitted to the mesh) against published adult male values (DefaultModelGenerator.cpp,
//   assets/default_model/README.md), tolerance about the reported spread relative to the mean;
//   rows marked "design value" or "plausibility value" compare with a number of the generator
//   that has no source of its own (they check the meshes keep it, not the anatomy);
// - landmarks: IJ, PX, C7, T8, SC, AC, AA, TS, AI, PC, EM, EL lie on their bone's surface
//   (|signed distance to the mesh| <= 4 mm, the bound of tests/bodies/DefaultModelTest.cpp: the
//   generator places landmarks on the separate implicit shapes before they are blended with
//   smooth unions of 2-10 mm radius, which bulge by up to a quarter of the radius, and meshes
//   the thorax with 15 mm triangles); GH is the centre of the head (distance to the humerus mesh
//   = head radius within 5 %);
// - ISB frames (Wu et al. 2005): every bone frame is right-handed and equals the frame built
//   from its landmarks by the ISB definitions, recomputed here independently (1e-9).

#include "VerifyRegistry.h"

#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle::verify {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kLandmarkOnSurface_m = 4e-3;
constexpr double kFrameTolerance = 1e-9;

const ShoulderModelDescription& defaultModel() {
    static const ShoulderModelDescription model = loadDefaultShoulderModel();
    return model;
}

Vec3 inThorax(const std::string& bone, const std::string& landmark) {
    const BoneDescription& b = defaultModel().getBone(bone);
    return b.X_TB * b.landmarks_B_m.at(landmark);
}

// Extent of a bone's mesh along a unit direction of the thorax frame (m).
double calcExtent(const std::string& bone, const Vec3& direction_T) {
    const BoneDescription& b = defaultModel().getBone(bone);
    const Eigen::RowVectorXd s =
        (b.X_TB.linear().transpose() * direction_T).transpose() * b.mesh.vertices_m;
    return s.maxCoeff() - s.minCoeff();
}

std::vector<Row> checkMeshes(const Options&) {
    std::vector<Row> rows;
    for (const BoneDescription& b : defaultModel().bones) {
        const MeshCheck c = MeshCheck::calc(b.mesh);
        const std::string p = "default model: " + b.name + " mesh: ";
        rows.push_back(bound(p + "boundary edges", 0, c.numBoundaryEdges));
        rows.push_back(bound(p + "non-manifold edges", 0, c.numNonManifoldEdges));
        rows.push_back(bound(p + "inconsistently oriented edges", 0, c.numInconsistentEdges));
        rows.push_back(bound(p + "inward components", 0, c.numInwardComponents));
        rows.push_back(bound(p + "self-intersecting triangle pairs", 0, c.numSelfIntersections));
        rows.push_back(bound(p + "components - 1", 0, c.numComponents - 1));
        // outward: positive volume, written as -volume <= 0
        rows.push_back(bound(p + "minus signed volume (m^3)", 0, -c.signedVolume_m3));
    }
    return rows;
}

// Median distance from GH of the humerus vertices within 45 deg of the direction to the glenoid:
// the radius of the head's articular surface as the mesh has it.
double calcHeadRadiusFromMesh() {
    const ShoulderModelDescription& m = defaultModel();
    const BoneDescription& h = m.getBone(bone::kHumerus);
    const BoneDescription& s = m.getBone(bone::kScapula);
    const Vec3 toGlenoid_T = s.X_TB.linear() * (m.glenoid.p_ScCentre_m - s.landmarks_B_m.at("GH"));
    const Vec3 d_H = (h.X_TB.linear().transpose() * toGlenoid_T).normalized();
    std::vector<double> r;
    for (int i = 0; i < h.mesh.getNumVertices(); ++i) {
        const Vec3 v = Vec3(h.mesh.vertices_m.col(i)) - h.landmarks_B_m.at("GH");
        if (v.normalized().dot(d_H) > std::cos(M_PI / 4))
            r.push_back(v.norm());
    }
    if (r.empty())
        return NAN;
    std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
    return r[r.size() / 2];
}

// Height (superior-inferior) and width (anterior-posterior) of the glenoid on the mesh: extent
// along the glenoid's superior and anterior axes of the scapula vertices more than 0.5 mm lateral
// of the plane through the bony glenoid centre and within 30 mm of its axis: the raised rim and
// the articular surface around the centre (neck and coracoid base lie medial of that plane).
Eigen::Vector2d calcGlenoidFaceFromMesh() {
    const ShoulderModelDescription& m = defaultModel();
    const BoneDescription& s = m.getBone(bone::kScapula);
    const GlenoidDescription& g = m.glenoid;
    const Vec3 a = g.e_ScSuperior.cross(g.n_ScNormal);
    double sMin = 1, sMax = -1, aMin = 1, aMax = -1;
    for (int i = 0; i < s.mesh.getNumVertices(); ++i) {
        const Vec3 q = Vec3(s.mesh.vertices_m.col(i)) - g.p_ScCentre_m;
        const double h = q.dot(g.n_ScNormal);
        if (h < 0.5e-3 || (q - h * g.n_ScNormal).norm() > 0.030)
            continue;
        sMin = std::min(sMin, q.dot(g.e_ScSuperior));
        sMax = std::max(sMax, q.dot(g.e_ScSuperior));
        aMin = std::min(aMin, q.dot(a));
        aMax = std::max(aMax, q.dot(a));
    }
    return Eigen::Vector2d(sMax - sMin, aMax - aMin);
}

std::vector<Row> checkAnatomy(const Options&) {
    const ShoulderModelDescription& m = defaultModel();
    const std::string p = "default model anatomy: ";
    std::vector<Row> rows;
    // clavicle: 149 mm SC-AC in adult males (Rios et al. 2007), spread about 10 mm
    rows.push_back(match(p + "clavicle length SC-AC (m)", 0.149,
                         (inThorax(bone::kClavicle, "SC") - inThorax(bone::kClavicle, "AC")).norm(),
                         0.07));
    // humerus: maximum length 335 mm for a 1.75 m male (Trotter & Gleser 1952 regression,
    // stature = 2.89 humerus + 78.1 cm), spread about 5 %
    const BoneDescription& h = m.getBone(bone::kHumerus);
    rows.push_back(match(p + "humerus maximum length (mesh extent along Yh) (m)", 0.335,
                         calcExtent(bone::kHumerus, h.X_TB.linear().col(1)), 0.05));
    // upper arm: shoulder to elbow joint centre 281.7 mm (de Leva 1996, males), spread about 7 %
    rows.push_back(match(p + "upper arm GH to elbow centre vs de Leva 1996 (m)", 0.2817,
                         (h.X_TB * m.elbow.p_HCentre_m - inThorax(bone::kHumerus, "GH")).norm(),
                         0.07));
    // epicondylar width: a design value of the generator (no source of its own)
    rows.push_back(match(p + "humerus epicondylar width EM-EL (design value) (m)", 0.064,
                         (inThorax(bone::kHumerus, "EM") - inThorax(bone::kHumerus, "EL")).norm(),
                         0.10));
    // humeral head radius 24 mm, about 22-26 mm (Iannotti et al. 1992)
    rows.push_back(
        match(p + "humeral head radius (description) (m)", 0.024, m.humeralHead.radius_m, 0.09));
    rows.push_back(match(p + "humeral head radius (median over the mesh's articular vertices) (m)",
                         0.024, calcHeadRadiusFromMesh(), 0.09));
    // glenoid 37.5 x 27.8 mm in males (Churchill et al. 2001), spread about 10 %
    rows.push_back(match(p + "glenoid height (description rim) (m)", 0.0375,
                         2 * m.glenoid.rimRadiusSuperiorInferior_m, 0.10));
    rows.push_back(match(p + "glenoid width (description rim) (m)", 0.0278,
                         2 * m.glenoid.rimRadiusAnteriorPosterior_m, 0.10));
    const Eigen::Vector2d face = calcGlenoidFaceFromMesh();
    rows.push_back(
        match(p + "glenoid height (articular face on the mesh) (m)", 0.0375, face[0], 0.15));
    rows.push_back(
        match(p + "glenoid width (articular face on the mesh) (m)", 0.0278, face[1], 0.15));
    // scapula: height superior to inferior angle about 165 mm, TS-AA about 120 mm, TS-AI about
    // 117 mm (design values of the generator, see the README)
    rows.push_back(match(p + "scapula height AS-AI (design value) (m)", 0.165,
                         (inThorax(bone::kScapula, "AS") - inThorax(bone::kScapula, "AI")).norm(),
                         0.10));
    const BoneDescription& s = m.getBone(bone::kScapula);
    rows.push_back(match(p + "scapula mesh extent along Ys (design value) (m)", 0.165,
                         calcExtent(bone::kScapula, s.X_TB.linear().col(1)), 0.10));
    rows.push_back(match(p + "scapula width TS-AA (design value) (m)", 0.120,
                         (inThorax(bone::kScapula, "TS") - inThorax(bone::kScapula, "AA")).norm(),
                         0.10));
    rows.push_back(match(p + "scapula medial border TS-AI (design value) (m)", 0.117,
                         (inThorax(bone::kScapula, "TS") - inThorax(bone::kScapula, "AI")).norm(),
                         0.10));
    // thorax: IJ-PX 187 mm, IJ-C7 152 mm (generator design values); ribcage width and depth
    // about 280 and 200 mm (plausibility values without a source of their own, see the README)
    rows.push_back(match(p + "sternum IJ-PX (design value) (m)", 0.187,
                         (inThorax(bone::kThorax, "IJ") - inThorax(bone::kThorax, "PX")).norm(),
                         0.10));
    rows.push_back(match(p + "IJ-C7 (design value) (m)", 0.152,
                         (inThorax(bone::kThorax, "IJ") - inThorax(bone::kThorax, "C7")).norm(),
                         0.10));
    rows.push_back(match(p + "thorax width, mesh extent along Zt (plausibility value) (m)", 0.280,
                         calcExtent(bone::kThorax, Vec3::UnitZ()), 0.12));
    rows.push_back(
        match(p + "thorax depth, mesh extent along Xt with spine (plausibility value) (m)", 0.200,
              calcExtent(bone::kThorax, Vec3::UnitX()), 0.15));
    // forearm: elbow to wrist joint centre 268.9 mm (de Leva 1996, males)
    rows.push_back(match(p + "forearm elbow centre to mid-styloid vs de Leva 1996 (m)", 0.2689,
                         (m.getBone(bone::kHumerus).X_TB * m.elbow.p_HCentre_m -
                          0.5 * (inThorax(bone::kForearm, "US") + inThorax(bone::kForearm, "RS")))
                             .norm(),
                         0.07));
    return rows;
}

std::vector<Row> checkLandmarks(const Options&) {
    const ShoulderModelDescription& m = defaultModel();
    const std::vector<std::pair<std::string, std::vector<std::string>>> surface = {
        {bone::kThorax, {"IJ", "PX", "C7", "T8"}},
        {bone::kClavicle, {"SC", "AC"}},
        {bone::kScapula, {"AA", "TS", "AI", "PC", "AC"}},
        {bone::kHumerus, {"EM", "EL"}}};
    std::vector<Row> rows;
    for (const auto& [boneName, names] : surface) {
        const BoneDescription& b = m.getBone(boneName);
        const MeshSignedDistance distance(b.mesh);
        for (const std::string& n : names) {
            const std::string check =
                "default model landmark " + n + ": |distance to the " + boneName + " mesh| (m)";
            const auto it = b.landmarks_B_m.find(n);
            if (it == b.landmarks_B_m.end()) {
                Row r = bound(check, kLandmarkOnSurface_m, INFINITY);
                r.status = "ERROR: landmark missing";
                rows.push_back(r);
                continue;
            }
            rows.push_back(bound(check, kLandmarkOnSurface_m,
                                 std::abs(distance.findSignedDistance(it->second).distance_m)));
        }
    }
    const BoneDescription& h = m.getBone(bone::kHumerus);
    const MeshSignedDistance humerus(h.mesh);
    rows.push_back(
        match("default model landmark GH: depth inside the humerus mesh vs head radius (m)",
              m.humeralHead.radius_m,
              -humerus.findSignedDistance(h.landmarks_B_m.at("GH")).distance_m, 0.05));
    return rows;
}

Eigen::Matrix3d axes(const Vec3& x, const Vec3& y, const Vec3& z) {
    Eigen::Matrix3d R;
    R << x, y, z;
    return R;
}

std::vector<Row> checkFrames(const Options&) {
    const ShoulderModelDescription& m = defaultModel();
    std::vector<Row> rows;
    auto add = [&](const std::string& bone, const Eigen::Matrix3d& R_isb, const Vec3& origin_T) {
        const Eigen::Isometry3d& X = m.getBone(bone).X_TB;
        const std::string p = "default model ISB frame " + bone + ": ";
        rows.push_back(bound(p + "|det R - 1| (right-handed)", kFrameTolerance,
                             std::abs(X.linear().determinant() - 1)));
        rows.push_back(
            bound(p + "|R^T R - I|", kFrameTolerance,
                  (X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).norm()));
        rows.push_back(
            bound(p + "|R - R(landmarks)|", kFrameTolerance, (X.linear() - R_isb).norm()));
        rows.push_back(bound(p + "origin offset from its landmark (m)", kFrameTolerance,
                             (X.translation() - origin_T).norm()));
    };
    // thorax: Yt from mid(PX, T8) to mid(IJ, C7), Zt normal to the plane (IJ, C7, mid(PX, T8))
    // pointing right, Xt = Yt x Zt (forward); origin IJ
    const Vec3 IJ = inThorax(bone::kThorax, "IJ"), C7 = inThorax(bone::kThorax, "C7"),
               PX = inThorax(bone::kThorax, "PX"), T8 = inThorax(bone::kThorax, "T8");
    {
        const Vec3 y = (0.5 * (IJ + C7) - 0.5 * (PX + T8)).normalized();
        Vec3 z = (C7 - IJ).cross(0.5 * (PX + T8) - IJ).normalized();
        z -= z.dot(y) * y;
        z.normalize();
        add(bone::kThorax, axes(y.cross(z), y, z), IJ);
    }
    // clavicle: Zc from SC to AC, Xc normal to Zc and Yt (forward), Yc = Zc x Xc; origin SC
    {
        const Vec3 SC = inThorax(bone::kClavicle, "SC"), AC = inThorax(bone::kClavicle, "AC");
        const Vec3 z = (AC - SC).normalized();
        const Vec3 x = Vec3::UnitY().cross(z).normalized();
        add(bone::kClavicle, axes(x, z.cross(x), z), SC);
    }
    // scapula: Zs from TS to AA, Xs normal to the plane (AI, AA, TS) pointing forward,
    // Ys = Zs x Xs; origin AA
    {
        const Vec3 AA = inThorax(bone::kScapula, "AA"), TS = inThorax(bone::kScapula, "TS"),
                   AI = inThorax(bone::kScapula, "AI");
        const Vec3 z = (AA - TS).normalized();
        Vec3 x = (AA - AI).cross(TS - AI).normalized();
        if (x.x() < 0)
            x = -x;
        add(bone::kScapula, axes(x, z.cross(x), z), AA);
    }
    // humerus (first option): Yh from mid(EL, EM) to GH, Xh normal to the plane (EL, EM, GH)
    // pointing forward, Zh = Xh x Yh; origin GH
    {
        const Vec3 GH = inThorax(bone::kHumerus, "GH"), EM = inThorax(bone::kHumerus, "EM"),
                   EL = inThorax(bone::kHumerus, "EL");
        const Vec3 y = (GH - 0.5 * (EM + EL)).normalized();
        Vec3 x = (EL - GH).cross(EM - GH).normalized();
        if (x.x() < 0)
            x = -x;
        add(bone::kHumerus, axes(x, y, x.cross(y)), GH);
    }
    return rows;
}

SHELLMUSCLE_VERIFY_CHECK("skeleton", "default model: meshes are closed outward solids",
                         checkMeshes);
SHELLMUSCLE_VERIFY_CHECK("skeleton", "default model: anatomical dimensions", checkAnatomy);
SHELLMUSCLE_VERIFY_CHECK("skeleton", "default model: landmarks on their bones", checkLandmarks);
SHELLMUSCLE_VERIFY_CHECK("skeleton", "default model: ISB frames from the landmarks", checkFrames);

}  // namespace
}  // namespace shellmuscle::verify
