// The built-in activity library: each activity starts at the arm at the side, stays within the
// ranges it documents and the anatomical ranges, and is continuous to the second derivative
// (angle, rate and acceleration) with rates and accelerations that are the derivatives of the
// angles; the humerus targets move with exact velocities and accelerations.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/activities/ActivityTargets.h>
#include <shellmuscle/controllers/activities/IsbJointAngles.h>
#include <shellmuscle/controllers/activities/ShoulderActivity.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace shellmuscle;

namespace {

constexpr double kDegPerRad = 180 / M_PI;

using Angles = std::array<double, kNumActivityDofs>;

struct Sample {
    Angles q{}, qd{}, qdd{};
};

Sample sample(const ShoulderActivity& a, double t_s) {
    Sample s;
    a.calcAngles(t_s, s.q, s.qd, s.qdd);
    return s;
}

// the times of the keyframes (s), where consecutive blends meet
std::vector<double> keyframeTimes(const ShoulderActivity& a) {
    std::vector<double> t;
    for (const ActivityPosture& p : a.getDefinition().keyframes)
        t.push_back(p.timeFraction * a.getDuration_s());
    return t;
}

}  // namespace

TEST(ShoulderActivity, LibraryHoldsTheIssuesActivitiesWithReferences) {
    std::set<std::string> names;
    for (const ShoulderActivityDefinition& d : getBuiltInActivities()) {
        names.insert(d.name);
        EXPECT_FALSE(d.reference.empty()) << d.name;
        EXPECT_FALSE(d.description.empty()) << d.name;
        EXPECT_GT(d.defaultDuration_s, 0) << d.name;
        EXPECT_TRUE(d.usesDof(ActivityDof::Elevation) || d.usesDof(ActivityDof::AxialRotation))
            << d.name << " moves the humerus";
    }
    const std::set<std::string> expected = {
        "abduction",         "frontal_abduction", "forward_flexion", "external_rotation",
        "internal_rotation", "comb_hair",         "drink",           "reach_forward",
        "reach_across",      "back_pocket"};
    EXPECT_EQ(names, expected);
    EXPECT_EQ(findBuiltInActivity("drink").name, "drink");
    try {
        findBuiltInActivity("juggling");
        FAIL() << "an unknown activity must throw";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("juggling"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("comb_hair"), std::string::npos);
    }
}

TEST(ShoulderActivity, EveryActivityStaysWithinItsDocumentedAndAnatomicalRanges) {
    const auto& anatomical = getAnatomicalActivityRanges();
    for (const ShoulderActivityDefinition& d : getBuiltInActivities()) {
        const auto ranges = d.calcRanges();
        for (int k = 0; k < kNumActivityDofs; ++k) {
            EXPECT_GE(ranges[k].min_deg, anatomical[k].min_deg) << d.name << " " << k;
            EXPECT_LE(ranges[k].max_deg, anatomical[k].max_deg) << d.name << " " << k;
        }
        for (double amplitude : {0.5, 1.0}) {
            const ShoulderActivity a(d, d.defaultDuration_s, amplitude);
            const Sample start = sample(a, 0);
            for (int k = 0; k < kNumActivityDofs; ++k)
                EXPECT_EQ(start.q[k], 0) << d.name << ": starts with the arm at the side";
            const int n = 2000;
            for (int i = 0; i <= n + 20; ++i) {
                const double t = a.getDuration_s() * i / n;  // a little past the end, held
                const Sample s = sample(a, t);
                for (int k = 0; k < kNumActivityDofs; ++k) {
                    const double q_deg = s.q[k] * kDegPerRad;
                    EXPECT_GE(q_deg, amplitude * ranges[k].min_deg - 1e-9) << d.name << " t " << t;
                    EXPECT_LE(q_deg, amplitude * ranges[k].max_deg + 1e-9) << d.name << " t " << t;
                }
            }
            // the documented extremes are reached (the postures are keyframes)
            for (const ActivityPosture& p : d.keyframes) {
                const Sample s = sample(a, p.timeFraction * a.getDuration_s());
                for (int k = 0; k < kNumActivityDofs; ++k)
                    EXPECT_NEAR(s.q[k] * kDegPerRad, amplitude * p.angles_deg[k], 1e-9) << d.name;
            }
        }
    }
}

TEST(ShoulderActivity, AnglesAreContinuousToTheSecondDerivative) {
    for (const ShoulderActivityDefinition& d : getBuiltInActivities()) {
        const ShoulderActivity a(d, d.defaultDuration_s);
        // rates and accelerations are the central differences of angles and rates
        const double h = 1e-5;
        for (int i = 1; i < 400; ++i) {
            const double t = a.getDuration_s() * (i + 0.37) / 400;
            const Sample s = sample(a, t), lo = sample(a, t - h), hi = sample(a, t + h);
            for (int k = 0; k < kNumActivityDofs; ++k) {
                EXPECT_NEAR(s.qd[k], (hi.q[k] - lo.q[k]) / (2 * h), 1e-6) << d.name << " t " << t;
                EXPECT_NEAR(s.qdd[k], (hi.qd[k] - lo.qd[k]) / (2 * h), 1e-5)
                    << d.name << " t " << t;
            }
        }
        // at the keyframes (and the start and end, where the posture is held) the angle, rate
        // and acceleration approach the same value from both sides: no jump in any of them
        const double e = 1e-7;
        for (double tk : keyframeTimes(a)) {
            const Sample before = sample(a, tk - e), after = sample(a, tk + e), at = sample(a, tk);
            for (int k = 0; k < kNumActivityDofs; ++k) {
                EXPECT_NEAR(before.q[k], after.q[k], 1e-9) << d.name << " tk " << tk;
                EXPECT_NEAR(before.qd[k], after.qd[k], 1e-8) << d.name << " tk " << tk;
                EXPECT_NEAR(before.qdd[k], after.qdd[k], 1e-4) << d.name << " tk " << tk;
                EXPECT_NEAR(at.qd[k], 0, 1e-12) << d.name << ": rest at a keyframe";
                EXPECT_NEAR(at.qdd[k], 0, 1e-12) << d.name << ": rest at a keyframe";
            }
        }
    }
}

TEST(ShoulderActivity, RejectsBadDurationsAmplitudesAndKeyframes) {
    const ShoulderActivityDefinition& d = findBuiltInActivity("comb_hair");
    EXPECT_THROW(ShoulderActivity(d, 0), Error);
    EXPECT_THROW(ShoulderActivity(d, 3, 0), Error);
    EXPECT_THROW(ShoulderActivity(d, 3, 1.6), Error);
    ShoulderActivityDefinition notAtRest = d;
    notAtRest.keyframes.front().angles_deg[1] = 10;
    EXPECT_THROW(ShoulderActivity(notAtRest, 3), Error);
    ShoulderActivityDefinition unordered = d;
    std::swap(unordered.keyframes[1], unordered.keyframes[2]);
    unordered.keyframes[1].timeFraction = 0.7;
    EXPECT_THROW(ShoulderActivity(unordered, 3), Error);
}

TEST(HumerusActivityTarget, VelocityAndAccelerationAreTheDerivativesOfThePosition) {
    // a right shoulder's GH centre and epicondyle, and their mirror images for a left one
    const Eigen::Vector3d cRight(0.01, -0.02, 0.17), pRight(0.0, -0.31, 0.19);
    const Eigen::Vector3d mirror(1, 1, -1);
    for (bool left : {false, true}) {
        const Eigen::Vector3d c = left ? Eigen::Vector3d(cRight.cwiseProduct(mirror)) : cRight;
        const Eigen::Vector3d p0 = left ? Eigen::Vector3d(pRight.cwiseProduct(mirror)) : pRight;
        for (const char* name : {"comb_hair", "reach_across", "back_pocket"}) {
            const ShoulderActivity a(findBuiltInActivity(name), 4);
            const HumerusActivityTarget target(a, c, p0, left);
            const double h = 1e-5;
            for (double t : {0.3, 1.1, 1.9, 2.5, 3.7}) {
                Eigen::Vector3d p, v, acc, pl, vl, al, ph, vh, ah;
                target.calcTarget(t, p, v, acc);
                target.calcTarget(t - h, pl, vl, al);
                target.calcTarget(t + h, ph, vh, ah);
                EXPECT_LT((v - (ph - pl) / (2 * h)).norm(), 1e-7) << name << " t " << t;
                EXPECT_LT((acc - (vh - vl) / (2 * h)).norm(), 1e-5) << name << " t " << t;
                // a rigid rotation about the GH centre keeps the distance to it
                EXPECT_NEAR((p - c).norm(), (p0 - c).norm(), 1e-12) << name;
            }
        }
    }
}

TEST(IsbJointAngles, HumerothoracicAnglesRoundTrip) {
    for (double plane : {-60.0, 0.0, 34.0, 90.0, 120.0}) {
        for (double elevation : {20.0, 90.0, 150.0}) {
            for (double axial : {-45.0, 0.0, 30.0}) {
                HumerothoracicAngles in{plane / kDegPerRad, elevation / kDegPerRad,
                                        axial / kDegPerRad};
                const HumerothoracicAngles out =
                    calcHumerothoracicAngles(calcHumerothoracicRotation(in));
                EXPECT_NEAR(out.planeOfElevation_rad, in.planeOfElevation_rad, 1e-9);
                EXPECT_NEAR(out.elevation_rad, in.elevation_rad, 1e-9);
                EXPECT_NEAR(out.axialRotation_rad, in.axialRotation_rad, 1e-9);
            }
        }
    }
    // elevation in the frontal plane (plane 0) lifts the arm's -y axis towards lateral (+z)
    const Eigen::Vector3d arm =
        calcHumerothoracicRotation({0, 90 / kDegPerRad, 0}) * Eigen::Vector3d(0, -1, 0);
    EXPECT_NEAR(arm.z(), 1, 1e-12);
}
