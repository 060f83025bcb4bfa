#pragma once
// A 1-DOF elbow-like arm moved by four surface muscles, shared by the surface_arm example and the
// ShellMuscleSubsystem benchmark. The upper arm is ground; the forearm turns on a pin about z
// through the origin (q > 0 flexes). Two flexors run above the joint (y = +20 mm) from the upper
// arm (x = -0.1 m) to the forearm (x = +0.1 m); two extensors run below it and wrap over a
// cylinder of radius 20 mm about the joint axis (an olecranon stand-in, fixed to the upper arm)
// when the elbow flexes. A linear spring-damper on the pin stands in for the joint capsule.

#include <shellmuscle/contact/CylinderContactSurface.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <Simbody.h>

#include <cmath>
#include <memory>
#include <string>

namespace shellmuscle::surface_arm {

struct ArmSettings {
    int elementsU = 16;            ///< elements along each muscle
    int elementsV = 2;             ///< elements across
    double muscleWidth_m = 0.008;  ///< width of each muscle strip
    double thickness_m = 2e-3;     ///< shell thickness
    double sigmaMax_Pa = 3e5;      ///< maximum isometric stress
    double olecranonRadius_m = 0.02;
    double jointStiffness_Nm_per_rad = 0.2;
    double jointDamping_Nms_per_rad = 0.02;
    /// Tendon ratio of the whole strip (0 muscle, 1 tendon: stiff, passive).
    double tendonRatio = 0;
    /// Mass of the forearm (kg); its inertia scales with it.
    double forearmMass_kg = 1.0;
    /// How the muscles advance (the quasi-static reference by default).
    ShellMuscleScheme scheme = ShellMuscleScheme::QuasiStatic;
};

/// Sets the prescribed excitations (SurfaceArm::calcExcitation) every `interval` seconds: a
/// forward controller acting through the subsystem's discrete excitation state.
class ExcitationHandler : public SimTK::PeriodicEventHandler {
public:
    ExcitationHandler(const ShellMuscleSubsystem& muscles, double interval_s)
        : SimTK::PeriodicEventHandler(interval_s), m_muscles(muscles) {}
    void handleEvent(SimTK::State& state, SimTK::Real, bool&) const override;

private:
    const ShellMuscleSubsystem& m_muscles;
};

class SurfaceArm {
public:
    static constexpr double kLength_m = 0.2;

    explicit SurfaceArm(const ArmSettings& settings = {}) : m_settings(settings) {
        SimTK::Body::Rigid forearm(SimTK::MassProperties(
            settings.forearmMass_kg, SimTK::Vec3(0.1, 0, 0), SimTK::UnitInertia(0.01, 0.02, 0.02)));
        SimTK::MobilizedBody::Pin elbow(m_matter.Ground(), SimTK::Transform(), forearm,
                                        SimTK::Transform());
        m_forearm = elbow.getMobilizedBodyIndex();
        m_muscles.setScheme(settings.scheme);
        SimTK::Force::MobilityLinearSpring(m_forces, elbow, 0, settings.jointStiffness_Nm_per_rad,
                                           0.0);
        SimTK::Force::MobilityLinearDamper(m_forces, elbow, 0, settings.jointDamping_Nms_per_rad);
        m_olecranon = std::make_shared<CylinderContactSurface>(settings.olecranonRadius_m);
        const double r = settings.olecranonRadius_m + 0.5 * settings.thickness_m;
        addMuscle("flexor_medial", r, -0.01, false);
        addMuscle("flexor_lateral", r, 0.01, false);
        addMuscle("extensor_medial", -r, -0.01, true);
        addMuscle("extensor_lateral", -r, 0.01, true);
        m_system.addEventHandler(new ExcitationHandler(m_muscles, 0.005));
    }
    SurfaceArm(const SurfaceArm&) = delete;
    SurfaceArm& operator=(const SurfaceArm&) = delete;

    SimTK::MultibodySystem& updSystem() { return m_system; }
    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    const SimTK::SimbodyMatterSubsystem& getMatter() const { return m_matter; }
    const ShellMuscleSubsystem& getMuscles() const { return m_muscles; }
    ShellMuscleSubsystem& updMuscles() { return m_muscles; }
    SimTK::MobilizedBodyIndex getForearm() const { return m_forearm; }
    const std::shared_ptr<const CylinderContactSurface>& getOlecranon() const {
        return m_olecranon;
    }
    double getElbowAngle(const SimTK::State& s) const {
        return m_matter.getMobilizedBody(m_forearm).getOneQ(s, 0);
    }

    /// Prescribed excitation: flexors 0.3 + 0.25 sin(2 pi f t), extensors 0.3 - 0.25 sin(...).
    static double calcExcitation(int muscle, double t_s, double frequency_Hz = 1.0) {
        const double wave = 0.25 * std::sin(2 * M_PI * frequency_Hz * t_s);
        return muscle < 2 ? 0.3 + wave : 0.3 - wave;
    }

private:
    void addMuscle(const std::string& name, double y, double z, bool wraps) {
        const ArmSettings& s = m_settings;
        BSplineSurface strip =
            makeRectangle(kLength_m, s.muscleWidth_m, 2, 2).refine(s.elementsU, s.elementsV);
        Eigen::Matrix3Xd P = strip.getControlPoints();
        for (int k = 0; k < P.cols(); ++k)
            P.col(k) =
                Eigen::Vector3d(P(0, k) - 0.5 * kLength_m, y, z + P(1, k) - 0.5 * s.muscleWidth_m);
        strip.setControlPoints(P);
        MuscleFields fields;
        fields.setThickness_m(s.thickness_m);
        fields.setSigmaMax_Pa(s.sigmaMax_Pa);
        fields.setTendonRatio(s.tendonRatio);
        ShellMuscle muscle(name, strip, std::make_shared<MuscleShellMaterial>(), fields);
        muscle.attachEdge(ShellEdge::UMin, 1, SimTK::GroundIndex, SimTK::Transform());
        muscle.attachEdge(ShellEdge::UMax, 1, m_forearm, SimTK::Transform());
        if (wraps) {
            muscle.addContactBody(SimTK::GroundIndex, m_olecranon, "olecranon");
            ShellContactOptions contact;
            contact.stiffness_Pa_per_m = 1e9;
            contact.smoothingWidth_m = 2e-5;  // 0.1 % of R; smoother onset of contact for Newton
            muscle.setContactOptions(contact, 0.5 * s.thickness_m);
        }
        m_muscles.addMuscle(muscle);
    }

    ArmSettings m_settings;
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter{m_system};
    SimTK::GeneralForceSubsystem m_forces{m_system};
    ShellMuscleSubsystem m_muscles{m_system};
    SimTK::MobilizedBodyIndex m_forearm;
    std::shared_ptr<const CylinderContactSurface> m_olecranon;
};

inline void ExcitationHandler::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
    for (int m = 0; m < m_muscles.getNumMuscles(); ++m)
        m_muscles.setExcitation(state, m, SurfaceArm::calcExcitation(m, state.getTime()));
}

/// Sets every muscle's excitation for the state's time.
inline void applyExcitations(const SurfaceArm& arm, SimTK::State& state) {
    for (int m = 0; m < arm.getMuscles().getNumMuscles(); ++m)
        arm.getMuscles().setExcitation(state, m, SurfaceArm::calcExcitation(m, state.getTime()));
}

}  // namespace shellmuscle::surface_arm
