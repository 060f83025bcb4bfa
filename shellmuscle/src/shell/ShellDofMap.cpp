#include <shellmuscle/Error.h>
#include <shellmuscle/shell/ShellDofMap.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numeric>
#include <string>

namespace shellmuscle {

ShellDofMap::ShellDofMap(const ShellModel& model) : m_reference(model.getReferenceControlPoints()) {
    const int n = getNumControlPoints();
    m_frames.assign(n, Eigen::Matrix3d::Identity());
    m_rotated.assign(n, 0);
    m_fixed.assign(3 * n, 0);
    m_prescribed.assign(3 * n, 0.0);
    m_hasPrescribed.assign(3 * n, 0);
    m_parent.resize(3 * n);
    std::iota(m_parent.begin(), m_parent.end(), 0);
}

void ShellDofMap::checkPoint(int k, const char* where) const {
    if (k < 0 || k >= getNumControlPoints())
        throw Error(std::string("ShellDofMap::") + where + ": control point " + std::to_string(k) +
                    " does not exist (the shell has " + std::to_string(getNumControlPoints()) +
                    ")");
}

void ShellDofMap::checkComponent(int c, const char* where) const {
    if (c < 0 || c > 2)
        throw Error(std::string("ShellDofMap::") + where + ": component " + std::to_string(c) +
                    " must be 0, 1 or 2");
}

void ShellDofMap::setFrame(int k, const Eigen::Matrix3d& R_GL) {
    checkPoint(k, "setFrame");
    const double orthoError = (R_GL.transpose() * R_GL - Eigen::Matrix3d::Identity()).norm();
    if (!(orthoError < 1e-9) || !(R_GL.determinant() > 0))
        throw Error("ShellDofMap::setFrame: the frame of control point " + std::to_string(k) +
                    " is not a rotation matrix");
    const bool identity = (R_GL - Eigen::Matrix3d::Identity()).norm() < 1e-14;
    const bool changed = (R_GL - m_frames[k]).norm() > 0;
    m_frames[k] = identity ? Eigen::Matrix3d::Identity() : R_GL;
    m_rotated[k] = identity ? 0 : 1;
    if (changed) {
        m_dirty = true;
        ++m_topologyRevision;
    }
}

void ShellDofMap::fix(int k, int c) {
    checkPoint(k, "fix");
    checkComponent(c, "fix");
    if (!m_fixed[slot(k, c)]) {
        m_fixed[slot(k, c)] = 1;
        m_dirty = true;
        ++m_topologyRevision;
    }
}

void ShellDofMap::fix(int k) {
    for (int c = 0; c < 3; ++c)
        fix(k, c);
}

void ShellDofMap::setPrescribedDisplacement(int k, int c, double displacement_m) {
    checkPoint(k, "setPrescribedDisplacement");
    checkComponent(c, "setPrescribedDisplacement");
    if (!std::isfinite(displacement_m))
        throw Error("ShellDofMap::setPrescribedDisplacement: displacement of control point " +
                    std::to_string(k) + " is not finite");
    fix(k, c);
    const int s = slot(k, c);
    m_prescribed[s] = displacement_m;
    m_hasPrescribed[s] = 1;
    if (!m_dirty)
        m_fixedValues[-m_code[s] - 1] = displacement_m;
}

void ShellDofMap::setPrescribedPosition(int k, const Eigen::Vector3d& p_G) {
    checkPoint(k, "setPrescribedPosition");
    const Eigen::Vector3d u = m_frames[k].transpose() * (p_G - m_reference.col(k));
    for (int c = 0; c < 3; ++c)
        setPrescribedDisplacement(k, c, u[c]);
}

int ShellDofMap::findRoot(int s) const {
    while (m_parent[s] != s) {
        m_parent[s] = m_parent[m_parent[s]];
        s = m_parent[s];
    }
    return s;
}

void ShellDofMap::unite(int a, int b) {
    const int ra = findRoot(a), rb = findRoot(b);
    if (ra == rb)
        return;
    // The smaller slot becomes the root, so numbering follows the control points.
    if (ra < rb)
        m_parent[rb] = ra;
    else
        m_parent[ra] = rb;
    m_dirty = true;
    ++m_topologyRevision;
}

void ShellDofMap::tie(int kA, int kB) {
    for (int c = 0; c < 3; ++c)
        tieComponent(kA, c, kB, c);
}

void ShellDofMap::tieComponent(int kA, int cA, int kB, int cB) {
    checkPoint(kA, "tieComponent");
    checkPoint(kB, "tieComponent");
    checkComponent(cA, "tieComponent");
    checkComponent(cB, "tieComponent");
    unite(slot(kA, cA), slot(kB, cB));
}

void ShellDofMap::clampEdge(const ShellModel& model, ShellEdge edge) {
    for (int row = 0; row < 2; ++row)
        for (int k : model.getEdgeControlPoints(edge, row))
            fix(k);
}

void ShellDofMap::fixEdge(const ShellModel& model, ShellEdge edge,
                          const std::array<bool, 3>& components, int numRows) {
    for (int row = 0; row < numRows; ++row)
        for (int k : model.getEdgeControlPoints(edge, row)) {
            if (hasRotatedFrame(k))
                throw Error("ShellDofMap::fixEdge: control point " + std::to_string(k) +
                            " has a rotated frame; fix its local components with fix()");
            for (int c = 0; c < 3; ++c)
                if (components[c])
                    fix(k, c);
        }
}

void ShellDofMap::applySymmetryPlane(const ShellModel& model, ShellEdge edge,
                                     const Eigen::Vector3d& normal_G, bool bending) {
    const double length = normal_G.norm();
    if (!(length > 0) || !std::isfinite(length))
        throw Error("ShellDofMap::applySymmetryPlane: the plane normal must be a non-zero vector");
    const Eigen::Vector3d n = normal_G / length;
    // Axis-aligned planes keep the identity frame and use the matching component.
    int axis = -1;
    for (int c = 0; c < 3; ++c)
        if (std::abs(std::abs(n[c]) - 1.0) < 1e-14)
            axis = c;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    if (axis < 0) {
        R.col(0) = n;
        R.col(1) = n.unitOrthogonal();
        R.col(2) = n.cross(R.col(1));
        axis = 0;
    }
    const std::vector<int> row0 = model.getEdgeControlPoints(edge, 0);
    const std::vector<int> row1 = model.getEdgeControlPoints(edge, 1);
    const int numRows = bending ? 2 : 1;
    const bool rotated = (R - Eigen::Matrix3d::Identity()).norm() > 0;
    for (int r = 0; r < numRows; ++r)
        for (int k : (r == 0 ? row0 : row1)) {
            if (hasRotatedFrame(k) && (m_frames[k] - R).norm() > 1e-12)
                throw Error("ShellDofMap::applySymmetryPlane: control point " + std::to_string(k) +
                            " already has a different rotated frame (two symmetry planes that "
                            "are not axis-aligned meet there); set its frame and constraints "
                            "by hand");
            if (rotated)
                setFrame(k, R);
        }
    for (int k : row0)
        fix(k, axis);
    if (bending)
        for (size_t i = 0; i < row0.size(); ++i)
            for (int c = 0; c < 3; ++c)
                if (c != axis)
                    tieComponent(row0[i], c, row1[i], c);
}

void ShellDofMap::tieEdge(const ShellModel& model, ShellEdge edge) {
    const std::vector<int> row = model.getEdgeControlPoints(edge, 0);
    for (size_t i = 1; i < row.size(); ++i)
        tie(row[0], row[i]);
}

void ShellDofMap::resolve() const {
    if (!m_dirty)
        return;
    const int numSlots = 3 * getNumControlPoints();
    // Tied slots must move along the same axis.
    for (int s = 0; s < numSlots; ++s) {
        const int r = findRoot(s);
        if (r == s)
            continue;
        const Eigen::Vector3d axisS = m_frames[s / 3].col(s % 3);
        const Eigen::Vector3d axisR = m_frames[r / 3].col(r % 3);
        if ((axisS - axisR).norm() > 1e-9)
            throw Error("ShellDofMap: component " + std::to_string(s % 3) + " of control point " +
                        std::to_string(s / 3) + " is tied to component " + std::to_string(r % 3) +
                        " of control point " + std::to_string(r / 3) +
                        ", but their local axes differ");
    }
    // A group is fixed if any of its slots is; its value is the first prescribed one.
    std::vector<char> rootFixed(numSlots, 0);
    std::vector<int> rootValueSlot(numSlots, -1);
    for (int s = 0; s < numSlots; ++s) {
        const int r = findRoot(s);
        if (m_fixed[s])
            rootFixed[r] = 1;
        if (m_hasPrescribed[s] && rootValueSlot[r] < 0)
            rootValueSlot[r] = s;
    }
    m_code.assign(numSlots, 0);
    std::vector<int> rootCode(numSlots, 0);
    int numFree = 0, numFixed = 0;
    std::vector<double> values;
    for (int s = 0; s < numSlots; ++s) {
        if (findRoot(s) != s)
            continue;
        if (rootFixed[s]) {
            rootCode[s] = -(numFixed + 1);
            values.push_back(rootValueSlot[s] >= 0 ? m_prescribed[rootValueSlot[s]] : 0.0);
            ++numFixed;
        } else {
            rootCode[s] = numFree++;
        }
    }
    for (int s = 0; s < numSlots; ++s)
        m_code[s] = rootCode[findRoot(s)];
    m_numFree = numFree;
    m_fixedValues = Eigen::Map<const Eigen::VectorXd>(values.data(), numFixed);
    m_dirty = false;
}

int ShellDofMap::getNumFreeDofs() const {
    resolve();
    return m_numFree;
}

int ShellDofMap::getNumFixedValues() const {
    resolve();
    return static_cast<int>(m_fixedValues.size());
}

int ShellDofMap::getDof(int k, int c) const {
    resolve();
    const int code = m_code[slot(k, c)];
    return code >= 0 ? code : -1;
}

int ShellDofMap::getFixedIndex(int k, int c) const {
    resolve();
    const int code = m_code[slot(k, c)];
    return code < 0 ? -code - 1 : -1;
}

const Eigen::VectorXd& ShellDofMap::getPrescribedValues() const {
    resolve();
    return m_fixedValues;
}

void ShellDofMap::calcPositions(const Eigen::VectorXd& q, const Eigen::VectorXd& fixedValues,
                                Eigen::Matrix3Xd& x) const {
    resolve();
    const int n = getNumControlPoints();
    x.resize(3, n);
    for (int k = 0; k < n; ++k) {
        Eigen::Vector3d u;
        for (int c = 0; c < 3; ++c) {
            const int code = m_code[slot(k, c)];
            u[c] = code >= 0 ? q[code] : fixedValues[-code - 1];
        }
        x.col(k) = m_reference.col(k) + (m_rotated[k] ? Eigen::Vector3d(m_frames[k] * u) : u);
    }
}

void ShellDofMap::calcDisplacements(const Eigen::Matrix3Xd& x, Eigen::VectorXd& q,
                                    Eigen::VectorXd& fixedValues) const {
    resolve();
    q.setZero(m_numFree);
    fixedValues.setZero(m_fixedValues.size());
    std::vector<char> seen(m_numFree + m_fixedValues.size(), 0);
    for (int k = 0; k < getNumControlPoints(); ++k) {
        const Eigen::Vector3d d = x.col(k) - m_reference.col(k);
        const Eigen::Vector3d u = m_rotated[k] ? Eigen::Vector3d(m_frames[k].transpose() * d) : d;
        for (int c = 0; c < 3; ++c) {
            const int code = m_code[slot(k, c)];
            const int index = code >= 0 ? code : m_numFree + (-code - 1);
            if (seen[index])
                continue;
            seen[index] = 1;
            if (code >= 0)
                q[code] = u[c];
            else
                fixedValues[-code - 1] = u[c];
        }
    }
}

void ShellDofMap::addIncrement(const Eigen::VectorXd& dq, double alpha, Eigen::Matrix3Xd& x) const {
    resolve();
    for (int k = 0; k < getNumControlPoints(); ++k) {
        Eigen::Vector3d du = Eigen::Vector3d::Zero();
        for (int c = 0; c < 3; ++c) {
            const int code = m_code[slot(k, c)];
            if (code >= 0)
                du[c] = alpha * dq[code];
        }
        x.col(k) += m_rotated[k] ? Eigen::Vector3d(m_frames[k] * du) : du;
    }
}

void ShellDofMap::reduce(const Eigen::Matrix3Xd& g, Eigen::VectorXd& r) const {
    resolve();
    r.setZero(m_numFree);
    for (int k = 0; k < getNumControlPoints(); ++k) {
        const Eigen::Vector3d gk =
            m_rotated[k] ? Eigen::Vector3d(m_frames[k].transpose() * g.col(k)) : g.col(k);
        for (int c = 0; c < 3; ++c) {
            const int code = m_code[slot(k, c)];
            if (code >= 0)
                r[code] += gk[c];
        }
    }
}

}  // namespace shellmuscle
