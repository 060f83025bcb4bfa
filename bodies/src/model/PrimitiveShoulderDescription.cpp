#include <shellmuscle/bodies/distance/EllipsoidContactSurface.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>
#include <shellmuscle/bodies/model/IsbFrames.h>
#include <shellmuscle/bodies/model/PrimitiveShoulderDescription.h>

#include <Eigen/Geometry>

namespace shellmuscle {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

const Vector3d kThoraxCentre_T(-0.08, -0.15, 0.0);
const Vector3d kThoraxRadii_m(0.10, 0.20, 0.13);

EllipsoidContactSurface makeThoraxEllipsoid() {
    Eigen::Isometry3d X_TE = Eigen::Isometry3d::Identity();
    X_TE.translation() = kThoraxCentre_T;
    return EllipsoidContactSurface(kThoraxRadii_m, X_TE);
}

// The point of the thorax ellipsoid's posterior side above (y, z), moved `offset_m` outwards.
Vector3d onPosteriorThorax(double y_m, double z_m, double offset_m) {
    const Vector3d u((y_m - kThoraxCentre_T.y()) / kThoraxRadii_m.y(), 0,
                     (z_m - kThoraxCentre_T.z()) / kThoraxRadii_m.z());
    const double x_m =
        kThoraxCentre_T.x() - kThoraxRadii_m.x() * std::sqrt(1 - u.x() * u.x() - u.z() * u.z());
    const Vector3d p_T(x_m, y_m, z_m);
    const ContactQuery q = makeThoraxEllipsoid().findSignedDistance(p_T);
    return q.p_BClosest + offset_m * q.n_B;
}

Eigen::Isometry3d makePose(const Matrix3d& R_TB, const Vector3d& p_TB) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R_TB;
    X.translation() = p_TB;
    return X;
}

// Uniform rod of mass m and length L along axis `axis` (0, 1, 2), with a small radius.
Matrix3d rodInertia(double mass_kg, double length_m, double radius_m, int axis) {
    const double transverse = mass_kg * (3 * radius_m * radius_m + length_m * length_m) / 12;
    Vector3d d = Vector3d::Constant(transverse);
    d[axis] = 0.5 * mass_kg * radius_m * radius_m;
    return d.asDiagonal();
}

BoneDescription makeBone(const std::string& name, double mass_kg, const Vector3d& p_BCom,
                         const Matrix3d& I_BCom, const Eigen::Isometry3d& X_TB) {
    BoneDescription b;
    b.name = name;
    b.mass_kg = mass_kg;
    b.p_BCom_m = p_BCom;
    b.I_BCom_kgm2 = I_BCom;
    b.X_TB = X_TB;
    b.mesh.source = "primitive shoulder (no mesh)";
    return b;
}

}  // namespace

ShoulderModelDescription makePrimitiveShoulderDescription() {
    ShoulderModelDescription d;
    d.name = "primitive right shoulder";
    d.source = "shellmuscle::makePrimitiveShoulderDescription()";
    d.gravity_T_mps2 = Vector3d(0, -9.81, 0);

    // landmarks in the thorax frame (m)
    const Vector3d IJ(0, 0, 0), PX(0.02, -0.17, 0), C7(-0.14, 0.02, 0), T8(-0.16, -0.19, 0);
    const Vector3d SC(0.005, 0.005, 0.025), AC(-0.035, 0.030, 0.160);
    const Vector3d AA(-0.080, 0.005, 0.190);
    const Vector3d TS = onPosteriorThorax(-0.045, 0.075, 0.005);
    const Vector3d AI = onPosteriorThorax(-0.165, 0.085, 0.005);
    const Vector3d PC(0.005, -0.005, 0.150);

    // thorax: welded to ground, frame = T
    BoneDescription thorax =
        makeBone(bone::kThorax, 20.0, kThoraxCentre_T, Vector3d(0.35, 0.20, 0.30).asDiagonal(),
                 Eigen::Isometry3d::Identity());
    thorax.landmarks_B_m = {{"IJ", IJ}, {"PX", PX}, {"C7", C7}, {"T8", T8}};
    // the ellipsoid as a closed mesh: a unit icosphere (20480 triangles) scaled to the radii
    thorax.mesh = MeshPrimitives::makeIcosphere(1.0, 5);
    for (int i = 0; i < thorax.mesh.getNumVertices(); ++i)
        thorax.mesh.vertices_m.col(i) =
            kThoraxCentre_T + thorax.mesh.vertices_m.col(i).cwiseProduct(kThoraxRadii_m);
    thorax.mesh.source = "primitive shoulder: thorax ellipsoid (icosphere, 5 subdivisions)";

    // clavicle (ISB); the thorax frame T is the ISB thorax frame, so Y_T is +Y
    const Eigen::Isometry3d X_TC = IsbFrames::calcClavicleFrame(SC, AC, Vector3d::UnitY());
    const double clavicleLength_m = (AC - SC).norm();
    BoneDescription clavicle =
        makeBone(bone::kClavicle, 0.16, Vector3d(0, 0, 0.5 * clavicleLength_m),
                 rodInertia(0.16, clavicleLength_m, 0.008, 2), X_TC);
    clavicle.landmarks_B_m = {{"SC", X_TC.inverse() * SC}, {"AC", X_TC.inverse() * AC}};

    // scapula (ISB)
    const Eigen::Isometry3d X_TSc = IsbFrames::calcScapulaFrame(AA, TS, AI);
    const Eigen::Isometry3d X_ScT = X_TSc.inverse();
    const Vector3d comSc_T = (AA + TS + AI) / 3;
    BoneDescription scapula = makeBone(bone::kScapula, 0.70, X_ScT * comSc_T,
                                       Vector3d(0.0021, 0.0008, 0.0013).asDiagonal(), X_TSc);

    // glenoid in Sc: faces laterally, a little anterior and superior; the head centre (GH)
    // sits one head radius out along the face normal
    GlenoidDescription& glenoid = d.glenoid;
    glenoid.p_ScCentre_m = Vector3d(0.010, -0.035, -0.022);
    glenoid.n_ScNormal = Vector3d(0.25, 0.05, 1.0).normalized();
    glenoid.e_ScSuperior =
        (Vector3d::UnitY() - Vector3d::UnitY().dot(glenoid.n_ScNormal) * glenoid.n_ScNormal)
            .normalized();
    d.humeralHead.radius_m = 0.024;
    const Vector3d GH_Sc = glenoid.p_ScCentre_m + d.humeralHead.radius_m * glenoid.n_ScNormal;
    const Vector3d GH = X_TSc * GH_Sc;
    scapula.landmarks_B_m = {{"AA", Vector3d::Zero()},
                             {"TS", X_ScT * TS},
                             {"AI", X_ScT * AI},
                             {"AC", X_ScT * AC},
                             {"PC", X_ScT * PC}};

    // humerus (ISB): origin GH, hanging straight down; epicondyles 0.29 m below GH
    const double humerusLength_m = 0.29;
    const Vector3d EL = GH + Vector3d(0, -humerusLength_m, 0.03);
    const Vector3d EM = GH + Vector3d(0, -humerusLength_m, -0.03);
    const Eigen::Isometry3d X_TH = makePose(Matrix3d::Identity(), GH);
    BoneDescription humerus = makeBone(bone::kHumerus, 2.0, Vector3d(0, -0.13, 0),
                                       rodInertia(2.0, humerusLength_m, 0.02, 1), X_TH);
    humerus.landmarks_B_m = {
        {"GH", Vector3d::Zero()}, {"EL", X_TH.inverse() * EL}, {"EM", X_TH.inverse() * EM}};
    d.humeralHead.p_HCentre_m = Vector3d::Zero();

    // forearm + hand: frame at the elbow centre, parallel to the humerus when extended
    const Vector3d elbow_T = 0.5 * (EL + EM);
    const Eigen::Isometry3d X_TF = makePose(Matrix3d::Identity(), elbow_T);
    BoneDescription forearm = makeBone(bone::kForearm, 1.65, Vector3d(0, -0.167, 0),
                                       rodInertia(1.65, 0.40, 0.03, 1), X_TF);
    forearm.landmarks_B_m = {{"US", Vector3d(0, -0.25, -0.02)},
                             {"RS", Vector3d(0, -0.25, 0.02)},
                             {"HAND", Vector3d(0, -0.33, 0)}};

    d.elbow.p_HCentre_m = X_TH.inverse() * elbow_T;
    d.elbow.p_ForearmCentre_m = Vector3d::Zero();
    d.elbow.axis_H = (EL - EM).normalized();  // lateral: positive flexion brings the hand forward
    d.elbow.flexion_rad = 0;
    d.elbow.p_ForearmHand_m = Vector3d(0, -0.33, 0);

    d.sternoclavicular = {"sternoclavicular", bone::kThorax, bone::kClavicle, SC, Vector3d::Zero()};
    d.acromioclavicular = {"acromioclavicular", bone::kClavicle, bone::kScapula,
                           X_TC.inverse() * AC, X_ScT * AC};

    // coracoclavicular ligaments, slack at their rest length
    auto ligament = [&](const std::string& name, const Vector3d& onClavicle_T,
                        const Vector3d& onScapula_T) {
        LigamentDescription l;
        l.name = name;
        l.origin = {bone::kClavicle, X_TC.inverse() * onClavicle_T};
        l.insertion = {bone::kScapula, X_ScT * onScapula_T};
        l.restLength_m = (onClavicle_T - onScapula_T).norm();
        l.stiffness_Npm = 5e4;
        l.damping_Nspm = 50;
        return l;
    };
    d.ligaments.push_back(
        ligament("conoid", Vector3d(-0.030, 0.018, 0.120), Vector3d(-0.022, -0.006, 0.125)));
    d.ligaments.push_back(
        ligament("trapezoid", Vector3d(-0.025, 0.020, 0.140), Vector3d(-0.012, -0.003, 0.142)));

    // scapulothoracic contact: the medial border TS..AI and a row 3 cm lateral of it
    constexpr double kGap_m = 0.0002;
    const int nAlong = 6;
    for (int row = 0; row < 2; ++row) {
        for (int i = 0; i < nAlong; ++i) {
            const double t = static_cast<double>(i) / (nAlong - 1);
            const Vector3d border = (1 - t) * TS + t * AI;
            const Vector3d p = border + row * 0.03 * X_TSc.linear().col(2);
            d.scapulothoracic.p_ScPoints_m.push_back(X_ScT *
                                                     onPosteriorThorax(p.y(), p.z(), kGap_m));
        }
    }

    d.bones = {thorax, clavicle, scapula, humerus, forearm};
    return d;
}

std::map<std::string, std::shared_ptr<const ContactSurface>>
makePrimitiveShoulderContactSurfaces() {
    return {
        {bone::kThorax, std::make_shared<const EllipsoidContactSurface>(makeThoraxEllipsoid())}};
}

}  // namespace shellmuscle
