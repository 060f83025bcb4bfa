#pragma once
/// @file
/// Frictionless contact of a shell with rigid bodies (bones): a smooth penalty on the signed
/// distance of the shell's quadrature points to each body's ContactSurface, so that muscles wrap
/// on bones without wrap objects or via points (DESIGN.md, "Muscles in Simbody", step 4).

#include <shellmuscle/contact/ContactSurface.h>
#include <shellmuscle/shell/ShellEnergyTerm.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// Parameters of the penalty law, the same for all bodies of a term.
///
/// With the gap g = d - offset (d the signed distance of a quadrature point of the mid-surface
/// to the body, offset usually half the shell thickness) and the penetration delta = -g, the
/// contact pressure (Pa, per unit reference area of the shell) is
///   p = 0                               for delta <= 0,
///   p = k delta^2 / (2 w)               for 0 < delta < w,
///   p = k (delta - w / 2)               for delta >= w,
/// i.e. the energy density phi(g) (J/m^2, p = -phi'(g)) is cubic on the smoothing width w and
/// quadratic beyond: phi is C2 and the pressure C1 in the gap, so Newton's method sees a
/// continuous tangent. Under a pressure p >> k w the penetration is about p / k + w / 2.
struct ShellContactOptions {
    /// Penalty stiffness k (Pa/m, > 0): contact pressure per metre of penetration beyond the
    /// smoothing width. A belt of tension T (N/m) on a pulley of radius R presses with T / R, so
    /// k = T / (R * allowed penetration). Default 1e10 Pa/m: 1 kPa of pressure penetrates 0.1 um.
    double stiffness_Pa_per_m = 1e10;
    /// Smoothing width w (m, > 0): the penetration over which the stiffness grows from 0 to k.
    /// Default 1e-6 m.
    double smoothingWidth_m = 1e-6;
    /// Include the curvature part phi'(g) d2d/dx2 of the tangent (exact on analytic surfaces,
    /// see ContactSurface::calcDistanceHessian). False keeps only phi'' n n^T (cheaper, Newton
    /// then converges linearly on curved bodies).
    bool curvatureTangent = true;
    /// With curvatureTangent: keep only the stiffening part of the curvature term, i.e. the
    /// concave directions of the body (negative eigenvalues of d2d/dx2), so the contact tangent
    /// stays positive semidefinite. For interpolated bodies (C1 distance grids), where the full
    /// term on convex regions makes Newton erratic and phi'' n n^T alone is too soft where a
    /// sheet lies in a concave fossa (Newton steps overshoot, the line search cuts them short and
    /// the residual falls slowly). Only the tangent changes, not the forces.
    bool concaveCurvatureOnly = false;
    /// Contact points on the side edges v = 0 and v = 1 (in a muscle the free edges between the
    /// attachment rows u = 0 and u = 1). The interior Gauss points leave a strip along every
    /// edge unsupported (about a ninth of the element's width for three points), so a sheet's
    /// side can lie in a bone while all quadrature points are outside. With n > 0 each element
    /// edge on v = 0 or v = 1 gets n Gauss-Legendre points along u, each standing for the
    /// reference area of a strip sideStripFraction of the element's v-span wide along its piece
    /// of the edge (that strip is then counted twice: the interior rule covers it too; it is a
    /// penalty, not a physical law). They carry no augmented-Lagrangian multiplier and are not
    /// in getPressures_Pa(); their forces are in the body results. Not on u = 0, 1, where only
    /// the attachment rows have basis support. 0 = off.
    int sidePointsPerElement = 0;
    double sideStripFraction = 0.1;
};

/// What the contact does to one body, evaluated at a shell state (see
/// ShellContactTerm::calcResults).
struct ShellContactBodyResult {
    /// Resultant force the shell exerts on the body (N, in G).
    Eigen::Vector3d force_G_N = Eigen::Vector3d::Zero();
    /// Resultant moment of those forces about the body origin (N m, in G).
    Eigen::Vector3d moment_G_Nm = Eigen::Vector3d::Zero();
    /// Penalty energy of this body's contact (J).
    double energy_J = 0;
    /// Largest penetration delta = offset - d over the quadrature points (m; 0 if none).
    double maxPenetration_m = 0;
    /// Quadrature points with positive pressure.
    int numActivePoints = 0;
};

/// Derivatives of the contact energy E of one body with respect to a rigid motion of that body,
/// for coupling a shell to the body's motion (ShellContactTerm::calcBodyMotionDerivatives). The
/// motion is the twist (omega, t) about a point o: rotation vector omega (rad) and translation t
/// (m) of the origin o, both in G, so that a body point p moves to exp([omega]) (p - o) + o + t.
/// Its dual generalized force is (moment about o (N m), force (N)).
struct ShellContactMotionDerivatives {
    /// dE/d(omega, t) at zero motion: minus the (moment about o, force) the shell exerts on the
    /// body.
    Eigen::Matrix<double, 6, 1> gradient = Eigen::Matrix<double, 6, 1>::Zero();
    /// d2E/d(omega, t)^2 (6 x 6), including the terms of the second-order rotation.
    Eigen::Matrix<double, 6, 6> hessian = Eigen::Matrix<double, 6, 6>::Zero();
    /// d(dE/dx_k)/d(omega, t) for every control point k (3 N x 6, row 3 k + c).
    Eigen::MatrixXd dGradient_dMotion;
};

/// A ShellEnergyTerm keeping the quadrature points of a shell's mid-surface (and, optionally,
/// points on its side edges: ShellContactOptions::sidePointsPerElement) at least `offset` away
/// from a list of rigid bodies. Each body is a ContactSurface (queried in its frame B, not owned:
/// it must outlive the term) with a pose X_GB = (R_GB, p_GB) that the caller updates before each
/// solve, and an offset (m), usually half the shell thickness so that the shell's faces touch the
/// bone (a strip wrapped on a cylinder of radius R then has the moment arm R + t/2).
///
/// Energy E = sum_bodies sum_q A_q phi(d_B(x_q) - offset), with A_q the reference area of
/// quadrature point q (ShellQuadraturePoint::area_m2) and x_q = sum_k R_k(u_q, v_q) x_k its
/// current position. Gradient and tangent are exact: dE/dx_k = sum_q A_q phi' R_k n_G and
/// d2E/dx_k dx_l = sum_q A_q R_k R_l (phi'' n_G n_G^T + phi' R_GB H_B R_GB^T), H_B the distance
/// Hessian (curvature part, ContactSurface::calcDistanceHessian: exact on the analytic surfaces,
/// central differences of the gradient on grids and meshes) and n_G = R_GB grad d (the unit
/// normal times ContactQuery::gradientNorm). Contact does not scale with the load factor.
///
/// Broad phase: per element and body one query at the centre of the bounding sphere of the
/// element's control points (a B-spline element lies in their convex hull); elements whose sphere
/// cannot reach the body are skipped. An optional bounding box per body (in B) rejects whole
/// shells first.
///
/// Optional augmented Lagrangian (Uzawa): updateMultipliers() after a converged solve shifts the
/// penalty law per point by the pressure found, so that repeated solves drive the penetration
/// towards w / 2 at fixed stiffness.
///
/// Per-iteration work does not allocate once the caches have been sized by the first call.
class ShellContactTerm : public ShellEnergyTerm {
public:
    /// @throws shellmuscle::Error on non-positive or non-finite options
    explicit ShellContactTerm(const ShellContactOptions& options = {});

    const ShellContactOptions& getOptions() const { return m_options; }
    /// @throws shellmuscle::Error on non-positive or non-finite options
    void setOptions(const ShellContactOptions& options);

    // -- Bodies -----------------------------------------------------------------------------------
    /// Adds a body with its surface (not owned), offset (m, >= 0) and a name for messages; pose
    /// identity until setBodyPose(). Adding a body after the first solve is allowed.
    /// @return the body index
    /// @throws shellmuscle::Error on a null surface or a negative / non-finite offset
    int addBody(const ContactSurface* surface, double offset_m, const std::string& name = "");
    int getNumBodies() const { return static_cast<int>(m_bodies.size()); }
    /// Sets X_GB: R_GB (rotation, columns the axes of B in G) and p_GB (origin of B in G, m).
    /// @throws shellmuscle::Error on a bad index or a matrix that is not a rotation
    void setBodyPose(int i, const Eigen::Matrix3d& R_GB, const Eigen::Vector3d& p_GB);
    const Eigen::Matrix3d& getBodyRotation(int i) const;
    const Eigen::Vector3d& getBodyOrigin(int i) const;
    /// @throws shellmuscle::Error on a bad index or a negative / non-finite offset
    void setBodyOffset(int i, double offset_m);
    double getBodyOffset(int i) const;
    /// A disabled body is skipped (no energy, zero results).
    void setBodyEnabled(int i, bool enabled);
    bool isBodyEnabled(int i) const;
    /// Optional axis-aligned box in B (m) that contains the body's solid: a shell whose control
    /// points' bounding sphere misses the box inflated by the offset is not queried at all.
    /// @throws shellmuscle::Error on a bad index or lo > hi
    void setBodyBoundingBox(int i, const Eigen::Vector3d& lo_B, const Eigen::Vector3d& hi_B);
    const ContactSurface& getBodySurface(int i) const;
    const std::string& getBodyName(int i) const;

    // -- Penalty law ------------------------------------------------------------------------------
    /// Energy density phi (J/m^2) at gap g (m) for stiffness k (Pa/m) and smoothing width w (m).
    static double calcEnergyDensity(double gap_m, double k, double w);
    /// Pressure p = -phi'(g) (Pa).
    static double calcPressure(double gap_m, double k, double w);
    /// Stiffness phi''(g) = -dp/dg (Pa/m).
    static double calcPressureSlope(double gap_m, double k, double w);

    // -- Results ----------------------------------------------------------------------------------
    /// Evaluates the results at x_G (control points, 3 x N). commit() calls it, so after a solve
    /// the results describe the accepted state.
    void calcResults(const ShellModel& model, const Eigen::Matrix3Xd& x_G);
    const ShellContactBodyResult& getBodyResult(int i) const;
    /// Totals over the bodies of the last calcResults().
    double getEnergy_J() const;
    double getMaxPenetration_m() const;
    int getNumActivePoints() const;
    /// Contact pressure (Pa, per reference area) at each quadrature point, summed over the bodies,
    /// from the last calcResults() (empty before).
    const std::vector<double>& getPressures_Pa() const { return m_pressures_Pa; }

    /// Derivatives of body i's contact energy at control points x_G with respect to a rigid
    /// motion of the body about o_G (see ShellContactMotionDerivatives), with the tangent the
    /// term assembles (so with concaveCurvatureOnly they are those of that tangent, not exact).
    /// @throws shellmuscle::Error on a bad index
    void calcBodyMotionDerivatives(const ShellModel& model, const Eigen::Matrix3Xd& x_G, int i,
                                   const Eigen::Vector3d& o_G,
                                   ShellContactMotionDerivatives& out) const;

    // -- Augmented Lagrangian ---------------------------------------------------------------------
    /// Sets every point's multiplier to the pressure at x_G (Uzawa update): the next solve uses
    /// p = p_penalty(g - lambda / k), which adds lambda to the pressure of a point in contact.
    void updateMultipliers(const ShellModel& model, const Eigen::Matrix3Xd& x_G);
    /// Back to the pure penalty.
    void clearMultipliers();
    bool hasMultipliers() const { return !m_shift_m.empty(); }

    // -- ShellEnergyTerm
    // ---------------------------------------------------------------------------
    void addContribution(const ShellTermInput& in, ShellTermOutput& out) const override;
    void commit(const ShellTermInput& in) override { calcResults(in.model, in.x_G); }
    /// Keeps the results of the state a solve starts from, so that a failed solve (rollback())
    /// leaves the results of that state, as the solver leaves its positions.
    void checkpoint() override;
    void rollback() override;
    std::string getName() const override { return "contact"; }

private:
    struct Body {
        const ContactSurface* surface = nullptr;
        std::string name;
        double offset_m = 0;
        bool enabled = true;
        Eigen::Matrix3d R_GB = Eigen::Matrix3d::Identity();
        Eigen::Vector3d p_GB = Eigen::Vector3d::Zero();
        bool hasBox = false;
        Eigen::Vector3d lo_B = Eigen::Vector3d::Zero(), hi_B = Eigen::Vector3d::Zero();
        double maxShift_m = 0;  // largest augmented-Lagrangian gap shift (broad phase)
    };
    // One contact point of a shell (a quadrature point or a side point) near a body.
    struct ContactPoint {
        int element = 0;
        int quadraturePoint = -1;  // -1 for a side point
        const int* controlPoints = nullptr;
        int numElementPoints = 0;
        const double* basis = nullptr;  // basis values, basisStride apart
        int basisStride = 1;
        double area_m2 = 0;
        double shift_m = 0;  // augmented-Lagrangian gap shift
        Eigen::Vector3d x_G = Eigen::Vector3d::Zero();
        Eigen::Vector3d p_BQ = Eigen::Vector3d::Zero();
        double basisAt(int i) const { return basis[i * basisStride]; }
    };
    // Calls visit(point) for every contact point of every element near body b (quadrature points,
    // then side points); returns false as soon as visit does. The element spheres and side points
    // must be prepared.
    template <class Visit>
    bool forEachPoint(const ShellModel& model, const Eigen::Matrix3Xd& x_G, int b,
                      const Visit& visit) const;
    // The tangent block d2E/dx_q^2 of a point in contact (N/m), as the options ask for.
    Eigen::Matrix3d calcPointTangent(const Body& body, const ContactPoint& point,
                                     const ContactQuery& query, double gap,
                                     const Eigen::Vector3d& n_G) const;
    void checkBody(int i, const char* where) const;
    // Per element bounding spheres of the control points at x_G (centre, radius), into m_spheres.
    void calcElementSpheres(const ShellModel& model, const Eigen::Matrix3Xd& x_G) const;
    bool isBodyReachable(const Body& body) const;
    bool isElementNear(const Body& body, int e) const;
    void checkShiftSize(const ShellModel& model) const;
    // Builds the side points (ShellContactOptions::sidePointsPerElement) for `model` unless they
    // were built for it already.
    void prepareSidePoints(const ShellModel& model) const;
    double getShift(int body, int q) const {
        return m_shift_m.empty() ? 0.0
                                 : m_shift_m[static_cast<size_t>(body) * m_numShiftPoints + q];
    }

    ShellContactOptions m_options;
    std::vector<Body> m_bodies;
    std::vector<ShellContactBodyResult> m_results;
    std::vector<double> m_pressures_Pa;
    std::vector<ShellContactBodyResult> m_savedResults;
    std::vector<double> m_savedPressures_Pa;
    // Augmented Lagrangian gap shifts lambda / k (m), body-major, empty when off.
    std::vector<double> m_shift_m;
    int m_numShiftPoints = 0;
    // Scratch (sized on first use).
    mutable std::vector<Eigen::Vector4d> m_spheres;  // per element: centre (G), radius
    mutable Eigen::Vector3d m_shellCentre_G = Eigen::Vector3d::Zero();
    mutable double m_shellRadius_m = 0;
    // Side points: those of element e are [m_sideFirst[e], m_sideFirst[e + 1]); per point its
    // reference area and the values of the element's basis functions (nE, basis order).
    mutable std::vector<int> m_sideFirst;
    mutable std::vector<double> m_sideArea_m2, m_sideBasis;
    mutable const ShellModel* m_sideModel = nullptr;
    mutable Eigen::Matrix<double, 6, 1> m_sideModelKey = Eigen::Matrix<double, 6, 1>::Zero();
    mutable int m_sideModelCount = -1;
};

}  // namespace shellmuscle
