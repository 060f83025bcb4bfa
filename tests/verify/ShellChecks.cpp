// Verification suite "shells": the Kirchhoff–Love shell solver against published benchmarks
// (Belytschko et al. 1985 obstacle course as computed with IGA KL shells by Kiendl et al. 2009;
// Sze, Liu & Lo 2004 geometrically nonlinear cantilevers; the neo-Hookean balloon closed form).
// Reference values are from /work/shared/REFERENCES.md.

#include "VerifyRegistry.h"

#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/material/StVenantKirchhoffShellMaterial.h>
#include <shellmuscle/shell/ShellDeadLoad.h>
#include <shellmuscle/shell/ShellEndMoment.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>
#include <shellmuscle/shell/ShellPressureLoad.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle::verify {
namespace {

// One mesh of a convergence study: the degree and the elements per direction.
struct Mesh {
    int degree;
    int elementsU;
    int elementsV;
};

struct Sample {
    Mesh mesh;
    int controlPoints = 0;
    std::vector<double> values;
    double seconds = 0;
    int iterations = 0;  // Newton iterations of all solves
};

using CaseFunction = std::function<Sample(const Mesh&)>;

// Runs a case on the final mesh (or all meshes with --convergence, printing a table to stderr).
// Errors in the table are relative to |reference|, or to `scale` when it is positive.
Sample runStudy(const Options& options, const std::string& title,
                const std::vector<std::string>& quantities, const std::vector<double>& references,
                const std::vector<Mesh>& meshes, const Mesh& quickMesh, const CaseFunction& run,
                double scale = 0.0) {
    if (options.quick && !options.convergence)
        return run(quickMesh);
    if (!options.convergence)
        return run(meshes.back());
    std::fprintf(stderr, "\n%s\n%-8s %-10s %-6s", title.c_str(), "degree", "elements", "cps");
    for (const auto& q : quantities)
        std::fprintf(stderr, " %14s %10s", q.c_str(), "rel.err");
    std::fprintf(stderr, " %8s %6s\n", "time[s]", "newton");
    Sample last;
    for (const Mesh& mesh : (options.quick ? std::vector<Mesh>{quickMesh} : meshes)) {
        last = run(mesh);
        std::fprintf(stderr, "%-8d %4dx%-5d %-6d", mesh.degree, mesh.elementsU, mesh.elementsV,
                     last.controlPoints);
        for (size_t i = 0; i < last.values.size(); ++i) {
            const double s = scale > 0                     ? scale
                             : std::abs(references[i]) > 0 ? std::abs(references[i])
                                                           : 1.0;
            std::fprintf(stderr, " %14.6g %10.2e", last.values[i],
                         std::abs(last.values[i] - references[i]) / s);
        }
        std::fprintf(stderr, " %8.2f %6d\n", last.seconds, last.iterations);
    }
    return last;
}

double elapsedSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Elevates a surface to the mesh degree in both directions and splits it into elements.
BSplineSurface prepareSurface(const BSplineSurface& coarse, const Mesh& mesh) {
    BSplineSurface s = coarse;
    if (s.getDegreeU() < mesh.degree)
        s = s.elevateDegreeU(mesh.degree - s.getDegreeU());
    if (s.getDegreeV() < mesh.degree)
        s = s.elevateDegreeV(mesh.degree - s.getDegreeV());
    const int eu = s.getKnotsU().getNumElements(), ev = s.getKnotsV().getNumElements();
    return s.refine(std::max(1, mesh.elementsU / eu), std::max(1, mesh.elementsV / ev));
}

// ---- Scordelis–Lo roof (linear) -----------------------------------------------------------
// Quarter model: x in [0, L/2] (diaphragm at x = 0, symmetry at x = L/2), arc from the crown
// (angle 90 deg, symmetry plane y = 0) to the free edge at 130 deg.
Sample runScordelisLo(const Mesh& mesh) {
    const auto start = std::chrono::steady_clock::now();
    const double R = 25, L = 50, t = 0.25, E = 4.32e8, nu = 0.0, q = 90;
    const double halfAngle = 40.0 * M_PI / 180.0;
    const BSplineSurface surface =
        prepareSurface(makeCylinderPatch(R, L / 2, M_PI / 2, M_PI / 2 + halfAngle, 2), mesh);
    ShellMaterialParameters params;
    params.thickness_m = t;
    ShellModel model(surface, std::make_shared<StVenantKirchhoffShellMaterial>(E, nu), params);
    ShellDofMap dofs(model);
    dofs.fixEdge(model, ShellEdge::UMin, {false, true, true});
    dofs.applySymmetryPlane(model, ShellEdge::UMax, Eigen::Vector3d::UnitX());
    dofs.applySymmetryPlane(model, ShellEdge::VMin, Eigen::Vector3d::UnitY());
    ShellNewtonSolver solver(std::move(model), std::move(dofs));
    auto weight = std::make_shared<ShellDeadLoad>();
    weight->addAreaForce(solver.getModel(), Eigen::Vector3d(0, 0, -q));
    solver.addTerm(weight);
    solver.solveLinear(1.0);
    const int corner = solver.getModel().getReferenceSurface().index(
        solver.getModel().getNumU() - 1, solver.getModel().getNumV() - 1);
    const double w =
        solver.getModel().getReferenceControlPoints()(2, corner) - solver.getPositions()(2, corner);
    return Sample{mesh, solver.getModel().getNumControlPoints(), {w}, elapsedSince(start), 1};
}

// ---- Pinched cylinder (linear) ------------------------------------------------------------
// Octant: x in [0, L/2] (diaphragm at x = 0, symmetry at x = L/2), angle 0 (plane z = 0) to
// 90 deg (plane y = 0); the load P/4 acts at (L/2, 0, R) towards the axis.
Sample runPinchedCylinder(const Mesh& mesh) {
    const auto start = std::chrono::steady_clock::now();
    const double R = 300, L = 600, t = 3, E = 3e6, nu = 0.3, P = 1;
    const BSplineSurface surface =
        prepareSurface(makeCylinderPatch(R, L / 2, 0.0, M_PI / 2, 2), mesh);
    ShellMaterialParameters params;
    params.thickness_m = t;
    ShellModel model(surface, std::make_shared<StVenantKirchhoffShellMaterial>(E, nu), params);
    ShellDofMap dofs(model);
    dofs.fixEdge(model, ShellEdge::UMin, {false, true, true});
    dofs.applySymmetryPlane(model, ShellEdge::UMax, Eigen::Vector3d::UnitX());
    dofs.applySymmetryPlane(model, ShellEdge::VMin, Eigen::Vector3d::UnitZ());
    dofs.applySymmetryPlane(model, ShellEdge::VMax, Eigen::Vector3d::UnitY());
    const int corner = model.getReferenceSurface().index(model.getNumU() - 1, model.getNumV() - 1);
    ShellNewtonSolver solver(std::move(model), std::move(dofs));
    auto load = std::make_shared<ShellDeadLoad>();
    load->addControlPointForce(corner, Eigen::Vector3d(0, 0, -P / 4));
    solver.addTerm(load);
    solver.solveLinear(1.0);
    const double w =
        solver.getModel().getReferenceControlPoints()(2, corner) - solver.getPositions()(2, corner);
    return Sample{mesh, solver.getModel().getNumControlPoints(), {w}, elapsedSince(start), 1};
}

// ---- Pinched hemisphere (linear) ----------------------------------------------------------
// Quarter of the hemisphere z >= 0: u from the pole (degenerate, u = 0) to the free equator, v
// from azimuth 0 (plane y = 0) to 90 deg (plane x = 0). Unit loads: +x at (R, 0, 0), -y at
// (0, R, 0). The pole row is tied, fixed in x, y (symmetry) and z (rigid-body translation; its
// reaction is zero since the loads have no z component); the ring next to the pole keeps the
// pole's z so that the tangent plane there stays horizontal (C1 at the degenerate point).
Sample runPinchedHemisphere(const Mesh& mesh, double polarStart = 0.0) {
    const auto start = std::chrono::steady_clock::now();
    const double R = 10, t = 0.04, E = 6.825e7, nu = 0.3, F = 1;
    const BSplineSurface surface =
        prepareSurface(makeSpherePatch(R, polarStart, M_PI / 2, 0.0, M_PI / 2), mesh);
    ShellMaterialParameters params;
    params.thickness_m = t;
    ShellModel model(surface, std::make_shared<StVenantKirchhoffShellMaterial>(E, nu), params);
    ShellDofMap dofs(model);
    dofs.applySymmetryPlane(model, ShellEdge::VMin, Eigen::Vector3d::UnitY());
    dofs.applySymmetryPlane(model, ShellEdge::VMax, Eigen::Vector3d::UnitX());
    const int nu_ = model.getNumU(), nv = model.getNumV();
    if (polarStart == 0.0) {
        dofs.tieEdge(model, ShellEdge::UMin);
        const int pole = model.getReferenceSurface().index(0, 0);
        dofs.fix(pole);
        for (int k : model.getEdgeControlPoints(ShellEdge::UMin, 1))
            dofs.tieComponent(pole, 2, k, 2);
    } else {
        // Hole edge free; one point fixed in z against the rigid-body translation.
        dofs.fix(model.getReferenceSurface().index(0, 0), 2);
    }
    const int loadX = model.getReferenceSurface().index(nu_ - 1, 0);
    const int loadY = model.getReferenceSurface().index(nu_ - 1, nv - 1);
    ShellNewtonSolver solver(std::move(model), std::move(dofs));
    auto load = std::make_shared<ShellDeadLoad>();
    load->addControlPointForce(loadX, Eigen::Vector3d(F, 0, 0));
    load->addControlPointForce(loadY, Eigen::Vector3d(0, -F, 0));
    solver.addTerm(load);
    solver.solveLinear(1.0);
    const double ux =
        solver.getPositions()(0, loadX) - solver.getModel().getReferenceControlPoints()(0, loadX);
    return Sample{mesh, solver.getModel().getNumControlPoints(), {ux}, elapsedSince(start), 1};
}

std::vector<Row> checkScordelisLo(const Options& options) {
    const double reference = 0.3006;
    const std::vector<Mesh> meshes = {{2, 4, 4}, {2, 8, 8},   {2, 16, 16}, {3, 4, 4},
                                      {3, 8, 8}, {3, 16, 16}, {4, 8, 8},   {4, 16, 16}};
    const Sample s = runStudy(options, "Scordelis-Lo roof: vertical displacement at the free edge",
                              {"w_mid"}, {reference}, meshes, {3, 6, 6}, runScordelisLo);
    return {match("Scordelis-Lo roof, mid free-edge deflection (degree " +
                      std::to_string(s.mesh.degree) + ", " + std::to_string(s.mesh.elementsU) +
                      "x" + std::to_string(s.mesh.elementsV) + " elements, quarter)",
                  reference, s.values[0], 0.01)};
}

std::vector<Row> checkPinchedCylinder(const Options& options) {
    const double reference = 1.8248e-5;
    const std::vector<Mesh> meshes = {{3, 8, 8},   {3, 16, 16}, {3, 32, 32}, {4, 8, 8},
                                      {4, 16, 16}, {4, 24, 24}, {4, 32, 32}};
    const Sample s = runStudy(options, "Pinched cylinder: radial displacement under the load",
                              {"w_load"}, {reference}, meshes, {4, 12, 12}, runPinchedCylinder);
    return {match("pinched cylinder, displacement under the load (degree " +
                      std::to_string(s.mesh.degree) + ", " + std::to_string(s.mesh.elementsU) +
                      "x" + std::to_string(s.mesh.elementsV) + " elements, octant)",
                  reference, s.values[0], 0.03)};
}

std::vector<Row> checkPinchedHemisphere(const Options& options) {
    const double reference = 0.0924;
    const std::vector<Mesh> meshes = {{3, 8, 8},   {3, 16, 16}, {4, 8, 8},
                                      {4, 16, 16}, {4, 24, 24}, {4, 32, 32}};
    const Sample s = runStudy(options, "Pinched hemisphere (full, degenerate pole): u_x at load",
                              {"u_load"}, {reference}, meshes, {4, 12, 12},
                              [](const Mesh& m) { return runPinchedHemisphere(m); });
    if (options.convergence) {
        // For information only: the variant with an 18 degree polar hole (reference about
        // 0.093-0.094), whose hole edge is free.
        runStudy(options, "Pinched hemisphere, 18 deg polar hole (information, no row): u_x",
                 {"u_load"}, {0.0935}, {{4, 8, 8}, {4, 16, 16}, {4, 24, 24}}, {4, 8, 8},
                 [](const Mesh& m) { return runPinchedHemisphere(m, 18.0 * M_PI / 180.0); });
    }
    return {match("pinched hemisphere, radial displacement at a load (degree " +
                      std::to_string(s.mesh.degree) + ", " + std::to_string(s.mesh.elementsU) +
                      "x" + std::to_string(s.mesh.elementsV) + " elements, quarter, with pole)",
                  reference, s.values[0], 0.03)};
}

// ---- Cantilevers ---------------------------------------------------------------------------
// A strip L x b of thickness h, St.Venant-Kirchhoff with E and nu = 0, clamped at u = 0.
std::unique_ptr<ShellNewtonSolver> makeCantilever(const Mesh& mesh, double L, double b, double h,
                                                  double E, int numLoadSteps) {
    BSplineSurface surface = makeRectangle(L, b, mesh.degree, 2);
    surface = surface.refine(mesh.elementsU, mesh.elementsV);
    ShellMaterialParameters params;
    params.thickness_m = h;
    ShellModel model(surface, std::make_shared<StVenantKirchhoffShellMaterial>(E, 0.0), params);
    ShellDofMap dofs(model);
    dofs.clampEdge(model, ShellEdge::UMin);
    ShellNewtonOptions options;
    options.numLoadSteps = numLoadSteps;
    return std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs), options);
}

// The solved mid-point of the free end, u = 1.
Eigen::Vector3d calcTipPoint(const ShellNewtonSolver& solver) {
    return solver.getModel()
        .getReferenceSurface()
        .calcDerivatives(1.0, 0.5, solver.getPositions())
        .x;
}

// ---- Cantilever under an end moment (geometrically nonlinear) -------------------------------
// L = 12, b = 1, h = 0.1, E = 1.2e6, nu = 0, M_max = 2 pi E I / L: the beam rolls into a circle.
// Solved with warm starts from fraction to fraction; values are the tip mid-point (x, z).
constexpr double kMomentLength = 12.0;
const std::vector<double> kMomentFractions = {0.25, 0.5, 1.0};

Sample runCantileverMoment(const Mesh& mesh) {
    const auto start = std::chrono::steady_clock::now();
    const double L = kMomentLength, b = 1, h = 0.1, E = 1.2e6;
    const double I = b * h * h * h / 12, Mmax = 2 * M_PI * E * I / L;
    const std::unique_ptr<ShellNewtonSolver> cantilever = makeCantilever(mesh, L, b, h, E, 8);
    ShellNewtonSolver& solver = *cantilever;
    // Axis -y turns the tip tangent from +x towards +z.
    solver.addTerm(std::make_shared<ShellEndMoment>(solver.getModel(), ShellEdge::UMax,
                                                    -Eigen::Vector3d::UnitY(), Mmax));
    Sample sample{mesh, solver.getModel().getNumControlPoints(), {}, 0};
    double previous = 0;
    for (double f : kMomentFractions) {
        solver.updOptions().numLoadSteps =
            std::max(1, static_cast<int>(std::lround((f - previous) * 20)));
        sample.iterations += solver.solve(f).iterations;
        previous = f;
        const Eigen::Vector3d tip = calcTipPoint(solver);
        sample.values.push_back(tip[0]);
        sample.values.push_back(tip[2]);
    }
    sample.seconds = elapsedSince(start);
    return sample;
}

std::vector<double> momentReferences() {
    std::vector<double> refs;
    for (double f : kMomentFractions) {
        const double theta = 2 * M_PI * f;
        refs.push_back(kMomentLength * std::sin(theta) / theta);
        refs.push_back(kMomentLength * (1 - std::cos(theta)) / theta);
    }
    return refs;
}

std::vector<Row> checkCantileverMoment(const Options& options) {
    const std::vector<Mesh> meshes = {{2, 8, 1}, {2, 16, 1}, {3, 8, 1}, {3, 16, 1}, {3, 32, 1}};
    const std::vector<double> refs = momentReferences();
    const Sample s = runStudy(
        options, "Cantilever, end moment: tip position (x, z) at f = 0.25, 0.5, 1 (errors / L)",
        {"x(0.25)", "z(0.25)", "x(0.5)", "z(0.5)", "x(1)", "z(1)"}, refs, meshes, {3, 16, 1},
        runCantileverMoment, kMomentLength);
    std::vector<Row> rows;
    for (size_t i = 0; i < kMomentFractions.size(); ++i) {
        // Distance of the tip from the analytic circle point, relative to L.
        const double dx = s.values[2 * i] - refs[2 * i], dz = s.values[2 * i + 1] - refs[2 * i + 1];
        Row row = match("cantilever end moment, tip position error / L at M/M_max = " +
                            std::to_string(kMomentFractions[i]).substr(0, 4) + " (degree " +
                            std::to_string(s.mesh.degree) + ", " +
                            std::to_string(s.mesh.elementsU) + " elements)",
                        0.0, std::hypot(dx, dz), 0.01, kMomentLength);
        rows.push_back(row);
    }
    return rows;
}

// ---- Cantilever under an end shear force (geometrically nonlinear) ------------------------
// L = 10, b = 1, h = 0.1, E = 1.2e6, nu = 0; P_max = 4 as a dead line load along the tip edge.
Sample runCantileverShear(const Mesh& mesh) {
    const auto start = std::chrono::steady_clock::now();
    const double L = 10, b = 1, h = 0.1, E = 1.2e6, P = 4;
    const std::unique_ptr<ShellNewtonSolver> cantilever = makeCantilever(mesh, L, b, h, E, 10);
    ShellNewtonSolver& solver = *cantilever;
    auto load = std::make_shared<ShellDeadLoad>();
    load->addEdgeForce(solver.getModel(), ShellEdge::UMax, Eigen::Vector3d(0, 0, P / b));
    solver.addTerm(load);
    const ShellNewtonReport report = solver.solve(1.0);
    const Eigen::Vector3d tip = calcTipPoint(solver);
    return Sample{mesh,
                  solver.getModel().getNumControlPoints(),
                  {L - tip[0], tip[2]},
                  elapsedSince(start),
                  report.iterations};
}

std::vector<Row> checkCantileverShear(const Options& options) {
    const std::vector<Mesh> meshes = {{2, 8, 1}, {2, 16, 1}, {3, 8, 1}, {3, 16, 1}, {3, 32, 1}};
    const Sample s =
        runStudy(options, "Cantilever, end shear P_max = 4: tip -u and w", {"-u_tip", "w_tip"},
                 {3.286, 6.698}, meshes, {3, 8, 1}, runCantileverShear);
    const std::string mesh = " (degree " + std::to_string(s.mesh.degree) + ", " +
                             std::to_string(s.mesh.elementsU) + " elements)";
    return {match("cantilever end shear, tip -u at P_max" + mesh, 3.286, s.values[0], 0.01),
            match("cantilever end shear, tip w at P_max" + mesh, 6.698, s.values[1], 0.01)};
}

// ---- Incompressible neo-Hookean balloon under internal pressure ---------------------------
// Octant of a sphere R = 10, t = 0.1, mu = 4.225e5 (membrane), follower pressure, symmetry planes
// x = 0, y = 0, z = 0 and a tied pole. Closed form p = 2 (t/R) mu (1/lambda - 1/lambda^7), peak
// at lambda = 7^(1/6). Pressure levels as fractions of the peak pressure, solved in sequence.
constexpr double kBalloonR = 10, kBalloonT = 0.1, kBalloonMu = 4.225e5;
const std::vector<double> kBalloonLevels = {0.5, 0.8, 0.9, 0.95, 0.99, 0.999};

double balloonPressure(double lambda) {
    return 2 * (kBalloonT / kBalloonR) * kBalloonMu * (1 / lambda - std::pow(lambda, -7));
}

Sample runBalloon(const Mesh& mesh) {
    const auto start = std::chrono::steady_clock::now();
    const BSplineSurface surface =
        prepareSurface(makeSpherePatch(kBalloonR, 0.0, M_PI / 2, 0.0, M_PI / 2), mesh);
    ShellMaterialParameters params;
    params.thickness_m = kBalloonT;
    ShellModelOptions modelOptions;
    modelOptions.bending = false;
    ShellModel model(surface, std::make_shared<NeoHookeanShellMaterial>(kBalloonMu), params,
                     modelOptions);
    ShellDofMap dofs(model);
    dofs.applySymmetryPlane(model, ShellEdge::VMin, Eigen::Vector3d::UnitY(), false);
    dofs.applySymmetryPlane(model, ShellEdge::VMax, Eigen::Vector3d::UnitX(), false);
    dofs.applySymmetryPlane(model, ShellEdge::UMax, Eigen::Vector3d::UnitZ(), false);
    dofs.tieEdge(model, ShellEdge::UMin);
    const int pole = model.getReferenceSurface().index(0, 0);
    dofs.fix(pole, 0);
    dofs.fix(pole, 1);
    ShellNewtonOptions options;
    options.numLoadSteps = 4;
    ShellNewtonSolver solver(std::move(model), std::move(dofs), options);
    const double peak = balloonPressure(std::pow(7.0, 1.0 / 6.0));
    auto pressure = std::make_shared<ShellPressureLoad>(peak);
    solver.addTerm(pressure);
    Sample sample{mesh, solver.getModel().getNumControlPoints(), {}, 0};
    for (double level : kBalloonLevels) {
        sample.iterations += solver.solve(level).iterations;
        // Mean stretch over the quadrature points (uniform for the exact solution).
        double sum = 0;
        const ShellModel& m = solver.getModel();
        for (int q = 0; q < m.getNumQuadraturePoints(); ++q) {
            const auto basis = m.getBasis(q);
            const int* cps = m.getElementControlPoints(m.getQuadraturePoint(q).element);
            Eigen::Vector3d x = Eigen::Vector3d::Zero();
            for (int c = 0; c < m.getNumElementControlPoints(); ++c)
                x += basis(0, c) * solver.getPositions().col(cps[c]);
            sum += x.norm() / kBalloonR;
        }
        sample.values.push_back(sum / m.getNumQuadraturePoints());
    }
    sample.seconds = elapsedSince(start);
    return sample;
}

std::vector<Row> checkBalloon(const Options& options) {
    const std::vector<Mesh> meshes = {{2, 2, 2}, {2, 4, 4}, {2, 8, 8}, {3, 8, 8}};
    std::vector<double> refs;  // the stretch at each level on the rising branch
    const double peak = balloonPressure(std::pow(7.0, 1.0 / 6.0));
    for (double level : kBalloonLevels) {
        double lo = 1.0, hi = std::pow(7.0, 1.0 / 6.0);
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            (balloonPressure(mid) < level * peak ? lo : hi) = mid;
        }
        refs.push_back(0.5 * (lo + hi));
    }
    std::vector<std::string> names;
    for (double level : kBalloonLevels)
        names.push_back("lam(" + std::to_string(level).substr(0, 5) + ")");
    const Sample s = runStudy(options, "Neo-Hookean balloon: stretch at p/p_peak levels", names,
                              refs, meshes, {2, 4, 4}, runBalloon);
    std::vector<Row> rows;
    for (size_t i = 0; i < kBalloonLevels.size(); ++i)
        rows.push_back(
            match("neo-Hookean balloon, closed-form pressure at the computed stretch " +
                      std::to_string(s.values[i]).substr(0, 6) +
                      " vs applied p/p_peak = " + std::to_string(kBalloonLevels[i]).substr(0, 5),
                  balloonPressure(s.values[i]), kBalloonLevels[i] * peak, 0.005));
    return rows;
}

}  // namespace

SHELLMUSCLE_VERIFY_CHECK("shells", "scordelis_lo", checkScordelisLo);
SHELLMUSCLE_VERIFY_CHECK("shells", "pinched_cylinder", checkPinchedCylinder);
SHELLMUSCLE_VERIFY_CHECK("shells", "pinched_hemisphere", checkPinchedHemisphere);
SHELLMUSCLE_VERIFY_CHECK("shells", "cantilever_moment", checkCantileverMoment);
SHELLMUSCLE_VERIFY_CHECK("shells", "cantilever_shear", checkCantileverShear);
SHELLMUSCLE_VERIFY_CHECK("shells", "balloon", checkBalloon);

}  // namespace shellmuscle::verify
