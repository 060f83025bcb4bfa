#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/skeleton/SurfaceMuscles.h>
#include <shellmuscle/fields/LaplaceFibreField.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/material/MuscleShellMaterial.h>
#include <shellmuscle/simbody/ShellMuscle.h>

#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace shellmuscle {

namespace {

std::string describe(const ShoulderModelDescription& d) {
    return "surface muscles of model '" + d.name + "'";
}

// Deepest point (m, > 0 inside) of a surface in ground inside a bone at pose X_GB, sampled on a
// 41 x 41 parameter grid.
double calcRestPenetration(const BSplineSurface& s, const ContactSurface& bone,
                           const SimTK::Transform& X_GB) {
    const Eigen::Isometry3d X_BG = toEigen(X_GB).inverse();
    const double u0 = s.getKnotsU().getDomainStart(), u1 = s.getKnotsU().getDomainEnd();
    const double v0 = s.getKnotsV().getDomainStart(), v1 = s.getKnotsV().getDomainEnd();
    double depth = 0;
    const int n = 40;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const Eigen::Vector3d p = s.calcPoint(u0 + (u1 - u0) * i / n, v0 + (v1 - v0) * j / n);
            depth = std::max(depth, -bone.findSignedDistance(X_BG * p).distance_m);
        }
    return depth;
}

// Length of the insertion edge u = u1 of a rest surface (m), at least the 6 mm of a point
// attachment: with the thickness and sigma_max it gives the muscle's capacity sigma_max t w.
double calcInsertionWidth_m(const BSplineSurface& s) {
    const double u1 = s.getKnotsU().getDomainEnd();
    const double v0 = s.getKnotsV().getDomainStart(), v1 = s.getKnotsV().getDomainEnd();
    double width = 0;
    Eigen::Vector3d previous = s.calcPoint(u1, v0);
    for (int j = 1; j <= 32; ++j) {
        const Eigen::Vector3d p = s.calcPoint(u1, v0 + (v1 - v0) * j / 32);
        width += (p - previous).norm();
        previous = p;
    }
    return std::max(width, 6e-3);
}

}  // namespace

ShellContactOptions SurfaceMuscleOptions::makeDefaultContactOptions() {
    ShellContactOptions c;
    c.stiffness_Pa_per_m = 2e8;
    c.smoothingWidth_m = 1e-4;
    // phi'' n n^T alone is too soft where a sheet lies in a concave region (a fossa: Newton
    // converges too slowly there); the full curvature term on the C1 grids' convex regions makes
    // Newton erratic.
    c.curvatureTangent = true;
    c.concaveCurvatureOnly = true;
    return c;
}

std::vector<std::string> addSurfaceMuscles(
    ShellMuscleSubsystem& subsystem, const ShoulderModelDescription& description,
    const std::vector<GeneratedMuscle>& muscles,
    const std::vector<MuscleSegmentDefinition>& definitions,
    const std::vector<std::string>& muscleNames, const SurfaceMuscleOptions& options,
    const std::map<std::string, SimTK::MobilizedBodyIndex>& bodies,
    std::map<std::string, std::shared_ptr<const ContactSurface>>& contactSurfaces) {
    const ShoulderModelDescription& d = description;
    if (!(options.contactOffset_m >= 0) || !(options.sigmaMax_Pa >= 0))
        throw Error(describe(d) + ": contact offset and sigmaMax must be >= 0");
    if (options.refinementU < 1 || options.copies < 1)
        throw Error(describe(d) + ": refinementU and copies must be >= 1");
    subsystem.setScheme(options.scheme);
    subsystem.setNumThreads(options.numThreads);
    subsystem.setCondensedCoupling(options.condensedCoupling);
    std::vector<std::string> notes;
    std::set<std::string> wanted(muscleNames.begin(), muscleNames.end());
    for (const std::string& name : wanted)
        if (std::none_of(muscles.begin(), muscles.end(),
                         [&](const GeneratedMuscle& m) { return m.name == name; }))
            throw Error(describe(d) + ": no generated muscle named '" + name + "'");
    for (const auto& texture : options.activationScaleTextures)
        if (std::none_of(muscles.begin(), muscles.end(),
                         [&](const GeneratedMuscle& m) { return m.name == texture.first; }))
            throw Error(describe(d) + ": activation-scale texture for '" + texture.first +
                        "', which is no generated muscle");
    for (const auto& entry : options.optimalFibreStretch) {
        // not a structured binding: C++17 lambdas cannot capture one (clang refuses it)
        const std::string& name = entry.first;
        const double stretch = entry.second;
        if (std::none_of(muscles.begin(), muscles.end(),
                         [&](const GeneratedMuscle& m) { return m.name == name; }))
            throw Error(describe(d) + ": optimal fibre stretch for '" + name +
                        "', which is no generated muscle");
        if (!(stretch > 0) || !std::isfinite(stretch))
            throw Error(describe(d) + ": optimal fibre stretch of '" + name + "' is " +
                        std::to_string(stretch) + "; it must be finite and > 0");
    }
    auto kept = [&](const GeneratedMuscle& g) {
        return wanted.empty() || wanted.count(g.name) > 0;
    };

    // Contact surfaces of the bones the kept muscles touch: 1 mm interpolated grids as the
    // generator settled the rest surfaces on (makeMuscleGeneratorBones), but answering beyond the
    // 3 mm band with a cheap lower bound instead of the exact mesh query: the contact law is zero
    // there (offset 0.6 mm), and most quadrature points of a lifted-off muscle are there.
    std::set<std::string> touched;
    for (const GeneratedMuscle& g : muscles)
        if (kept(g))
            touched.insert(g.contactBones.begin(), g.contactBones.end());
    for (const std::string& name : touched) {
        if (contactSurfaces.count(name) || !d.hasBone(name) ||
            d.getBone(name).mesh.getNumTriangles() == 0)
            continue;
        SignedDistanceGridOptions grid;
        grid.spacing_m = 1e-3;
        grid.bandWidth_m = 3e-3;
        grid.cellTolerance_h = 0;  // every band cell interpolated (C1 normals for Newton)
        grid.numThreads = 1;       // deterministic and polite on shared machines
        grid.exactOutsideBand = false;
        contactSurfaces[name] =
            std::make_shared<const SignedDistanceGrid>(d.getBone(name).mesh, grid);
    }
    auto bodyOf = [&](const std::string& bone) {
        const auto it = bodies.find(bone);
        if (it == bodies.end())
            throw Error(describe(d) + ": no body for bone '" + bone + "'");
        return it->second;
    };
    auto pose = [&](const std::string& bone) {
        if (!bodies.count(bone))
            throw Error(describe(d) + ": unknown bone '" + bone + "'");
        return toTransform(d.getBone(bone).X_TB);
    };
    for (const GeneratedMuscle& g : muscles) {
        if (!kept(g))
            continue;
        if (!g.restSurface)
            throw Error(describe(d) + ": muscle '" + g.name + "' has no rest surface");
        const MuscleSegmentDefinition* def = nullptr;
        for (const MuscleSegmentDefinition& candidate : definitions)
            if (candidate.name == g.name)
                def = &candidate;
        const double thickness_m = def ? def->thickness_m : 5e-3;
        MuscleFields fields;
        fields.setThickness_m(thickness_m);
        fields.setSigmaMax_Pa(options.sigmaMax_Pa);
        if (const auto texture = options.activationScaleTextures.find(g.name);
            texture != options.activationScaleTextures.end())
            fields.setActivationScaleTexture(texture->second);
        const BSplineSurface surface = options.refinementU > 1
                                           ? g.restSurface->refine(options.refinementU, 1)
                                           : *g.restSurface;
        // the generator's fibre field lives on the generated surface; a refined sheet gets the
        // same Laplace problem (origin edge to insertion edge) solved on its own surface
        if (options.refinementU > 1)
            fields.setFibreDirectionField(std::make_shared<const LaplaceFibreField>(
                surface, ShellEdge::UMin, ShellEdge::UMax));
        else if (g.fibreField)
            fields.setFibreDirectionField(g.fibreField);
        MuscleMaterialProperties properties;
        if (const auto it = options.optimalFibreStretch.find(g.name);
            it != options.optimalFibreStretch.end())
            properties.optimalFibreStretch = it->second;
        const auto material = std::make_shared<MuscleShellMaterial>(properties);
        // the muscle's capacity, the force scale of its Newton tolerance
        double capacity_N =
            options.sigmaMax_Pa * thickness_m * calcInsertionWidth_m(*g.restSurface);
        if (options.physiologicalStrength && def && def->pcsa_m2 > 0 && options.sigmaMax_Pa > 0) {
            MuscleStrengthOptions strength = options.strength;
            strength.maxIsometricForce_N = def->pcsa_m2 * options.sigmaMax_Pa;
            strength.sigmaMax_Pa = options.sigmaMax_Pa;
            strength.tendonFraction = def->tendonFraction;
            MuscleStrengthProfile::calc(surface, *material, strength, &fields).applyTo(fields);
            capacity_N = strength.maxIsometricForce_N;
        }
        ShellModelOptions shell = ShellMuscle::makeDefaultShellOptions();
        shell.bending = options.bending;
        ShellMuscle muscle(g.name, surface, material, fields, shell);
        if (options.refinementU > 1) {
            // the generator attaches the edge rows u = 0 and u = 1, which refinement keeps
            if (static_cast<int>(g.originControlPoints.size()) != g.restSurface->getNumV() ||
                static_cast<int>(g.insertionControlPoints.size()) != g.restSurface->getNumV())
                throw Error(describe(d) + ": muscle '" + g.name +
                            "' is not attached by its edge rows; it cannot be refined");
            muscle.attachEdge(ShellEdge::UMin, 1, bodyOf(g.originBone), pose(g.originBone));
            muscle.attachEdge(ShellEdge::UMax, 1, bodyOf(g.insertionBone), pose(g.insertionBone));
        } else {
            muscle.addAttachment(bodyOf(g.originBone), pose(g.originBone), g.originControlPoints);
            muscle.addAttachment(bodyOf(g.insertionBone), pose(g.insertionBone),
                                 g.insertionControlPoints);
        }
        for (const std::string& bone : g.contactBones) {
            const auto found = contactSurfaces.find(bone);
            const std::shared_ptr<const ContactSurface> surface =
                found == contactSurfaces.end() ? nullptr : found->second;
            if (!surface)
                throw Error(describe(d) + ": muscle '" + g.name + "' touches bone '" + bone +
                            "', which has no surface");
            const double depth = calcRestPenetration(*g.restSurface, *surface, pose(bone));
            if (depth > options.maxRestPenetration_m) {
                notes.push_back("muscle '" + g.name + "': no contact with '" + bone +
                                "', its rest surface cuts " + std::to_string(1e3 * depth) +
                                " mm into it");
                continue;
            }
            muscle.addContactBody(bodyOf(bone), surface, bone);
        }
        muscle.setContactOptions(options.contact, options.contactOffset_m);
        ShellNewtonOptions newton = ShellMuscle::makeDefaultNewtonOptions();
        newton.residualTolerance = options.newtonResidualTolerance;
        newton.minForceScale_N = capacity_N;
        newton.maxIterations = options.newtonMaxIterations;
        newton.incrementTolerance = options.newtonIncrementTolerance;
        newton.lineSearch = ShellLineSearch::Backtracking;
        newton.modifyIndefiniteTangent = options.modifyIndefiniteTangent;
        muscle.setNewtonOptions(newton);
        muscle.setFollowBonesPredictor(options.followBonesPredictor);
        muscle.setStepOptions(options.step);
        subsystem.addMuscle(muscle);
        for (int copy = 2; copy <= options.copies; ++copy)
            subsystem.addMuscle(muscle.withName(g.name + "#" + std::to_string(copy)));
    }
    return notes;
}

}  // namespace shellmuscle
