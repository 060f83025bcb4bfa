#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/ScapulothoracicContactForce.h>
#include <shellmuscle/controllers/motion/FullShoulderElevation.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shellmuscle {

FullShoulderScapularPlane calcFullShoulderScapularPlane(const FullShoulderModel& model,
                                                        const SimTK::State& state) {
    FullShoulderScapularPlane plane;
    const SimTK::MobilizedBody& humerus =
        model.getMatterSubsystem().getMobilizedBody(model.getBodyIndex("humerus"));
    plane.centre_G_m = toEigen(humerus.findStationLocationInGround(
        state, toVec3(model.getDescription().humeralHead.p_HCentre_m)));
    const Eigen::Vector3d aa = model.findLandmarkLocationInGround(state, "scapula", "AA");
    const Eigen::Vector3d ts = model.findLandmarkLocationInGround(state, "scapula", "TS");
    const Eigen::Vector3d ai = model.findLandmarkLocationInGround(state, "scapula", "AI");
    Eigen::Vector3d n = (ts - aa).cross(ai - aa);
    if (!(n.norm() > 1e-6))
        throw Error("full-shoulder scapular plane: AA, TS and AI are collinear");
    n.normalize();
    const Eigen::Vector3d em = model.findLandmarkLocationInGround(state, "humerus", "EM");
    const Eigen::Vector3d el = model.findLandmarkLocationInGround(state, "humerus", "EL");
    // ground is the thorax frame (z to the right): the elbow rises away from the midline
    const Eigen::Vector3d lateral(0, 0, plane.centre_G_m.z() > 0 ? 1 : -1);
    if (n.cross(0.5 * (em + el) - plane.centre_G_m).dot(lateral) < 0)
        n = -n;
    plane.axis_G = n;
    return plane;
}

ScapulaGlide::ScapulaGlide(const FullShoulderModel& model, const SimTK::State& state,
                           const Eigen::Vector3d& axis_G, double maxTheta_rad) {
    const ScapulothoracicContactForce* contact = model.getSkeleton().findScapulothoracicContact();
    if (!contact || contact->getNumPoints() == 0)
        throw Error("ScapulaGlide: the model has no scapulothoracic contact points");
    if (!axis_G.allFinite() || !(axis_G.norm() > 0))
        throw Error("ScapulaGlide: the axis must be finite and non-zero");
    if (!std::isfinite(maxTheta_rad) || !(maxTheta_rad > 0))
        throw Error("ScapulaGlide: the largest upward rotation must be finite and > 0 rad, got " +
                    std::to_string(maxTheta_rad));
    const SimTK::SimbodyMatterSubsystem& matter = model.getMatterSubsystem();
    const SimTK::MobilizedBody& scapula = matter.getMobilizedBody(model.getBodyIndex("scapula"));
    const SimTK::MobilizedBody& clavicle = matter.getMobilizedBody(model.getBodyIndex("clavicle"));
    const SimTK::Transform X_GF = clavicle.getBodyTransform(state) * scapula.getInboardFrame(state);
    m_o_G = toEigen(X_GF.p());
    m_axis_G = axis_G.normalized();
    m_e1_G = m_axis_G.unitOrthogonal();
    m_e2_G = m_axis_G.cross(m_e1_G);
    const SimTK::Rotation R_GS0 = scapula.getBodyRotation(state);
    const SimTK::Rotation R_GF = X_GF.R();
    const SimTK::Rotation R_SM = scapula.getOutboardFrame(state).R();
    SimTK::State probe = state;
    const int n = contact->getNumPoints();
    Eigen::VectorXd d0(n);
    for (int i = 0; i < n; ++i)
        d0[i] = contact->calcSignedDistance_m(state, i);
    // distances of the contact points at (theta, alpha, beta) minus those of the start
    auto distances = [&](double theta, double alpha, double beta) {
        const Eigen::Matrix3d R =
            Eigen::Matrix3d(Eigen::AngleAxisd(alpha, m_e1_G) * Eigen::AngleAxisd(beta, m_e2_G) *
                            Eigen::AngleAxisd(theta, m_axis_G));
        SimTK::Rotation R_G;
        R_G.setRotationFromApproximateMat33(toMat33(R));
        scapula.setQToFitRotation(probe, ~R_GF * (R_G * R_GS0) * R_SM);
        model.getSystem().realize(probe, SimTK::Stage::Position);
        Eigen::VectorXd d(n);
        for (int i = 0; i < n; ++i)
            d[i] = contact->calcSignedDistance_m(probe, i) - d0[i];
        return d;
    };
    const int grid = std::max(8, static_cast<int>(std::ceil(maxTheta_rad / (0.5 * M_PI / 180))));
    Eigen::VectorXd thetas(grid + 1), alphas(grid + 1), betas(grid + 1);
    double alpha = 0, beta = 0;
    for (int g = 0; g <= grid; ++g) {
        const double theta = maxTheta_rad * g / grid;
        const double h = 1e-6;
        for (int it = 0; it < 20; ++it) {
            const Eigen::VectorXd r = distances(theta, alpha, beta);
            Eigen::MatrixXd J(n, 2);
            J.col(0) = (distances(theta, alpha + h, beta) - r) / h;
            J.col(1) = (distances(theta, alpha, beta + h) - r) / h;
            const Eigen::Vector2d step = J.colPivHouseholderQr().solve(-r);
            alpha += step[0];
            beta += step[1];
            if (step.norm() < 1e-9)
                break;
        }
        thetas[g] = theta;
        alphas[g] = alpha;
        betas[g] = beta;
        m_worstDistanceChange_m =
            std::max(m_worstDistanceChange_m, distances(theta, alpha, beta).cwiseAbs().maxCoeff());
        m_worstPlaneDistanceChange_m =
            std::max(m_worstPlaneDistanceChange_m, distances(theta, 0, 0).cwiseAbs().maxCoeff());
    }
    const int degree = 4;
    Eigen::MatrixXd V(grid + 1, degree + 1);
    for (int g = 0; g <= grid; ++g)
        for (int k = 0; k <= degree; ++k)
            V(g, k) = std::pow(thetas[g], k);
    m_alphaCoefficients = V.colPivHouseholderQr().solve(alphas);
    m_betaCoefficients = V.colPivHouseholderQr().solve(betas);
    m_worstFitError_rad = std::max((V * m_alphaCoefficients - alphas).cwiseAbs().maxCoeff(),
                                   (V * m_betaCoefficients - betas).cwiseAbs().maxCoeff());
    m_finalTilt_rad = alphas[grid];
    m_finalRotation_rad = betas[grid];
}

Eigen::Matrix3d ScapulaGlide::calcRotation(double theta_rad) const {
    double alpha = 0, beta = 0, power = 1;
    for (Eigen::Index k = 0; k < m_alphaCoefficients.size(); ++k, power *= theta_rad) {
        alpha += m_alphaCoefficients[k] * power;
        beta += m_betaCoefficients[k] * power;
    }
    return Eigen::Matrix3d(Eigen::AngleAxisd(alpha, m_e1_G) * Eigen::AngleAxisd(beta, m_e2_G) *
                           Eigen::AngleAxisd(theta_rad, m_axis_G));
}

Eigen::Vector3d ScapulaGlide::move(double theta_rad, const Eigen::Vector3d& p_G_m) const {
    return m_o_G + calcRotation(theta_rad) * (p_G_m - m_o_G);
}

GlidingPointTarget::GlidingPointTarget(std::shared_ptr<const ScapulaGlide> glide,
                                       const Eigen::Vector3d& axis_G,
                                       const Eigen::Vector3d& onScapula_G_m,
                                       const Eigen::Vector3d& offset_G_m,
                                       const MinimumJerkAngle& elevation, double scapulaShare)
    : m_glide(std::move(glide)),
      m_axis(axis_G.normalized()),
      m_onScapula(onScapula_G_m),
      m_offset(offset_G_m),
      m_elevation(elevation),
      m_scapulaShare(scapulaShare) {
    if (!m_glide)
        throw Error("GlidingPointTarget: no scapula glide");
}

Eigen::Vector3d GlidingPointTarget::calcPosition(double time_s) const {
    double th, thd, thdd;
    m_elevation.calc(time_s, th, thd, thdd);
    return m_glide->move(m_scapulaShare * th, m_onScapula) +
           Eigen::AngleAxisd(th, m_axis) * m_offset;
}

void GlidingPointTarget::calcTarget(double time_s, Eigen::Vector3d& p_G_m, Eigen::Vector3d& v_G_mps,
                                    Eigen::Vector3d& a_G_mps2) const {
    const double h = 1e-4;
    p_G_m = calcPosition(time_s);
    const Eigen::Vector3d pp = calcPosition(time_s + h), pm = calcPosition(time_s - h);
    v_G_mps = (pp - pm) / (2 * h);
    a_G_mps2 = (pp - 2 * p_G_m + pm) / (h * h);
}

FullShoulderElevation makeFullShoulderElevation(const FullShoulderModel& model,
                                                const SimTK::State& state,
                                                const FullShoulderElevationOptions& options) {
    if (!std::isfinite(options.angle_rad) || !(options.duration_s > 0) ||
        !std::isfinite(options.duration_s) || !std::isfinite(options.start_s))
        throw Error(
            "full-shoulder elevation: the angle and start must be finite and the "
            "duration finite and > 0");
    if (!(options.scapulaShare >= 0 && options.scapulaShare < 1))
        throw Error("full-shoulder elevation: the scapula's share must be in [0, 1), got " +
                    std::to_string(options.scapulaShare));
    if (!(options.scapulaWeight >= 0) || !std::isfinite(options.scapulaWeight))
        throw Error(
            "full-shoulder elevation: the scapula targets' weight must be finite and "
            ">= 0");
    FullShoulderElevation out;
    out.plane = calcFullShoulderScapularPlane(model, state);
    out.angle = MinimumJerkAngle{options.angle_rad, options.start_s, options.duration_s};
    // a glide over at least a degree, so that its fit is defined for a share of 0 too
    const double maxTheta =
        std::max(options.scapulaShare * std::abs(options.angle_rad), M_PI / 180);
    out.glide = std::make_shared<ScapulaGlide>(model, state, out.plane.axis_G, maxTheta);
    const SimTK::MobilizedBodyIndex humerus = model.getBodyIndex("humerus");
    const SimTK::MobilizedBodyIndex scapula = model.getBodyIndex("scapula");
    for (const char* name : {"EM", "EL"}) {
        const Eigen::Vector3d p = model.findLandmarkLocationInGround(state, "humerus", name);
        out.targets.push_back({Landmark{name, humerus, model.getLandmarkStation("humerus", name)},
                               std::make_shared<GlidingPointTarget>(
                                   out.glide, out.plane.axis_G, out.plane.centre_G_m,
                                   p - out.plane.centre_G_m, out.angle, options.scapulaShare),
                               1.0});
    }
    if (options.scapulaWeight > 0)
        for (const char* name : {"AA", "TS", "AI"}) {
            const Eigen::Vector3d p = model.findLandmarkLocationInGround(state, "scapula", name);
            out.targets.push_back(
                {Landmark{name, scapula, model.getLandmarkStation("scapula", name)},
                 std::make_shared<GlidingPointTarget>(out.glide, out.plane.axis_G, p,
                                                      Eigen::Vector3d::Zero(), out.angle,
                                                      options.scapulaShare),
                 options.scapulaWeight});
        }
    return out;
}

}  // namespace shellmuscle
