#include <shellmuscle/Error.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/geometry/GaussLegendreRule.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

namespace {

void checkOptions(const ShellContactOptions& o) {
    if (!(o.stiffness_Pa_per_m > 0) || !std::isfinite(o.stiffness_Pa_per_m))
        throw Error("ShellContactTerm: stiffness " + std::to_string(o.stiffness_Pa_per_m) +
                    " Pa/m must be positive and finite");
    if (!(o.smoothingWidth_m > 0) || !std::isfinite(o.smoothingWidth_m))
        throw Error("ShellContactTerm: smoothing width " + std::to_string(o.smoothingWidth_m) +
                    " m must be positive and finite");
    if (o.sidePointsPerElement < 0 || !(o.sideStripFraction > 0) || !(o.sideStripFraction <= 1))
        throw Error("ShellContactTerm: sidePointsPerElement (" +
                    std::to_string(o.sidePointsPerElement) +
                    ") must be >= 0 and sideStripFraction (" + std::to_string(o.sideStripFraction) +
                    ") in (0, 1]");
}

void checkOffset(double offset_m, const std::string& body) {
    if (!(offset_m >= 0) || !std::isfinite(offset_m))
        throw Error("ShellContactTerm: offset " + std::to_string(offset_m) + " m of body '" + body +
                    "' must be non-negative and finite");
}

// Distance from a point to an axis-aligned box (0 inside).
double distanceToBox(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
    const Eigen::Vector3d below = (lo - p).cwiseMax(0.0);
    const Eigen::Vector3d above = (p - hi).cwiseMax(0.0);
    return (below + above).norm();
}

}  // namespace

ShellContactTerm::ShellContactTerm(const ShellContactOptions& options) : m_options(options) {
    checkOptions(options);
}

void ShellContactTerm::setOptions(const ShellContactOptions& options) {
    checkOptions(options);
    m_options = options;
}

int ShellContactTerm::addBody(const ContactSurface* surface, double offset_m,
                              const std::string& name) {
    const std::string label = name.empty() ? "#" + std::to_string(m_bodies.size()) : name;
    if (!surface)
        throw Error("ShellContactTerm::addBody: body '" + label + "' has no surface");
    checkOffset(offset_m, label);
    Body body;
    body.surface = surface;
    body.name = label;
    body.offset_m = offset_m;
    m_bodies.push_back(body);
    m_results.emplace_back();
    // Multipliers are per body: a new body starts without them.
    if (!m_shift_m.empty())
        m_shift_m.resize(m_bodies.size() * static_cast<size_t>(m_numShiftPoints), 0.0);
    return static_cast<int>(m_bodies.size()) - 1;
}

void ShellContactTerm::checkBody(int i, const char* where) const {
    if (i < 0 || i >= getNumBodies())
        throw Error(std::string("ShellContactTerm::") + where + ": body " + std::to_string(i) +
                    " does not exist (" + std::to_string(getNumBodies()) + " bodies)");
}

void ShellContactTerm::setBodyPose(int i, const Eigen::Matrix3d& R_GB,
                                   const Eigen::Vector3d& p_GB) {
    checkBody(i, "setBodyPose");
    if (!R_GB.allFinite() || !p_GB.allFinite() ||
        !(R_GB.transpose() * R_GB).isApprox(Eigen::Matrix3d::Identity(), 1e-9) ||
        !(R_GB.determinant() > 0))
        throw Error("ShellContactTerm::setBodyPose: the pose of body '" + m_bodies[i].name +
                    "' is not finite or R_GB is not a rotation");
    m_bodies[i].R_GB = R_GB;
    m_bodies[i].p_GB = p_GB;
}

const Eigen::Matrix3d& ShellContactTerm::getBodyRotation(int i) const {
    checkBody(i, "getBodyRotation");
    return m_bodies[i].R_GB;
}

const Eigen::Vector3d& ShellContactTerm::getBodyOrigin(int i) const {
    checkBody(i, "getBodyOrigin");
    return m_bodies[i].p_GB;
}

void ShellContactTerm::setBodyOffset(int i, double offset_m) {
    checkBody(i, "setBodyOffset");
    checkOffset(offset_m, m_bodies[i].name);
    m_bodies[i].offset_m = offset_m;
}

double ShellContactTerm::getBodyOffset(int i) const {
    checkBody(i, "getBodyOffset");
    return m_bodies[i].offset_m;
}

void ShellContactTerm::setBodyEnabled(int i, bool enabled) {
    checkBody(i, "setBodyEnabled");
    m_bodies[i].enabled = enabled;
}

bool ShellContactTerm::isBodyEnabled(int i) const {
    checkBody(i, "isBodyEnabled");
    return m_bodies[i].enabled;
}

void ShellContactTerm::setBodyBoundingBox(int i, const Eigen::Vector3d& lo_B,
                                          const Eigen::Vector3d& hi_B) {
    checkBody(i, "setBodyBoundingBox");
    if (!lo_B.allFinite() || !hi_B.allFinite() || (lo_B.array() > hi_B.array()).any())
        throw Error("ShellContactTerm::setBodyBoundingBox: the box of body '" + m_bodies[i].name +
                    "' is not finite or has lo > hi");
    m_bodies[i].hasBox = true;
    m_bodies[i].lo_B = lo_B;
    m_bodies[i].hi_B = hi_B;
}

const ContactSurface& ShellContactTerm::getBodySurface(int i) const {
    checkBody(i, "getBodySurface");
    return *m_bodies[i].surface;
}

const std::string& ShellContactTerm::getBodyName(int i) const {
    checkBody(i, "getBodyName");
    return m_bodies[i].name;
}

// -- Penalty law ------------------------------------------------------------------------------

double ShellContactTerm::calcEnergyDensity(double gap_m, double k, double w) {
    const double delta = -gap_m;
    if (delta <= 0)
        return 0;
    if (delta < w)
        return k * delta * delta * delta / (6 * w);
    return k * (0.5 * delta * delta - 0.5 * w * delta + w * w / 6);
}

double ShellContactTerm::calcPressure(double gap_m, double k, double w) {
    const double delta = -gap_m;
    if (delta <= 0)
        return 0;
    if (delta < w)
        return k * delta * delta / (2 * w);
    return k * (delta - 0.5 * w);
}

double ShellContactTerm::calcPressureSlope(double gap_m, double k, double w) {
    const double delta = -gap_m;
    if (delta <= 0)
        return 0;
    if (delta < w)
        return k * delta / w;
    return k;
}

// -- Broad phase ------------------------------------------------------------------------------

void ShellContactTerm::calcElementSpheres(const ShellModel& model,
                                          const Eigen::Matrix3Xd& x_G) const {
    const int numElements = model.getNumElements();
    const int nE = model.getNumElementControlPoints();
    if (static_cast<int>(m_spheres.size()) != numElements)
        m_spheres.resize(numElements);
    Eigen::Vector3d shellLo = Eigen::Vector3d::Constant(1e300);
    Eigen::Vector3d shellHi = Eigen::Vector3d::Constant(-1e300);
    for (int e = 0; e < numElements; ++e) {
        const int* cps = model.getElementControlPoints(e);
        Eigen::Vector3d lo = x_G.col(cps[0]), hi = lo;
        for (int i = 1; i < nE; ++i) {
            lo = lo.cwiseMin(x_G.col(cps[i]));
            hi = hi.cwiseMax(x_G.col(cps[i]));
        }
        const Eigen::Vector3d centre = 0.5 * (lo + hi);
        double radius2 = 0;
        for (int i = 0; i < nE; ++i)
            radius2 = std::max(radius2, (x_G.col(cps[i]) - centre).squaredNorm());
        m_spheres[e] << centre, std::sqrt(radius2);
        shellLo = shellLo.cwiseMin(lo);
        shellHi = shellHi.cwiseMax(hi);
    }
    m_shellCentre_G = 0.5 * (shellLo + shellHi);
    m_shellRadius_m = 0.5 * (shellHi - shellLo).norm();
}

bool ShellContactTerm::isBodyReachable(const Body& body) const {
    if (!body.enabled)
        return false;
    if (!body.hasBox)
        return true;
    const Eigen::Vector3d c_B = body.R_GB.transpose() * (m_shellCentre_G - body.p_GB);
    return distanceToBox(c_B, body.lo_B, body.hi_B) <=
           m_shellRadius_m + body.offset_m + body.maxShift_m;
}

bool ShellContactTerm::isElementNear(const Body& body, int e) const {
    const Eigen::Vector3d c_B = body.R_GB.transpose() * (m_spheres[e].head<3>() - body.p_GB);
    // The distance is 1-Lipschitz, and far queries are lower bounds: no point of the element can
    // be in contact if the centre is farther than radius + offset.
    const double d = body.surface->findSignedDistance(c_B).distance_m;
    return !(d > m_spheres[e][3] + body.offset_m + body.maxShift_m);
}

// -- Side points --------------------------------------------------------------------------------

void ShellContactTerm::prepareSidePoints(const ShellModel& model) const {
    const int n = m_options.sidePointsPerElement;
    const int numElements = model.getNumElements();
    // the model's address alone could be reused by another model: its first and last
    // reference quadrature points go into the key too
    const int numPoints = model.getNumQuadraturePoints();
    Eigen::Matrix<double, 6, 1> key = Eigen::Matrix<double, 6, 1>::Zero();
    if (numPoints > 0)
        key << model.getQuadraturePoint(0).X, model.getQuadraturePoint(numPoints - 1).X;
    if (m_sideModel == &model && m_sideModelCount == n * numElements && m_sideModelKey == key &&
        static_cast<int>(m_sideFirst.size()) == numElements + 1)
        return;
    const int nE = model.getNumElementControlPoints();
    const BSplineSurface& surface = model.getReferenceSurface();
    const std::vector<double> breaksU = surface.getKnotsU().getBreakpoints();
    const std::vector<double> breaksV = surface.getKnotsV().getBreakpoints();
    const int numU = model.getNumElementsU(), numV = model.getNumElementsV();
    m_sideFirst.assign(numElements + 1, 0);
    m_sideArea_m2.clear();
    m_sideBasis.clear();
    SurfaceBasisValues values;
    for (int e = 0; e < numElements; ++e) {
        m_sideFirst[e] = static_cast<int>(m_sideArea_m2.size());
        const int eu = e % numU, ev = e / numU;
        if (n == 0 || (ev != 0 && ev != numV - 1))
            continue;
        const GaussLegendreRule rule(n);
        const double strip = m_options.sideStripFraction * (breaksV[ev + 1] - breaksV[ev]);
        std::vector<double> edges;
        if (ev == 0)
            edges.push_back(breaksV.front());
        if (ev == numV - 1)
            edges.push_back(breaksV.back());
        const int* cps = model.getElementControlPoints(e);
        for (const double v : edges) {
            for (int g = 0; g < n; ++g) {
                const double u = rule.getNode(g, breaksU[eu], breaksU[eu + 1]);
                surface.calcBasis(u, v, values);
                Eigen::Vector3d Xu = Eigen::Vector3d::Zero(), Xv = Xu;
                for (int c = 0; c < nE; ++c) {
                    if (values.controlPoint[c] != cps[c])
                        throw Error("ShellContactTerm: side point of element " + std::to_string(e) +
                                    " outside its knot span");
                    Xu += values.values(1, c) * surface.getControlPoints().col(cps[c]);
                    Xv += values.values(2, c) * surface.getControlPoints().col(cps[c]);
                }
                m_sideArea_m2.push_back(rule.getWeight(g, breaksU[eu], breaksU[eu + 1]) * strip *
                                        Xu.cross(Xv).norm());
                for (int c = 0; c < nE; ++c)
                    m_sideBasis.push_back(values.values(0, c));
            }
        }
    }
    m_sideFirst[numElements] = static_cast<int>(m_sideArea_m2.size());
    m_sideModel = &model;
    m_sideModelKey = key;
    m_sideModelCount = n * numElements;
}

// -- Energy, gradient, tangent ------------------------------------------------------------------

template <class Visit>
bool ShellContactTerm::forEachPoint(const ShellModel& model, const Eigen::Matrix3Xd& x_G, int b,
                                    const Visit& visit) const {
    const Body& body = m_bodies[b];
    if (!isBodyReachable(body))
        return true;
    const int nE = model.getNumElementControlPoints();
    const int perElement = model.getNumQuadraturePointsPerElement();
    ContactPoint point;
    point.numElementPoints = nE;
    const auto visitPoint = [&]() {
        point.x_G.setZero();
        for (int i = 0; i < nE; ++i)
            point.x_G += point.basisAt(i) * x_G.col(point.controlPoints[i]);
        point.p_BQ = body.R_GB.transpose() * (point.x_G - body.p_GB);
        return visit(point);
    };
    for (int e = 0; e < model.getNumElements(); ++e) {
        if (!isElementNear(body, e))
            continue;
        point.element = e;
        point.controlPoints = model.getElementControlPoints(e);
        const int first = model.getElementFirstQuadraturePoint(e);
        for (int q = first; q < first + perElement; ++q) {
            point.quadraturePoint = q;
            point.basis = model.getBasis(q).data();  // row 0 of a column-major 6 x nE block
            point.basisStride = 6;
            point.area_m2 = model.getQuadraturePoint(q).area_m2;
            point.shift_m = getShift(b, q);
            if (!visitPoint())
                return false;
        }
        for (int s = m_sideFirst[e]; s < m_sideFirst[e + 1]; ++s) {
            point.quadraturePoint = -1;
            point.basis = m_sideBasis.data() + static_cast<size_t>(s) * nE;
            point.basisStride = 1;
            point.area_m2 = m_sideArea_m2[s];
            point.shift_m = 0.0;
            if (!visitPoint())
                return false;
        }
    }
    return true;
}

Eigen::Matrix3d ShellContactTerm::calcPointTangent(const Body& body, const ContactPoint& point,
                                                   const ContactQuery& query, double gap,
                                                   const Eigen::Vector3d& n_G) const {
    const double k = m_options.stiffness_Pa_per_m, w = m_options.smoothingWidth_m;
    Eigen::Matrix3d K = (point.area_m2 * calcPressureSlope(gap, k, w)) * n_G * n_G.transpose();
    if (m_options.curvatureTangent) {
        Eigen::Matrix3d H_B = body.surface->calcDistanceHessian(point.p_BQ, query);
        if (m_options.concaveCurvatureOnly) {
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(H_B);
            H_B = eigen.eigenvectors() * eigen.eigenvalues().cwiseMin(0.0).asDiagonal() *
                  eigen.eigenvectors().transpose();
        }
        K -= (point.area_m2 * calcPressure(gap, k, w)) * (body.R_GB * H_B * body.R_GB.transpose());
    }
    return K;
}

void ShellContactTerm::addContribution(const ShellTermInput& in, ShellTermOutput& out) const {
    if (m_bodies.empty())
        return;
    const ShellModel& model = in.model;
    const int nE = model.getNumElementControlPoints();
    const double k = m_options.stiffness_Pa_per_m, w = m_options.smoothingWidth_m;
    const bool tangent = in.wantTangent;
    checkShiftSize(model);
    calcElementSpheres(model, in.x_G);
    prepareSidePoints(model);
    double energy = 0;
    for (int b = 0; b < getNumBodies(); ++b) {
        const Body& body = m_bodies[b];
        const bool finite = forEachPoint(model, in.x_G, b, [&](const ContactPoint& point) {
            const ContactQuery query = body.surface->findSignedDistance(point.p_BQ);
            if (!std::isfinite(query.distance_m) || !query.n_B.allFinite() ||
                !std::isfinite(query.gradientNorm))
                return false;
            const double gap = query.distance_m - body.offset_m - point.shift_m;
            if (gap >= 0)
                return true;
            const double pressure = calcPressure(gap, k, w);
            energy += point.area_m2 * calcEnergyDensity(gap, k, w);
            // grad d (= n unless the field is interpolated, see ContactQuery::gradientNorm).
            const Eigen::Vector3d n_G = query.gradientNorm * (body.R_GB * query.n_B);
            const Eigen::Vector3d g = (-point.area_m2 * pressure) * n_G;
            for (int i = 0; i < nE; ++i)
                out.addGradient(point.controlPoints[i], point.basisAt(i) * g);
            if (!tangent)
                return true;
            const Eigen::Matrix3d K = calcPointTangent(body, point, query, gap, n_G);
            for (int j = 0; j < nE; ++j) {
                if (point.basisAt(j) == 0.0)
                    continue;
                for (int i = 0; i < nE; ++i)
                    if (point.basisAt(i) != 0.0)
                        out.addElementTangent(point.element, i, j,
                                              (point.basisAt(i) * point.basisAt(j)) * K, nE);
            }
            return true;
        });
        if (!finite) {
            out.markInvalid();
            return;
        }
    }
    out.addEnergy(energy);
}

void ShellContactTerm::calcBodyMotionDerivatives(const ShellModel& model,
                                                 const Eigen::Matrix3Xd& x_G, int i,
                                                 const Eigen::Vector3d& o_G,
                                                 ShellContactMotionDerivatives& out) const {
    checkBody(i, "calcBodyMotionDerivatives");
    const int numPoints = model.getNumControlPoints();
    if (out.dGradient_dMotion.rows() != 3 * numPoints)
        out.dGradient_dMotion.resize(3 * numPoints, 6);
    out.dGradient_dMotion.setZero();
    out.gradient.setZero();
    out.hessian.setZero();
    const Body& body = m_bodies[i];
    if (!body.enabled)
        return;
    const int nE = model.getNumElementControlPoints();
    const double k = m_options.stiffness_Pa_per_m, w = m_options.smoothingWidth_m;
    checkShiftSize(model);
    calcElementSpheres(model, x_G);
    prepareSidePoints(model);
    const auto cross = [](const Eigen::Vector3d& v) {
        Eigen::Matrix3d C;
        C << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
        return C;
    };
    forEachPoint(model, x_G, i, [&](const ContactPoint& point) {
        const ContactQuery query = body.surface->findSignedDistance(point.p_BQ);
        const double gap = query.distance_m - body.offset_m - point.shift_m;
        if (!std::isfinite(gap) || gap >= 0)
            return true;
        const Eigen::Vector3d n_G = query.gradientNorm * (body.R_GB * query.n_B);
        // the point's energy gradient and tangent in x, as in addContribution
        const Eigen::Vector3d g = (-point.area_m2 * calcPressure(gap, k, w)) * n_G;
        const Eigen::Matrix3d H = calcPointTangent(body, point, query, gap, n_G);
        // Moving the body by (omega, t) about o moves the point, seen from the body, to
        // x' = exp(-[omega]) (x - o - t) + o: dx'/d(omega, t) = [[r]x, -I] with r = x - o.
        const Eigen::Vector3d r = point.x_G - o_G;
        const Eigen::Matrix3d Cr = cross(r), Cg = cross(g);
        Eigen::Matrix<double, 3, 6> J;
        J << Cr, -Eigen::Matrix3d::Identity();
        out.gradient += J.transpose() * g;
        Eigen::Matrix<double, 6, 6> hessian = J.transpose() * H * J;
        // second derivatives of x' contracted with the gradient
        hessian.topLeftCorner<3, 3>() +=
            0.5 * (r * g.transpose() + g * r.transpose()) - r.dot(g) * Eigen::Matrix3d::Identity();
        hessian.topRightCorner<3, 3>() -= Cg;
        hessian.bottomLeftCorner<3, 3>() += Cg;
        out.hessian += hessian;
        // dE/dx_k = R_k exp([omega]) grad E(x'): its derivative rotates the gradient too
        Eigen::Matrix<double, 3, 6> dg;
        dg << H * Cr - Cg, -H;
        for (int j = 0; j < nE; ++j)
            if (point.basisAt(j) != 0.0)
                out.dGradient_dMotion.middleRows<3>(3 * point.controlPoints[j]) +=
                    point.basisAt(j) * dg;
        return true;
    });
}

// -- Results ----------------------------------------------------------------------------------

void ShellContactTerm::calcResults(const ShellModel& model, const Eigen::Matrix3Xd& x_G) {
    const double k = m_options.stiffness_Pa_per_m, w = m_options.smoothingWidth_m;
    if (static_cast<int>(m_pressures_Pa.size()) != model.getNumQuadraturePoints())
        m_pressures_Pa.resize(model.getNumQuadraturePoints());
    std::fill(m_pressures_Pa.begin(), m_pressures_Pa.end(), 0.0);
    m_results.resize(m_bodies.size());
    checkShiftSize(model);
    calcElementSpheres(model, x_G);
    prepareSidePoints(model);
    for (int b = 0; b < getNumBodies(); ++b) {
        const Body& body = m_bodies[b];
        ShellContactBodyResult& result = m_results[b];
        result = ShellContactBodyResult();
        forEachPoint(model, x_G, b, [&](const ContactPoint& point) {
            const ContactQuery query = body.surface->findSignedDistance(point.p_BQ);
            result.maxPenetration_m =
                std::max(result.maxPenetration_m, body.offset_m - query.distance_m);
            const double gap = query.distance_m - body.offset_m - point.shift_m;
            if (gap >= 0)
                return true;
            const double pressure = calcPressure(gap, k, w);
            const Eigen::Vector3d f_G =
                (-point.area_m2 * pressure * query.gradientNorm) * (body.R_GB * query.n_B);
            result.force_G_N += f_G;
            result.moment_G_Nm += (point.x_G - body.p_GB).cross(f_G);
            result.energy_J += point.area_m2 * calcEnergyDensity(gap, k, w);
            result.numActivePoints += pressure > 0 ? 1 : 0;
            if (point.quadraturePoint >= 0)
                m_pressures_Pa[point.quadraturePoint] += pressure;
            return true;
        });
    }
}

const ShellContactBodyResult& ShellContactTerm::getBodyResult(int i) const {
    checkBody(i, "getBodyResult");
    return m_results[i];
}

double ShellContactTerm::getEnergy_J() const {
    double energy = 0;
    for (const auto& r : m_results)
        energy += r.energy_J;
    return energy;
}

double ShellContactTerm::getMaxPenetration_m() const {
    double penetration = 0;
    for (const auto& r : m_results)
        penetration = std::max(penetration, r.maxPenetration_m);
    return penetration;
}

int ShellContactTerm::getNumActivePoints() const {
    int count = 0;
    for (const auto& r : m_results)
        count += r.numActivePoints;
    return count;
}

void ShellContactTerm::checkpoint() {
    // Assignment reuses the saved vectors' storage once they have the size.
    m_savedResults = m_results;
    m_savedPressures_Pa = m_pressures_Pa;
}

void ShellContactTerm::rollback() {
    m_results = m_savedResults;
    m_pressures_Pa = m_savedPressures_Pa;
}

// -- Augmented Lagrangian -----------------------------------------------------------------------

void ShellContactTerm::checkShiftSize(const ShellModel& model) const {
    if (!m_shift_m.empty() && m_numShiftPoints != model.getNumQuadraturePoints())
        throw Error("ShellContactTerm: the multipliers were computed for a shell of " +
                    std::to_string(m_numShiftPoints) + " quadrature points, this one has " +
                    std::to_string(model.getNumQuadraturePoints()) + "; call clearMultipliers()");
}

void ShellContactTerm::updateMultipliers(const ShellModel& model, const Eigen::Matrix3Xd& x_G) {
    const int numPoints = model.getNumQuadraturePoints();
    const int nE = model.getNumElementControlPoints();
    const double k = m_options.stiffness_Pa_per_m, w = m_options.smoothingWidth_m;
    if (m_shift_m.empty()) {
        m_numShiftPoints = numPoints;
        m_shift_m.assign(m_bodies.size() * static_cast<size_t>(numPoints), 0.0);
    }
    checkShiftSize(model);
    // Every point is updated (not only near elements): a point that left the contact loses its
    // multiplier.
    for (int b = 0; b < getNumBodies(); ++b) {
        Body& body = m_bodies[b];
        double maxShift = 0;
        for (int q = 0; q < numPoints; ++q) {
            const int* cps = model.getElementControlPoints(model.getQuadraturePoint(q).element);
            const auto basis = model.getBasis(q);
            Eigen::Vector3d x = Eigen::Vector3d::Zero();
            for (int i = 0; i < nE; ++i)
                x += basis(0, i) * x_G.col(cps[i]);
            const ContactQuery query =
                body.surface->findSignedDistance(body.R_GB.transpose() * (x - body.p_GB));
            double& shift = m_shift_m[static_cast<size_t>(b) * numPoints + q];
            const double gap = query.distance_m - body.offset_m - shift;
            shift = calcPressure(gap, k, w) / k;
            maxShift = std::max(maxShift, shift);
        }
        body.maxShift_m = maxShift;
    }
}

void ShellContactTerm::clearMultipliers() {
    m_shift_m.clear();
    m_numShiftPoints = 0;
    for (auto& body : m_bodies)
        body.maxShift_m = 0;
}

}  // namespace shellmuscle
