#pragma once
/// @file
/// Which control points of a shell are coupled in its tangent: the block sparsity pattern at the
/// level of control points (3 x 3 blocks), independent of constraints.

#include <shellmuscle/shell/ShellModel.h>

#include <utility>
#include <vector>

namespace shellmuscle {

/// Symmetric graph of control-point pairs (k, l) with a non-zero tangent block: all pairs that
/// share an element plus extra pairs requested by energy terms. Each pair has an index; element
/// pair tables give the index of every (local i, local j) pair of an element, so that assembly is
/// a plain indexed add.
class ShellCouplingGraph {
public:
    ShellCouplingGraph() = default;
    /// @param extraPairs  additional couplings (k, l); (l, k) is added too
    ShellCouplingGraph(const ShellModel& model, const std::vector<std::pair<int, int>>& extraPairs);

    int getNumControlPoints() const { return static_cast<int>(m_rowStart.size()) - 1; }
    int getNumPairs() const { return static_cast<int>(m_columns.size()); }
    /// Index of pair (k, l), or -1 if they are not coupled. O(log(degree)).
    int findPair(int k, int l) const;
    int getPairRow(int p) const { return m_rows[p]; }
    int getPairColumn(int p) const { return m_columns[p]; }
    /// Pair indices of element e: entry i + nE * j is the pair (cp_i, cp_j) of the element's
    /// control points (nE = control points per element).
    const int* getElementPairs(int e) const {
        return m_elementPairs.data() + static_cast<size_t>(e) * m_numElementPairs;
    }

private:
    std::vector<int> m_rowStart, m_columns, m_rows;
    std::vector<int> m_elementPairs;
    int m_numElementPairs = 0;
};

}  // namespace shellmuscle
