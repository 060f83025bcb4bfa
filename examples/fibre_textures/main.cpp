// fibre_textures: a synthetic fusiform muscle shell between two fixed blocks, fully activated,
// once intact and once with a paralysed spot. Tendon ends and the paralysis come from PNG
// textures, the fibre directions from a Laplace problem between the two tendon edges.
// Writes <out>/intact.vtp, <out>/paralysed.vtp (ParaView), <out>/forces.csv and the textures.
// Flags: see README.md or --help.

#include <shellmuscle/Error.h>
#include <shellmuscle/fields/Image.h>
#include <shellmuscle/fields/LaplaceFibreField.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/io/SurfaceVtpWriter.h>
#include <shellmuscle/material/MuscleShellMaterial.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellModel.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include "ExampleCommandLine.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

using namespace shellmuscle;
namespace fs = std::filesystem;

namespace {

struct Settings {
    std::string outDir = "fibre_textures_output";
    int elementsU = 12;     // elements along the muscle
    int elementsV = 4;      // elements across
    double activation = 1;  // final activation, reached in `steps` equal increments
    int steps = 5;
    int gridU = 61, gridV = 21;  // tessellation of the written surfaces
};

// Muscle dimensions (m) and material values.
constexpr double kLength_m = 0.12;
constexpr double kBellyWidth_m = 0.04;
constexpr double kThickness_m = 5e-3;
constexpr double kSigmaMax_Pa = 3e5;

// The flags of README.md, with their defaults from Settings.
void addFlags(CLI::App& app, Settings& s) {
    app.add_option("--out", s.outDir, "output folder (created)");
    app.add_option("--elements-u", s.elementsU, "elements along the muscle")
        ->check(examples::integerBetween(2, 256));
    app.add_option("--elements-v", s.elementsV, "elements across the muscle")
        ->check(examples::integerBetween(1, 64));
    app.add_option("--activation", s.activation, "final activation")
        ->check(examples::between(0, 1));
    app.add_option("--steps", s.steps, "activation increments")
        ->check(examples::integerBetween(1, 1000));
    app.add_option("--grid-u", s.gridU, "written grid points along u")
        ->check(examples::integerBetween(2, 1001));
    app.add_option("--grid-v", s.gridV, "written grid points along v")
        ->check(examples::integerBetween(2, 1001));
}

// A flat fusiform sheet in the z = 0 plane: a refined rectangle whose control columns are
// narrowed towards the ends (60 % of the belly width there).
BSplineSurface makeFusiformSheet(int elementsU, int elementsV) {
    BSplineSurface s = makeRectangle(kLength_m, kBellyWidth_m, 2, 2).refine(elementsU, elementsV);
    Eigen::Matrix3Xd P = s.getControlPoints();
    for (int k = 0; k < P.cols(); ++k) {
        const double taper = 0.6 + 0.4 * std::sin(M_PI * P(0, k) / kLength_m);
        P(1, k) = (P(1, k) - 0.5 * kBellyWidth_m) * taper;  // centre line on y = 0
    }
    s.setControlPoints(P);
    return s;
}

double smoothStep(double edge0, double edge1, double x) {
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

// Grayscale textures over (s, t): image x along s (u), image y along t (v) from the top row.
Image makeTendonImage() {
    Image im;
    im.width = 128;
    im.height = 32;
    im.channels = 1;
    im.data.resize(static_cast<size_t>(im.width) * im.height);
    for (int y = 0; y < im.height; ++y) {
        for (int x = 0; x < im.width; ++x) {
            const double s = (x + 0.5) / im.width;
            // tendon on the outer 12 %, blending into muscle by 20 %
            const double r = 1.0 - smoothStep(0.12, 0.2, std::min(s, 1.0 - s));
            im.at(x, y, 0) = static_cast<float>(r);
        }
    }
    return im;
}

Image makeParalysisImage() {
    Image im;
    im.width = 128;
    im.height = 32;
    im.channels = 1;
    im.data.resize(static_cast<size_t>(im.width) * im.height);
    for (int y = 0; y < im.height; ++y) {
        for (int x = 0; x < im.width; ++x) {
            const double s = (x + 0.5) / im.width, t = (y + 0.5) / im.height;
            // an elliptic paralysed spot off the centre line (s = 0.45, t = 0.3), soft edge
            const double d = std::hypot((s - 0.45) / 0.12, (t - 0.3) / 0.22);
            im.at(x, y, 0) = static_cast<float>(smoothStep(0.8, 1.2, d));
        }
    }
    return im;
}

struct EndLoad {
    Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();
};

struct CaseResult {
    std::string name;
    EndLoad origin, insertion;
    int newtonIterations = 0;
    int activationHalvings = 0;
};

// Force and moment the muscle exerts on the block at one end: minus the reactions at the
// clamped control points, moment about the reference centre of the end edge.
EndLoad calcEndLoad(ShellNewtonSolver& solver, ShellEdge edge) {
    const ShellModel& model = solver.getModel();
    const Eigen::Matrix3Xd& g = solver.getFullGradient();
    const Eigen::Matrix3Xd& x = solver.getPositions();
    const double u = (edge == ShellEdge::UMin) ? 0.0 : 1.0;
    const Eigen::Vector3d centre = model.getReferenceSurface().calcPoint(u, 0.5);
    EndLoad load;
    for (int row = 0; row < 2; ++row) {
        for (int k : model.getEdgeControlPoints(edge, row)) {
            load.force_N -= g.col(k);
            load.moment_Nm -= (x.col(k) - centre).cross(g.col(k));
        }
    }
    return load;
}

// Surface fields at (u, v) of the current configuration.
void addSurfaceFields(SurfaceVtpWriter& writer, const MuscleFields& fields,
                      const MuscleShellMaterial& material, const BSplineSurface& reference,
                      const Eigen::Matrix3Xd& x, double activation) {
    struct Point {
        ShellMaterialParameters p;
        FibreStress stress;
        Eigen::Vector3d direction;
    };
    // Everything a field needs at one (u, v), for the current configuration.
    auto evaluate = [&fields, &material, &reference, &x, activation](double u, double v) {
        Point point;
        point.p = fields.calcParameters(reference, u, v);
        point.p.activation = activation;
        const SurfaceDerivatives d0 = reference.calcDerivatives(u, v);
        const SurfaceDerivatives d = reference.calcDerivatives(u, v, x);
        ShellSectionState state;
        state.A = Eigen::Vector3d(d0.xu.dot(d0.xu), d0.xv.dot(d0.xv), d0.xu.dot(d0.xv));
        state.a = Eigen::Vector3d(d.xu.dot(d.xu), d.xv.dot(d.xv), d.xu.dot(d.xv));
        const double lambda = MuscleShellMaterial::calcFibreStretch(state, point.p);
        point.stress = material.calcFibreStress(lambda, point.p);
        const Eigen::Vector2d& f = point.p.fibreDirection;
        point.direction = (f[0] * d.xu + f[1] * d.xv).normalized();
        return point;
    };
    writer.addScalarField("activation", [=](double u, double v) {
        const Point pt = evaluate(u, v);
        return pt.p.activation * (1.0 - pt.p.extra[MuscleShellMaterial::kParalysisSlot]);
    });
    writer.addScalarField("tendon_ratio",
                          [=](double u, double v) { return evaluate(u, v).p.tendonRatio; });
    writer.addScalarField("fibre_stretch",
                          [=](double u, double v) { return evaluate(u, v).stress.stretch; });
    writer.addScalarField("fibre_stress_Pa",
                          [=](double u, double v) { return evaluate(u, v).stress.total; });
    writer.addScalarField("active_fibre_stress_Pa",
                          [=](double u, double v) { return evaluate(u, v).stress.active; });
    writer.addVectorField("fibre_direction",
                          [=](double u, double v) { return evaluate(u, v).direction; });
}

CaseResult runCase(const std::string& name, const Settings& settings, const MuscleFields& fields,
                   const BSplineSurface& sheet,
                   const std::shared_ptr<const MuscleShellMaterial>& material) {
    ShellModel model(sheet, material, ShellMaterialParameters{});
    fields.applyTo(model);
    ShellDofMap dofs(model);
    dofs.clampEdge(model, ShellEdge::UMin);  // the two blocks
    dofs.clampEdge(model, ShellEdge::UMax);
    ShellNewtonSolver solver(std::move(model), std::move(dofs));

    CaseResult result;
    result.name = name;
    // Activation continuation: the solver's load steps scale loads and prescribed displacements,
    // not the activation, so a failed increment is retried from the last solution with half the
    // increment (a failed solve leaves the state unchanged).
    const double increment = settings.activation / settings.steps;
    double a = 0, da = increment;
    int halvings = 0;
    while (a < settings.activation) {
        const double target = std::min(settings.activation, a + da);
        MuscleFields::setModelActivation(solver.updModel(), target);
        try {
            const ShellNewtonReport report = solver.solve(1.0);
            result.newtonIterations += report.iterations;
            a = target;
            da = std::min(increment, 2 * da);
        } catch (const ConvergenceError& e) {
            if (++halvings > 10)
                throw Error("fibre_textures: " + name + ": no equilibrium at activation " +
                            std::to_string(target) + " after 10 halvings of the increment (" +
                            e.what() + ")");
            MuscleFields::setModelActivation(solver.updModel(), a);
            da *= 0.5;
        }
    }
    result.activationHalvings = halvings;
    solver.assemble(false);
    result.origin = calcEndLoad(solver, ShellEdge::UMin);
    result.insertion = calcEndLoad(solver, ShellEdge::UMax);

    SurfaceVtpWriter writer(sheet, settings.gridU, settings.gridV);
    addSurfaceFields(writer, fields, *material, sheet, solver.getPositions(), settings.activation);
    const std::string path = (fs::path(settings.outDir) / (name + ".vtp")).string();
    writer.write(path, solver.getPositions());
    std::cout << name << ": " << result.newtonIterations << " Newton iterations, "
              << result.activationHalvings << " activation-step halvings, wrote " << path << "\n";
    return result;
}

void writeForces(const std::string& path, const std::vector<CaseResult>& results) {
    std::ofstream out(path);
    if (!out)
        throw Error("fibre_textures: cannot write " + path);
    out << "case,end,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm\n" << std::setprecision(8);
    auto row = [&](const std::string& name, const char* end, const EndLoad& load) {
        out << name << "," << end;
        for (int i = 0; i < 3; ++i)
            out << "," << load.force_N[i];
        for (int i = 0; i < 3; ++i)
            out << "," << load.moment_Nm[i];
        out << "\n";
    };
    for (const CaseResult& r : results) {
        row(r.name, "origin", r.origin);
        row(r.name, "insertion", r.insertion);
    }
}

// The program once its flags are parsed.
int run(const Settings& settings) {
    examples::prepareOutputFolder("--out", settings.outDir);

    // Textures: written as PNG and read back, as a user's painted textures would be.
    const std::string tendonPath = (fs::path(settings.outDir) / "tendon_ratio.png").string();
    const std::string paralysisPath = (fs::path(settings.outDir) / "activation_scale.png").string();
    makeTendonImage().writePng(tendonPath, 16);
    makeParalysisImage().writePng(paralysisPath, 16);

    const BSplineSurface sheet = makeFusiformSheet(settings.elementsU, settings.elementsV);
    auto material = std::make_shared<const MuscleShellMaterial>();
    auto laplace =
        std::make_shared<const LaplaceFibreField>(sheet, ShellEdge::UMin, ShellEdge::UMax);
    MuscleFields intact;
    intact.setThickness_m(kThickness_m);
    intact.setSigmaMax_Pa(kSigmaMax_Pa);
    intact.setTendonRatioTexture(Texture::fromPngFile(tendonPath));
    intact.setFibreDirectionField(laplace);
    MuscleFields paralysed = intact;
    paralysed.setActivationScaleTexture(Texture::fromPngFile(paralysisPath));

    std::vector<CaseResult> results;
    results.push_back(runCase("intact", settings, intact, sheet, material));
    results.push_back(runCase("paralysed", settings, paralysed, sheet, material));
    const std::string csv = (fs::path(settings.outDir) / "forces.csv").string();
    writeForces(csv, results);

    std::cout << std::setprecision(4);
    for (const CaseResult& r : results) {
        const Eigen::Vector3d balance = r.origin.force_N + r.insertion.force_N;
        std::cout << r.name << ": force on the insertion block Fx = " << r.insertion.force_N[0]
                  << " N (towards the origin), Fy = " << r.insertion.force_N[1]
                  << " N, moment about its centre Mz = " << r.insertion.moment_Nm[2]
                  << " N m; balance |F_origin + F_insertion| = " << balance.norm() << " N\n";
    }
    std::cout << "wrote " << csv << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return examples::runProgram<Settings>(
        argc, argv, "fibre_textures",
        "A synthetic fusiform muscle shell between two fixed blocks, fully activated, "
        "intact and with a paralysed spot (see README.md).",
        addFlags, run);
}
