#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/forces/ScapulothoracicContactForce.h>
#include <shellmuscle/controllers/motion/FullShoulderTrial.h>
#include <shellmuscle/controllers/motion/TrcFile.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace shellmuscle {

namespace {

double rotationAngle_deg(const Eigen::Matrix3d& R) {
    return std::acos(std::clamp(0.5 * (R.trace() - 1), -1.0, 1.0)) * 180 / M_PI;
}

double elevation_deg(const Eigen::Vector3d& arm_G) {
    return std::acos(std::clamp(-arm_G.normalized().y(), -1.0, 1.0)) * 180 / M_PI;
}

Eigen::Matrix3d exponential(const Eigen::Vector3d& w) {
    const double angle = w.norm();
    if (angle < 1e-300)
        return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

// The pose of the model's girdle (clavicle on SC, scapula on AC) that comes closest to wanted
// positions of the scapula's landmarks while its scapulothoracic contact points keep their
// distances to the thorax: Levenberg-Marquardt over the two bones' rotations in ground (rotation
// vectors applied to their poses in the fitting state), derivatives by forward differences.
class GirdleFit {
public:
    GirdleFit(const FullShoulderModel& model, const SimTK::State& state,
              std::vector<SimTK::Vec3> stations_S_m, const FullShoulderTrialOptions& options)
        : m_model(model),
          m_probe(state),
          m_clavicle(model.getMatterSubsystem().getMobilizedBody(model.getBodyIndex("clavicle"))),
          m_scapula(model.getMatterSubsystem().getMobilizedBody(model.getBodyIndex("scapula"))),
          m_contact(model.getSkeleton().findScapulothoracicContact()),
          m_stations(std::move(stations_S_m)),
          m_contactWeight(options.contactWeight),
          m_liftOffWeight(options.liftOffWeight),
          m_positionWeight(options.scapulaPositionWeight) {
        model.getSystem().realize(m_probe, SimTK::Stage::Position);
        m_R_GC0 = toEigen(m_clavicle.getBodyRotation(state));
        const Eigen::Vector3d sc = model.findLandmarkLocationInGround(m_probe, "clavicle", "SC");
        const Eigen::Vector3d ac = model.findLandmarkLocationInGround(m_probe, "clavicle", "AC");
        m_clavicleAxis_G = (ac - sc).normalized();
        m_R_GS0 = toEigen(m_scapula.getBodyRotation(state));
        if (m_contact)
            for (int i = 0; i < m_contact->getNumPoints(); ++i)
                m_d0.push_back(m_contact->calcSignedDistance_m(m_probe, i));
        for (const TensionOnlyLigament* ligament : model.getSkeleton().getLigaments()) {
            m_ligaments.push_back(ligament);
            m_ligamentLength0_m.push_back(ligament->calcLength_m(m_probe));
        }
    }

    // Moves the probe to the rotations w (clavicle's, scapula's) and returns the residuals:
    // station positions minus `wanted` (m), then weighted changes of the contact distances.
    Eigen::VectorXd calcResiduals(const Eigen::Matrix<double, 6, 1>& w,
                                  const std::vector<Eigen::Vector3d>& wanted) {
        pose(w);
        const int ns = static_cast<int>(m_stations.size());
        const int nc = static_cast<int>(m_d0.size());
        Eigen::VectorXd r(3 * ns + 3 + nc + static_cast<int>(m_ligaments.size()) + 1);
        // the stations about their centroid against the wanted ones about theirs (the
        // orientation, in metres), then the centroids (the position, weighted)
        std::vector<Eigen::Vector3d> p(ns);
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero(),
                        wantedCentroid = Eigen::Vector3d::Zero();
        for (int j = 0; j < ns; ++j) {
            p[j] = toEigen(m_scapula.findStationLocationInGround(m_probe, m_stations[j]));
            centroid += p[j] / ns;
            wantedCentroid += wanted[j] / ns;
        }
        for (int j = 0; j < ns; ++j)
            r.segment<3>(3 * j) = (p[j] - centroid) - (wanted[j] - wantedCentroid);
        r.segment<3>(3 * ns) = m_positionWeight * (centroid - wantedCentroid);
        for (int i = 0; i < nc; ++i) {
            const double d = m_contact->calcSignedDistance_m(m_probe, i);
            const double into = std::min(d - (isTouching(i) ? m_d0[i] : 0.0), 0.0);
            const double off = isTouching(i) ? std::max(d - m_d0[i], 0.0) : 0.0;
            r[3 * ns + 3 + i] = m_contactWeight * into + m_liftOffWeight * off;
        }
        for (size_t l = 0; l < m_ligaments.size(); ++l)
            r[3 * ns + 3 + nc + static_cast<int>(l)] =
                m_contactWeight *
                std::max(m_ligaments[l]->calcLength_m(m_probe) - m_ligamentLength0_m[l], 0.0);
        // the clavicle's spin about SC-AC moves no landmark (the AC joint turns back): kept small
        r[r.size() - 1] = 1e-3 * w.head<3>().dot(m_clavicleAxis_G);
        return r;
    }

    // Solves from `w` (the previous frame's solution) and leaves the probe at the solution.
    void solve(Eigen::Matrix<double, 6, 1>& w, const std::vector<Eigen::Vector3d>& wanted) {
        double lambda = 1e-6;
        Eigen::VectorXd r = calcResiduals(w, wanted);
        const double h = 1e-7;
        for (int it = 0; it < 30; ++it) {
            Eigen::MatrixXd J(r.size(), 6);
            for (int k = 0; k < 6; ++k) {
                Eigen::Matrix<double, 6, 1> wk = w;
                wk[k] += h;
                J.col(k) = (calcResiduals(wk, wanted) - r) / h;
            }
            const Eigen::MatrixXd A = J.transpose() * J;
            const Eigen::VectorXd g = J.transpose() * r;
            bool improved = false;
            for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
                Eigen::MatrixXd Ad = A;
                Ad.diagonal().array() += lambda * (1 + A.diagonal().array());
                const Eigen::Matrix<double, 6, 1> step = Ad.ldlt().solve(-g);
                const Eigen::VectorXd rTrial = calcResiduals(w + step, wanted);
                if (rTrial.squaredNorm() < r.squaredNorm()) {
                    w += step;
                    r = rTrial;
                    lambda = std::max(1e-9, 0.1 * lambda);
                    improved = true;
                    if (step.norm() < 1e-10)
                        it = 30;
                } else {
                    lambda *= 10;
                }
            }
            if (!improved)
                break;
        }
        calcResiduals(w, wanted);
    }

    const SimTK::State& getProbe() const { return m_probe; }
    const SimTK::MobilizedBody& getScapula() const { return m_scapula; }
    int getNumContactPoints() const { return static_cast<int>(m_d0.size()); }
    // Largest change of a touching contact point's distance, or penetration of another, at the
    // probe's pose (m).
    double calcWorstDistanceChange_m() const {
        double worst = 0;
        for (int i = 0; i < static_cast<int>(m_d0.size()); ++i) {
            const double d = m_contact->calcSignedDistance_m(m_probe, i);
            worst = std::max(worst, isTouching(i) ? std::abs(d - m_d0[i]) : -std::min(d, 0.0));
        }
        return worst;
    }

private:
    // Points within 2 mm of the thorax at the start stay at their distance (they slide on it);
    // the others may lift off but not enter it.
    bool isTouching(int i) const { return m_d0[i] < 2e-3; }

    void pose(const Eigen::Matrix<double, 6, 1>& w) {
        const SimTK::Transform X_GFc =
            m_clavicle.getParentMobilizedBody().getBodyTransform(m_probe) *
            m_clavicle.getInboardFrame(m_probe);
        m_clavicle.setQToFitRotation(m_probe, ~X_GFc.R() *
                                                  toRotation(exponential(w.head<3>()) * m_R_GC0) *
                                                  m_clavicle.getOutboardFrame(m_probe).R());
        m_model.getSystem().realize(m_probe, SimTK::Stage::Position);
        const SimTK::Transform X_GFs =
            m_clavicle.getBodyTransform(m_probe) * m_scapula.getInboardFrame(m_probe);
        m_scapula.setQToFitRotation(m_probe, ~X_GFs.R() *
                                                 toRotation(exponential(w.tail<3>()) * m_R_GS0) *
                                                 m_scapula.getOutboardFrame(m_probe).R());
        m_model.getSystem().realize(m_probe, SimTK::Stage::Position);
    }

    const FullShoulderModel& m_model;
    SimTK::State m_probe;
    const SimTK::MobilizedBody& m_clavicle;
    const SimTK::MobilizedBody& m_scapula;
    const ScapulothoracicContactForce* m_contact;
    std::vector<SimTK::Vec3> m_stations;
    double m_contactWeight, m_liftOffWeight, m_positionWeight;
    Eigen::Matrix3d m_R_GC0, m_R_GS0;
    Eigen::Vector3d m_clavicleAxis_G;
    std::vector<double> m_d0;
    std::vector<const TensionOnlyLigament*> m_ligaments;
    std::vector<double> m_ligamentLength0_m;
};

}  // namespace

FullShoulderTrial makeFullShoulderTrial(const FullShoulderModel& model, const SimTK::State& state,
                                        const std::string& trcPath,
                                        const FullShoulderTrialOptions& options) {
    return makeFullShoulderTrial(model, state, readTrcFile(trcPath), trcPath, options);
}

FullShoulderTrial makeFullShoulderTrial(const FullShoulderModel& model, const SimTK::State& state,
                                        MarkerTrajectories markers, const std::string& source,
                                        const FullShoulderTrialOptions& options) {
    const std::string where = "full-shoulder trial '" + source + "': ";
    if (!(options.scapulaWeight >= 0) || !std::isfinite(options.scapulaWeight))
        throw Error(where + "the scapula weight must be finite and >= 0, got " +
                    std::to_string(options.scapulaWeight));
    for (const std::string& name : options.scapulaLandmarks)
        if (name != "AA" && name != "TS" && name != "AI")
            throw Error(where + "no scapula landmark '" + name + "' to track (AA, TS, AI)");
    if (!(options.contactWeight > 0) || !std::isfinite(options.contactWeight))
        throw Error(where + "the contact weight must be finite and > 0, got " +
                    std::to_string(options.contactWeight));
    if (!(options.liftOffWeight >= 0) || !std::isfinite(options.liftOffWeight))
        throw Error(where + "the lift-off weight must be finite and >= 0, got " +
                    std::to_string(options.liftOffWeight));
    if (!(options.scapulaPositionWeight > 0) || !std::isfinite(options.scapulaPositionWeight))
        throw Error(where + "the scapula position weight must be finite and > 0, got " +
                    std::to_string(options.scapulaPositionWeight));
    if (!std::isfinite(options.modelStart_s))
        throw Error(where + "the model start time must be finite");
    if (!(options.end_s > options.start_s))
        throw Error(where + "the window's end (" + std::to_string(options.end_s) +
                    " s) must come after its start (" + std::to_string(options.start_s) + " s)");
    // every marker looked up before any work, so a wrong name is the first thing reported
    const auto index = [&](const std::string& name) { return markers.getMarkerIndex(name); };
    const int iIj = index(options.ij), iIjc7 = index(options.ijc7), iPxt8 = index(options.pxt8);
    const int iGu = index(options.glenohumeral), iCe = index(options.elbowCentre);
    const int iEpl = index(options.lateralEpicondyle);
    const int iAa = index(options.acromialAngle), iTs = index(options.trigonumSpinae);
    const int iAi = index(options.inferiorAngle);
    markers.fillGaps();
    if (options.cutoff_Hz > 0)
        markers.lowPassFilter(options.cutoff_Hz);

    const Eigen::VectorXd& times = markers.getTimes_s();
    std::vector<int> frames;
    for (int k = 0; k < markers.getNumFrames(); ++k)
        if (times[k] >= options.start_s - 1e-9 && times[k] <= options.end_s + 1e-9)
            frames.push_back(k);
    if (frames.size() < 4) {
        std::ostringstream msg;
        msg << where << "fewer than 4 frames in [" << options.start_s << ", " << options.end_s
            << "] s (the file covers " << (times.size() ? times[0] : 0) << " to "
            << (times.size() ? times[times.size() - 1] : 0) << " s)";
        throw Error(msg.str());
    }
    const int F = static_cast<int>(frames.size());

    const auto landmark = [&](const char* bone, const char* name) {
        return model.findLandmarkLocationInGround(state, bone, name);
    };
    const Eigen::Vector3d ij = landmark("thorax", "IJ");
    const std::vector<Eigen::Vector3d> thoraxModel = {
        ij, 0.5 * (ij + landmark("thorax", "C7")),
        0.5 * (landmark("thorax", "PX") + landmark("thorax", "T8"))};
    const SimTK::MobilizedBody& humerus =
        model.getMatterSubsystem().getMobilizedBody(model.getBodyIndex("humerus"));
    const Eigen::Vector3d c0 = toEigen(humerus.findStationLocationInGround(
        state, toVec3(model.getDescription().humeralHead.p_HCentre_m)));
    const Eigen::Vector3d em0 = landmark("humerus", "EM"), el0 = landmark("humerus", "EL");
    const std::vector<Eigen::Vector3d> scapula0 = {
        landmark("scapula", "AA"), landmark("scapula", "TS"), landmark("scapula", "AI")};

    FullShoulderTrial out;
    out.duration_s = times[frames.back()] - times[frames.front()];
    // per frame: the markers in the model's ground, the frame's thorax onto the model's
    const auto at = [&](int marker, int k) { return markers.getPositions_m(marker).col(k); };
    struct Frame {
        Eigen::Vector3d gu, em, el, aa, ts, ai;
    };
    std::vector<Frame> registered(F);
    for (int i = 0; i < F; ++i) {
        const int k = frames[i];
        const RigidTransform X =
            calcRigidRegistration({at(iIj, k), at(iIjc7, k), at(iPxt8, k)}, thoraxModel);
        if (i == 0)
            out.registration = X;
        out.worstThoraxResidual_m = std::max(out.worstThoraxResidual_m, X.rmsResidual_m);
        const auto map = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
            return X.R * p + X.p_offset_m;
        };
        Frame& f = registered[i];
        f.gu = map(at(iGu, k));
        f.el = map(at(iEpl, k));
        f.em = map(2 * at(iCe, k) - at(iEpl, k));
        f.aa = map(at(iAa, k));
        f.ts = map(at(iTs, k));
        f.ai = map(at(iAi, k));
    }
    // a trial of the other arm: mirrored through the mid-sagittal plane through IJ
    out.mirrored = (registered[0].gu.z() - ij.z()) * (c0.z() - ij.z()) < 0;
    if (out.mirrored)
        for (Frame& f : registered)
            for (Eigen::Vector3d* p : {&f.gu, &f.em, &f.el, &f.aa, &f.ts, &f.ai})
                p->z() = 2 * ij.z() - p->z();

    Eigen::VectorXd t(F);
    std::vector<Eigen::Matrix3Xd> samples(5, Eigen::Matrix3Xd(3, F));
    std::vector<Eigen::Matrix3Xd> subject(6, Eigen::Matrix3Xd(3, F));
    const Frame& first = registered[0];
    const std::vector<Eigen::Vector3d> scapulaFirst = {first.aa, first.ts, first.ai};
    out.maxElevation_deg = -1;
    // the girdle pose of each frame: the subject's scapula motion made reachable by the model
    const SimTK::MobilizedBody& scapulaBody =
        model.getMatterSubsystem().getMobilizedBody(model.getBodyIndex("scapula"));
    const std::vector<SimTK::Vec3> stations = {model.getLandmarkStation("scapula", "AA"),
                                               model.getLandmarkStation("scapula", "TS"),
                                               model.getLandmarkStation("scapula", "AI")};
    const SimTK::Vec3 centre_S = scapulaBody.findStationAtGroundPoint(state, toVec3(c0));
    std::unique_ptr<GirdleFit> fit;
    if (options.placement == TrialPlacement::SubjectMotion)
        fit = std::make_unique<GirdleFit>(model, state, stations, options);
    Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < F; ++i) {
        const Frame& f = registered[i];
        t[i] = options.modelStart_s + times[frames[i]] - times[frames[0]];
        Eigen::Vector3d em, el, centre;
        std::vector<Eigen::Vector3d> scapula;
        if (options.placement == TrialPlacement::Markers) {
            em = f.em;
            el = f.el;
            centre = f.gu;
            scapula = {f.aa, f.ts, f.ai};
        } else {
            RigidTransform S;
            try {
                S = calcRigidRegistration(scapulaFirst, {f.aa, f.ts, f.ai});
            } catch (const Error& e) {
                std::ostringstream msg;
                msg << where << "the scapula markers at t = " << times[frames[i]]
                    << " s: " << e.what();
                throw Error(msg.str());
            }
            out.maxScapulaRotation_deg =
                std::max(out.maxScapulaRotation_deg, rotationAngle_deg(S.R));
            std::vector<Eigen::Vector3d> wanted;
            for (const Eigen::Vector3d& p : scapula0)
                wanted.push_back(S.R * p + S.p_offset_m);
            fit->solve(w, wanted);
            const SimTK::State& probe = fit->getProbe();
            for (int j = 0; j < 3; ++j) {
                scapula.push_back(
                    toEigen(fit->getScapula().findStationLocationInGround(probe, stations[j])));
                out.worstScapulaFit_m =
                    std::max(out.worstScapulaFit_m, (scapula[j] - wanted[j]).norm());
            }
            out.worstContactDistanceChange_m =
                std::max(out.worstContactDistanceChange_m, fit->calcWorstDistanceChange_m());
            centre = toEigen(fit->getScapula().findStationLocationInGround(probe, centre_S));
            const Eigen::Matrix3d R_h = calcRotationAboutOrigin(
                {first.em - first.gu, first.el - first.gu}, {f.em - f.gu, f.el - f.gu});
            em = centre + R_h * (em0 - c0);
            el = centre + R_h * (el0 - c0);
        }
        const Eigen::Vector3d* measured[] = {&f.gu, &f.em, &f.el, &f.aa, &f.ts, &f.ai};
        for (int j = 0; j < 6; ++j)
            subject[j].col(i) = *measured[j];
        samples[0].col(i) = em;
        samples[1].col(i) = el;
        for (int j = 0; j < 3; ++j)
            samples[2 + j].col(i) = scapula[j];
        const double e = elevation_deg(0.5 * (em + el) - centre);
        if (i == 0)
            out.startElevation_deg = e;
        out.maxElevation_deg = std::max(out.maxElevation_deg, e);
    }
    out.samples = MarkerTrajectories({"EM", "EL", "AA", "TS", "AI"}, t, samples, source);
    out.subject = MarkerTrajectories({"GH", "EM", "EL", "AA", "TS", "AI"}, t, subject, source);

    const auto addTarget = [&](const char* bone, const char* name, int sample, double weight) {
        const SimTK::MobilizedBody& body =
            model.getMatterSubsystem().getMobilizedBody(model.getBodyIndex(bone));
        out.targets.push_back(LandmarkTarget{
            Landmark{name, body.getMobilizedBodyIndex(), model.getLandmarkStation(bone, name)},
            std::make_shared<MarkerTargetTrajectory>(out.samples, sample), weight});
    };
    addTarget("humerus", "EM", 0, 1.0);
    addTarget("humerus", "EL", 1, 1.0);
    if (options.scapulaWeight > 0) {
        const char* names[] = {"AA", "TS", "AI"};
        for (int j = 0; j < 3; ++j)
            if (std::find(options.scapulaLandmarks.begin(), options.scapulaLandmarks.end(),
                          names[j]) != options.scapulaLandmarks.end())
                addTarget("scapula", names[j], 2 + j, options.scapulaWeight);
    }
    return out;
}

}  // namespace shellmuscle
