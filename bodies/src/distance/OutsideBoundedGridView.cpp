#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/OutsideBoundedGridView.h>

namespace shellmuscle {

OutsideBoundedGridView::OutsideBoundedGridView(std::shared_ptr<const SignedDistanceGrid> grid)
    : m_grid(std::move(grid)) {
    if (!m_grid)
        throw Error("OutsideBoundedGridView: the grid is null");
}

ContactQuery OutsideBoundedGridView::findSignedDistance(const Eigen::Vector3d& p_BQ) const {
    return m_grid->findSignedDistanceBoundedOutside(p_BQ);
}

double OutsideBoundedGridView::getExactBand_m() const {
    return m_grid->getBandWidth_m();
}

}  // namespace shellmuscle
