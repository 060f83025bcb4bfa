// Generates the default model's surface muscles from their attachment curves and writes them with
// the bones as .vtp files, plus the straight lines between the same attachments, coloured by how
// deep they cut through bone. See README.md.

#include <shellmuscle/Error.h>
#include <shellmuscle/app/ShoulderPicture.h>
#include <shellmuscle/bodies/mesh/VtpWriter.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/generation/MuscleGenerator.h>
#include <shellmuscle/io/PolyDataVtpWriter.h>
#include <shellmuscle/io/SurfaceVtpWriter.h>

#include "ExampleCommandLine.h"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

namespace {

using namespace shellmuscle;

// Straight lines between matching attachment points as VTK line cells, with the signed distance
// to the nearest bone at every point (negative = inside bone).
void writeStraightLines(const std::string& path, const MuscleGenerator& generator,
                        const std::vector<GeneratedMuscle>& muscles) {
    const int nB = 7, nL = 40;
    std::vector<Eigen::Vector3d> points;
    std::vector<double> distance;
    std::vector<double> muscleIndex;
    for (size_t m = 0; m < muscles.size(); ++m) {
        const Eigen::Matrix3Xd O = MuscleGenerator::resamplePolyline(muscles[m].originCurve_G, nB);
        const Eigen::Matrix3Xd I =
            MuscleGenerator::resamplePolyline(muscles[m].insertionCurve_G, nB);
        for (int b = 0; b < nB; ++b)
            for (int k = 0; k <= nL; ++k) {
                const double t = double(k) / nL;
                const Eigen::Vector3d x = (1 - t) * O.col(b) + t * I.col(b);
                points.push_back(x);
                distance.push_back(generator.findSignedDistance(x, {}));
                muscleIndex.push_back(double(m));
            }
    }
    const int numLines = static_cast<int>(points.size()) / (nL + 1);
    std::vector<int> connectivity(points.size()), offsets(numLines);
    for (size_t k = 0; k < points.size(); ++k)
        connectivity[k] = static_cast<int>(k);
    for (int l = 0; l < numLines; ++l)
        offsets[l] = (l + 1) * (nL + 1);
    Eigen::Matrix3Xd p(3, points.size());
    for (size_t k = 0; k < points.size(); ++k)
        p.col(k) = points[k];
    PolyDataVtpWriter("straight lines")
        .setPrecision(9, 9)
        .setPoints(p)
        .setLines(std::move(connectivity), std::move(offsets))
        .addPointScalars("signedDistance_m", Eigen::Map<const Eigen::VectorXd>(
                                                 distance.data(), Eigen::Index(distance.size())))
        .addPointScalars("muscle", Eigen::Map<const Eigen::VectorXd>(
                                       muscleIndex.data(), Eigen::Index(muscleIndex.size())))
        .write(path);
}

// The rest surface on a uniform grid of nU x nV parameter points (point i + nU j), triangulated
// as SurfaceVtpWriter does.
TriangleMesh tessellate(const BSplineSurface& s, int nU, int nV) {
    const KnotVector& ku = s.getKnotsU();
    const KnotVector& kv = s.getKnotsV();
    TriangleMesh mesh;
    mesh.vertices_m.resize(3, nU * nV);
    for (int j = 0; j < nV; ++j)
        for (int i = 0; i < nU; ++i)
            mesh.vertices_m.col(i + nU * j) = s.calcPoint(
                ku.getDomainStart() + (ku.getDomainEnd() - ku.getDomainStart()) * i / (nU - 1),
                kv.getDomainStart() + (kv.getDomainEnd() - kv.getDomainStart()) * j / (nV - 1));
    mesh.triangles = SurfaceVtpWriter::calcGridTriangles(nU, nV);
    return mesh;
}

// Front, side, back and top pictures of the bones and the rest surfaces, each muscle in its own
// colour of the activation scale (by its place in the list).
void writePictures(const std::string& folder, const ShoulderModelDescription& model,
                   const std::vector<GeneratedMuscle>& muscles) {
    app::ShoulderScene scene;
    for (const auto& b : model.bones) {
        if (b.mesh.getNumTriangles() == 0)
            continue;
        TriangleMesh mesh = b.mesh;
        mesh.vertices_m = (b.X_TB.linear() * mesh.vertices_m).colwise() + b.X_TB.translation();
        scene.bones.push_back(std::move(mesh));
    }
    for (size_t k = 0; k < muscles.size(); ++k) {
        scene.muscles.push_back(tessellate(*muscles[k].restSurface, 41, 21));
        scene.muscleValues.push_back(Eigen::VectorXd::Constant(
            scene.muscles.back().getNumVertices(),
            muscles.size() > 1 ? double(k) / double(muscles.size() - 1) : 0.5));
        scene.muscleNames.push_back(muscles[k].name);
    }
    std::vector<app::PictureView> views = app::makeShoulderViews(false);
    views.push_back({"back", Eigen::Vector3d(-1, 0, 0.35).normalized(), Eigen::Vector3d::UnitY()});
    views.push_back({"top", Eigen::Vector3d(0, 1, 0), -Eigen::Vector3d::UnitX()});
    std::filesystem::create_directories(folder);
    for (const auto& view : views)
        app::writeShoulderPicture(scene, view,
                                  (std::filesystem::path(folder) / (view.name + ".png")).string());
}

}  // namespace

int main(int argc, char** argv) {
    std::string out = "generated_muscles";
    bool noCache = false, noFiles = false, fitOnly = false;
    double tautness = -1, pressure = -1, sheetThickness = -1, contactSmoothing = -1;
    bool lineSearch = false, curvatureTangent = false, pictures = false;
    std::vector<std::string> names;
    // The overrides of generator options apply only when given; --help shows the generator's
    // defaults.
    const MuscleGeneratorOptions defaults = DefaultMuscleOptions().generator;
    auto shown = [](double x) {
        std::ostringstream text;
        text << x;
        return text.str();
    };
    auto addFlags = [&](CLI::App& app) {
        app.add_option("--out", out, "output folder")->type_name("DIR");
        app.add_flag("--no-cache", noCache, "regenerate instead of reading the cache");
        app.add_flag("--no-files", noFiles, "print the table only, write no files");
        app.add_flag("--fit-only", fitOnly,
                     "stop after the least-squares fit (no inflation and settling)");
        app.add_option("--tautness", tautness, "generator tautness")
            ->check(examples::above(0, 1))
            ->default_str(shown(defaults.tautness));
        app.add_option("--pressure", pressure, "generator inflation pressure scale")
            ->check(examples::between(0, 100))
            ->default_str(shown(defaults.inflationPressureScale));
        app.add_option("--sheet-thickness", sheetThickness,
                       "generation sheet thickness (m), same membrane stiffness")
            ->check(examples::above(0, 0.1))
            ->type_name("T_m")
            ->default_str(shown(defaults.sheetThickness_m));
        app.add_flag("--line-search", lineSearch, "backtracking line search in the generator");
        app.add_option("--contact-smoothing", contactSmoothing, "contact smoothing width (m)")
            ->check(examples::above(0, 0.1))
            ->type_name("WIDTH_M")
            ->default_str(shown(defaults.contactSmoothingWidth_m));
        app.add_flag("--curvature-tangent", curvatureTangent,
                     "contact tangent with the obstacle's curvature");
        app.add_option("--muscle", names, "generate only this muscle (repeatable)")
            ->type_name("NAME");
        app.add_flag("--pictures", pictures,
                     "also write DIR/pictures/{front,side,back,top}.png of the bones and sheets");
    };
    const int status = examples::parseCommandLine(
        argc, argv, "shellmuscle-generate-muscles",
        "Generates the default model's muscles (assets/default_model/muscles.json) and writes "
        "DIR/<muscle>.vtp, DIR/bone_<bone>.vtp and DIR/straight_lines.vtp (see README.md).",
        addFlags);
    if (status >= 0)
        return status;
    const bool useCache = !noCache, writeFiles = !noFiles;
    return examples::runGuarded("shellmuscle-generate-muscles", [&] {
        if (writeFiles)
            examples::prepareOutputFolder("--out", out);
        const ShoulderModelDescription model = loadDefaultShoulderModel();
        DefaultMuscleOptions options;
        options.useCache = useCache;
        options.generator.runMechanics = !fitOnly;
        if (tautness >= 0)
            options.generator.tautness = tautness;
        if (pressure >= 0)
            options.generator.inflationPressureScale = pressure;
        if (sheetThickness > 0) {
            // the same membrane stiffness mu t, more bending stiffness
            options.generator.sheetShearModulus_Pa *=
                options.generator.sheetThickness_m / sheetThickness;
            options.generator.sheetThickness_m = sheetThickness;
        }
        if (contactSmoothing > 0)
            options.generator.contactSmoothingWidth_m = contactSmoothing;
        if (curvatureTangent)
            options.generator.contactCurvatureTangent = true;
        if (lineSearch)
            options.generator.backtracking = true;
        options.muscleNames = names;
        const std::vector<GeneratedMuscle> muscles = loadDefaultMuscles(model, options);
        const MuscleGenerator generator(makeMuscleGeneratorBones(model), options.generator);
        std::printf("%-18s %5s %8s %9s %9s %8s %9s %9s %7s %6s\n", "muscle", "ctrl", "attach_mm",
                    "penetr_mm", "minJratio", "kmax_1pm", "line_mm", "fibre_mm", "time_s",
                    "p_left");
        for (const auto& m : muscles) {
            const MuscleGenerationMetrics q = generator.calcMetrics(m);
            std::printf("%-18s %2dx%-2d %8.4f %9.4f %9.3f %8.1f %9.2f %9.1f %7.2f %6.2f\n",
                        m.name.c_str(), m.restSurface->getNumU(), m.restSurface->getNumV(),
                        1e3 * q.maxAttachmentError_m, 1e3 * q.maxPenetration_m, q.minJacobianRatio,
                        q.maxCurvature_per_m, 1e3 * q.straightLineMaxDepth_m,
                        1e3 * m.restFibreLength_m[m.restFibreLength_m.size() / 2], m.totalTime_s,
                        m.releasedLoadFactor);
            if (q.maxPenetration_m > 5e-4)
                std::printf("  deepest in %s\n", q.deepestBone.c_str());
            if (!m.mechanicsConverged && !m.mechanicsMessage.empty())
                std::printf("  %s\n", m.mechanicsMessage.c_str());
        }
        if (!writeFiles)
            return 0;
        for (const auto& m : muscles) {
            SurfaceVtpWriter writer(*m.restSurface, 41, 21);
            auto field = m.fibreField;
            writer.addVectorField("fibreDirection", [field](double u, double v) {
                return field->calcDirection_G(u, v);
            });
            writer.write((std::filesystem::path(out) / (m.name + ".vtp")).string());
        }
        for (const auto& b : model.bones) {
            if (b.mesh.getNumTriangles() == 0)
                continue;
            TriangleMesh mesh = b.mesh;
            mesh.vertices_m = (b.X_TB.linear() * mesh.vertices_m).colwise() + b.X_TB.translation();
            VtpWriter(mesh).write(
                (std::filesystem::path(out) / ("bone_" + b.name + ".vtp")).string());
        }
        writeStraightLines((std::filesystem::path(out) / "straight_lines.vtp").string(), generator,
                           muscles);
        if (pictures)
            writePictures((std::filesystem::path(out) / "pictures").string(), model, muscles);
        std::printf("wrote %zu muscles, the bones and straight_lines.vtp to %s\n", muscles.size(),
                    std::filesystem::absolute(out).string().c_str());
        return 0;
    });
}
