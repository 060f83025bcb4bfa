#pragma once
// Rigs of the "wrapping" verification suite for ShellMuscleSubsystem, shared with
// tests/shellmuscle and the benchmark: muscle strips from ground to an arm on a pin joint (axis z
// through the origin), width along z so that rotating the pin keeps a free strip flat.

#include <shellmuscle/contact/CylinderContactSurface.h>
#include <shellmuscle/contact/SphereContactSurface.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <Simbody.h>

#include <memory>

namespace shellmuscle::rigs {

struct PinStripRig {
    static constexpr double kLength_m = 0.2;
    static constexpr double kWidth_m = 0.01;
    static constexpr double kThickness_m = 1e-3;

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    ShellMuscleSubsystem muscles{system};
    SimTK::MobilizedBodyIndex arm;
    double offset_m;

    /// offset_m: distance of the strip from the pin axis (along y).
    PinStripRig(int elementsU, int elementsV, double offset = 0.02, int rows = 1,
                const ShellNewtonOptions& newton = ShellMuscle::makeDefaultNewtonOptions(),
                bool followBonesPredictor = true)
        : offset_m(offset) {
        SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0.1, 0, 0),
                                                      SimTK::UnitInertia(0.01, 0.02, 0.02)));
        SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body,
                                      SimTK::Transform());
        arm = pin.getMobilizedBodyIndex();

        BSplineSurface strip =
            makeRectangle(kLength_m, kWidth_m, 2, 2).refine(elementsU, elementsV);
        Eigen::Matrix3Xd P = strip.getControlPoints();
        for (int k = 0; k < P.cols(); ++k) {
            const double x = P(0, k), y = P(1, k);
            P.col(k) = Eigen::Vector3d(x - 0.5 * kLength_m, offset, y - 0.5 * kWidth_m);
        }
        strip.setControlPoints(P);
        MuscleFields fields;
        fields.setThickness_m(kThickness_m);
        fields.setSigmaMax_Pa(3e5);
        ShellMuscle muscle("strip", strip, std::make_shared<MuscleShellMaterial>(), fields);
        muscle.attachEdge(ShellEdge::UMin, rows, SimTK::GroundIndex, SimTK::Transform());
        muscle.attachEdge(ShellEdge::UMax, rows, arm, SimTK::Transform());
        muscle.setNewtonOptions(newton);
        muscle.setFollowBonesPredictor(followBonesPredictor);
        muscles.addMuscle(muscle);
    }

    /// Default state at pin angle q (rad), activation a, realized to Dynamics.
    SimTK::State makeState(double q, double a) {
        SimTK::State state = system.realizeTopology();
        matter.getMobilizedBody(arm).setOneQ(state, 0, q);
        muscles.setActivation(state, 0, a);
        system.realize(state, SimTK::Stage::Dynamics);
        return state;
    }
};

/// A strip wrapping over a rigid body (cylinder of radius R about the pin axis, or sphere of
/// radius R centred on it) fixed to ground: origin edge on ground at x = -0.1 m, insertion edge on
/// the arm at x = +0.1 m, both at height R + t/2 so that at q = 0 the straight strip touches the
/// top of the body. Turning the arm to q < 0 moves the insertion down and wraps the strip over
/// the body; the tension's line at the insertion is then tangent to the circle of radius
/// R + t/2, the ideal moment arm.
struct WrapRig {
    static constexpr double kLength_m = 0.2;
    static constexpr double kThickness_m = 2e-3;

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    ShellMuscleSubsystem muscles{system};
    SimTK::MobilizedBodyIndex arm;
    double radius_m;

    WrapRig(bool sphere, double radius, double width, int elementsU, int elementsV,
            double stiffness_Pa_per_m = 1e9,
            const ShellNewtonOptions& newton = ShellMuscle::makeDefaultNewtonOptions())
        : radius_m(radius) {
        SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0.1, 0, 0),
                                                      SimTK::UnitInertia(0.01, 0.02, 0.02)));
        SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body,
                                      SimTK::Transform());
        arm = pin.getMobilizedBodyIndex();
        const double r = radius + 0.5 * kThickness_m;
        BSplineSurface strip = makeRectangle(kLength_m, width, 2, 2).refine(elementsU, elementsV);
        Eigen::Matrix3Xd P = strip.getControlPoints();
        for (int k = 0; k < P.cols(); ++k)
            P.col(k) = Eigen::Vector3d(P(0, k) - 0.5 * kLength_m, r, P(1, k) - 0.5 * width);
        strip.setControlPoints(P);
        MuscleFields fields;
        fields.setThickness_m(kThickness_m);
        fields.setSigmaMax_Pa(3e5);
        ShellMuscle muscle("wrapped strip", strip, std::make_shared<MuscleShellMaterial>(), fields);
        muscle.attachEdge(ShellEdge::UMin, 1, SimTK::GroundIndex, SimTK::Transform());
        muscle.attachEdge(ShellEdge::UMax, 1, arm, SimTK::Transform());
        std::shared_ptr<const ContactSurface> surface;
        if (sphere)
            surface = std::make_shared<SphereContactSurface>(radius);
        else
            surface = std::make_shared<CylinderContactSurface>(radius);
        muscle.addContactBody(SimTK::GroundIndex, surface, sphere ? "sphere" : "cylinder");
        ShellContactOptions contact;
        contact.stiffness_Pa_per_m = stiffness_Pa_per_m;
        contact.smoothingWidth_m = 2e-5;  // 0.1 % of R: a smoother onset of contact for Newton
        muscle.setContactOptions(contact, 0.5 * kThickness_m);
        muscle.setNewtonOptions(newton);
        muscles.addMuscle(muscle);
    }

    double getEffectiveRadius_m() const { return radius_m + 0.5 * kThickness_m; }
};

}  // namespace shellmuscle::rigs
