#pragma once
/// @file
/// A signed-distance grid seen by a contact solve: points far outside the bone get a cheap
/// bound instead of an exact mesh search (SignedDistanceGrid::findSignedDistanceBoundedOutside).

#include <shellmuscle/bodies/distance/SignedDistanceGrid.h>
#include <shellmuscle/contact/ContactSurface.h>

#include <memory>

namespace shellmuscle {

/// The same grid as `grid`, queried with findSignedDistanceBoundedOutside: inside the bone and
/// within the grid's band the answers are those of grid.findSignedDistance; outside beyond the
/// band the distance is a lower bound (>= the band width) with an approximate normal. A penalty
/// contact whose gap and shift stay below the band therefore gives the same energy, forces and
/// tangent through this view as through the grid, without the mesh searches for the points of a
/// sheet lifted off the bone (the generator's inflation: most of the time of a generated muscle
/// went to them). Not for measuring distances: use the grid or its exact query for that.
class OutsideBoundedGridView : public ContactSurface {
public:
    /// @throws shellmuscle::Error if `grid` is null
    explicit OutsideBoundedGridView(std::shared_ptr<const SignedDistanceGrid> grid);

    ContactQuery findSignedDistance(const Eigen::Vector3d& p_BQ) const override;
    /// The grid's band width (m): beyond it, outside points get a bound.
    double getExactBand_m() const override;
    double getHessianStep_m() const override { return m_grid->getHessianStep_m(); }

    const SignedDistanceGrid& getGrid() const { return *m_grid; }

private:
    std::shared_ptr<const SignedDistanceGrid> m_grid;
};

}  // namespace shellmuscle
