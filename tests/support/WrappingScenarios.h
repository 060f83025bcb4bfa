#pragma once
// Contact scenarios of the "wrapping" verification suite, shared with tests/shellmuscle: a
// membrane belt over a rigid pulley (cylinder) and a strip draped over a sphere, both held by
// prescribed (clamped) ends that turn about the body's axis to set the wrap angle.

#include <shellmuscle/contact/ContactSurface.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellModel.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <vector>

namespace shellmuscle::wrapping {

/// Parameters of a wrapped strip. Lengths in m, shear modulus in Pa, penalty stiffness in Pa/m.
struct StripSetup {
    double bodyRadius_m = 0.02;    ///< R of the pulley / sphere (axis / centre at the origin)
    double thickness_m = 2e-3;     ///< t: the contact offset is t / 2
    double length_m = 0.16;        ///< strip length L along x
    double width_m = 0.02;         ///< strip width b along z
    double lateralOffset_m = 0.0;  ///< z of the strip's centre line
    int elementsU = 32, elementsV = 4;
    double shearModulus_Pa = 1e5;     ///< incompressible neo-Hookean membrane
    double preStretch = 0.05;         ///< strain of the strip's total length, at every wrap angle
    double stiffness_Pa_per_m = 1e9;  ///< penalty stiffness
    double smoothingWidth_m = 1e-6;
    double residualTolerance = 1e-12;  ///< ShellNewtonOptions::residualTolerance
};

/// A strip along x, first tangent to the top (y = R + t/2) of a body at the origin, whose two
/// clamped ends (two control rows each) are turned about the z axis by -+ wrapAngle / 2 and slid
/// along their new lines so that the geometric path (two tangent spans plus the arc R' theta,
/// R' = R + t / 2) is always (1 + preStretch) L long. For a cylinder the spans are then the
/// tangents of the circle of radius R': the ideal moment arm of the belt.
class WrappedStrip {
public:
    WrappedStrip(const StripSetup& setup, std::shared_ptr<const ContactSurface> body)
        : m_setup(setup), m_body(std::move(body)) {
        const double r = setup.bodyRadius_m + 0.5 * setup.thickness_m;
        BSplineSurface surface = makeRectangle(setup.length_m, setup.width_m, 2, 2)
                                     .refine(setup.elementsU, setup.elementsV);
        Eigen::Matrix3Xd X = surface.getControlPoints();
        for (int k = 0; k < X.cols(); ++k) {
            const Eigen::Vector3d p = X.col(k);
            X.col(k) = Eigen::Vector3d(p.x() - 0.5 * setup.length_m, r,
                                       p.y() - 0.5 * setup.width_m + setup.lateralOffset_m);
        }
        surface.setControlPoints(X);
        ShellMaterialParameters parameters;
        parameters.thickness_m = setup.thickness_m;
        ShellModelOptions options;
        options.bending = false;
        ShellModel model(surface, std::make_shared<NeoHookeanShellMaterial>(setup.shearModulus_Pa),
                         parameters, options);
        ShellDofMap dofs(model);
        for (ShellEdge edge : {ShellEdge::UMin, ShellEdge::UMax})
            for (int row = 0; row < 2; ++row)
                for (int k : model.getEdgeControlPoints(edge, row)) {
                    dofs.fix(k);
                    (edge == ShellEdge::UMin ? m_leftEnd : m_rightEnd).push_back(k);
                }
        ShellNewtonOptions newton;
        newton.residualTolerance = setup.residualTolerance;
        // Energy line search: steps that overshoot into the penalty are cut back.
        newton.lineSearch = ShellLineSearch::Backtracking;
        m_solver = std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs), newton);
        ShellContactOptions contact;
        contact.stiffness_Pa_per_m = setup.stiffness_Pa_per_m;
        contact.smoothingWidth_m = setup.smoothingWidth_m;
        m_contact = std::make_shared<ShellContactTerm>(contact);
        m_contact->addBody(m_body.get(), 0.5 * setup.thickness_m, "pulley");
        m_solver->addTerm(m_contact);
        // An unstressed membrane has no out-of-plane stiffness: start from the straight strip
        // stretched uniformly by the pre-stretch, so that the first tangent is regular.
        Eigen::Matrix3Xd stretched = m_solver->getPositions();
        stretched.row(0) *= 1 + setup.preStretch;
        m_solver->setPositions(stretched);
    }

    ShellNewtonSolver& getSolver() { return *m_solver; }
    ShellContactTerm& getContact() { return *m_contact; }
    const StripSetup& getSetup() const { return m_setup; }
    double getEffectiveRadius_m() const { return m_setup.bodyRadius_m + 0.5 * m_setup.thickness_m; }

    /// Prescribes the ends for wrap angle theta (rad) and solves (warm start).
    /// @throws shellmuscle::ConvergenceError if Newton fails
    ShellNewtonReport solve(double wrapAngle_rad) {
        const double r = getEffectiveRadius_m();
        const double slide = 0.5 * m_setup.preStretch * m_setup.length_m - 0.5 * r * wrapAngle_rad;
        const Eigen::Matrix3Xd& X = m_solver->getDofMap().getReferenceControlPoints();
        for (int side = 0; side < 2; ++side) {
            const double sign = side == 0 ? -1.0 : 1.0;  // left end x < 0, right end x > 0
            const Eigen::Matrix3d R =
                Eigen::AngleAxisd(-sign * 0.5 * wrapAngle_rad, Eigen::Vector3d::UnitZ()).matrix();
            for (int k : side == 0 ? m_leftEnd : m_rightEnd) {
                const Eigen::Vector3d p = X.col(k) + Eigen::Vector3d(sign * slide, 0, 0);
                m_solver->updDofMap().setPrescribedPosition(k, R * p);
            }
        }
        m_wrapAngle_rad = wrapAngle_rad;
        return m_solver->solve(1.0);
    }

    /// Sum of the forces the shell exerts on the clamped control points of one end (N, in G):
    /// minus the full gradient there (the gradient is the support's force on the shell).
    Eigen::Vector3d calcEndForce(bool right) const {
        Eigen::Vector3d f = Eigen::Vector3d::Zero();
        for (int k : right ? m_rightEnd : m_leftEnd)
            f -= m_solver->getFullGradient().col(k);
        return f;
    }
    /// Moment of those forces about the z axis (N m).
    double calcEndMomentZ(bool right) const {
        double m = 0;
        for (int k : right ? m_rightEnd : m_leftEnd) {
            const Eigen::Vector3d x = m_solver->getPositions().col(k);
            const Eigen::Vector3d f = -m_solver->getFullGradient().col(k);
            m += x.x() * f.y() - x.y() * f.x();
        }
        return m;
    }

    /// Distance (m) from the z axis of the straight line fitted (least squares, in the xy plane)
    /// to the centre line of the right free span, sampled between two elements past the
    /// contact arc and two elements before the clamp. Also returns the largest deviation of the
    /// samples from that line (m) in `straightness`.
    double calcSpanLineDistance(double* straightness = nullptr) const {
        const BSplineSurface& S = m_solver->getModel().getReferenceSurface();
        const double L = m_setup.length_m, r = getEffectiveRadius_m();
        const double element = 1.0 / m_setup.elementsU;
        const double uArc = 0.5 + 0.5 * r * m_wrapAngle_rad / ((1 + m_setup.preStretch) * L);
        const double u0 = uArc + 2 * element, u1 = 1.0 - 2 * element;
        const double v = 0.5;  // centre line
        const int n = 41;
        std::vector<Eigen::Vector2d> points;
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (int i = 0; i < n; ++i) {
            const double u = u0 + (u1 - u0) * i / (n - 1);
            const Eigen::Vector3d x = S.calcDerivatives(u, v, m_solver->getPositions()).x;
            points.emplace_back(x.x(), x.y());
            mean += points.back();
        }
        mean /= n;
        Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
        for (const auto& p : points)
            C += (p - mean) * (p - mean).transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(C);
        const Eigen::Vector2d d = eig.eigenvectors().col(1);  // largest eigenvalue: the direction
        if (straightness) {
            *straightness = 0;
            for (const auto& p : points)
                *straightness = std::max(*straightness,
                                         std::abs((p - mean).x() * d.y() - (p - mean).y() * d.x()));
        }
        return std::abs(mean.x() * d.y() - mean.y() * d.x());
    }

private:
    StripSetup m_setup;
    std::shared_ptr<const ContactSurface> m_body;
    std::unique_ptr<ShellNewtonSolver> m_solver;
    std::shared_ptr<ShellContactTerm> m_contact;
    std::vector<int> m_leftEnd, m_rightEnd;
    double m_wrapAngle_rad = 0;
};

}  // namespace shellmuscle::wrapping
