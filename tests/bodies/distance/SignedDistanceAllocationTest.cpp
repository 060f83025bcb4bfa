// The signed-distance queries are called thousands of times per Newton iteration: they must not
// touch the heap. This test counts calls of the global operator new around the queries.

#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/bodies/mesh/MeshPrimitives.h>

#include <gtest/gtest.h>
#include <support/CountingOperatorNew.h>

#include <random>

namespace shellmuscle {
namespace {

TEST(SignedDistanceAllocation, QueriesDoNotAllocate) {
    auto exact = std::make_shared<const MeshSignedDistance>(MeshPrimitives::makeIcosphere(0.02, 3));
    SignedDistanceGridOptions options;
    options.spacing_m = 1e-3;
    options.bandWidth_m = 3e-3;
    const SignedDistanceGrid grid(exact, options);
    options.exactOutsideBand = false;
    const SignedDistanceGrid bounded(exact, options);
    std::vector<Eigen::Vector3d> points;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (int i = 0; i < 2000; ++i)
        points.emplace_back(u(rng), u(rng), u(rng));

    const long before = test::getNumAllocations();
    double sum = 0;
    int hint = -1;
    for (const auto& p : points) {
        sum += exact->findSignedDistance(p).distance_m;
        sum += exact->findSignedDistance(p, hint).distance_m;
        ContactQuery q;
        if (exact->findSignedDistanceWithin(p, 0.01, q))
            sum += q.distance_m;
        sum += grid.findSignedDistance(p).distance_m;
        sum += bounded.findSignedDistance(p).distance_m;
    }
    const long after = test::getNumAllocations();
    EXPECT_EQ(after - before, 0);
    EXPECT_TRUE(std::isfinite(sum));
    // The counter works: an allocation is seen.
    auto* probe = new std::vector<int>(10);
    EXPECT_GT(test::getNumAllocations(), after);
    delete probe;
}

}  // namespace
}  // namespace shellmuscle
