// Marker processing: gap filling, the zero-lag Butterworth low-pass, Kabsch registration, marker
// splines as targets, and clear errors for unknown landmark and marker names.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/ButterworthFilter.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>
#include <shellmuscle/controllers/motion/RigidRegistration.h>

#include <gtest/gtest.h>

#include <cmath>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-10;

MarkerTrajectories makeLine(int frames, double rate_Hz) {
    Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(frames, 0, (frames - 1) / rate_Hz);
    Eigen::Matrix3Xd p(3, frames);
    for (int j = 0; j < frames; ++j) {
        p.col(j) = Eigen::Vector3d(t[j], 2 * t[j], 0.5 * t[j] * t[j]);
    }
    return MarkerTrajectories({"M"}, t, {p}, "test");
}

TEST(MarkerTrajectories, FillsGapsLinearlyAndAtTheEnds) {
    MarkerTrajectories m = makeLine(6, 10);
    Eigen::Matrix3Xd p = m.getPositions_m(0);
    const Eigen::Matrix3Xd original = p;
    p.col(0).setConstant(std::nan(""));
    p.col(2).setConstant(std::nan(""));
    p.col(3).setConstant(std::nan(""));
    p.col(5).setConstant(std::nan(""));
    MarkerTrajectories gappy({"M"}, m.getTimes_s(), {p}, "test");
    EXPECT_EQ(gappy.fillGaps(), 4);
    const Eigen::Matrix3Xd& f = gappy.getPositions_m(0);
    EXPECT_NEAR((f.col(0) - original.col(1)).norm(), 0, kTolerance);  // held
    EXPECT_NEAR((f.col(2) - (2 * original.col(1) + original.col(4)) / 3).norm(), 0, kTolerance);
    EXPECT_NEAR((f.col(5) - original.col(4)).norm(), 0, kTolerance);
    Eigen::Matrix3Xd empty = Eigen::Matrix3Xd::Constant(3, 6, std::nan(""));
    MarkerTrajectories none({"M"}, m.getTimes_s(), {empty}, "test");
    EXPECT_THROW(none.fillGaps(), Error);
}

TEST(ButterworthFilter, HalfPowerAtCutoffAndZeroLag) {
    const double rate = 100, cutoff = 6;
    const ButterworthFilter filter(cutoff, rate);
    EXPECT_NEAR(filter.calcGain(cutoff), 1 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(filter.calcGain(0), 1.0, 1e-12);
    // a 1 Hz sine passes with no phase shift; 30 Hz noise is removed
    const int n = 400;
    Eigen::VectorXd slow(n), noisy(n);
    for (int i = 0; i < n; ++i) {
        const double t = i / rate;
        slow[i] = std::sin(2 * M_PI * t);
        noisy[i] = slow[i] + 0.2 * std::sin(2 * M_PI * 30 * t);
    }
    const Eigen::VectorXd y = filter.filterForwardBackward(noisy);
    const double gain1 = std::pow(filter.calcGain(1.0), 2);
    double err = 0;
    for (int i = 50; i < n - 50; ++i) {  // away from the ends
        err = std::max(err, std::abs(y[i] - gain1 * slow[i]));
    }
    EXPECT_LT(err, 2e-3);
    EXPECT_THROW(ButterworthFilter(60, 100), Error);
}

TEST(MarkerTrajectories, LowPassNeedsGapFreeData) {
    MarkerTrajectories m = makeLine(50, 100);
    m.lowPassFilter(10);
    // a quadratic is smooth: filtering leaves it nearly unchanged
    EXPECT_NEAR(m.getPositions_m(0)(1, 25), 2 * 0.25, 1e-4);
    Eigen::Matrix3Xd p = m.getPositions_m(0);
    p(0, 3) = std::nan("");
    MarkerTrajectories gappy({"M"}, m.getTimes_s(), {p}, "test");
    EXPECT_THROW(gappy.lowPassFilter(10), Error);
}

TEST(RigidRegistration, RecoversAKnownTransform) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d offset(0.1, -0.2, 0.3);
    std::vector<Eigen::Vector3d> measured = {
        {0, 0, 0}, {0.1, 0, 0}, {0, 0.2, 0}, {0.05, 0.05, 0.1}};
    std::vector<Eigen::Vector3d> model;
    for (const auto& p : measured) {
        model.push_back(R * p + offset);
    }
    const RigidTransform X = calcRigidRegistration(measured, model);
    EXPECT_NEAR((X.R - R).norm(), 0, 1e-12);
    EXPECT_NEAR((X.p_offset_m - offset).norm(), 0, 1e-12);
    EXPECT_NEAR(X.rmsResidual_m, 0, 1e-12);
    EXPECT_NEAR(X.R.determinant(), 1, 1e-12);
    std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    EXPECT_THROW(calcRigidRegistration(line, line), Error);
}

TEST(RigidRegistration, RegistersTrajectoriesByNamedMarkers) {
    Eigen::VectorXd t(2);
    t << 0, 0.01;
    std::vector<Eigen::Matrix3Xd> p(3, Eigen::Matrix3Xd(3, 2));
    p[0] << 0, 0, 0, 0, 0, 0;
    p[1] << 1, 1, 0, 0, 0, 0;
    p[2] << 0, 0, 1, 1, 0, 0;
    MarkerTrajectories m({"IJ", "C7", "PX"}, t, p, "thorax.trc");
    // the model has the thorax shifted by (0, 0, 1)
    const RigidTransform X =
        registerToModel(m, {"IJ", "C7", "PX"}, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}});
    EXPECT_NEAR(X.p_offset_m.z(), 1.0, 1e-12);
    EXPECT_NEAR(m.getPositions_m(1)(2, 1), 1.0, 1e-12);
    try {
        registerToModel(m, {"IJ", "C7", "T8"}, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("thorax.trc: no marker named 'T8'"), std::string::npos)
            << e.what();
    }
}

TEST(LandmarkTarget, MarkerSplineGivesDerivativesAndNamesAreChecked) {
    const MarkerTrajectories m = makeLine(40, 100);
    MarkerTargetTrajectory target(m, 0);
    Eigen::Vector3d p, v, a;
    target.calcTarget(0.2, p, v, a);
    EXPECT_NEAR(p.x(), 0.2, 1e-9);
    EXPECT_NEAR(v.y(), 2.0, 1e-6);
    EXPECT_NEAR(a.z(), 1.0, 1e-2);  // natural end conditions perturb the quadratic slightly
    const std::vector<Landmark> landmarks = {{"EM", SimTK::MobilizedBodyIndex(1), SimTK::Vec3(0)}};
    EXPECT_EQ(makeMarkerTargets(m, landmarks, {{"EM", "M"}}).size(), 1u);
    EXPECT_THROW(makeMarkerTargets(m, landmarks, {{"EL", "M"}}), Error);
    EXPECT_THROW(makeMarkerTargets(m, landmarks, {{"EM", "N"}}), Error);
}

}  // namespace
}  // namespace shellmuscle
