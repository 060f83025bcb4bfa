#include <shellmuscle/Error.h>
#include <shellmuscle/shell/ShellEnergyTerm.h>

namespace shellmuscle {

void ShellTermOutput::addTangent(int k, int l, const Eigen::Matrix3d& K) {
    const int p = m_graph.findPair(k, l);
    if (p < 0)
        throw Error("ShellTermOutput::addTangent: control points " + std::to_string(k) + " and " +
                    std::to_string(l) +
                    " are not coupled in the sparsity pattern; declare the pair in "
                    "ShellEnergyTerm::appendCouplings()");
    m_blocks[p] += K;
}

}  // namespace shellmuscle
