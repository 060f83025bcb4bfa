#pragma once
/// @file
/// Intersection, penetration and separation of two posed convex hulls with libccd (GJK, MPR,
/// EPA), e.g. for bone-bone proximity such as humeral head vs acromion.

#include <shellmuscle/bodies/mesh/ConvexHull.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shellmuscle {

/// Options of ConvexProximity.
struct ConvexProximityOptions {
    /// Convergence tolerance of MPR and EPA (m): depths and distances are accurate to about this.
    double tolerance_m = 1e-7;
    /// Iteration limit of GJK, MPR and EPA.
    unsigned long maxIterations = 500;
};

/// Result of a penetration query between hulls A and B, in ground G.
struct ConvexPenetration {
    bool intersecting = false;
    /// Penetration depth (m, >= 0): translating B by depth_m along direction_G separates them.
    double depth_m = 0;
    /// Unit direction in which B must move to separate (roughly from A towards B).
    Eigen::Vector3d direction_G = Eigen::Vector3d::UnitX();
    /// Where a contact force would act (m, in G): midway between A's deepest point along
    /// direction_G and B's deepest point against it.
    Eigen::Vector3d p_GContact = Eigen::Vector3d::Zero();
};

/// Proximity queries between two convex hulls posed in ground by X_GA and X_GB, computed on the
/// hulls' support mappings by libccd. Separation distances of disjoint hulls are found by EPA on
/// hull A grown by a sphere of radius r >= the distance: the grown hull penetrates B by exactly
/// r - distance. Stateless; queries may run concurrently.
class ConvexProximity {
public:
    explicit ConvexProximity(const ConvexProximityOptions& options = {});

    /// Whether the hulls overlap (GJK, ccdGJKIntersect).
    bool calcIntersects(const ConvexHull& a, const Eigen::Isometry3d& X_GA, const ConvexHull& b,
                        const Eigen::Isometry3d& X_GB) const;
    /// Penetration by Minkowski portal refinement (ccdMPRPenetration): fast, and exact for the
    /// direction through both hulls' interior points; elsewhere the depth is an upper bound.
    ConvexPenetration calcPenetrationMpr(const ConvexHull& a, const Eigen::Isometry3d& X_GA,
                                         const ConvexHull& b, const Eigen::Isometry3d& X_GB) const;
    /// Minimum penetration depth by GJK + EPA (ccdGJKPenetration).
    /// @throws shellmuscle::Error if libccd runs out of memory
    ConvexPenetration calcPenetration(const ConvexHull& a, const Eigen::Isometry3d& X_GA,
                                      const ConvexHull& b, const Eigen::Isometry3d& X_GB) const;
    /// Signed distance between the hulls (m): the separation distance (> 0) when disjoint, minus
    /// the minimum penetration depth when they overlap. direction_G, if given, receives the unit
    /// direction in which moving B increases the distance fastest.
    /// @throws shellmuscle::Error if libccd fails
    double calcSignedDistance(const ConvexHull& a, const Eigen::Isometry3d& X_GA,
                              const ConvexHull& b, const Eigen::Isometry3d& X_GB,
                              Eigen::Vector3d* direction_G = nullptr) const;

    const ConvexProximityOptions& getOptions() const { return m_options; }

private:
    ConvexProximityOptions m_options;
};

}  // namespace shellmuscle
