#include "support/MuscleSweep.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/ShoulderAbduction.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <Eigen/Geometry>

#include <cmath>
#include <set>

namespace shellmuscle::test {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool isArm(const std::string& bone) {
    return bone == bone::kHumerus || bone == bone::kForearm;
}

}  // namespace

const char* getElevationPlaneName(ElevationPlane plane) {
    switch (plane) {
        case ElevationPlane::Coronal:
            return "coronal";
        case ElevationPlane::Scapular:
            return "scapular";
        case ElevationPlane::Flexion:
            return "flexion";
    }
    return "?";
}

MuscleSweepRig::MuscleSweepRig(ShoulderModelDescription description,
                               std::vector<GeneratedMuscle> muscles,
                               std::vector<MuscleSegmentDefinition> definitions,
                               std::vector<MuscleSweepBone> measureBones,
                               const MuscleSweepOptions& options)
    : m_description(std::move(description)),
      m_muscles(std::move(muscles)),
      m_definitions(std::move(definitions)),
      m_bones(std::move(measureBones)),
      m_options(options) {
    m_options.model.scheme = ShellMuscleScheme::QuasiStatic;
    m_options.model.muscleNames.clear();
    m_options.model.copies = 1;
    // one model with every muscle makes the contact grids once; the per-muscle models reuse them
    ReducedShoulderModel all(m_description, m_muscles, m_definitions, m_options.model);
    for (const GeneratedMuscle& g : m_muscles)
        for (const std::string& b : g.contactBones)
            if (auto s = all.findContactSurface(b))
                m_options.model.contactSurfaces[b] = s;
    m_notes = all.getNotes();
    m_centre_G = all.getGlenohumeralCentre_G_m();
    const Eigen::Matrix3d R_GT = m_description.getBone(bone::kThorax).X_TB.linear();
    const Eigen::Vector3d x_T = R_GT.col(0), z_T = R_GT.col(2);
    const Eigen::Vector3d thoraxOrigin = m_description.getBone(bone::kThorax).X_TB.translation();
    m_side = (m_centre_G - thoraxOrigin).dot(z_T) >= 0 ? 1.0 : -1.0;
    const BoneDescription& humerus = m_description.getBone(bone::kHumerus);
    const Eigen::Vector3d elbow_H =
        0.5 * (humerus.landmarks_B_m.at("EM") + humerus.landmarks_B_m.at("EL"));
    const Eigen::Vector3d elbow_G = humerus.X_TB * elbow_H;
    const Eigen::Vector3d r = elbow_G - m_centre_G;
    m_distal_H = (humerus.X_TB.linear().transpose() * r).normalized();
    // signs: coronal lifts the elbow laterally, flexion moves it forwards
    m_coronal = x_T.cross(r).dot(m_side * z_T) >= 0 ? x_T : Eigen::Vector3d(-x_T);
    m_flexion = z_T.cross(r).dot(x_T) >= 0 ? z_T : Eigen::Vector3d(-z_T);
    m_scapular = makeScapularPlaneAbduction(all, kPi / 2, 1.0).axis_G.normalized();
}

bool MuscleSweepRig::crossesGlenohumeral(int muscle) const {
    const GeneratedMuscle& g = m_muscles.at(muscle);
    return isArm(g.originBone) != isArm(g.insertionBone);
}

Eigen::Vector3d MuscleSweepRig::getElevationAxis(ElevationPlane plane) const {
    switch (plane) {
        case ElevationPlane::Coronal:
            return m_coronal;
        case ElevationPlane::Scapular:
            return m_scapular;
        case ElevationPlane::Flexion:
            return m_flexion;
    }
    return m_coronal;
}

std::unique_ptr<ReducedShoulderModel> MuscleSweepRig::makeModel(int muscle) const {
    ReducedShoulderOptions o = m_options.model;
    o.muscleNames = {m_muscles.at(muscle).name};
    return std::make_unique<ReducedShoulderModel>(m_description, m_muscles, m_definitions, o);
}

MusclePoseResult MuscleSweepRig::solvePose(const ReducedShoulderModel& model,
                                           SimTK::State& state) const {
    MusclePoseResult out;
    const ShellMuscleSubsystem& muscles = model.getMuscles();
    const SimTK::SimbodyMatterSubsystem& matter = model.getMatterSubsystem();
    try {
        model.getSystem().realize(state, SimTK::Stage::Dynamics);
    } catch (const std::exception& e) {
        out.failure = e.what();
        return out;
    }
    out.solved = true;
    const ShellMuscleSolution& s = muscles.getSolution(state, 0);
    out.iterations = s.iterations;
    out.tension_N = toEigen(muscles.getInsertionLoad(state, 0).force_G_N).norm();
    std::set<SimTK::MobilizedBodyIndex> arm;
    for (const char* b : {bone::kHumerus, bone::kForearm})
        arm.insert(model.getBodyIndex(b));
    const auto addMoment = [&](const ShellMuscleBodyLoad& load) {
        if (!arm.count(load.body))
            return;
        const Eigen::Vector3d origin_G =
            toEigen(matter.getMobilizedBody(load.body).getBodyOriginLocation(state));
        out.moment_G_Nm +=
            toEigen(load.moment_G_Nm) + (origin_G - m_centre_G).cross(toEigen(load.force_G_N));
    };
    for (const ShellMuscleBodyLoad& l : s.attachmentLoads)
        addMoment(l);
    Eigen::Vector3d contact_G_N = Eigen::Vector3d::Zero();
    for (const ShellMuscleBodyLoad& l : s.contactLoads) {
        addMoment(l);
        contact_G_N += toEigen(l.force_G_N);
    }
    out.contactForce_N = contact_G_N.norm();
    // penetration of the solved surface into every bone at its current pose
    BSplineSurface surface = muscles.getShellModel(0).getReferenceSurface();
    surface.setControlPoints(s.x_G);
    const double u0 = surface.getKnotsU().getDomainStart(), u1 = surface.getKnotsU().getDomainEnd();
    const double v0 = surface.getKnotsV().getDomainStart(), v1 = surface.getKnotsV().getDomainEnd();
    const int n = m_options.penetrationSamples - 1;
    for (const MuscleSweepBone& b : m_bones) {
        const Eigen::Isometry3d X_BG =
            toEigen(matter.getMobilizedBody(model.getBodyIndex(b.name)).getBodyTransform(state))
                .inverse();
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                const Eigen::Vector3d p =
                    surface.calcPoint(u0 + (u1 - u0) * i / n, v0 + (v1 - v0) * j / n);
                const double depth = -b.surface->findSignedDistance(X_BG * p).distance_m;
                if (depth > out.penetration_m) {
                    out.penetration_m = depth;
                    out.penetrationBone = b.name;
                    out.penetrationU = double(i) / n;
                    out.penetrationV = double(j) / n;
                }
            }
    }
    const auto findBone = [&](const char* name) -> const MuscleSweepBone* {
        for (const MuscleSweepBone& b : m_bones)
            if (b.name == name)
                return &b;
        return nullptr;
    };
    if (const MuscleSweepBone* scapula = findBone(bone::kScapula)) {
        const Eigen::Isometry3d X_GH = toEigen(
            matter.getMobilizedBody(model.getBodyIndex(bone::kHumerus)).getBodyTransform(state));
        const Eigen::Isometry3d X_SG =
            toEigen(
                matter.getMobilizedBody(model.getBodyIndex(bone::kScapula)).getBodyTransform(state))
                .inverse();
        const Eigen::Matrix3Xd& v = m_description.getBone(bone::kHumerus).mesh.vertices_m;
        for (int k = 0; k < v.cols(); ++k) {
            const double depth =
                -scapula->surface->findSignedDistance(X_SG * (X_GH * Eigen::Vector3d(v.col(k))))
                     .distance_m;
            out.humerusInScapula_m = std::max(out.humerusInScapula_m, depth);
        }
    }
    muscles.acceptSolution(state);
    return out;
}

MusclePoseResult MuscleSweepRig::calcRestPose(int muscle, double activation) const {
    std::unique_ptr<ReducedShoulderModel> model = makeModel(muscle);
    SimTK::State state = model->initializeState();
    model->getMuscles().setActivation(state, 0, activation);
    MusclePoseResult r = solvePose(*model, state);
    r.axialAxis_G = m_side * (m_description.getBone(bone::kHumerus).X_TB.linear() * m_distal_H);
    return r;
}

std::vector<MuscleElevationSweep> MuscleSweepRig::calcSweeps(int muscle) const {
    std::unique_ptr<ReducedShoulderModel> model = makeModel(muscle);
    SimTK::State rest = model->initializeState();
    model->getMuscles().setActivation(rest, 0, m_options.activation);
    const Eigen::Matrix3d R_GH = m_description.getBone(bone::kHumerus).X_TB.linear();
    std::vector<MuscleElevationSweep> out;
    bool restSolved = false;
    for (const ElevationPlane plane : m_options.planes) {
        MuscleElevationSweep sweep;
        sweep.plane = plane;
        sweep.angles_deg = m_options.angles_deg;
        const Eigen::Vector3d k = getElevationAxis(plane);
        SimTK::State state = rest;
        for (const double angle : m_options.angles_deg) {
            const Eigen::Matrix3d R = Eigen::AngleAxisd(angle * kPi / 180, k).toRotationMatrix();
            setHumerusRotation(*model, state, R);
            MusclePoseResult r = solvePose(*model, state);
            r.elevationAxis_G = k;
            r.axialAxis_G = m_side * (R * R_GH * m_distal_H);
            sweep.poses.push_back(r);
            // every plane starts from the solution at rest
            if (angle == 0 && r.solved && !restSolved) {
                rest = state;
                restSolved = true;
            }
        }
        out.push_back(std::move(sweep));
    }
    return out;
}

}  // namespace shellmuscle::test
