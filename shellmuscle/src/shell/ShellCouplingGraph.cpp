#include <shellmuscle/Error.h>
#include <shellmuscle/shell/ShellCouplingGraph.h>

#include <algorithm>

namespace shellmuscle {

ShellCouplingGraph::ShellCouplingGraph(const ShellModel& model,
                                       const std::vector<std::pair<int, int>>& extraPairs) {
    const int numPoints = model.getNumControlPoints();
    const int nE = model.getNumElementControlPoints();
    std::vector<std::vector<int>> neighbours(numPoints);
    for (int e = 0; e < model.getNumElements(); ++e) {
        const int* cps = model.getElementControlPoints(e);
        for (int i = 0; i < nE; ++i)
            for (int j = 0; j < nE; ++j)
                neighbours[cps[i]].push_back(cps[j]);
    }
    for (const auto& pair : extraPairs) {
        if (pair.first < 0 || pair.first >= numPoints || pair.second < 0 ||
            pair.second >= numPoints)
            throw Error("ShellCouplingGraph: coupling (" + std::to_string(pair.first) + ", " +
                        std::to_string(pair.second) +
                        ") names a control point that does not exist");
        neighbours[pair.first].push_back(pair.second);
        neighbours[pair.second].push_back(pair.first);
    }
    m_rowStart.assign(numPoints + 1, 0);
    for (int k = 0; k < numPoints; ++k) {
        auto& row = neighbours[k];
        std::sort(row.begin(), row.end());
        row.erase(std::unique(row.begin(), row.end()), row.end());
        m_rowStart[k + 1] = m_rowStart[k] + static_cast<int>(row.size());
    }
    m_columns.reserve(m_rowStart.back());
    m_rows.reserve(m_rowStart.back());
    for (int k = 0; k < numPoints; ++k)
        for (int l : neighbours[k]) {
            m_columns.push_back(l);
            m_rows.push_back(k);
        }
    m_numElementPairs = nE * nE;
    m_elementPairs.resize(static_cast<size_t>(model.getNumElements()) * m_numElementPairs);
    for (int e = 0; e < model.getNumElements(); ++e) {
        const int* cps = model.getElementControlPoints(e);
        int* pairs = m_elementPairs.data() + static_cast<size_t>(e) * m_numElementPairs;
        for (int j = 0; j < nE; ++j)
            for (int i = 0; i < nE; ++i)
                pairs[i + nE * j] = findPair(cps[i], cps[j]);
    }
}

int ShellCouplingGraph::findPair(int k, int l) const {
    if (k < 0 || k + 1 >= static_cast<int>(m_rowStart.size()))
        return -1;
    const auto begin = m_columns.begin() + m_rowStart[k];
    const auto end = m_columns.begin() + m_rowStart[k + 1];
    const auto it = std::lower_bound(begin, end, l);
    if (it == end || *it != l)
        return -1;
    return static_cast<int>(it - m_columns.begin());
}

}  // namespace shellmuscle
