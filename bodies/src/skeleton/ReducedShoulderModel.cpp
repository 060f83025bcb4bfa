#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>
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
    return "reduced shoulder of model '" + d.name + "'";
}

// Mass properties about the body origin (Simbody's convention) from the COM inertia.
SimTK::MassProperties makeMassProperties(const ShoulderModelDescription& d,
                                         const BoneDescription& b) {
    if (!(b.mass_kg > 0) || !std::isfinite(b.mass_kg))
        throw Error(describe(d) + ": bone '" + b.name + "' has mass " + std::to_string(b.mass_kg) +
                    " kg, must be > 0");
    const Eigen::Matrix3d I = 0.5 * (b.I_BCom_kgm2 + b.I_BCom_kgm2.transpose());
    if (!I.allFinite())
        throw Error(describe(d) + ": bone '" + b.name + "' has a non-finite inertia");
    const SimTK::Vec3 p_BCom = toVec3(b.p_BCom_m);
    try {
        const SimTK::Inertia I_BCom(toMat33(I));
        return SimTK::MassProperties(b.mass_kg, p_BCom,
                                     I_BCom.shiftFromMassCenter(p_BCom, b.mass_kg));
    } catch (const std::exception& e) {
        throw Error(describe(d) + ": bone '" + b.name + "' has an invalid inertia: " + e.what());
    }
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

ShellContactOptions ReducedShoulderOptions::makeDefaultContactOptions() {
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

ReducedShoulderModel::ReducedShoulderModel(ShoulderModelDescription description,
                                           const std::vector<GeneratedMuscle>& muscles,
                                           const std::vector<MuscleSegmentDefinition>& definitions,
                                           const ReducedShoulderOptions& options)
    : m_description(std::move(description)),
      m_options(options),
      m_matter(m_system),
      m_forces(m_system),
      m_muscles(m_system) {
    const ShoulderModelDescription& d = m_description;
    if (!(options.jointDamping_Nms_per_rad >= 0) ||
        !std::isfinite(options.jointDamping_Nms_per_rad))
        throw Error(describe(d) + ": joint damping must be finite and >= 0");
    if (!(options.contactOffset_m >= 0) || !(options.sigmaMax_Pa >= 0))
        throw Error(describe(d) + ": contact offset and sigmaMax must be >= 0");
    if (options.refinementU < 1 || options.copies < 1)
        throw Error(describe(d) + ": refinementU and copies must be >= 1");
    m_muscles.setScheme(options.scheme);
    m_muscles.setNumThreads(options.numThreads);
    m_muscles.setCondensedCoupling(options.condensedCoupling);

    // girdle welded to ground at the rest posture (G = thorax frame T at rest)
    for (const char* name : {bone::kThorax, bone::kClavicle, bone::kScapula}) {
        const BoneDescription& b = d.getBone(name);
        SimTK::MobilizedBody::Weld weld(m_matter.Ground(), toTransform(b.X_TB),
                                        SimTK::Body::Rigid(makeMassProperties(d, b)),
                                        SimTK::Transform());
        m_bodyIndex[name] = weld.getMobilizedBodyIndex();
    }
    // humerus on a ball about the head centre; F carries the rest orientation so q = 0 is rest
    const BoneDescription& scapula = d.getBone(bone::kScapula);
    const BoneDescription& humerus = d.getBone(bone::kHumerus);
    const Eigen::Vector3d p_HCentre = d.humeralHead.p_HCentre_m;
    m_centre_G_m = humerus.X_TB * p_HCentre;
    const Eigen::Isometry3d X_ScH = scapula.X_TB.inverse() * humerus.X_TB;
    const SimTK::Transform X_ScF(toRotation(X_ScH.linear()),
                                 toVec3(scapula.X_TB.inverse() * m_centre_G_m));
    SimTK::MobilizedBody::Ball ball(m_matter.updMobilizedBody(m_bodyIndex.at(bone::kScapula)),
                                    X_ScF, SimTK::Body::Rigid(makeMassProperties(d, humerus)),
                                    SimTK::Transform(toVec3(p_HCentre)));
    m_bodyIndex[bone::kHumerus] = ball.getMobilizedBodyIndex();
    if (options.jointDamping_Nms_per_rad > 0)
        for (int i = 0; i < 3; ++i)
            SimTK::Force::MobilityLinearDamper(m_forces, ball, SimTK::MobilizerUIndex(i),
                                               options.jointDamping_Nms_per_rad);
    // forearm + hand welded at the rest elbow
    const BoneDescription& forearm = d.getBone(bone::kForearm);
    SimTK::MobilizedBody::Weld elbow(ball, toTransform(humerus.X_TB.inverse() * forearm.X_TB),
                                     SimTK::Body::Rigid(makeMassProperties(d, forearm)),
                                     SimTK::Transform());
    m_bodyIndex[bone::kForearm] = elbow.getMobilizedBodyIndex();

    const Eigen::Vector3d g_G = d.getBone(bone::kThorax).X_TB.linear() * d.gravity_T_mps2;
    if (options.gravity && g_G.norm() > 0)
        SimTK::Force::Gravity(m_forces, m_matter, SimTK::UnitVec3(toVec3(g_G)), g_G.norm());

    std::set<std::string> wanted(options.muscleNames.begin(), options.muscleNames.end());
    for (const std::string& name : wanted)
        if (std::none_of(muscles.begin(), muscles.end(),
                         [&](const GeneratedMuscle& m) { return m.name == name; }))
            throw Error(describe(d) + ": no generated muscle named '" + name + "'");
    auto kept = [&](const GeneratedMuscle& g) {
        return options.surfaceMuscles && (wanted.empty() || wanted.count(g.name));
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
        if (const auto given = options.contactSurfaces.find(name);
            given != options.contactSurfaces.end()) {
            if (!given->second)
                throw Error(describe(d) + ": the contact surface given for bone '" + name +
                            "' is null");
            m_surfaces[name] = given->second;
            continue;
        }
        if (!d.hasBone(name) || d.getBone(name).mesh.getNumTriangles() == 0)
            continue;
        SignedDistanceGridOptions grid;
        grid.spacing_m = 1e-3;
        grid.bandWidth_m = 3e-3;
        grid.cellTolerance_h = 0;  // every band cell interpolated (C1 normals for Newton)
        grid.numThreads = 1;       // deterministic and polite on shared machines
        grid.exactOutsideBand = false;
        m_surfaces[name] = std::make_shared<const SignedDistanceGrid>(d.getBone(name).mesh, grid);
    }
    auto pose = [&](const std::string& bone) {
        if (!m_bodyIndex.count(bone))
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
        const BSplineSurface surface = options.refinementU > 1
                                           ? g.restSurface->refine(options.refinementU, 1)
                                           : *g.restSurface;
        const auto material = std::make_shared<MuscleShellMaterial>();
        // the muscle's capacity, the force scale of its Newton tolerance
        double capacity_N =
            options.sigmaMax_Pa * thickness_m * calcInsertionWidth_m(*g.restSurface);
        // the generator's fibre field lives on the generated surface; a refined sheet gets the
        // same Laplace problem (origin edge to insertion edge) solved on its own surface
        if (options.refinementU > 1)
            fields.setFibreDirectionField(std::make_shared<const LaplaceFibreField>(
                surface, ShellEdge::UMin, ShellEdge::UMax));
        else if (g.fibreField)
            fields.setFibreDirectionField(g.fibreField);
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
            muscle.attachEdge(ShellEdge::UMin, 1, getBodyIndex(g.originBone), pose(g.originBone));
            muscle.attachEdge(ShellEdge::UMax, 1, getBodyIndex(g.insertionBone),
                              pose(g.insertionBone));
        } else {
            muscle.addAttachment(getBodyIndex(g.originBone), pose(g.originBone),
                                 g.originControlPoints);
            muscle.addAttachment(getBodyIndex(g.insertionBone), pose(g.insertionBone),
                                 g.insertionControlPoints);
        }
        for (const std::string& bone : g.contactBones) {
            auto surface = findContactSurface(bone);
            if (!surface)
                throw Error(describe(d) + ": muscle '" + g.name + "' touches bone '" + bone +
                            "', which has no surface");
            const double depth = calcRestPenetration(*g.restSurface, *surface, pose(bone));
            if (depth > options.maxRestPenetration_m) {
                m_notes.push_back("muscle '" + g.name + "': no contact with '" + bone +
                                  "', its rest surface cuts " + std::to_string(1e3 * depth) +
                                  " mm into it");
                continue;
            }
            muscle.addContactBody(getBodyIndex(bone), surface, bone);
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
        m_muscles.addMuscle(muscle);
        for (int copy = 2; copy <= options.copies; ++copy)
            m_muscles.addMuscle(muscle.withName(g.name + "#" + std::to_string(copy)));
    }
}

std::unique_ptr<ReducedShoulderModel> ReducedShoulderModel::makeDefault(
    const ReducedShoulderOptions& options, const DefaultMuscleOptions& muscles) {
    ShoulderModelDescription d = loadDefaultShoulderModel();
    const std::vector<GeneratedMuscle> generated = loadDefaultMuscles(d, muscles);
    const std::vector<MuscleSegmentDefinition> definitions =
        MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), d);
    return std::make_unique<ReducedShoulderModel>(std::move(d), generated, definitions, options);
}

SimTK::State ReducedShoulderModel::initializeState() {
    SimTK::State state = m_system.realizeTopology();
    m_system.realize(state, SimTK::Stage::Position);
    return state;
}

SimTK::MobilizedBodyIndex ReducedShoulderModel::getBodyIndex(const std::string& bone) const {
    const auto it = m_bodyIndex.find(bone);
    if (it == m_bodyIndex.end())
        throw Error(describe(m_description) + ": unknown bone '" + bone + "'");
    return it->second;
}

SimTK::Vec3 ReducedShoulderModel::getLandmarkStation(const std::string& bone,
                                                     const std::string& name) const {
    getBodyIndex(bone);
    const BoneDescription& b = m_description.getBone(bone);
    const auto it = b.landmarks_B_m.find(name);
    if (it == b.landmarks_B_m.end())
        throw Error(describe(m_description) + ": bone '" + bone + "' has no landmark '" + name +
                    "'");
    return toVec3(it->second);
}

Eigen::Vector3d ReducedShoulderModel::findLandmarkLocationInGround(const SimTK::State& state,
                                                                   const std::string& bone,
                                                                   const std::string& name) const {
    const SimTK::Vec3 station = getLandmarkStation(bone, name);
    return toEigen(
        m_matter.getMobilizedBody(getBodyIndex(bone)).findStationLocationInGround(state, station));
}

std::shared_ptr<const ContactSurface> ReducedShoulderModel::findContactSurface(
    const std::string& bone) const {
    const auto it = m_surfaces.find(bone);
    return it == m_surfaces.end() ? nullptr : it->second;
}

Eigen::Vector3d ReducedShoulderModel::getGravity_G_mps2() const {
    if (!m_options.gravity)
        return Eigen::Vector3d::Zero();
    return m_description.getBone(bone::kThorax).X_TB.linear() * m_description.gravity_T_mps2;
}

}  // namespace shellmuscle
