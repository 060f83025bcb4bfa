#include "support/DefaultModelGenerator.h"
#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/IsbFrames.h>
#include <shellmuscle/bodies/model/ModelJson.h>

#include <shellmuscle/bodies/mesh/ImplicitSurfaceMesher.h>
#include <shellmuscle/bodies/mesh/MassProperties.h>
#include "support/ImplicitShapes.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

// Where the numbers come from (adult male, right side; lengths in m):
//  - frames and landmark names: Wu et al. 2005, ISB recommendation part II (shoulder, elbow,
//    wrist, hand), J Biomech 38:981-992.
//  - rest posture of the scapula: about 35 deg internal rotation, 10 deg anterior tilt and a
//    nearly horizontal spine (here 5 deg upward rotation), the resting averages reviewed by
//    Struyf et al. 2011, Scand J Med Sci Sports 21:352-358. Clavicle: 20 deg retraction and
//    5 deg elevation (typical resting values of bone-pin and palpation studies).
//  - clavicle length SC-AC 150 mm with the S-shaped double curve (medial two thirds convex
//    anteriorly), conoid tubercle about 45 mm and trapezoid line about 25 mm from the lateral
//    end (Rios et al. 2007, Am J Sports Med 35:811), coracoclavicular interval 11-13 mm.
//  - scapula: height (superior to inferior angle) about 165 mm, TS-AA 120 mm, TS-AI 117 mm,
//    glenoid 38 x 28 mm with about 5 deg retroversion and 5 deg superior inclination
//    (Churchill et al. 2001, J Shoulder Elbow Surg 10:327 for the glenoid); acromion about 45 x
//    22 mm, 8 mm thick.
//  - humerus: head radius 24 mm (Iannotti et al. 1992, J Bone Joint Surg Am 74:491: 22-26 mm),
//    neck-shaft angle 135 deg, head retroversion 25 deg, maximum length about 330 mm,
//    epicondylar width 64 mm.
//  - forearm and hand: elbow to wrist 266 mm, wrist (bistyloid) width 55 mm, hand length 190 mm
//    and width 86 mm (elbow to fingertip about 460 mm), segment lengths of de Leva 1996.
//  - thorax: IJ-C7 152 mm, IJ-PX 187 mm, PX-T8 depth 190 mm; the ribcage envelope is an
//    ellipsoid whose half-width and half-depth are solved so that the medial border of the
//    scapula in its rest posture lies on it (the result, about 280 x 180 mm, is within the range
//    of adult male bony ribcage dimensions).
//  - inertia: de Leva 1996, J Biomech 29:1223 (adjusted Zatsiorsky-Seluyanov, males): upper arm
//    2.71 % of body mass, COM at 57.72 % from the shoulder joint centre, radii of gyration
//    28.5 / 26.9 / 15.8 % (sagittal / transverse / longitudinal); forearm 1.62 %, 45.74 %,
//    27.6 / 26.5 / 12.1 %; hand 0.61 %, 79.00 % of wrist-MET3, 62.8 / 51.3 / 40.1 %; upper
//    trunk 15.96 %. Clavicle 0.16 kg and scapula 0.70 kg as in the Delft shoulder model
//    (van der Helm 1994, from the cadaver data of Veeger et al. 1991, J Biomech 24:615); their
//    COM and inertia come from the generated solid, uniform density, scaled to that mass.

namespace shellmuscle {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Iso = Eigen::Isometry3d;
using implicit::smoothMax;
using implicit::smoothMin;

constexpr double kPi = 3.14159265358979323846;
constexpr double toRad(double deg) {
    return deg * kPi / 180.0;
}

Mat3 rotX(double a) {
    return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
}
Mat3 rotY(double a) {
    return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix();
}
Mat3 rotZ(double a) {
    return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}

Iso makePose(const Mat3& R, const Vec3& p) {
    Iso X = Iso::Identity();
    X.linear() = R;
    X.translation() = p;
    return X;
}

Iso makeFrame(const Vec3& origin, const Vec3& x, const Vec3& y, const Vec3& z) {
    Mat3 R;
    R << x, y, z;
    return makePose(R, origin);
}

// ---------------------------------------------------------------------------------------------
// Design values (m, rad). See the sources at the top of the file.

// thorax landmarks in T: IJ at the origin; the ISB Y axis (mid PX-T8 to mid IJ-C7) is +Y exactly
const Vec3 kIJ(0, 0, 0);
const Vec3 kC7(-0.140, 0.060, 0);
const Vec3 kPX(0.025, -0.185, 0);
const Vec3 kT8(-0.165, -0.175, 0);
// ribcage envelope: centre and vertical semi-axis fixed, the other two solved (see above)
const Vec3 kRibCentre(-0.075, -0.130, 0);
constexpr double kRibHalfHeight = 0.230;
const Vec3 kRibRadiiGuess(0.090, kRibHalfHeight, 0.140);
constexpr double kThoraxCapHeight = 0.070;  // the envelope is flattened above C7

// clavicle
const Vec3 kSC(0.008, 0.004, 0.025);
constexpr double kClavicleLength = 0.150;
constexpr double kClavicleRetraction = toRad(20);
constexpr double kClavicleElevation = toRad(5);
constexpr double kConoidFromAC = 0.045;
constexpr double kTrapezoidFromAC = 0.025;

// scapula (ISB YXZ sequence: protraction about Yt, lateral rotation about X, tilt about Z)
constexpr double kScapulaProtraction = toRad(35);
constexpr double kScapulaUpwardRotation = toRad(5);
constexpr double kScapulaAnteriorTilt = toRad(10);
constexpr double kTStoAA = 0.120;
constexpr double kTStoAI = 0.117;
constexpr double kMedialBorderAngle = toRad(8);  // AI medial of TS in the scapular plane
constexpr double kScapulaGap = 0.002;            // anterior face of the blade to the ribcage
constexpr double kBladeThickness = 0.004;
constexpr double kMedialBorderRadius = 0.0025;
constexpr double kBladeLift = 0.012;  // lateral blade lifts off the ribcage
const Vec3 kGlenoidCentre_Sc(0.018, -0.039, -0.030);
constexpr double kGlenoidRetroversion = toRad(5);
constexpr double kGlenoidInclination = toRad(5);
constexpr double kGlenoidHalfHeight = 0.019;  // 38 mm superior-inferior
constexpr double kGlenoidHalfWidth = 0.014;   // 28 mm anterior-posterior
constexpr double kGlenoidSphereRadius = 0.030;
constexpr double kGlenoidRimHeight = 0.004;
constexpr double kCartilageGap = 0.001;  // head sphere to the bony glenoid centre
constexpr double kConoidLength = 0.017;
constexpr double kCoracoidRadius = 0.0065;
constexpr double kCrestRadius = 0.004;

// humerus (frame H)
constexpr double kHeadRadius = 0.024;
constexpr double kGHToEpicondyles = 0.290;
constexpr double kEpicondylarHalfWidth = 0.032;
constexpr double kNeckShaftAngle = toRad(135);
constexpr double kHeadRetroversion = toRad(25);
const Vec3 kElbowCentre_H(0.006, -0.298, 0.0);  // trochlea-capitulum centre

// forearm and hand, in a frame D at the elbow centre with the thorax's axes (rest posture)
const Vec3 kUS_D(-0.006, -0.262, -0.022);
const Vec3 kRS_D(0.004, -0.270, 0.030);
constexpr double kHandLength = 0.190;    // wrist crease to fingertip
constexpr double kMet3Distance = 0.085;  // wrist joint centre to MET3 (de Leva's hand length)

// inertia (de Leva 1996, males)
constexpr double kUpperArmMassFraction = 0.0271, kUpperArmCom = 0.5772;
constexpr double kUpperArmGyration[3] = {0.285, 0.269, 0.158};
constexpr double kForearmMassFraction = 0.0162, kForearmCom = 0.4574;
constexpr double kForearmGyration[3] = {0.276, 0.265, 0.121};
constexpr double kHandMassFraction = 0.0061, kHandCom = 0.7900;
constexpr double kHandGyration[3] = {0.628, 0.513, 0.401};
constexpr double kUpperTrunkMassFraction = 0.1596;
constexpr double kClavicleMass_kg = 0.16;
constexpr double kScapulaMass_kg = 0.70;

// ligaments: stiffness of the order of cadaver tensile tests (tens of N/mm); the damping is a
// numerical choice
constexpr double kConoidStiffness_Npm = 6.0e4;
constexpr double kTrapezoidStiffness_Npm = 8.0e4;
constexpr double kLigamentDamping_Nspm = 50.0;

// ---------------------------------------------------------------------------------------------

double ribcageDistance(const Vec3& p_T, const Vec3& radii) {
    return implicit::ellipsoid(p_T, kRibCentre, radii);
}

// A point found by bisection along a ray where f changes sign (f(start) < 0 inside).
Vec3 findSurfaceAlongRay(const std::function<double(const Vec3&)>& f, const Vec3& start,
                         const Vec3& direction, double maxDistance) {
    const Vec3 d = direction.normalized();
    double lo = 0, hi = maxDistance;
    if (f(start) >= 0 || f(start + hi * d) < 0)
        throw Error("DefaultModelGenerator: a surface landmark ray does not cross its bone");
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (f(start + mid * d) < 0 ? lo : hi) = mid;
    }
    return start + 0.5 * (lo + hi) * d;
}

// Everything about the rest posture that the shapes need, in the thorax frame T unless a frame
// is named.
struct Layout {
    Vec3 ribRadii;
    // clavicle
    Vec3 AC_T;
    Iso X_TC;
    // scapula
    Iso X_TSc;
    Vec3 TS_Sc, AI_Sc, AC_Sc, AS_Sc;
    Iso X_ScA;  // acromion plate frame
    Vec3 glenoidNormal_Sc, glenoidSuperior_Sc, GH_Sc;
    // humerus
    Iso X_TH;
    Vec3 EM_H, EL_H;
    // forearm
    Iso X_TD, X_TF;
};

Vec3 calcACInAcromion() {
    return Vec3(0.022, 0.0035, -0.020);
}

Layout calcLayout() {
    Layout L;
    L.AC_T =
        kSC + kClavicleLength * Vec3(-std::sin(kClavicleRetraction) * std::cos(kClavicleElevation),
                                     std::sin(kClavicleElevation),
                                     std::cos(kClavicleRetraction) * std::cos(kClavicleElevation));
    L.X_TC = IsbFrames::calcClavicleFrame(kSC, L.AC_T, Vec3::UnitY());

    // scapula orientation, then the acromion plate (its long axis along the thorax's anterior
    // direction, its normal the scapula's Y axis) and AC on its medial edge
    const Mat3 R_TSc =
        rotY(kScapulaProtraction) * rotX(-kScapulaUpwardRotation) * rotZ(-kScapulaAnteriorTilt);
    Vec3 u = R_TSc.transpose() * Vec3::UnitX();
    u = (u - u.y() * Vec3::UnitY()).normalized();
    L.X_ScA = makeFrame(Vec3::Zero(), u, Vec3::UnitY(), u.cross(Vec3::UnitY()));
    L.AC_Sc = L.X_ScA * calcACInAcromion();
    L.X_TSc = makePose(R_TSc, L.AC_T - R_TSc * L.AC_Sc);
    L.TS_Sc = Vec3(0, 0, -kTStoAA);
    L.AI_Sc =
        L.TS_Sc + kTStoAI * Vec3(0, -std::cos(kMedialBorderAngle), -std::sin(kMedialBorderAngle));

    // ribcage half-depth and half-width such that TS and AI (on the posterior face of the medial
    // border) lie on the ribcage at the border's thickness
    const double target = kScapulaGap + 2 * kMedialBorderRadius;
    const Vec3 TS_T = L.X_TSc * L.TS_Sc, AI_T = L.X_TSc * L.AI_Sc;
    Vec3 r = kRibRadiiGuess;
    auto residual = [&](const Vec3& radii) {
        return Eigen::Vector2d(ribcageDistance(TS_T, radii) - target,
                               ribcageDistance(AI_T, radii) - target);
    };
    for (int it = 0; it < 30; ++it) {
        const Eigen::Vector2d f0 = residual(r);
        if (f0.norm() < 1e-12)
            break;
        Eigen::Matrix2d J;
        for (int c = 0; c < 2; ++c) {
            Vec3 rc = r;
            rc[c == 0 ? 0 : 2] += 1e-7;
            J.col(c) = (residual(rc) - f0) / 1e-7;
        }
        const Eigen::Vector2d step = J.fullPivLu().solve(-f0);
        const double scale = std::min(1.0, 0.01 / step.cwiseAbs().maxCoeff());
        r.x() += scale * step[0];
        r.z() += scale * step[1];
    }
    if (residual(r).norm() > 1e-9)
        throw Error("DefaultModelGenerator: cannot fit the ribcage to the scapula's rest posture");
    L.ribRadii = r;

    // glenoid frame: normal retroverted and inclined, superior axis in the face
    L.glenoidNormal_Sc =
        Vec3(-std::tan(kGlenoidRetroversion), std::tan(kGlenoidInclination), 1.0).normalized();
    const Vec3 n = L.glenoidNormal_Sc;
    L.glenoidSuperior_Sc = (Vec3::UnitY() - n.y() * n).normalized();
    L.GH_Sc = kGlenoidCentre_Sc + (kHeadRadius + kCartilageGap) * n;

    // humerus hangs along the thorax's vertical with the epicondyles in the frontal plane
    L.EM_H = Vec3(0, -kGHToEpicondyles, -kEpicondylarHalfWidth);
    L.EL_H = Vec3(0, -kGHToEpicondyles, kEpicondylarHalfWidth);
    L.X_TH = makePose(Mat3::Identity(), L.X_TSc * L.GH_Sc);

    // forearm: extended elbow, palm forward
    L.X_TD = makePose(Mat3::Identity(), L.X_TH * kElbowCentre_H);
    // ISB forearm axes; the origin is put at the elbow flexion centre instead of US
    L.X_TF = IsbFrames::calcForearmFrame(L.X_TD * kUS_D, L.X_TD * kRS_D, L.X_TH * L.EL_H,
                                         L.X_TH * L.EM_H);
    L.X_TF.translation() = L.X_TD.translation();

    // the designed poses must be the ISB frames of the designed landmarks
    auto check = [](const Iso& a, const Iso& b, const char* bone) {
        if (!a.matrix().isApprox(b.matrix(), 1e-12))
            throw Error(std::string("DefaultModelGenerator: the ") + bone +
                        " pose is not the ISB frame of its landmarks");
    };
    check(IsbFrames::calcScapulaFrame(L.X_TSc * Vec3::Zero(), TS_T, AI_T), L.X_TSc, "scapula");
    check(IsbFrames::calcHumerusFrame(L.X_TH * Vec3::Zero(), L.X_TH * L.EL_H, L.X_TH * L.EM_H),
          L.X_TH, "humerus");
    return L;
}

// ---------------------------------------------------------------------------------------------
// Thorax, meshed in T.

struct ThoraxShape {
    const Layout& L;

    double operator()(const Vec3& p) const {
        // ribcage envelope, flattened above C7
        double f = smoothMax(ribcageDistance(p, L.ribRadii), p.y() - kThoraxCapHeight, 0.03);
        // spinous processes from C7 to T12: their posterior surface passes through C7 and T8
        constexpr double rSpine = 0.010;
        const Vec3 a = kC7 + Vec3(rSpine, 0, 0), b = kT8 + Vec3(rSpine, 0, 0);
        const Vec3 c = b + (b - a) * (0.06 / (b - a).norm());
        f = smoothMin(f, implicit::capsule(p, a, c, rSpine), 0.008);
        // sternum: manubrium under IJ, body down to PX
        const double manubrium =
            implicit::ellipsoid(p, Vec3(-0.004, -0.024, 0), Vec3(0.009, 0.025, 0.026));
        const double body =
            implicit::capsule(p, Vec3(-0.002, -0.045, 0), kPX + Vec3(-0.007, 0.007, 0), 0.007);
        f = smoothMin(f, smoothMin(manubrium, body, 0.01), 0.01);
        return f;
    }
};

// ---------------------------------------------------------------------------------------------
// Clavicle, meshed in C (origin SC, Z towards AC).

struct ClavicleShape {
    static constexpr int kNumBeads = 34;
    std::vector<Iso> beadFromC;  // maps C into the frame of each ellipsoid along the centreline
    std::vector<Vec3> beadRadii;
    Vec3 conoidTubercle, conoidTubercleRadii;

    static Vec3 calcCentreline(double s) {
        // S-shape: anterior convexity on the medial 62 %, concavity laterally, C1 at s0
        constexpr double s0 = 0.62, A = 0.012, B = A * (1 - s0) / s0;
        const double bow =
            s < s0 ? A * std::sin(kPi * s / s0) : -B * std::sin(kPi * (s - s0) / (1 - s0));
        // the bone lies behind SC (its most ventral point) and in front of AC (the most dorsal
        // point of the acromioclavicular joint)
        const double offset = -0.010 * (1 - s) * (1 - s) + 0.008 * s * s;
        return Vec3(bow + offset, 0.002 * std::sin(kPi * s), s * kClavicleLength);
    }

    // semi-axes (anterior-posterior, superior-inferior) of the cross-section
    static Eigen::Vector2d calcSection(double s) {
        const double knots[5] = {0.0, 0.15, 0.5, 0.8, 1.0};
        const double ap[5] = {0.0110, 0.0080, 0.0065, 0.0090, 0.0110};
        const double si[5] = {0.0115, 0.0080, 0.0060, 0.0050, 0.0045};
        int k = 0;
        while (k < 3 && s > knots[k + 1])
            ++k;
        const double t = std::clamp((s - knots[k]) / (knots[k + 1] - knots[k]), 0.0, 1.0);
        return Eigen::Vector2d(ap[k] + t * (ap[k + 1] - ap[k]), si[k] + t * (si[k + 1] - si[k]));
    }

    ClavicleShape() {
        const double s0 = 0.035, s1 = 0.975;
        const double spacing = (s1 - s0) * kClavicleLength / (kNumBeads - 1);
        for (int i = 0; i < kNumBeads; ++i) {
            const double s = s0 + (s1 - s0) * i / (kNumBeads - 1);
            const Vec3 p = calcCentreline(s);
            const Vec3 t = (calcCentreline(s + 1e-4) - calcCentreline(s - 1e-4)).normalized();
            const Vec3 y = (Vec3::UnitY() - t.y() * t).normalized();
            beadFromC.push_back(makeFrame(p, y.cross(t), y, t).inverse());
            const Eigen::Vector2d sec = calcSection(s);
            const bool end = i == 0 || i == kNumBeads - 1;
            beadRadii.push_back(Vec3(sec[0], sec[1], end ? sec.minCoeff() : 1.8 * spacing));
        }
        const double sc = 1 - kConoidFromAC / kClavicleLength;
        conoidTubercle = calcCentreline(sc) + Vec3(-0.0055, -0.0035, 0);
        conoidTubercleRadii = Vec3(0.0045, 0.0040, 0.0075);
    }

    double operator()(const Vec3& p) const {
        double f = implicit::ellipsoid(beadFromC[0] * p, beadRadii[0]);
        for (int i = 1; i < kNumBeads; ++i)
            f = smoothMin(f, implicit::ellipsoid(beadFromC[i] * p, beadRadii[i]), 0.004);
        return smoothMin(f, implicit::ellipsoid(p, conoidTubercle, conoidTubercleRadii), 0.003);
    }
};

// ---------------------------------------------------------------------------------------------
// Scapula, meshed in Sc. The blade is a shell at a fixed distance from the ribcage, so its
// anterior face follows the thorax's curvature; the rest is built on it in the scapula frame.

struct ScapulaShape {
    const Layout& L;
    Eigen::Matrix<double, 2, Eigen::Dynamic> outline;  // (z, y) in the scapular plane
    std::vector<Vec3> medialBorder, lateralBorder;
    std::vector<double> lateralBorderRadius;
    Vec3 crestStart, crestMiddle, crestEnd, neckStart, neckEnd;
    Iso X_GSc;    // into the glenoid frame G: x anterior, y superior, z normal
    Iso X_BoxSc;  // into the frame of the acromion plate's box
    Vec3 coracoidBase, coracoidKnuckle, coracoidTip;
    Vec3 conoidOnCoracoid, trapezoidOnCoracoid;

    double calcRibDistance(const Vec3& q) const { return ribcageDistance(L.X_TSc * q, L.ribRadii); }
    static double calcLift(double z) { return kBladeLift * implicit::smoothStep(-0.085, -0.03, z); }
    static double calcBladeMid(double z) {
        return kScapulaGap + calcLift(z) + 0.5 * kBladeThickness;
    }

    // The point of the scapular chart (y, z) whose ribcage distance is depth (m).
    Vec3 calcBladePoint(double y, double z, double depth) const {
        double lo = -0.12, hi = 0.12;  // posterior (far from the ribs) to anterior
        if (calcRibDistance(Vec3(lo, y, z)) < depth || calcRibDistance(Vec3(hi, y, z)) > depth)
            throw Error("DefaultModelGenerator: scapular blade point off the ribcage");
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (calcRibDistance(Vec3(mid, y, z)) > depth ? lo : hi) = mid;
        }
        return Vec3(0.5 * (lo + hi), y, z);
    }

    ScapulaShape(const Layout& layout, const Vec3& conoidOnClavicle_Sc,
                 const Vec3& trapezoidOnClavicle_Sc)
        : L(layout) {
        const Vec3& TS = L.TS_Sc;
        const Vec3& AI = L.AI_Sc;
        // outline: superior angle, superior border, coracoid base, glenoid neck, lateral
        // border, inferior angle, medial border (TS and AI just inside the rim)
        const double pts[][2] = {{-0.113, 0.051},           {-0.080, 0.034},
                                 {-0.052, 0.016},           {-0.040, 0.002},
                                 {-0.035, -0.020},          {-0.038, -0.056},
                                 {-0.080, -0.093},          {AI.z() - 0.002, AI.y() - 0.0035},
                                 {TS.z() - 0.0035, -0.030}, {TS.z() - 0.0035, 0.0},
                                 {TS.z() + 0.002, 0.030}};
        const int n = sizeof(pts) / sizeof(pts[0]);
        outline.resize(2, n);
        for (int i = 0; i < n; ++i)
            outline.col(i) = Eigen::Vector2d(pts[i][0], pts[i][1]);

        // thick medial border along the rim, from the superior angle through TS to AI
        const double mb[][2] = {{0.046, -0.110},   {0.030, -0.1155},  {0.0, -0.1185},
                                {-0.030, -0.1195}, {-0.060, -0.1235}, {-0.090, -0.1295},
                                {-0.110, -0.1340}};
        for (const auto& q : mb)
            medialBorder.push_back(calcBladePoint(q[0], q[1], kScapulaGap + kMedialBorderRadius));
        // glenoid frame
        const Vec3& gn = L.glenoidNormal_Sc;
        const Vec3& gs = L.glenoidSuperior_Sc;
        X_GSc = makeFrame(kGlenoidCentre_Sc, gs.cross(gn), gs, gn).inverse();
        X_BoxSc = (L.X_ScA * makePose(Mat3::Identity(), Vec3(0.0225, -0.0005, -0.0110))).inverse();
        // lateral border from the infraglenoid tubercle to the inferior angle
        lateralBorder.push_back(kGlenoidCentre_Sc - 0.0175 * gs - 0.008 * gn);
        lateralBorderRadius.push_back(0.0065);
        const double lb[][3] = {
            {-0.062, -0.047, 0.0060}, {-0.090, -0.081, 0.0050}, {-0.108, -0.120, 0.0035}};
        for (const auto& q : lb) {
            // the border's anterior side flush with the blade's anterior face
            lateralBorder.push_back(
                calcBladePoint(q[0], q[1], kScapulaGap + calcLift(q[1]) + q[2]));
            lateralBorderRadius.push_back(q[2]);
        }
        // spine: a crest from TS to the acromion, rising behind the ISB plane (TS, AA) on its way
        crestStart = Vec3(kMedialBorderRadius, 0, TS.z() + 0.001);
        crestMiddle = Vec3(-0.004, 0, -0.060);
        crestEnd = Vec3(0.004, 0, -0.008);
        // neck between the lateral angle of the blade and the back of the glenoid
        neckStart = calcBladePoint(-0.030, -0.048, calcBladeMid(-0.048));
        neckEnd = kGlenoidCentre_Sc - 0.016 * gn;
        // coracoid: from the superior glenoid neck up to a knuckle under the conoid tubercle,
        // then anterolaterally (and slightly down) to its tip
        const Vec3 up = L.X_TSc.linear().transpose() * Vec3::UnitY();
        coracoidBase = kGlenoidCentre_Sc + 0.018 * gs - 0.010 * gn + 0.003 * gs.cross(gn);
        coracoidKnuckle = conoidOnClavicle_Sc - (kConoidLength + kCoracoidRadius) * up;
        conoidOnCoracoid = coracoidKnuckle + kCoracoidRadius * up;
        const Vec3 tipDirection =
            (L.X_TSc.linear().transpose() * Vec3(0.80, -0.25, 0.55)).normalized();
        coracoidTip = coracoidKnuckle + 0.030 * tipDirection;
        // the trapezoid leaves the upper surface of the horizontal part towards the trapezoid
        // line
        const double t =
            implicit::segmentParameter(trapezoidOnClavicle_Sc, coracoidKnuckle, coracoidTip);
        const Vec3 axisPoint = coracoidKnuckle + t * (coracoidTip - coracoidKnuckle);
        trapezoidOnCoracoid =
            axisPoint + kCoracoidRadius * (trapezoidOnClavicle_Sc - axisPoint).normalized();
    }

    double calcBlade(const Vec3& q) const {
        const double d = calcRibDistance(q);
        const double shell = std::abs(d - calcBladeMid(q.z())) - 0.5 * kBladeThickness;
        const double rim = implicit::polygon2d(Eigen::Vector2d(q.z(), q.y()), outline);
        // only the sheet behind the thorax, not the one the chart prism meets in front of it
        return smoothMax(smoothMax(shell, rim, 0.003), q.x() - 0.07, 0.003);
    }

    double operator()(const Vec3& q) const {
        double f = calcBlade(q);
        for (size_t i = 0; i + 1 < medialBorder.size(); ++i)
            f = smoothMin(
                f, implicit::capsule(q, medialBorder[i], medialBorder[i + 1], kMedialBorderRadius),
                0.002);
        for (size_t i = 0; i + 1 < lateralBorder.size(); ++i)
            f = smoothMin(
                f,
                implicit::taperedCapsule(q, lateralBorder[i], lateralBorder[i + 1],
                                         lateralBorderRadius[i], lateralBorderRadius[i + 1]),
                0.004);
        // spine: crest and the wall between the crest and the blade
        // thin where it meets the medial border (as thick as the border), then a rounded lip
        const double crest = smoothMin(
            implicit::taperedCapsule(q, crestStart, crestMiddle, kMedialBorderRadius, kCrestRadius),
            implicit::capsule(q, crestMiddle, crestEnd, kCrestRadius), 0.002);
        const double crestX =
            q.z() < crestMiddle.z()
                ? crestStart.x() + (crestMiddle.x() - crestStart.x()) * (q.z() - crestStart.z()) /
                                       (crestMiddle.z() - crestStart.z())
                : crestMiddle.x() + (crestEnd.x() - crestMiddle.x()) * (q.z() - crestMiddle.z()) /
                                        (crestEnd.z() - crestMiddle.z());
        double wall = smoothMax(std::abs(q.y()) - 0.0035, crestX - q.x(), 0.002);
        wall = smoothMax(wall, calcBladeMid(q.z()) - calcRibDistance(q), 0.002);
        // only over the blade (not beyond its lateral angle, where the thorax is far)
        wall = smoothMax(wall, implicit::polygon2d(Eigen::Vector2d(q.z(), q.y()), outline), 0.002);
        wall = smoothMax(wall, q.x() - 0.07, 0.002);
        wall = smoothMax(wall, std::max(L.TS_Sc.z() + 0.002 - q.z(), q.z() - crestEnd.z()), 0.002);
        f = smoothMin(f, smoothMin(crest, wall, 0.003), 0.004);
        // acromion plate, AA at its posterolateral corner
        const double acromion =
            implicit::roundedBox(X_BoxSc * q, Vec3(0.0195, 0.001, 0.008), 0.003);
        f = smoothMin(f, acromion, 0.005);
        // neck and glenoid: a pad cut flat at the rim and hollowed by a sphere
        f = smoothMin(f, implicit::capsule(q, neckStart, neckEnd, 0.010), 0.008);
        const Vec3 g = X_GSc * q;
        // elliptic cylinder: rim of the glenoid's size, face kGlenoidRimHeight above the centre
        const double rim =
            implicit::ellipsoid(Vec3(g.x(), g.y(), 0),
                                Vec3(kGlenoidHalfWidth + 0.0005, kGlenoidHalfHeight + 0.0005, 1.0));
        double pad = smoothMax(rim, std::abs(g.z() + 0.006) - (0.006 + kGlenoidRimHeight), 0.003);
        pad = smoothMax(
            pad, -implicit::sphere(g, Vec3(0, 0, kGlenoidSphereRadius), kGlenoidSphereRadius),
            0.002);
        f = smoothMin(f, pad, 0.004);
        // coracoid
        const double coracoid = smoothMin(
            implicit::taperedCapsule(q, coracoidBase, coracoidKnuckle, 0.008, kCoracoidRadius),
            implicit::taperedCapsule(q, coracoidKnuckle, coracoidTip, kCoracoidRadius, 0.005),
            0.004);
        f = smoothMin(f, coracoid, 0.005);
        return f;
    }
};

// ---------------------------------------------------------------------------------------------
// Humerus, meshed in H (origin GH, Y towards GH from the epicondyles, Z lateral).

struct HumerusShape {
    const Layout& L;

    double operator()(const Vec3& p) const {
        // head sphere and the metaphysis that carries it
        double f = implicit::sphere(p, Vec3::Zero(), kHeadRadius);
        f = smoothMin(f,
                      implicit::ellipsoid(p, Vec3(0.003, -0.020, 0.010), Vec3(0.019, 0.024, 0.019)),
                      0.006);
        // greater (lateral) and lesser (anterior) tubercles
        f = smoothMin(
            f, implicit::ellipsoid(p, Vec3(0.004, 0.002, 0.022), Vec3(0.012, 0.014, 0.009)), 0.005);
        f = smoothMin(f,
                      implicit::ellipsoid(p, Vec3(0.019, -0.010, 0.002), Vec3(0.007, 0.010, 0.007)),
                      0.004);
        // shaft, with the deltoid tuberosity laterally
        const Vec3 s0(0.003, -0.035, 0.007), s1(0.0, -0.150, 0.002), s2(-0.001, -0.245, 0.0);
        f = smoothMin(f, implicit::taperedCapsule(p, s0, s1, 0.016, 0.0115), 0.01);
        f = smoothMin(f, implicit::taperedCapsule(p, s1, s2, 0.0115, 0.011), 0.006);
        f = smoothMin(f,
                      implicit::ellipsoid(p, Vec3(0.002, -0.115, 0.009), Vec3(0.006, 0.018, 0.005)),
                      0.004);
        // distal end: condylar block, epicondyles, trochlea and capitulum
        f = smoothMin(f,
                      implicit::ellipsoid(p, Vec3(-0.002, -0.270, 0.0), Vec3(0.0095, 0.022, 0.024)),
                      0.012);
        f = smoothMin(
            f, implicit::ellipsoid(p, L.EM_H + Vec3(0, 0.002, 0.007), Vec3(0.008, 0.009, 0.007)),
            0.005);
        f = smoothMin(
            f, implicit::ellipsoid(p, L.EL_H + Vec3(0, 0.002, -0.006), Vec3(0.007, 0.008, 0.006)),
            0.005);
        f = smoothMin(f,
                      implicit::taperedCapsule(p, kElbowCentre_H + Vec3(0, 0, -0.020),
                                               kElbowCentre_H + Vec3(0, 0, 0.019), 0.0105, 0.0095),
                      0.005);
        return f;
    }
};

// ---------------------------------------------------------------------------------------------
// Forearm and hand, designed in D (origin at the elbow centre, thorax axes) and meshed in F.

struct ForearmShape {
    Vec3 wrist;

    ForearmShape() : wrist(0.5 * (kUS_D + kRS_D)) {}

    double operator()(const Vec3& p) const {
        // ulna: olecranon, shaft, head
        double ulna = implicit::ellipsoid(p, Vec3(-0.016, 0.0, -0.008), Vec3(0.008, 0.012, 0.009));
        ulna = smoothMin(ulna,
                         implicit::taperedCapsule(p, Vec3(-0.006, -0.006, -0.010),
                                                  kUS_D + Vec3(0.0, 0.0045, 0.003), 0.010, 0.0045),
                         0.008);
        ulna = smoothMin(
            ulna,
            implicit::ellipsoid(p, kUS_D + Vec3(0.001, 0.011, 0.006), Vec3(0.008, 0.009, 0.008)),
            0.004);
        // radius: head, shaft widening distally, distal end
        double radius = implicit::sphere(p, Vec3(0.004, -0.012, 0.016), 0.0105);
        radius = smoothMin(radius,
                           implicit::taperedCapsule(p, Vec3(0.004, -0.020, 0.016),
                                                    Vec3(0.004, -0.235, 0.020), 0.0075, 0.010),
                           0.006);
        radius = smoothMin(
            radius, implicit::ellipsoid(p, Vec3(0.002, -0.252, 0.016), Vec3(0.011, 0.013, 0.017)),
            0.008);
        radius = smoothMin(
            radius,
            implicit::capsule(p, Vec3(0.003, -0.255, 0.026), kRS_D + Vec3(0, 0.004, -0.002), 0.004),
            0.004);
        // proximal and distal radioulnar joints and the carpus join the two bones and the hand
        double f = smoothMin(ulna, radius, 0.012);
        f = smoothMin(
            f, implicit::ellipsoid(p, Vec3(0.0, -0.016, 0.003), Vec3(0.008, 0.010, 0.012)), 0.006);
        f = smoothMin(
            f,
            implicit::ellipsoid(p, wrist + Vec3(-0.001, -0.006, -0.002), Vec3(0.011, 0.013, 0.027)),
            0.008);
        // hand in anatomical position (palm forward): palm, fingers, thumb
        // the palm starts below the styloids (the carpus joins it to the forearm)
        const Vec3 palm = wrist + Vec3(0.003, -0.065, 0.0);
        const Vec3 fingers = wrist + Vec3(0.004, -0.150, -0.002);
        const double hand =
            smoothMin(implicit::roundedBox(p - palm, Vec3(0.008, 0.037, 0.036), 0.007),
                      implicit::roundedBox(p - fingers, Vec3(0.004, 0.038, 0.031), 0.0065), 0.012);
        const double thumb =
            implicit::taperedCapsule(p, wrist + Vec3(0.010, -0.025, 0.030),
                                     wrist + Vec3(0.026, -0.095, 0.036), 0.011, 0.008);
        f = smoothMin(f, smoothMin(hand, thumb, 0.01), 0.012);
        return f;
    }
};

// ---------------------------------------------------------------------------------------------

TriangleMesh meshBone(const std::function<double(const Vec3&)>& f, const Eigen::AlignedBox3d& box,
                      double gridSpacing_m, double edgeLength_m, const std::string& name) {
    ImplicitSurfaceMesher::Options options;
    options.gridSpacing_m = gridSpacing_m;
    options.targetEdgeLength_m = edgeLength_m;
    options.chordTolerance_m = 0.15e-3 + 0.02 * edgeLength_m;
    TriangleMesh mesh = ImplicitSurfaceMesher(f, box, options, name).calcMesh();
    mesh.source = "DefaultModelGenerator:" + name;
    return mesh;
}

// Segment inertia from de Leva's radii of gyration: about the axes (sagittal, longitudinal,
// transverse), with the longitudinal axis along `axis` and the sagittal axis as close to `front`
// as possible, all in the same frame.
Mat3 calcSegmentInertia(double mass_kg, double length_m, const double gyration[3], const Vec3& axis,
                        const Vec3& front) {
    const Vec3 y = axis.normalized();
    const Vec3 x = (front - front.dot(y) * y).normalized();
    Mat3 R;
    R << x, y, x.cross(y);
    const Vec3 principal(mass_kg * std::pow(gyration[0] * length_m, 2),
                         mass_kg * std::pow(gyration[2] * length_m, 2),
                         mass_kg * std::pow(gyration[1] * length_m, 2));
    return R * principal.asDiagonal() * R.transpose();
}

// Inertia about a point displaced by d from the COM (parallel axis).
Mat3 shiftInertia(const Mat3& I_com, double mass_kg, const Vec3& d) {
    return I_com + mass_kg * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

Vec3 toBone(const Iso& X_TB, const Vec3& p_T) {
    return X_TB.inverse() * p_T;
}

}  // namespace

ShoulderModelDescription DefaultModelGenerator::calcDescription() const {
    const Layout L = calcLayout();
    ShoulderModelDescription model;
    model.name = "shellmuscle default right shoulder";
    model.source = "DefaultModelGenerator";

    // ---- thorax
    BoneDescription thorax;
    thorax.name = bone::kThorax;
    const ThoraxShape thoraxShape{L};
    thorax.mesh = meshBone(thoraxShape,
                           Eigen::AlignedBox3d(Vec3(-0.20, -0.39, -0.18), Vec3(0.06, 0.10, 0.18)),
                           0.005, 0.015, bone::kThorax);
    thorax.landmarks_B_m = {{"IJ", kIJ}, {"PX", kPX}, {"C7", kC7}, {"T8", kT8}};
    thorax.mass_kg = kUpperTrunkMassFraction * kBodyMass_kg;
    thorax.p_BCom_m = kRibCentre;
    {
        const Vec3 r2 = L.ribRadii.cwiseProduct(L.ribRadii);
        thorax.I_BCom_kgm2 =
            (thorax.mass_kg / 5.0 * Vec3(r2.y() + r2.z(), r2.x() + r2.z(), r2.x() + r2.y()))
                .asDiagonal();
    }
    thorax.X_TB = Iso::Identity();

    // ---- clavicle
    BoneDescription clavicle;
    clavicle.name = bone::kClavicle;
    const ClavicleShape clavicleShape;
    clavicle.mesh = meshBone(
        clavicleShape, Eigen::AlignedBox3d(Vec3(-0.035, -0.025, -0.02), Vec3(0.035, 0.025, 0.175)),
        0.0014, 0.0045, bone::kClavicle);
    clavicle.X_TB = L.X_TC;
    const Vec3 AC_C = toBone(L.X_TC, L.AC_T);
    clavicle.landmarks_B_m = {{"SC", Vec3::Zero()}, {"AC", AC_C}};
    // ligament attachments on the clavicle: conoid tubercle (posteroinferior) and the trapezoid
    // line (inferior), found on the surface along rays from the centreline
    const double sConoid = 1 - kConoidFromAC / kClavicleLength;
    const double sTrapezoid = 1 - kTrapezoidFromAC / kClavicleLength;
    const Vec3 conoidOnClavicle = findSurfaceAlongRay(
        clavicleShape, ClavicleShape::calcCentreline(sConoid), Vec3(-0.3, -1, 0), 0.03);
    const Vec3 trapezoidOnClavicle = findSurfaceAlongRay(
        clavicleShape, ClavicleShape::calcCentreline(sTrapezoid), Vec3(0.1, -1, 0), 0.03);

    // ---- scapula
    const Iso X_ScC = L.X_TSc.inverse() * L.X_TC;
    const ScapulaShape scapulaShape(L, X_ScC * conoidOnClavicle, X_ScC * trapezoidOnClavicle);
    BoneDescription scapula;
    scapula.name = bone::kScapula;
    scapula.mesh = meshBone(
        scapulaShape, Eigen::AlignedBox3d(Vec3(-0.03, -0.135, -0.15), Vec3(0.09, 0.075, 0.03)),
        0.0014, 0.005, bone::kScapula);
    scapula.X_TB = L.X_TSc;
    const Vec3 AS =
        scapulaShape.calcBladePoint(0.046, -0.110, kScapulaGap + 2 * kMedialBorderRadius);
    scapula.landmarks_B_m = {
        {"AA", Vec3::Zero()},
        {"TS", L.TS_Sc},
        {"AI", L.AI_Sc},
        {"AC", L.AC_Sc},
        {"PC", findSurfaceAlongRay(scapulaShape, scapulaShape.coracoidTip,
                                   scapulaShape.coracoidTip - scapulaShape.coracoidKnuckle, 0.03)},
        {"AS", AS},
        {"GC", kGlenoidCentre_Sc},
        {"GH", L.GH_Sc}};

    // ---- humerus
    const HumerusShape humerusShape{L};
    BoneDescription humerus;
    humerus.name = bone::kHumerus;
    humerus.mesh = meshBone(
        humerusShape, Eigen::AlignedBox3d(Vec3(-0.035, -0.325, -0.055), Vec3(0.04, 0.035, 0.05)),
        0.0018, 0.006, bone::kHumerus);
    humerus.X_TB = L.X_TH;
    humerus.landmarks_B_m = {{"GH", Vec3::Zero()}, {"EM", L.EM_H}, {"EL", L.EL_H}};

    // ---- forearm and hand
    const ForearmShape forearmShape;
    const Iso X_FD = L.X_TF.inverse() * L.X_TD;
    const Iso X_DF = X_FD.inverse();
    BoneDescription forearm;
    forearm.name = bone::kForearm;
    forearm.mesh = meshBone([&](const Vec3& p_F) { return forearmShape(X_DF * p_F); },
                            Eigen::AlignedBox3d(Vec3(-0.06, -0.50, -0.08), Vec3(0.07, 0.05, 0.12)),
                            0.002, 0.0075, bone::kForearm);
    forearm.X_TB = L.X_TF;
    const Vec3 wrist_D = forearmShape.wrist;
    const Vec3 handAxis_D = Vec3(0.004, -1, -0.002).normalized();
    const Vec3 met3_D = wrist_D + kMet3Distance * handAxis_D;
    const Vec3 handCentre_D = wrist_D + kHandCom * kMet3Distance * handAxis_D + Vec3(0.012, 0, 0);
    forearm.landmarks_B_m = {
        {"US", X_FD * kUS_D}, {"RS", X_FD * kRS_D}, {"HC", X_FD * handCentre_D}};

    // ---- segment inertias
    {
        // clavicle and scapula: literature mass, distribution of the generated solid
        for (BoneDescription* b : {&clavicle, &scapula}) {
            b->mass_kg = b == &clavicle ? kClavicleMass_kg : kScapulaMass_kg;
            const MassProperties solid = MassProperties::calcFromMass(b->mesh, b->mass_kg);
            b->p_BCom_m = solid.getCentroid_B_m();
            b->I_BCom_kgm2 = solid.getInertiaAboutCentroid_B_kgm2();
        }
        // humerus: de Leva's upper arm between the shoulder and elbow joint centres
        const Vec3 elbow_H = kElbowCentre_H;
        const double upperArmLength = elbow_H.norm();
        humerus.mass_kg = kUpperArmMassFraction * kBodyMass_kg;
        humerus.p_BCom_m = kUpperArmCom * elbow_H;
        humerus.I_BCom_kgm2 = calcSegmentInertia(humerus.mass_kg, upperArmLength, kUpperArmGyration,
                                                 -elbow_H, Vec3::UnitX());
        // forearm and hand as one rigid segment
        const Vec3 wrist_F = X_FD * wrist_D, met3_F = X_FD * met3_D;
        const Vec3 front_F = X_FD.linear() * Vec3::UnitX();
        const double mForearm = kForearmMassFraction * kBodyMass_kg;
        const double mHand = kHandMassFraction * kBodyMass_kg;
        const Vec3 comForearm = kForearmCom * wrist_F;  // the elbow centre is F's origin
        const Vec3 comHand = wrist_F + kHandCom * (met3_F - wrist_F);
        const Mat3 IForearm =
            calcSegmentInertia(mForearm, wrist_F.norm(), kForearmGyration, -wrist_F, front_F);
        const Mat3 IHand = calcSegmentInertia(mHand, (met3_F - wrist_F).norm(), kHandGyration,
                                              wrist_F - met3_F, front_F);
        forearm.mass_kg = mForearm + mHand;
        forearm.p_BCom_m = (mForearm * comForearm + mHand * comHand) / forearm.mass_kg;
        forearm.I_BCom_kgm2 = shiftInertia(IForearm, mForearm, comForearm - forearm.p_BCom_m) +
                              shiftInertia(IHand, mHand, comHand - forearm.p_BCom_m);
    }

    // ---- joints, ligaments, glenoid, head, elbow, contact points
    model.sternoclavicular = {"sternoclavicular", bone::kThorax, bone::kClavicle, kSC,
                              Vec3::Zero()};
    model.acromioclavicular = {"acromioclavicular", bone::kClavicle, bone::kScapula, AC_C, L.AC_Sc};
    auto makeLigament = [&](const std::string& name, const Vec3& onClavicle, const Vec3& onScapula,
                            double stiffness) {
        LigamentDescription lig;
        lig.name = name;
        lig.origin = {bone::kScapula, onScapula};
        lig.insertion = {bone::kClavicle, onClavicle};
        // just taut in the rest posture
        lig.restLength_m = (L.X_TSc * onScapula - L.X_TC * onClavicle).norm();
        lig.stiffness_Npm = stiffness;
        lig.damping_Nspm = kLigamentDamping_Nspm;
        return lig;
    };
    model.ligaments.push_back(makeLigament("conoid", conoidOnClavicle,
                                           scapulaShape.conoidOnCoracoid, kConoidStiffness_Npm));
    model.ligaments.push_back(makeLigament("trapezoid", trapezoidOnClavicle,
                                           scapulaShape.trapezoidOnCoracoid,
                                           kTrapezoidStiffness_Npm));
    clavicle.landmarks_B_m["ConoidTubercle"] = conoidOnClavicle;
    scapula.landmarks_B_m["Coracoid"] = scapulaShape.coracoidKnuckle;

    model.glenoid.p_ScCentre_m = kGlenoidCentre_Sc;
    model.glenoid.n_ScNormal = L.glenoidNormal_Sc;
    model.glenoid.e_ScSuperior = L.glenoidSuperior_Sc;
    model.glenoid.rimRadiusSuperiorInferior_m = kGlenoidHalfHeight;
    model.glenoid.rimRadiusAnteriorPosterior_m = kGlenoidHalfWidth;
    model.humeralHead.p_HCentre_m = Vec3::Zero();
    model.humeralHead.radius_m = kHeadRadius;

    model.elbow.p_HCentre_m = kElbowCentre_H;
    model.elbow.p_ForearmCentre_m = Vec3::Zero();
    model.elbow.axis_H = (L.EL_H - L.EM_H).normalized();
    model.elbow.flexion_rad = 0;
    model.elbow.p_ForearmHand_m = forearm.landmarks_B_m.at("HC");

    // scapulothoracic contact: anterior face of the medial border and of the inferior angle
    // region, at the blade's gap from the ribcage
    const double contact[][2] = {
        {0.040, -0.107},  {0.020, -0.112},  {0.0, -0.114},    {-0.030, -0.115}, {-0.060, -0.119},
        {-0.085, -0.124}, {-0.103, -0.128}, {-0.100, -0.112}, {-0.070, -0.100}, {-0.030, -0.098}};
    for (const auto& c : contact) {
        // from inside the blade towards the ribcage, onto the anterior surface
        const Vec3 inside = scapulaShape.calcBladePoint(c[0], c[1], kScapulaGap + 0.002);
        const Vec3 front = scapulaShape.calcBladePoint(c[0], c[1], kScapulaGap);
        model.scapulothoracic.p_ScPoints_m.push_back(
            findSurfaceAlongRay(scapulaShape, inside, front - inside, 0.01));
    }

    model.bones = {thorax, clavicle, scapula, humerus, forearm};
    return model;
}

void DefaultModelGenerator::writeAssets(const std::string& directory) const {
    ModelJson::writeModelDirectory(calcDescription(), directory);
}

}  // namespace shellmuscle
