// Verification of shell-bone contact (suite "wrapping"): a membrane belt over a rigid pulley
// (moment arm R + t/2, momentum balance, penetration, smoothness, Newton iterations, augmented
// Lagrangian) and a strip draped over a sphere through a 120 degree wrap (no snap-through).
// The scenarios are in WrappingScenarios.h; the penalty law in shellmuscle/ShellContactTerm.h.

#include "VerifyRegistry.h"
#include "support/ContactTermEvaluation.h"
#include "support/WrappingScenarios.h"

#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>
#include <shellmuscle/contact/CylinderContactSurface.h>
#include <shellmuscle/contact/PlaneContactSurface.h>
#include <shellmuscle/contact/SphereContactSurface.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

using namespace shellmuscle;
using shellmuscle::verify::bound;
using shellmuscle::verify::match;
using shellmuscle::verify::Options;
using shellmuscle::verify::Row;
using shellmuscle::wrapping::StripSetup;
using shellmuscle::wrapping::WrappedStrip;

namespace {

std::string label(const char* pattern, double value) {
    char buffer[200];
    std::snprintf(buffer, sizeof(buffer), pattern, value);
    return buffer;
}

// R = 20 mm pulley, t = 2 mm neo-Hookean membrane strip (mu = 100 kPa) of 160 x 20 mm, 32 x 4
// quadratic elements, ends clamped and turned to wrap 0..90 degrees at 5 % total stretch; penalty
// k = 1e9 Pa/m, w = 1 um (StripSetup defaults).
std::vector<Row> checkBeltOverPulley(const Options& options) {
    const StripSetup setup;
    const double R = setup.bodyRadius_m;
    WrappedStrip belt(setup, std::make_shared<CylinderContactSurface>(R));
    const double arm0 = belt.getEffectiveRadius_m();
    const int stepDeg = options.quick ? 10 : 5;
    const double step = stepDeg * M_PI / 180;
    std::vector<Row> rows;
    std::vector<double> forces;
    double maxPenetration = 0, maxMomentum = 0, maxEndArmError = 0;
    int maxIterations = 0, firstContactIterations = 0;
    for (int deg = 0; deg <= 90; deg += stepDeg) {
        const ShellNewtonReport report = belt.solve(deg * M_PI / 180);
        const ShellContactTerm& contact = belt.getContact();
        const Eigen::Vector3d onBody = contact.getBodyResult(0).force_G_N;
        const Eigen::Vector3d onEnds = belt.calcEndForce(false) + belt.calcEndForce(true);
        forces.push_back(onBody.norm());
        maxPenetration = std::max(maxPenetration, contact.getMaxPenetration_m());
        if (deg > 0) {
            maxMomentum = std::max(maxMomentum, (onBody + onEnds).norm() / onBody.norm());
            if (deg == stepDeg)
                firstContactIterations = report.iterations;
            else
                maxIterations = std::max(maxIterations, report.iterations);
        }
        const double endArm = std::abs(belt.calcEndMomentZ(true)) / belt.calcEndForce(true).norm();
        maxEndArmError = std::max(maxEndArmError, std::abs(endArm - arm0) / arm0);
        rows.push_back(match(label("belt: distance of the free span from the axis at %.0f deg "
                                   "(m) = R + t/2",
                                   deg),
                             arm0, belt.calcSpanLineDistance(), 0.02));
    }
    rows.push_back(match("belt: end-reaction moment arm |M_z|/|F| (worst over the sweep) (m)", arm0,
                         arm0 * (1 + maxEndArmError), 0.02));
    rows.push_back(
        bound("belt: max penetration over the sweep (m) <= 1 % R", 0.01 * R, maxPenetration));
    rows.push_back(bound("belt: |F_contact on pulley + F_shell on ends| / |F_contact| (worst)",
                         1e-9, maxMomentum));
    // Smoothness: for F = C sin(theta/2) the second difference is C sin(theta/2) step^2 / 4;
    // allow twice that of the largest force (a point popping in or out of contact would exceed it).
    double maxSecond = 0;
    for (size_t i = 1; i + 1 < forces.size(); ++i)
        maxSecond = std::max(maxSecond, std::abs(forces[i + 1] - 2 * forces[i] + forces[i - 1]));
    const double fMax = *std::max_element(forces.begin(), forces.end());
    rows.push_back(bound(label("belt: max |second difference| of |F_contact| over %.0f deg steps "
                               "(N) <= F_max step^2 / 2",
                               stepDeg),
                         0.5 * fMax * step * step, maxSecond));
    rows.push_back(bound(label("belt: Newton iterations of the first contact step (%.0f deg "
                               "from the straight strip)",
                               stepDeg),
                         100, firstContactIterations));
    rows.push_back(bound(label("belt: max Newton iterations per later %.0f deg step", stepDeg), 10,
                         maxIterations));
    // Warm re-solve after a small motion.
    const ShellNewtonReport small = belt.solve((90.0 - 0.5) * M_PI / 180);
    rows.push_back(
        bound("belt: Newton iterations of a warm re-solve after 0.5 deg", 5, small.iterations));
    belt.solve(0.5 * M_PI);
    // Augmented Lagrangian: three Uzawa updates at 90 degrees; the penetration must drop below
    // the pure penalty's (towards w / 2).
    const double penaltyPenetration = belt.getContact().getMaxPenetration_m();
    int alIterations = 0;
    for (int i = 0; i < 3; ++i) {
        belt.getContact().updateMultipliers(belt.getSolver().getModel(),
                                            belt.getSolver().getPositions());
        alIterations += belt.solve(0.5 * M_PI).iterations;
    }
    const double alPenetration = belt.getContact().getMaxPenetration_m();
    std::fprintf(stderr,
                 "wrapping: belt at 90 deg: penalty penetration %.3e m, after 3 augmented "
                 "Lagrangian updates %.3e m (%d Newton iterations); first-contact iterations %d\n",
                 penaltyPenetration, alPenetration, alIterations, firstContactIterations);
    rows.push_back(
        bound("belt: penetration at 90 deg after 3 augmented-Lagrangian updates (m) "
              "<= pure penalty's",
              penaltyPenetration, alPenetration));
    belt.getContact().clearMultipliers();
    return rows;
}

// R = 30 mm sphere, 200 x 20 mm strip centred over its crest, ends turned to wrap 0..120 deg:
// beyond about 90 deg the straight line between the ends runs through the sphere, then below it,
// so a strip that snapped through would have its middle below the centre.
std::vector<Row> checkStripOverSphere(const Options& options) {
    StripSetup setup;
    setup.bodyRadius_m = 0.03;
    setup.length_m = 0.2;
    const double R = setup.bodyRadius_m;
    WrappedStrip strip(setup, std::make_shared<SphereContactSurface>(R));
    const double r = strip.getEffectiveRadius_m();
    const int stepDeg = options.quick ? 10 : 5;
    double maxPenetration = 0, minHeight = 1e300;
    int maxIterations = 0;
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (int deg = 0; deg <= 120; deg += stepDeg) {
        const ShellNewtonReport report = strip.solve(deg * M_PI / 180);
        if (deg > stepDeg)
            maxIterations = std::max(maxIterations, report.iterations);
        maxPenetration = std::max(maxPenetration, strip.getContact().getMaxPenetration_m());
        mid = strip.getSolver()
                  .getModel()
                  .getReferenceSurface()
                  .calcDerivatives(0.5, 0.5, strip.getSolver().getPositions())
                  .x;
        minHeight = std::min(minHeight, mid.y());
    }
    std::vector<Row> rows;
    rows.push_back(bound("sphere: max penetration over the 0-120 deg sweep (m) <= 1 % R", 0.01 * R,
                         maxPenetration));
    rows.push_back(
        match("sphere: lowest height of the strip's middle over the sweep (m) = R + t/2 "
              "(stays on top)",
              r, minHeight, 0.01));
    rows.push_back(match("sphere: distance of the strip's middle from the centre at 120 deg (m)", r,
                         mid.norm(), 0.01));
    rows.push_back(bound(label("sphere: max Newton iterations per later %.0f deg step", stepDeg),
                         15, maxIterations));
    return rows;
}

// Central differences (step 0.1 um) of the contact energy and gradient of a wrinkled 0.1 m
// quadratic membrane plate (4 x 4 elements, offset 1 mm, k = 1e6 Pa/m, w = 1 mm) pressed up to
// 2.5 mm into each body, over all 225 control-point coordinates; errors relative to the largest
// entry. The grid is a 1 mm SignedDistanceGrid of a 50 mm icosphere (5120 triangles).
std::vector<Row> checkDerivatives(const Options&) {
    ShellMaterialParameters parameters;
    parameters.thickness_m = 2e-3;
    ShellModelOptions modelOptions;
    modelOptions.bending = false;
    const ShellModel model(makeRectangle(0.1, 0.1, 2, 2).refine(4, 4),
                           std::make_shared<NeoHookeanShellMaterial>(1e5), parameters,
                           modelOptions);
    Eigen::Matrix3Xd x = model.getReferenceControlPoints();
    for (int k = 0; k < x.cols(); ++k)
        x(2, k) += 5e-4 * std::sin(1.3 * k + 0.4);
    SignedDistanceGridOptions gridOptions;
    gridOptions.spacing_m = 1e-3;
    gridOptions.bandWidth_m = 6e-3;
    struct Case {
        const char* name;
        std::shared_ptr<const ContactSurface> surface;
        Eigen::Matrix3d R_GB;
        Eigen::Vector3d p_GB;
    };
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    const std::vector<Case> cases = {
        {"sphere R 0.2 m", std::make_shared<SphereContactSurface>(0.2), turn,
         Eigen::Vector3d(0.05, 0.05, -0.2 + 0.0015)},
        {"cylinder R 0.05 m", std::make_shared<CylinderContactSurface>(0.05),
         (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()))
             .matrix(),
         Eigen::Vector3d(0.05, 0.05, -0.05 + 0.002)},
        {"plane", std::make_shared<PlaneContactSurface>(),
         Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()).matrix(),
         Eigen::Vector3d(0.05, 0.05, 0.0005)},
        {"capped cylinder rim",
         std::make_shared<CylinderContactSurface>(0.03, Eigen::Vector3d::Zero(),
                                                  Eigen::Vector3d::UnitZ(), 0.03),
         Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix(),
         Eigen::Vector3d(0.0, 0.05, -0.03 + 0.0015)},
        {"grid of a sphere mesh",
         std::make_shared<SignedDistanceGrid>(MeshPrimitives::makeIcosphere(0.05, 4), gridOptions),
         turn, Eigen::Vector3d(0.05, 0.05, -0.05 + 0.0015)},
    };
    std::vector<Row> rows;
    for (const Case& c : cases) {
        ShellContactOptions options;
        options.stiffness_Pa_per_m = 1e6;
        options.smoothingWidth_m = 1e-3;
        ShellContactTerm term(options);
        term.addBody(c.surface.get(), 1e-3, c.name);
        term.setBodyPose(0, c.R_GB, c.p_GB);
        const test::FiniteDifferenceErrors e =
            test::checkTermByFiniteDifferences(term, model, x, 1e-7);
        const std::string name = c.name;
        rows.push_back(bound("contact FD: gradient error / max |gradient|, " + name, 1e-6,
                             e.gradientError / e.gradientScale));
        rows.push_back(bound("contact FD: tangent error / max |tangent|, " + name, 1e-5,
                             e.tangentError / e.tangentScale));
    }
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("wrapping", "contact derivatives", checkDerivatives);
SHELLMUSCLE_VERIFY_CHECK("wrapping", "belt over pulley", checkBeltOverPulley);
SHELLMUSCLE_VERIFY_CHECK("wrapping", "strip over sphere", checkStripOverSphere);
