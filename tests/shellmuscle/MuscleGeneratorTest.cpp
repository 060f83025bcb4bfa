#include <shellmuscle/Error.h>
#include <shellmuscle/MuscleGenerator.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace shellmuscle;

namespace {

constexpr double kAttachmentTolerance_m = 1e-4;
constexpr double kPenetrationTolerance_m = 5e-4;

// An analytic sphere as a bone.
class SphereSurface : public ContactSurface {
public:
    SphereSurface(Eigen::Vector3d centre, double radius) : m_c(centre), m_r(radius) {}
    ContactQuery findSignedDistance(const Eigen::Vector3d& p) const override {
        ContactQuery q;
        const Eigen::Vector3d d = p - m_c;
        const double r = d.norm();
        q.n_B = r > 0 ? Eigen::Vector3d(d / r) : Eigen::Vector3d::UnitX();
        q.distance_m = r - m_r;
        q.p_BClosest = m_c + m_r * q.n_B;
        return q;
    }

private:
    Eigen::Vector3d m_c;
    double m_r;
};

constexpr double kRadius = 0.024;

// An arc of the sphere at longitude alpha around z, latitudes in [-beta, beta].
Eigen::Matrix3Xd makeArc(double alpha, double beta, int count) {
    Eigen::Matrix3Xd p(3, count);
    for (int k = 0; k < count; ++k) {
        const double b = -beta + 2 * beta * k / (count - 1);
        p.col(k) = kRadius * Eigen::Vector3d(std::cos(alpha) * std::cos(b),
                                             std::sin(alpha) * std::cos(b), std::sin(b));
    }
    return p;
}

MuscleGenerator makeGenerator(MuscleGeneratorOptions options = {}) {
    MuscleGeneratorBone head{"head",
                             std::make_shared<SphereSurface>(Eigen::Vector3d::Zero(), kRadius),
                             Eigen::Isometry3d::Identity()};
    return MuscleGenerator({head}, options);
}

MuscleSegmentDefinition makeWrap() {
    MuscleSegmentDefinition def;
    def.name = "wrap";
    def.origin = {"head", makeArc(-1.75, 0.3, 5)};
    def.insertion = {"head", makeArc(1.75, 0.3, 5)};
    def.shape = MuscleShape::BroadToBroad;
    return def;
}

}  // namespace

TEST(MuscleGenerator, ResamplesPolylineByArcLength) {
    Eigen::Matrix3Xd line(3, 3);
    line << 0, 1, 3, 0, 0, 0, 0, 0, 0;
    const Eigen::Matrix3Xd r = MuscleGenerator::resamplePolyline(line, 4);
    ASSERT_EQ(r.cols(), 4);
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(r(0, k), k * 1.0, 1e-14);
    EXPECT_THROW(MuscleGenerator::resamplePolyline(Eigen::Matrix3Xd(3, 0), 3), Error);
    EXPECT_NEAR(MuscleGenerator::calcDistanceToPolyline(Eigen::Vector3d(2, 1, 0), line), 1.0,
                1e-14);
}

TEST(MuscleGenerator, RejectsBadInput) {
    const MuscleGenerator generator = makeGenerator();
    MuscleSegmentDefinition def = makeWrap();
    def.origin.bone = "nowhere";
    EXPECT_THROW(generator.generate(def), Error);
    def = makeWrap();
    def.insertion.p_B_m.resize(3, 0);
    EXPECT_THROW(generator.generate(def), Error);
    def = makeWrap();
    def.origin.p_B_m(0, 0) = std::nan("");
    EXPECT_THROW(generator.generate(def), Error);
}

TEST(MuscleGenerator, WrapsASphereWithoutPenetration) {
    const MuscleGenerator generator = makeGenerator();
    const MuscleSegmentDefinition def = makeWrap();
    const GeneratedMuscle m = generator.generate(def);
    const BSplineSurface& s = *m.restSurface;
    const SphereSurface sphere(Eigen::Vector3d::Zero(), kRadius);

    // the straight line between the attachment centres passes through the sphere
    const Eigen::Vector3d mid = 0.5 * (def.origin.p_B_m.col(2) + def.insertion.p_B_m.col(2));
    EXPECT_LT(sphere.findSignedDistance(mid).distance_m, -0.01);

    double minDistance = 1e300, minJacobian = 1e300, maxEdgeError = 0;
    const int n = 60;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const SurfaceDerivatives d = s.evaluateDerivatives(double(i) / n, double(j) / n);
            minDistance = std::min(minDistance, sphere.findSignedDistance(d.x).distance_m);
            // orientation: normal away from the sphere, so the Jacobian sign is meaningful
            minJacobian = std::min(minJacobian, d.xu.cross(d.xv).dot(d.x.normalized()));
        }
    for (int j = 0; j <= n; ++j) {
        maxEdgeError = std::max(maxEdgeError, MuscleGenerator::calcDistanceToPolyline(
                                                  s.evaluate(0.0, double(j) / n), m.originCurve_G));
        maxEdgeError =
            std::max(maxEdgeError, MuscleGenerator::calcDistanceToPolyline(
                                       s.evaluate(1.0, double(j) / n), m.insertionCurve_G));
    }
    EXPECT_GT(minDistance, -kPenetrationTolerance_m);
    EXPECT_LT(minDistance, 2e-3) << "the sheet should rest on the sphere";
    EXPECT_GT(minJacobian, 0.0);
    EXPECT_LT(maxEdgeError, kAttachmentTolerance_m);
    // the attachment curves lie on the sphere
    for (int k = 0; k < m.originCurve_G.cols(); ++k)
        EXPECT_NEAR(m.originCurve_G.col(k).norm(), kRadius, 1e-9);
    // settled: shorter than the inflated sheet would be, longer than the chord
    const double chord = (def.origin.p_B_m.col(2) - def.insertion.p_B_m.col(2)).norm();
    const double fibre = m.restFibreLength_m[m.restFibreLength_m.size() / 2];
    EXPECT_GT(fibre, chord);
    EXPECT_GT(m.inflationIterations, 0);
    EXPECT_GT(m.releaseIterations, 0);
    // a stable sheet takes the full inflation pressure and releases all of it
    EXPECT_EQ(m.inflatedLoadFactor, 1.0);
    EXPECT_EQ(m.releasedLoadFactor, 0.0);
    std::printf(
        "wrap: fibre %.2f mm (chord %.2f, arc %.2f), min distance %.3f mm, edge error %.2e m,"
        " iterations %d + %d, %.3f s\n",
        1e3 * fibre, 1e3 * chord, 1e3 * kRadius * 2 * (M_PI - 1.75), 1e3 * minDistance,
        maxEdgeError, m.inflationIterations, m.releaseIterations, m.totalTime_s);
}

TEST(MuscleGenerator, IsDeterministic) {
    const MuscleGenerator generator = makeGenerator();
    const GeneratedMuscle a = generator.generate(makeWrap());
    const GeneratedMuscle b = generator.generate(makeWrap());
    EXPECT_EQ((a.restSurface->getControlPoints() - b.restSurface->getControlPoints())
                  .cwiseAbs()
                  .maxCoeff(),
              0.0);
}

TEST(MuscleGenerator, SpreadsASinglePointAttachment) {
    const MuscleGenerator generator = makeGenerator();
    MuscleSegmentDefinition def = makeWrap();
    def.insertion.p_B_m = makeArc(1.75, 0.0, 2).leftCols<1>();
    def.shape = MuscleShape::BroadToNarrow;
    const GeneratedMuscle m = generator.generate(def);
    const double width =
        (m.insertionCurve_G.leftCols<1>() - m.insertionCurve_G.rightCols<1>()).norm();
    EXPECT_NEAR(width, generator.getOptions().narrowWidth_m, 2e-4);
    for (int k = 0; k < m.insertionCurve_G.cols(); ++k)
        EXPECT_NEAR(m.insertionCurve_G.col(k).norm(), kRadius, 1e-9);
}
