#pragma once
// Test rig shared by the muscle subsystem tests: a thin straight strip from ground to an arm on
// a pin joint (axis z through the origin), parallel to x at a distance from the axis, its width
// along z so that rotating the pin keeps the strip flat.

#include <shellmuscle/BSplinePrimitives.h>
#include <shellmuscle/ShellMuscleSubsystem.h>

#include <Simbody.h>

#include <memory>

namespace shellmuscle::test {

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
    PinStripRig(int elementsU, int elementsV, double offset = 0.02, int rows = 1)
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

}  // namespace shellmuscle::test
