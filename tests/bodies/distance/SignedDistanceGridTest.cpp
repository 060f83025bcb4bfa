// SignedDistanceGrid: interpolation error against the exact mesh distance within the band, an
// analytic gradient that matches finite differences and is continuous across cells, exact
// fallback (or a true lower bound) outside the band, the bound for outside points only (the
// contact view of muscle generation), and option checks.

#include "support/MeshTestUtilities.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/OutsideBoundedGridView.h>
#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace shellmuscle {
namespace {

class SphereGrid : public ::testing::Test {
protected:
    static constexpr double kRadius = 0.02;
    static constexpr double kSpacing = 1e-3;
    static constexpr double kBand = 3e-3;
    // Built once for all tests of the fixture (about a second).
    static void SetUpTestSuite() {
        exact =
            std::make_shared<const MeshSignedDistance>(MeshPrimitives::makeIcosphere(kRadius, 5));
        SignedDistanceGridOptions options;
        options.spacing_m = kSpacing;
        options.bandWidth_m = kBand;
        options.numThreads = 2;
        grid = std::make_unique<SignedDistanceGrid>(exact, options);
    }
    static void TearDownTestSuite() {
        grid.reset();
        exact.reset();
    }
    // A point at signed distance ~d from the analytic sphere in a random direction.
    static Eigen::Vector3d pointAt(std::mt19937& rng, double d) {
        std::normal_distribution<double> g(0, 1);
        return (kRadius + d) * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    }
    static std::shared_ptr<const MeshSignedDistance> exact;
    static std::unique_ptr<SignedDistanceGrid> grid;
};

std::shared_ptr<const MeshSignedDistance> SphereGrid::exact;
std::unique_ptr<SignedDistanceGrid> SphereGrid::grid;

TEST_F(SphereGrid, InterpolationErrorWithinTwoPercentOfSpacing) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> depth(-kBand, kBand);
    double worst = 0, worstNormal = 0;
    for (int i = 0; i < 20000; ++i) {
        const Eigen::Vector3d p = pointAt(rng, depth(rng));
        ASSERT_TRUE(grid->isInterpolated(p));
        const ContactQuery g = grid->findSignedDistance(p);
        const ContactQuery e = exact->findSignedDistance(p);
        worst = std::max(worst, std::abs(g.distance_m - e.distance_m));
        worstNormal = std::max(worstNormal, (g.n_B - e.n_B).norm());
        ASSERT_NEAR(g.n_B.norm(), 1.0, 1e-12);
        ASSERT_LE((g.p_BClosest - (p - g.distance_m * g.n_B)).norm(), 1e-15);
    }
    RecordProperty("max_error_over_spacing", std::to_string(worst / kSpacing));
    EXPECT_LE(worst, 0.02 * kSpacing);
    EXPECT_LE(worstNormal, 0.05);  // rad; the exact normal itself jumps between facets
}

TEST_F(SphereGrid, GradientMatchesFiniteDifferencesAndIsContinuous) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> depth(-0.8 * kBand, 0.8 * kBand);
    const double h = 1e-7;
    for (int i = 0; i < 300; ++i) {
        const Eigen::Vector3d p = pointAt(rng, depth(rng));
        Eigen::Vector3d gradient;
        for (int a = 0; a < 3; ++a) {
            Eigen::Vector3d e = Eigen::Vector3d::Zero();
            e[a] = h;
            gradient[a] = (grid->findSignedDistance(p + e).distance_m -
                           grid->findSignedDistance(p - e).distance_m) /
                          (2 * h);
        }
        // n is the normalised analytic gradient; its length is 1 up to interpolation error.
        const Eigen::Vector3d n = grid->findSignedDistance(p).n_B;
        EXPECT_LE((gradient.normalized() - n).norm(), 1e-6) << "at " << p.transpose();
        EXPECT_NEAR(gradient.norm(), 1.0, 0.02);
    }
    // C1 across a cell face: approach a node plane from both sides.
    const Eigen::Vector3d onSurface(kRadius, 0.0003, 0.0004);
    for (int a = 0; a < 3; ++a) {
        // Find the node plane nearest to onSurface along axis a and straddle it.
        Eigen::Vector3d below = onSurface, above = onSurface;
        const double step = 1e-9;
        const double x = onSurface[a];
        // Node planes are at origin + k h, and the grid origin is box.min - (band + 2 h).
        const double gridOrigin = exact->getBoundingBox_B().min()[a] - (kBand + 2 * kSpacing);
        const double plane = gridOrigin + std::round((x - gridOrigin) / kSpacing) * kSpacing;
        below[a] = plane - step;
        above[a] = plane + step;
        const ContactQuery qb = grid->findSignedDistance(below);
        const ContactQuery qa = grid->findSignedDistance(above);
        EXPECT_NEAR(qb.distance_m, qa.distance_m, 4 * step);
        EXPECT_LE((qb.n_B - qa.n_B).norm(), 1e-6) << "axis " << a;
    }
}

TEST_F(SphereGrid, ExactOutsideTheBand) {
    std::mt19937 rng(3);
    for (int i = 0; i < 200; ++i) {
        for (double d : {-0.015, 0.02, 0.1}) {
            const Eigen::Vector3d p = pointAt(rng, d);
            const ContactQuery g = grid->findSignedDistance(p);
            if (grid->isInterpolated(p))
                continue;  // an allocated block reaching beyond the band
            EXPECT_EQ(g.distance_m, exact->findSignedDistance(p).distance_m);
        }
    }
    EXPECT_GT(grid->getExactBand_m(), 1e100);
}

TEST_F(SphereGrid, BoundOutsideTheBand) {
    SignedDistanceGridOptions options;
    options.spacing_m = kSpacing;
    options.bandWidth_m = kBand;
    options.exactOutsideBand = false;
    options.cellTolerance_h = 0;  // not what this test is about; halves the build
    const SignedDistanceGrid bounded(exact, options);
    EXPECT_EQ(bounded.getExactBand_m(), kBand);
    std::mt19937 rng(4);
    int outside = 0;
    for (int i = 0; i < 2000; ++i) {
        const Eigen::Vector3d p =
            pointAt(rng, std::uniform_real_distribution<double>(-kRadius, 0.1)(rng));
        const ContactQuery g = bounded.findSignedDistance(p);
        const double d = exact->findSignedDistance(p).distance_m;
        if (bounded.isInterpolated(p)) {
            EXPECT_NEAR(g.distance_m, d, 0.02 * kSpacing);
            continue;
        }
        ++outside;
        // Same sign, |bound| <= |d|, and beyond the band.
        EXPECT_GT(g.distance_m * d, 0);
        EXPECT_LE(std::abs(g.distance_m), std::abs(d) + 1e-12);
        EXPECT_GE(std::abs(g.distance_m), kBand - 1e-9);
        EXPECT_NEAR(g.n_B.norm(), 1.0, 1e-9);
    }
    EXPECT_GT(outside, 500);
}

TEST_F(SphereGrid, BoundOnlyOutsideForContact) {
    // The exact-fallback grid queried with findSignedDistanceBoundedOutside, directly and through
    // OutsideBoundedGridView: every point inside or within the band gets exactly the answer of
    // findSignedDistance; points outside beyond the band get a lower bound >= the band.
    const OutsideBoundedGridView view(std::shared_ptr<const SignedDistanceGrid>(
        grid.get(), [](const SignedDistanceGrid*) {}));  // the fixture owns the grid
    EXPECT_EQ(view.getExactBand_m(), kBand);
    std::mt19937 rng(6);
    int bounded = 0, exactInside = 0;
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector3d p =
            pointAt(rng, std::uniform_real_distribution<double>(-kRadius, 0.1)(rng));
        const ContactQuery full = grid->findSignedDistance(p);
        const ContactQuery q = view.findSignedDistance(p);
        const ContactQuery direct = grid->findSignedDistanceBoundedOutside(p);
        EXPECT_EQ(q.distance_m, direct.distance_m);
        if (full.distance_m <= kBand) {
            // bit for bit: distance, normal, gradient norm and closest point
            EXPECT_EQ(q.distance_m, full.distance_m);
            EXPECT_EQ(q.n_B, full.n_B);
            EXPECT_EQ(q.gradientNorm, full.gradientNorm);
            EXPECT_EQ(q.p_BClosest, full.p_BClosest);
            exactInside += full.distance_m < -kBand ? 1 : 0;
            continue;
        }
        bounded += q.distance_m < full.distance_m ? 1 : 0;
        EXPECT_GE(q.distance_m, kBand - 1e-9);
        EXPECT_LE(q.distance_m, full.distance_m + 1e-12);
        EXPECT_NEAR(q.n_B.norm(), 1.0, 1e-9);
    }
    EXPECT_GT(bounded, 500);      // the bound is in use far outside
    EXPECT_GT(exactInside, 300);  // and deep inside the answers stay exact (about 425)
}

TEST_F(SphereGrid, AnyFinitePointAndNoOtherIsAQuery) {
    // Far points, exact and bounded, by every query: positive, the bounded one a lower bound;
    // a non-finite point is an Error.
    SignedDistanceGridOptions options;
    options.spacing_m = kSpacing;
    options.bandWidth_m = kBand;
    options.exactOutsideBand = false;
    options.cellTolerance_h = 0;
    const SignedDistanceGrid bounded(exact, options);
    for (const double far : {1.0, 1e100, 1e200, 1e300}) {
        const Eigen::Vector3d p = far * Eigen::Vector3d(0.3, -1, 0.5);
        const double d = exact->findSignedDistance(p).distance_m;
        EXPECT_GT(d, 0);
        EXPECT_EQ(grid->findSignedDistance(p).distance_m, d);
        for (const ContactQuery& q :
             {bounded.findSignedDistance(p), grid->findSignedDistanceBoundedOutside(p)}) {
            EXPECT_GT(q.distance_m, 0) << "at " << p.transpose();
            EXPECT_LE(q.distance_m, d) << "at " << p.transpose();
            EXPECT_NEAR(q.n_B.norm(), 1.0, 1e-12);
        }
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(0, inf, 0)}) {
        EXPECT_THROW(grid->findSignedDistance(p), Error);
        EXPECT_THROW(grid->findSignedDistanceBoundedOutside(p), Error);
        EXPECT_THROW(bounded.findSignedDistance(p), Error);
        EXPECT_FALSE(grid->isInterpolated(p));
    }
}

TEST(OutsideBoundedGridView, RejectsANullGrid) {
    EXPECT_THROW(OutsideBoundedGridView(nullptr), Error);
}

TEST_F(SphereGrid, UsesOnlyBlocksNearTheSurface) {
    EXPECT_LT(grid->getNumActiveBlocks(), grid->getNumBlocks());
    EXPECT_GT(grid->getNumActiveBlocks(), 0);
    // The centre of the sphere is 20 mm deep: far outside the 4 mm band.
    EXPECT_FALSE(grid->isInterpolated(Eigen::Vector3d::Zero()));
    EXPECT_GT(grid->calcMemoryBytes(), 0u);
}

TEST(SignedDistanceGrid, BoxErrorAwayFromEdgesAndNearThem) {
    // The box's distance is smooth away from its edges; near edges its second derivative jumps
    // (and inside its gradient does), which cubic interpolation rounds off. Record both.
    const Eigen::Vector3d half(0.02, 0.015, 0.01);
    const double h = 1e-3;
    SignedDistanceGridOptions options;
    options.spacing_m = h;
    options.bandWidth_m = 3e-3;
    const SignedDistanceGrid grid(MeshPrimitives::makeBox(half, 2), options);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    double worstSmooth = 0, worstAll = 0;
    for (int i = 0; i < 20000; ++i) {
        const Eigen::Vector3d p = (half + Eigen::Vector3d::Constant(3e-3))
                                      .cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
        const double d = meshtest::boxSignedDistance(p, half);
        if (std::abs(d) > 3e-3)
            continue;
        const double error = std::abs(grid.findSignedDistance(p).distance_m - d);
        worstAll = std::max(worstAll, error);
        // Distance of p from the nearest non-smooth set of the box distance: the planes through
        // the edges (outside) and the bisector planes (inside) are all within the slabs where
        // two coordinates are within 2 h + |d| of the box's extent.
        const Eigen::Vector3d q = (p.cwiseAbs() - half).cwiseAbs();
        int nearFaces = 0;
        for (int a = 0; a < 3; ++a)
            nearFaces += q[a] < 2 * h + std::abs(d) + 2 * h;
        if (nearFaces <= 1)
            worstSmooth = std::max(worstSmooth, error);
    }
    RecordProperty("box_smooth_error_over_spacing", std::to_string(worstSmooth / h));
    RecordProperty("box_all_error_over_spacing", std::to_string(worstAll / h));
    // Away from edges the distance is linear: the cubics reproduce it.
    EXPECT_LE(worstSmooth, 1e-6 * h);
    // Inside, across the bisector plane of a 90-degree edge the gradient jumps by sqrt(2);
    // interpolating a kink of slope jump J on a grid of spacing h errs by up to about J h / 4
    // (the linear-interpolation error of |x| at mid-cell).
    EXPECT_LE(worstAll, std::sqrt(2.0) / 4 * h);
}

TEST_F(SphereGrid, SmoothSurfacePassesTheCellCheck) {
    // The default check (0.1 h) finds nothing to fall back on for a sphere finely meshed
    // relative to h, and neither does a 10x stricter one.
    EXPECT_GT(grid->getNumCheckedCells(), 10000);
    EXPECT_EQ(grid->getNumInaccurateCells(), 0);
    SignedDistanceGridOptions options;
    options.spacing_m = kSpacing;
    options.bandWidth_m = kBand;
    options.cellTolerance_h = 0.01;
    EXPECT_EQ(SignedDistanceGrid(exact, options).getNumInaccurateCells(), 0);
}

TEST(SignedDistanceGrid, CellCheckSendsSharpFeaturesToTheExactQuery) {
    // A 1.6 mm plate on a 1 mm grid: its edges and thin interior cannot be interpolated well.
    auto exact = std::make_shared<const MeshSignedDistance>(
        MeshPrimitives::makeBox(Eigen::Vector3d(0.02, 0.02, 0.0008), 4));
    SignedDistanceGridOptions options;
    options.spacing_m = 1e-3;
    options.bandWidth_m = 3e-3;
    options.cellTolerance_h = 0;
    const SignedDistanceGrid unchecked(exact, options);
    options.cellTolerance_h = 0.1;
    const SignedDistanceGrid checked(exact, options);
    EXPECT_EQ(unchecked.getNumCheckedCells(), 0);
    EXPECT_GT(checked.getNumInaccurateCells(), 0);
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-0.023, 0.023);
    double worstUnchecked = 0, worstChecked = 0;
    int fallbacks = 0;
    for (int n = 0; n < 20000;) {
        const Eigen::Vector3d p(u(rng), u(rng), u(rng));
        const double d = exact->findSignedDistance(p).distance_m;
        if (std::abs(d) > 3e-3)
            continue;
        ++n;
        EXPECT_TRUE(unchecked.isInterpolated(p));
        const double e = checked.findSignedDistance(p).distance_m;
        if (!checked.isInterpolated(p)) {
            ++fallbacks;
            EXPECT_EQ(e, d);  // answered by the exact query
        }
        worstChecked = std::max(worstChecked, std::abs(e - d));
        worstUnchecked =
            std::max(worstUnchecked, std::abs(unchecked.findSignedDistance(p).distance_m - d));
    }
    RecordProperty("plate_error_unchecked_over_h", std::to_string(worstUnchecked / 1e-3));
    RecordProperty("plate_error_checked_over_h", std::to_string(worstChecked / 1e-3));
    EXPECT_GT(fallbacks, 0);
    EXPECT_LT(worstChecked, worstUnchecked);
}

TEST(SignedDistanceGrid, RejectsBadOptions) {
    const TriangleMesh sphere = MeshPrimitives::makeIcosphere(0.02, 2);
    SignedDistanceGridOptions options;
    options.spacing_m = 0;
    EXPECT_THROW(SignedDistanceGrid(sphere, options), Error);
    options.spacing_m = 1e-3;
    options.bandWidth_m = 0.5e-3;
    EXPECT_THROW(SignedDistanceGrid(sphere, options), Error);
    options.bandWidth_m = 2e-3;
    EXPECT_NO_THROW(SignedDistanceGrid(sphere, options));
    EXPECT_THROW(SignedDistanceGrid(std::shared_ptr<const MeshSignedDistance>(), options), Error);
}

}  // namespace
}  // namespace shellmuscle
