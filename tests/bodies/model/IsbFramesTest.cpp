// IsbFrames: each frame is orthonormal and right-handed, sits at its landmark and has the axes
// of Wu et al. (2005) stated as directions and normals of its landmarks, in a common frame that
// is not the thorax frame; coincident landmarks are refused naming the bone.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/IsbFrames.h>

#include <gtest/gtest.h>

#include <string>

namespace shellmuscle {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kTolerance = 1e-12;

// The common frame F: the landmarks below are given in an ISB-like thorax frame T (X forward, Y
// up, Z right) and expressed in F by X_FT, so that no axis of F is an answer.
class IsbFramesTest : public ::testing::Test {
protected:
    void SetUp() override {
        X_FT.linear() = Eigen::AngleAxisd(0.8, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
        X_FT.translation() = Vec3(0.3, -0.1, 1.2);
    }
    Vec3 inF(double x, double y, double z) const { return X_FT * Vec3(x, y, z); }
    Vec3 forward() const { return X_FT.linear() * Vec3::UnitX(); }
    Vec3 up() const { return X_FT.linear() * Vec3::UnitY(); }
    Vec3 right() const { return X_FT.linear() * Vec3::UnitZ(); }

    static void expectProperFrame(const Eigen::Isometry3d& X, const Vec3& origin) {
        const Eigen::Matrix3d& R = X.linear();
        EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), kTolerance);
        EXPECT_NEAR(R.determinant(), 1.0, kTolerance);
        EXPECT_LT((X.translation() - origin).norm(), kTolerance);
    }
    // the unit axis is along d (same direction)
    static void expectAlong(const Vec3& axis, const Vec3& d) {
        EXPECT_NEAR(axis.dot(d.normalized()), 1.0, kTolerance);
    }
    static Vec3 axis(const Eigen::Isometry3d& X, int i) { return X.linear().col(i); }

    Eigen::Isometry3d X_FT = Eigen::Isometry3d::Identity();
};

TEST_F(IsbFramesTest, Thorax) {
    const Vec3 IJ = inF(0, 0, 0), PX = inF(0.02, -0.17, 0.001), C7 = inF(-0.14, 0.02, -0.002),
               T8 = inF(-0.16, -0.19, 0.003);
    const Eigen::Isometry3d X = IsbFrames::calcThoraxFrame(IJ, PX, C7, T8);
    expectProperFrame(X, IJ);
    expectAlong(axis(X, 1), 0.5 * (IJ + C7) - 0.5 * (PX + T8));
    EXPECT_NEAR(axis(X, 2).dot(C7 - IJ), 0, kTolerance);
    EXPECT_NEAR(axis(X, 2).dot(0.5 * (PX + T8) - IJ), 0, kTolerance);
    EXPECT_GT(axis(X, 2).dot(right()), 0.99);
    EXPECT_GT(axis(X, 0).dot(forward()), 0.99);
}

TEST_F(IsbFramesTest, Clavicle) {
    const Vec3 SC = inF(0.005, 0.005, 0.025), AC = inF(-0.035, 0.030, 0.160);
    const Eigen::Isometry3d X = IsbFrames::calcClavicleFrame(SC, AC, up());
    expectProperFrame(X, SC);
    expectAlong(axis(X, 2), AC - SC);
    EXPECT_NEAR(axis(X, 0).dot(up()), 0, kTolerance);
    EXPECT_GT(axis(X, 0).dot(forward()), 0.9);
}

TEST_F(IsbFramesTest, Scapula) {
    const Vec3 AA = inF(-0.080, 0.005, 0.190), TS = inF(-0.17, -0.045, 0.075),
               AI = inF(-0.15, -0.165, 0.085);
    const Eigen::Isometry3d X = IsbFrames::calcScapulaFrame(AA, TS, AI);
    expectProperFrame(X, AA);
    expectAlong(axis(X, 2), AA - TS);
    EXPECT_NEAR(axis(X, 0).dot(AI - AA), 0, kTolerance);
    EXPECT_NEAR(axis(X, 0).dot(TS - AA), 0, kTolerance);
    EXPECT_GT(axis(X, 0).dot(forward()), 0.5);
}

TEST_F(IsbFramesTest, Humerus) {
    const Vec3 GH = inF(-0.04, -0.04, 0.18), EL = inF(-0.03, -0.33, 0.21),
               EM = inF(-0.05, -0.33, 0.15);
    const Eigen::Isometry3d X = IsbFrames::calcHumerusFrame(GH, EL, EM);
    expectProperFrame(X, GH);
    expectAlong(axis(X, 1), GH - 0.5 * (EL + EM));
    EXPECT_NEAR(axis(X, 0).dot(EL - EM), 0, kTolerance);
    EXPECT_NEAR(axis(X, 0).dot(GH - EM), 0, kTolerance);
    EXPECT_GT(axis(X, 0).dot(forward()), 0.9);
}

TEST_F(IsbFramesTest, Forearm) {
    // extended elbow, palm forward: the radius is lateral at the wrist
    const Vec3 EL = inF(-0.03, -0.33, 0.21), EM = inF(-0.05, -0.33, 0.15),
               US = inF(-0.03, -0.59, 0.15), RS = inF(-0.02, -0.59, 0.21);
    const Eigen::Isometry3d X = IsbFrames::calcForearmFrame(US, RS, EL, EM);
    expectProperFrame(X, US);
    expectAlong(axis(X, 1), 0.5 * (EL + EM) - US);
    EXPECT_NEAR(axis(X, 0).dot(RS - US), 0, kTolerance);
    EXPECT_GT(axis(X, 0).dot(forward()), 0.9);
}

TEST_F(IsbFramesTest, CoincidentOrCollinearLandmarksAreRefusedNamingTheBone) {
    const Vec3 a = inF(0, 0, 0), b = inF(0.1, 0, 0), c = inF(0.2, 0, 0);
    try {
        IsbFrames::calcScapulaFrame(a, b, c);
        ADD_FAILURE() << "collinear scapula landmarks accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("scapula landmarks AA, TS, AI"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(IsbFrames::calcClavicleFrame(a, a, up()), Error);
    EXPECT_THROW(IsbFrames::calcClavicleFrame(a, a + up(), up()), Error);
    EXPECT_THROW(IsbFrames::calcHumerusFrame(a, b, b), Error);
    EXPECT_THROW(IsbFrames::calcThoraxFrame(a, a, a, a), Error);
    EXPECT_THROW(IsbFrames::calcForearmFrame(a, b, c, c), Error);
}

}  // namespace
}  // namespace shellmuscle
