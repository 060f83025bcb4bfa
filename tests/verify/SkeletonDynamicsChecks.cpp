// Suite "skeleton": the passive shoulder skeleton (muscles off) holding a hanging arm.
// Per model and hand load (0 and 2 kg): after settling (damped integration, then Newton on q with
// u = 0),
// - the glenohumeral joint force carries the weight of everything below it (humerus,
//   forearm + hand, load; masses from the description): vertical component against the weight,
//   relative error <= 1e-6, and the horizontal remainder <= 1e-6 of the weight;
// - the scapula stays on the thorax: largest contact-point penetration <= 1 mm, and it does not
//   lift off: at least one contact point carries load (the count is the row's computed value);
// - no drift: largest displacement of the medial epicondyle EM over 10 s of further simulation
//   (RK-Merson, accuracy 1e-5) <= 1 mm (1 s with --quick).
// Models: the embedded default model (assets/default_model, thorax contact on the exact signed
// distance of its closed mesh) and the primitive shoulder (makePrimitiveShoulderDescription),
// kept because its thorax is an analytic ellipsoid: the same rows without mesh faceting.

#include "VerifyRegistry.h"

#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MeshContactSurfaces.h>
#include <shellmuscle/bodies/model/PrimitiveShoulderDescription.h>
#include <shellmuscle/bodies/skeleton/ShoulderModel.h>
#include <shellmuscle/bodies/skeleton/StaticEquilibriumSolver.h>

#include "SkeletonHangingArm.h"

#include <cmath>
#include <sstream>

namespace shellmuscle::verify {

std::vector<Row> calcHangingArmRows(const std::string& label,
                                    const ShoulderModelDescription& description,
                                    const ShoulderModel::ContactSurfaceMap& surfaces,
                                    double load_kg, const Options& options,
                                    HangingArmReport* report) {
    constexpr double kWeightTolerance = 1e-6;
    constexpr double kMaxPenetration_m = 1e-3;
    constexpr double kMaxDrift_m = 1e-3;
    constexpr double kDriftTime_s = 10.0;

    ShoulderModelOptions modelOptions;
    modelOptions.handLoad_kg = load_kg;
    ShoulderModel model(description, surfaces, modelOptions);
    SimTK::State state = model.initializeState();

    StaticEquilibriumSolver::Options solverOptions;
    solverOptions.settleTime_s = 0.5;
    solverOptions.tolerance = 1e-10;
    StaticEquilibriumSolver(model.getSystem(), solverOptions).solve(state);
    model.getSystem().realize(state, SimTK::Stage::Velocity);

    std::ostringstream prefix;
    prefix << label << ", hanging arm, " << load_kg << " kg in hand: ";
    // static balance of humerus + forearm: the joint force is minus their weight
    const Eigen::Vector3d g_G = model.getGravity_G_mps2();
    const Eigen::Vector3d up = -g_G.normalized();
    const double weight_N = g_G.norm() * model.getMassBelowGlenohumeral_kg();
    const GlenohumeralForce gh = model.calcGlenohumeralForce(state);
    std::vector<Row> rows;
    rows.push_back(match(prefix.str() + "GH force along -gravity (N) vs weight below GH", weight_N,
                         gh.f_G_N.dot(up), kWeightTolerance));
    rows.push_back(bound(prefix.str() + "GH force across gravity / weight", kWeightTolerance,
                         (gh.f_G_N - gh.f_G_N.dot(up) * up).norm() / weight_N));
    const double penetration_m = model.calcMaxScapulothoracicPenetration_m(state);
    rows.push_back(bound(prefix.str() + "max scapulothoracic penetration (m)", kMaxPenetration_m,
                         penetration_m));
    int inContact = 0;
    if (const ScapulothoracicContactForce* contact = model.findScapulothoracicContact()) {
        inContact = contact->calcNumPointsInContact(state);
        // at least one point loaded: a row "computed >= 1" as 1 / count <= 1
        Row r = bound(prefix.str() + "scapular contact points in contact (1 / count)", 1.0,
                      inContact > 0 ? 1.0 / inContact : INFINITY);
        rows.push_back(r);
    }
    if (report) {
        report->weight_N = weight_N;
        report->ghForceUp_N = gh.f_G_N.dot(up);
        report->penetration_m = penetration_m;
        report->pointsInContact = inContact;
    }

    const Eigen::Vector3d em0 = model.findLandmarkLocationInGround(state, bone::kHumerus, "EM");
    SimTK::RungeKuttaMersonIntegrator integrator(model.getSystem());
    integrator.setAccuracy(1e-5);
    SimTK::TimeStepper stepper(model.getSystem(), integrator);
    stepper.initialize(state);
    const double duration_s = options.quick ? 1.0 : kDriftTime_s;
    double drift_m = 0;
    const int samples = static_cast<int>(std::round(duration_s / 0.01));
    for (int i = 1; i <= samples; ++i) {
        stepper.stepTo(state.getTime() + 0.01 * i);
        const Eigen::Vector3d em =
            model.findLandmarkLocationInGround(integrator.getState(), bone::kHumerus, "EM");
        drift_m = std::max(drift_m, (em - em0).norm());
    }
    std::ostringstream driftName;
    driftName << prefix.str() << "max EM displacement over " << duration_s << " s (m)";
    rows.push_back(bound(driftName.str(), kMaxDrift_m, drift_m));
    return rows;
}

namespace {

std::vector<Row> defaultModelHangingArm(double load_kg, const Options& options) {
    const ShoulderModelDescription d = loadDefaultShoulderModel();
    return calcHangingArmRows("default model", d, makeMeshContactSurfaces(d), load_kg, options);
}

std::vector<Row> primitiveHangingArm(double load_kg, const Options& options) {
    return calcHangingArmRows("primitive model", makePrimitiveShoulderDescription(),
                              makePrimitiveShoulderContactSurfaces(), load_kg, options);
}

SHELLMUSCLE_VERIFY_CHECK("skeleton", "default model: static hanging arm, no load",
                         [](const Options& o) { return defaultModelHangingArm(0.0, o); });
SHELLMUSCLE_VERIFY_CHECK("skeleton", "default model: static hanging arm, 2 kg",
                         [](const Options& o) { return defaultModelHangingArm(2.0, o); });
SHELLMUSCLE_VERIFY_CHECK("skeleton", "primitive model: static hanging arm, no load",
                         [](const Options& o) { return primitiveHangingArm(0.0, o); });
SHELLMUSCLE_VERIFY_CHECK("skeleton", "primitive model: static hanging arm, 2 kg",
                         [](const Options& o) { return primitiveHangingArm(2.0, o); });

}  // namespace
}  // namespace shellmuscle::verify
