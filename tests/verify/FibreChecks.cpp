// Verification of the muscle shell material (suite "fibres"): isometric force against the
// force–length curve, a half-paralysed strip, a tendon-ended strip, Laplace fibre fields, and an
// activated strip shortening against a light load. Every strip is a membrane in the z = 0 plane
// (z fixed), fibres along u, so that the analytic uniaxial answers apply.

#include "VerifyRegistry.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/fields/FibreStretchTracker.h>
#include <shellmuscle/fields/Image.h>
#include <shellmuscle/fields/LaplaceFibreField.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/MuscleCurves.h>
#include <shellmuscle/material/MuscleShellMaterial.h>
#include <shellmuscle/shell/ShellDeadLoad.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellModel.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

using namespace shellmuscle;
using shellmuscle::verify::bound;
using shellmuscle::verify::match;
using shellmuscle::verify::Options;
using shellmuscle::verify::Row;

namespace {

constexpr double kThickness_m = 5e-3;
constexpr double kSigmaMax_Pa = 3e5;

std::string format(const char* pattern, double value) {
    char buffer[160];
    std::snprintf(buffer, sizeof(buffer), pattern, value);
    return buffer;
}

// A flat strip [0, L] x [0, w], degree 2, as a membrane with the muscle material.
struct Strip {
    double length_m, width_m;
    std::unique_ptr<ShellNewtonSolver> solver;

    Strip(double length, double width, int elementsU, int elementsV,
          const MuscleMaterialProperties& properties, const MuscleFields& fields,
          const std::vector<double>& c0KnotsU = {})
        : length_m(length), width_m(width) {
        BSplineSurface surface = makeRectangle(length, width, 2, 2).refine(elementsU, elementsV);
        // A material jump across a knot line needs a C0 basis there, or the strain jump rings.
        for (double u : c0KnotsU)
            surface = surface.insertKnotU(u);
        ShellModelOptions options;
        options.bending = false;
        ShellModel model(surface, std::make_shared<MuscleShellMaterial>(properties),
                         ShellMaterialParameters{}, options);
        fields.applyTo(model);
        ShellDofMap dofs(model);
        for (int k = 0; k < model.getNumControlPoints(); ++k)
            dofs.fix(k, 2);  // in-plane problem
        solver = std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs));
    }

    const ShellModel& getModel() const { return solver->getModel(); }
    std::vector<int> edge(ShellEdge e) const { return getModel().getEdgeControlPoints(e, 0); }

    // Ends that keep their x position but may contract laterally (one point pinned in y).
    void holdEndAxially(ShellEdge e, double displacement_m) {
        for (int k : edge(e))
            solver->updDofMap().setPrescribedDisplacement(k, 0, displacement_m);
    }
    void pinY(int k) { solver->updDofMap().fix(k, 1); }
    void clampEnd(ShellEdge e, double displacement_m) {
        for (int k : edge(e)) {
            solver->updDofMap().setPrescribedDisplacement(k, 0, displacement_m);
            solver->updDofMap().fix(k, 1);
        }
    }

    // Force and moment about the centre line y = w/2 (z axis) that the supports of an edge
    // exert on the strip, from the consistent control-point reactions.
    Eigen::Vector2d calcEdgeForceAndMoment(ShellEdge e) {
        solver->assemble(false);
        const Eigen::Matrix3Xd& g = solver->getFullGradient();
        const Eigen::Matrix3Xd& x = solver->getPositions();
        double force = 0, moment = 0;
        for (int k : edge(e)) {
            force += g(0, k);
            moment += (x(1, k) - 0.5 * width_m) * g(0, k);
        }
        return Eigen::Vector2d(force, moment);
    }

    // Smallest ratio J / J_ref of the area change over a fine grid: a folded surface has
    // J < 0 between quadrature points even when every quadrature point is valid.
    double calcMinAreaRatio() const {
        const BSplineSurface& surface = getModel().getReferenceSurface();
        double ratio = 1e300;
        for (int i = 0; i <= 200; ++i) {
            for (int j = 0; j <= 20; ++j) {
                const double u = i / 200.0, v = j / 20.0;
                const SurfaceDerivatives d = surface.calcDerivatives(u, v, solver->getPositions());
                const SurfaceDerivatives d0 = surface.calcDerivatives(u, v);
                ratio = std::min(ratio, d.xu.cross(d.xv)[2] / d0.xu.cross(d0.xv)[2]);
            }
        }
        return ratio;
    }
    // Non-positive pivots of the tangent's LDL^T factorisation at the current state: an
    // equilibrium with some is unstable.
    int countNegativePivots() {
        solver->assemble(true);
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(solver->getTangent());
        if (ldlt.info() != Eigen::Success)
            return solver->getNumFreeDofs();
        return static_cast<int>((ldlt.vectorD().array() <= 0).count());
    }
    // Throws if the solution folded over (so that no row is computed from a folded state).
    void requireUnfolded(const std::string& what) const {
        const double ratio = calcMinAreaRatio();
        if (!(ratio > 0))
            throw Error(what + ": the solution is folded (min J/J_ref = " + std::to_string(ratio) +
                        ")");
    }

    // Centre-line position x at parameter s (v = 0.5).
    double calcCentreLineX(double s) const {
        return getModel()
            .getReferenceSurface()
            .calcDerivatives(s, 0.5, solver->getPositions())
            .x[0];
    }
};

MuscleFields makeFields(double activation) {
    MuscleFields fields;
    fields.setThickness_m(kThickness_m);
    fields.setSigmaMax_Pa(kSigmaMax_Pa);
    fields.setActivation(activation);
    fields.setFibreDirectionFromEdges(ShellEdge::UMin, ShellEdge::UMax);
    return fields;
}

// Nominal uniaxial stress of the muscle at stretch lambda from the curves and the closed-form
// neo-Hookean uniaxial stress, independent of the material class.
double calcMuscleUniaxialStress(const MuscleMaterialProperties& props, double activation,
                                double lambda) {
    const ActiveForceLength fl(props.forceLengthShape, props.gaussianWidth);
    const PassiveFiberForce fp(props.passiveFibreShape);
    const double l = lambda / props.optimalFibreStretch;
    return kSigmaMax_Pa * (activation * fl.calcValue(l).value + fp.calcValue(l).value) +
           props.muscleShearModulus_Pa * (lambda - 1.0 / (lambda * lambda));
}

// Root of f on [lo, hi] by bisection (f(lo), f(hi) of opposite signs).
double bisect(const std::function<double(double)>& f, double lo, double hi) {
    double flo = f(lo);
    if (flo * f(hi) > 0)
        throw Error("FibreChecks: the bracket [" + std::to_string(lo) + ", " + std::to_string(hi) +
                    "] does not contain a root");
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double fm = f(mid);
        if ((fm < 0) == (flo < 0)) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

// -- isometric strip across the force-length curve ------------------------------------------
// Ends held at a fixed distance (free to contract laterally), so that the exact solution is the
// homogeneous uniaxial state, and the end force is t w times the uniaxial stress.
std::vector<Row> checkIsometricForce(const Options& options) {
    std::vector<Row> rows;
    const double length = 0.1, width = 0.02;
    int negativePivots = 0;
    auto makeStrip = [&](const MuscleMaterialProperties& props, double lambda) {
        auto strip = std::make_unique<Strip>(length, width, options.quick ? 4 : 8, 2, props,
                                             makeFields(1.0));
        strip->holdEndAxially(ShellEdge::UMin, 0.0);
        strip->holdEndAxially(ShellEdge::UMax, (lambda - 1.0) * length);
        strip->pinY(strip->edge(ShellEdge::UMin)[0]);
        return strip;
    };
    // Stretches where the strip is stable (dP/dlambda > 0); the steep descending limb of the
    // Blemker curve (about 1.1 to 1.35 with the default passive curve) is not: see below.
    const std::vector<std::pair<ForceLengthShape, std::vector<double>>> cases = {
        {ForceLengthShape::ThelenGaussian, {0.6, 0.7, 0.85, 1.0, 1.15, 1.3, 1.45}},
        {ForceLengthShape::Blemker2005, {0.7, 0.85, 1.0, 1.05, 1.45, 1.55}}};
    for (const auto& [shape, stretches] : cases) {
        MuscleMaterialProperties props;
        props.forceLengthShape = shape;
        const char* name = shape == ForceLengthShape::ThelenGaussian ? "Gaussian" : "Blemker";
        for (double lambda : stretches) {
            auto strip = makeStrip(props, lambda);
            // Small steps: large prescribed shortening in few steps can land on a folded
            // equilibrium (see requireUnfolded).
            strip->solver->updOptions().numLoadSteps = 10;
            strip->solver->solve(1.0);
            const std::string check = std::string("isometric end force, ") + name +
                                      format(" f_L, lambda = %.2f (N)", lambda);
            strip->requireUnfolded(check);
            negativePivots += strip->countNegativePivots();
            const double force = strip->calcEdgeForceAndMoment(ShellEdge::UMax)[0];
            const double reference =
                kThickness_m * width * calcMuscleUniaxialStress(props, 1.0, lambda);
            rows.push_back(match(check, reference, force, 0.01));
        }
    }
    rows.push_back(
        bound("isometric strips: negative tangent pivots at the solutions", 0, negativePivots));

    // On the Blemker descending limb the uniaxial stress falls with stretch: the homogeneous
    // state is an unstable equilibrium (the strip localises). The tangent must say so.
    MuscleMaterialProperties blemker;
    blemker.forceLengthShape = ForceLengthShape::Blemker2005;
    const double lambda = 1.2;
    const double h = 1e-6;
    const double slope = (calcMuscleUniaxialStress(blemker, 1.0, lambda + h) -
                          calcMuscleUniaxialStress(blemker, 1.0, lambda - h)) /
                         (2 * h);
    auto strip = makeStrip(blemker, lambda);
    Eigen::Matrix3Xd x = strip->getModel().getReferenceControlPoints();
    x.row(0) *= lambda;
    x.row(1) /= std::sqrt(lambda);
    strip->solver->setPositions(x);
    strip->solver->assemble(false);
    const double residual = strip->solver->getResidual().norm();
    const double force = strip->calcEdgeForceAndMoment(ShellEdge::UMax)[0];
    rows.push_back(
        match("Blemker f_L, lambda = 1.20: homogeneous state is an equilibrium "
              "(|r| / end force)",
              0.0, residual / force, 1e-8, 1.0));
    rows.push_back(match(format("Blemker f_L, lambda = 1.20: dP/dlambda = %.3g Pa < 0, homogeneous "
                                "state unstable (1 = negative pivots found)",
                                slope),
                         1.0, (slope < 0) == (strip->countNegativePivots() > 0) ? 1.0 : 0.0, 0.0));
    return rows;
}

// -- half of the width paralysed ---------------------------------------------------------------
// Both ends clamped (x and y), stretched by 10 %; the lower half of the width (y < w/2) intact,
// the upper half paralysed by an activation-scale image.
std::vector<Row> checkHalfParalysed(const Options& options) {
    const double length = 0.1, width = 0.02, lambda = 1.1;
    const MuscleMaterialProperties props;
    auto solveWith = [&](const MuscleFields& fields) {
        Strip strip(length, width, options.quick ? 4 : 8, 4, props, fields);
        strip.clampEnd(ShellEdge::UMin, 0.0);
        strip.clampEnd(ShellEdge::UMax, (lambda - 1.0) * length);
        strip.solver->updOptions().numLoadSteps = 4;
        strip.solver->solve(1.0);
        strip.requireUnfolded("half-paralysed strip");
        return strip.calcEdgeForceAndMoment(ShellEdge::UMax);
    };
    const Eigen::Vector2d intact = solveWith(makeFields(1.0));
    // 64 x 64 pixels, image rows from the top: t in [0, 0.5) intact, [0.5, 1] paralysed.
    Image image;
    image.width = 64;
    image.height = 64;
    image.channels = 1;
    image.data.assign(64 * 64, 1.0f);
    for (int y = 32; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            image.at(x, y, 0) = 0.0f;
    MuscleFields fields = makeFields(1.0);
    fields.setActivationScaleTexture(Texture::fromImage(image, "half-width paralysis"));
    const Eigen::Vector2d half = solveWith(fields);

    // Small-deformation estimate (uniaxial stresses, lateral end constraint neglected): the whole
    // width carries the passive stress, the intact half also sigma_max f_L(lambda), whose line of
    // action is the middle of that half, w/4 below the centre line.
    const double passive = kThickness_m * width * calcMuscleUniaxialStress(props, 0.0, lambda);
    const double active = kThickness_m * 0.5 * width * kSigmaMax_Pa *
                          ActiveForceLength(props.forceLengthShape).calcValue(lambda).value;
    const double moment = -active * 0.25 * width;
    std::vector<Row> rows;
    rows.push_back(match("strip at lambda = 1.1: intact end force (N)", passive + 2 * active,
                         intact[0], 0.01));
    rows.push_back(match("half-paralysed / intact end force",
                         (passive + active) / (passive + 2 * active), half[0] / intact[0], 0.01));
    rows.push_back(
        match("half-paralysed active force (half-paralysed minus passive) / intact active "
              "force",
              0.5, (half[0] - passive) / (intact[0] - passive), 0.02));
    rows.push_back(
        match("half-paralysed moment about the centre line (N m)", moment, half[1], 0.02));
    rows.push_back(match("half-paralysed line of action from the centre line (m)",
                         moment / (passive + active), half[1] / half[0], 0.02));
    rows.push_back(match("intact moment about the centre line (N m, scale: half-paralysed)", 0.0,
                         intact[1], 1e-6, std::abs(moment)));
    return rows;
}

// -- tendon-ended strip under an end force -----------------------------------------------------
std::vector<Row> checkTendonStrain(const Options& options) {
    // Long and narrow: the lateral-contraction mismatch at a muscle-tendon junction decays over
    // about w sqrt(E_tendon / G) along the strongly anisotropic tendon.
    const double length = 0.2, width = 0.004;
    const MuscleMaterialProperties props;
    MuscleFields fields = makeFields(0.0);
    // Tendon on the outer quarters (s < 0.25, s > 0.75), which fall on element boundaries.
    fields.setTendonRatioTexture(Texture::fromFunction(
        1, [](double s, double, double* r) { r[0] = (s < 0.25 || s > 0.75) ? 1.0 : 0.0; },
        "tendon ends"));
    Strip strip(length, width, options.quick ? 16 : 32, 2, props, fields, {0.25, 0.75});
    strip.holdEndAxially(ShellEdge::UMin, 0.0);
    strip.pinY(strip.edge(ShellEdge::UMin)[0]);

    // End force that stretches the muscle by 10 %.
    const MuscleShellMaterial material(props);
    ShellMaterialParameters muscle;
    muscle.tendonRatio = 0;
    muscle.sigmaMax_Pa = kSigmaMax_Pa;
    ShellMaterialParameters tendon = muscle;
    tendon.tendonRatio = 1;
    const double stress_Pa = material.calcUniaxialNominalStress_Pa(1.1, muscle);
    auto load = std::make_shared<ShellDeadLoad>();
    load->addEdgeForce(strip.getModel(), ShellEdge::UMax,
                       Eigen::Vector3d(stress_Pa * kThickness_m, 0, 0));
    strip.solver->addTerm(load);
    strip.solver->updOptions().numLoadSteps = 4;
    strip.solver->solve(1.0);
    strip.requireUnfolded("tendon-ended strip");

    auto strainBetween = [&](double s0, double s1) {
        return (strip.calcCentreLineX(s1) - strip.calcCentreLineX(s0)) / ((s1 - s0) * length) - 1.0;
    };
    // Middle parts of each region, away from the material jumps and their shear lag.
    const double tendonStrain = 0.5 * (strainBetween(0.03, 0.2) + strainBetween(0.8, 0.97));
    const double muscleStrain = strainBetween(0.4, 0.6);
    // Uniaxial law of each region at the applied stress.
    auto predictedStrain = [&](const ShellMaterialParameters& p) {
        return bisect(
                   [&](double l) {
                       return material.calcUniaxialNominalStress_Pa(l, p) - stress_Pa;
                   },
                   1.0, 2.0) -
               1.0;
    };
    const double tendonPredicted = predictedStrain(tendon);
    const double musclePredicted = predictedStrain(muscle);
    std::vector<Row> rows;
    rows.push_back(match("tendon-ended strip: muscle strain", musclePredicted, muscleStrain, 0.02));
    rows.push_back(match("tendon-ended strip: tendon strain", tendonPredicted, tendonStrain, 0.02));
    rows.push_back(
        match("tendon-ended strip: muscle/tendon strain ratio (= tendon/muscle secant "
              "stiffness)",
              musclePredicted / tendonPredicted, muscleStrain / tendonStrain, 0.02));
    return rows;
}

// -- Laplace fibre fields
// ---------------------------------------------------------------------------
struct DirectionErrors {
    double maxAngle_deg = 0, maxLengthError = 0, maxNormalComponent = 0;
};

DirectionErrors sampleDirections(const LaplaceFibreField& field,
                                 const std::function<Eigen::Vector3d(double, double)>& expected) {
    DirectionErrors e;
    const BSplineSurface& s = field.getSurface();
    for (int i = 0; i <= 20; ++i) {
        for (int j = 0; j <= 20; ++j) {
            const double u = 0.01 + 0.98 * i / 20.0, v = 0.01 + 0.98 * j / 20.0;
            const Eigen::Vector3d f = field.calcDirection_G(u, v);
            const SurfaceDerivatives d = s.calcDerivatives(u, v);
            const Eigen::Vector3d n = d.xu.cross(d.xv).normalized();
            const Eigen::Vector3d ref = expected(u, v).normalized();
            const double cosine = std::min(1.0, std::abs(f.normalized().dot(ref)));
            e.maxAngle_deg = std::max(e.maxAngle_deg, std::acos(cosine) * 180.0 / M_PI);
            e.maxLengthError = std::max(e.maxLengthError, std::abs(f.norm() - 1.0));
            e.maxNormalComponent = std::max(e.maxNormalComponent, std::abs(f.dot(n)));
        }
    }
    return e;
}

void appendDirectionRows(const std::string& name, const DirectionErrors& e,
                         std::vector<Row>& rows) {
    rows.push_back(bound(name + ": max angle to the long axis (deg)", 1.0, e.maxAngle_deg));
    rows.push_back(bound(name + ": max | |f| - 1 |", 1e-10, e.maxLengthError));
    rows.push_back(bound(name + ": max |f . n| (tangency)", 1e-10, e.maxNormalComponent));
}

std::vector<Row> checkLaplaceFields(const Options& options) {
    std::vector<Row> rows;
    // Rectangle 0.12 x 0.03 with a distorted interior parametrisation: the parametric direction
    // is off the axis, the Laplace gradient is not.
    BSplineSurface rectangle = makeRectangle(0.12, 0.03, 2, 2).refine(6, 3);
    Eigen::Matrix3Xd P = rectangle.getControlPoints();
    for (int j = 1; j + 1 < rectangle.getNumV(); ++j)
        for (int i = 1; i + 1 < rectangle.getNumU(); ++i)
            P.col(rectangle.index(i, j)) +=
                Eigen::Vector3d(0.004 * std::sin(1.7 * i + j), 0.002 * std::cos(2.3 * j + i), 0);
    rectangle.setControlPoints(P);
    const LaplaceFibreField onRectangle(rectangle, ShellEdge::UMin, ShellEdge::UMax);
    appendDirectionRows(
        "Laplace field, distorted rectangle",
        sampleDirections(onRectangle, [](double, double) { return Eigen::Vector3d(1, 0, 0); }),
        rows);

    // Sphere band R = 0.05 from polar angle 20 to 110 deg over 40 deg of longitude, origin and
    // insertion on the two parallels: fibres along the meridians (the long direction).
    const BSplineSurface band =
        makeSpherePatch(0.05, 20 * M_PI / 180, 110 * M_PI / 180, 0.0, 40 * M_PI / 180)
            .refine(options.quick ? 2 : 4, 2);
    const LaplaceFibreField onBand(band, ShellEdge::UMin, ShellEdge::UMax);
    appendDirectionRows(
        "Laplace field, sphere band",
        sampleDirections(onBand, [&](double u, double v) { return band.calcDerivatives(u, v).xu; }),
        rows);

    // Cylinder patch R = 0.04, 0.03 long, over 150 deg of arc, origin and insertion on the two
    // straight edges: fibres along the circumference (the long direction).
    const BSplineSurface cylinder =
        makeCylinderPatch(0.04, 0.03, 0.0, 150 * M_PI / 180, 2).refine(2, options.quick ? 3 : 6);
    const LaplaceFibreField onCylinder(cylinder, ShellEdge::VMin, ShellEdge::VMax);
    appendDirectionRows(
        "Laplace field, cylinder patch",
        sampleDirections(onCylinder,
                         [&](double u, double v) { return cylinder.calcDerivatives(u, v).xv; }),
        rows);

    // Cylinder patch R = 0.04 over 90 deg, 0.15 long, fibres from end circle to end circle (the
    // long axis). Moving interior control points along the axis keeps the surface on the
    // cylinder (y, z depend on the arc parameter only) but skews the parametrisation.
    BSplineSurface skewed =
        makeCylinderPatch(0.04, 0.15, 0.0, 0.5 * M_PI, 2).refine(options.quick ? 4 : 8, 2);
    Eigen::Matrix3Xd Q = skewed.getControlPoints();
    for (int j = 0; j < skewed.getNumV(); ++j)
        for (int i = 1; i + 1 < skewed.getNumU(); ++i)
            Q(0, skewed.index(i, j)) += 0.006 * std::sin(0.9 * i + 1.3 * j);
    skewed.setControlPoints(Q);
    const LaplaceFibreField onSkewed(skewed, ShellEdge::UMin, ShellEdge::UMax);
    appendDirectionRows(
        "Laplace field, cylinder with skewed parametrisation",
        sampleDirections(onSkewed, [](double, double) { return Eigen::Vector3d(1, 0, 0); }), rows);
    return rows;
}

// -- activated strip shortening against a light load -------------------------------------------
std::vector<Row> checkShortening(const Options& options) {
    const double length = 0.1, width = 0.01;
    const MuscleMaterialProperties props;
    Strip strip(length, width, options.quick ? 4 : 8, 2, props, makeFields(0.0));
    strip.holdEndAxially(ShellEdge::UMin, 0.0);
    strip.pinY(strip.edge(ShellEdge::UMin)[0]);
    // Half the maximum isometric force.
    const double load_N = 0.5 * kSigmaMax_Pa * kThickness_m * width;
    auto load = std::make_shared<ShellDeadLoad>();
    load->addEdgeForce(strip.getModel(), ShellEdge::UMax, Eigen::Vector3d(load_N / width, 0, 0));
    strip.solver->addTerm(load);
    strip.solver->updOptions().numLoadSteps = 4;
    strip.solver->solve(1.0);
    strip.solver->updOptions().numLoadSteps = 1;

    // Ramp the activation 0 -> 1, one warm-started solve per increment; count negative pivots of
    // the tangent at every converged state (an unstable equilibrium has some).
    const int numSteps = 20;
    int maxIterations = 0, negativePivots = 0, halvings = 0;
    double previousLength = strip.calcCentreLineX(1.0), maxLengthIncrease = 0;
    for (int step = 1; step <= numSteps; ++step) {
        const double a = static_cast<double>(step) / numSteps;
        MuscleFields::setModelActivation(strip.solver->updModel(), a);
        const ShellNewtonReport report = strip.solver->solve(1.0);
        maxIterations = std::max(maxIterations, report.iterations);
        halvings += report.stepHalvings;
        negativePivots += strip.countNegativePivots();
        strip.requireUnfolded("shortening strip");
        const double endX = strip.calcCentreLineX(1.0);
        if (step > 1)  // the first increment may still stretch the passive strip
            maxLengthIncrease = std::max(maxLengthIncrease, endX - previousLength);
        previousLength = endX;
    }
    const double lambda = strip.calcCentreLineX(1.0) / length;
    // Force-length equilibrium on the ascending limb: t w P(lambda) = load.
    const double expected = bisect(
        [&](double l) {
            return kThickness_m * width * calcMuscleUniaxialStress(props, 1.0, l) - load_N;
        },
        0.3, 1.0);
    std::vector<Row> rows;
    rows.push_back(match("shortening strip: final fibre stretch (force-length equilibrium)",
                         expected, lambda, 0.005));
    rows.push_back(bound("shortening strip: negative tangent pivots over the activation ramp", 0,
                         negativePivots));
    rows.push_back(
        bound("shortening strip: max Newton iterations per activation step", 10, maxIterations));
    rows.push_back(bound("shortening strip: load-step halvings", 0, halvings));
    rows.push_back(bound("shortening strip: length increase between activation steps (m)", 1e-9,
                         maxLengthIncrease));
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("fibres", "isometric force-length", checkIsometricForce);
SHELLMUSCLE_VERIFY_CHECK("fibres", "half-paralysed strip", checkHalfParalysed);
SHELLMUSCLE_VERIFY_CHECK("fibres", "tendon-ended strip", checkTendonStrain);
SHELLMUSCLE_VERIFY_CHECK("fibres", "Laplace fibre fields", checkLaplaceFields);
SHELLMUSCLE_VERIFY_CHECK("fibres", "activated strip shortening", checkShortening);
