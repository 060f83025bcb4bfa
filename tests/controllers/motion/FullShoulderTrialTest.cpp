// Targets of a motion-capture trial on the full shoulder (makeFullShoulderTrial) from synthetic
// markers made of the default model's own landmarks in a laboratory frame.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>
#include <shellmuscle/controllers/motion/FullShoulderElevation.h>
#include <shellmuscle/controllers/motion/FullShoulderTrial.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {
namespace {

// The model's landmarks at the rest state, in ground.
struct RestLandmarks {
    Eigen::Vector3d ij, c7, px, t8, gh, em, el, aa, ts, ai;
};

// Where each subject landmark is at time t (model ground).
struct Pose {
    Eigen::Vector3d gh, em, el, aa, ts, ai;
};

class FullShoulderTrialTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        FullShoulderOptions options;
        options.surfaceMuscles = false;
        s_model = FullShoulderModel::makeDefault(options).release();
        s_state = new SimTK::State(s_model->initializeState());
    }
    static void TearDownTestSuite() {
        delete s_state;
        delete s_model;
    }

    static RestLandmarks rest() {
        const auto at = [](const char* bone, const char* name) {
            return s_model->findLandmarkLocationInGround(*s_state, bone, name);
        };
        const SimTK::MobilizedBody& humerus =
            s_model->getMatterSubsystem().getMobilizedBody(s_model->getBodyIndex("humerus"));
        RestLandmarks r;
        r.ij = at("thorax", "IJ");
        r.c7 = at("thorax", "C7");
        r.px = at("thorax", "PX");
        r.t8 = at("thorax", "T8");
        r.gh = toEigen(humerus.findStationLocationInGround(
            *s_state, toVec3(s_model->getDescription().humeralHead.p_HCentre_m)));
        r.em = at("humerus", "EM");
        r.el = at("humerus", "EL");
        r.aa = at("scapula", "AA");
        r.ts = at("scapula", "TS");
        r.ai = at("scapula", "AI");
        return r;
    }

    // Markers of the Seth et al. trials' names at the poses, seen from a laboratory frame
    // (p_lab = R_L p + o_L); `mirror` puts them on the other side of the mid-sagittal plane.
    static MarkerTrajectories makeMarkers(const std::vector<double>& times,
                                          const std::function<Pose(double)>& pose,
                                          bool mirror = false) {
        const RestLandmarks r = rest();
        const Eigen::Matrix3d R_L =
            Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
        const Eigen::Vector3d o_L(0.3, -0.2, 1.1);
        const int F = static_cast<int>(times.size());
        std::vector<Eigen::Matrix3Xd> p(9, Eigen::Matrix3Xd(3, F));
        Eigen::VectorXd t(F);
        for (int k = 0; k < F; ++k) {
            t[k] = times[k];
            const Pose q = pose(times[k]);
            const std::vector<Eigen::Vector3d> points = {q.gh,
                                                         0.5 * (q.em + q.el),
                                                         q.el,
                                                         0.5 * (r.px + r.t8),
                                                         0.5 * (r.ij + r.c7),
                                                         r.ij,
                                                         q.ts,
                                                         q.aa,
                                                         q.ai};
            for (int m = 0; m < 9; ++m) {
                Eigen::Vector3d g = points[m];
                if (mirror)
                    g.z() = 2 * r.ij.z() - g.z();
                p[m].col(k) = R_L * g + o_L;
            }
        }
        return MarkerTrajectories(
            {"gu", "centelbow", "EpL", "centpxt8", "centijc7", "ij", "ts", "aa", "ai"}, t, p,
            "synthetic.trc");
    }

    static std::vector<double> frameTimes(int n = 41, double dt = 0.01) {
        std::vector<double> t;
        for (int k = 0; k < n; ++k)
            t.push_back(dt * k);
        return t;
    }

    static Eigen::Vector3d targetAt(const FullShoulderTrial& trial, int l, double t) {
        Eigen::Vector3d p, v, a;
        trial.targets.at(l).target->calcTarget(t, p, v, a);
        return p;
    }

    // The humerus turning about its head centre in the scapular plane, the girdle at rest.
    static Pose armRaised(double t) {
        const RestLandmarks r = rest();
        const FullShoulderScapularPlane plane = calcFullShoulderScapularPlane(*s_model, *s_state);
        const Eigen::Matrix3d R = Eigen::AngleAxisd(1.5 * t, plane.axis_G).toRotationMatrix();
        return Pose{r.gh, r.gh + R * (r.em - r.gh), r.gh + R * (r.el - r.gh), r.aa, r.ts, r.ai};
    }

    static FullShoulderModel* s_model;
    static SimTK::State* s_state;
};

FullShoulderModel* FullShoulderTrialTest::s_model = nullptr;
SimTK::State* FullShoulderTrialTest::s_state = nullptr;

// With the subject's own landmarks as markers, both placements give the landmarks back: the
// thorax registration undoes the laboratory frame, and the humerus turning on a girdle at rest
// needs no girdle motion.
TEST_F(FullShoulderTrialTest, OwnLandmarksComeBackInBothPlacements) {
    const MarkerTrajectories markers = makeMarkers(frameTimes(), armRaised);
    for (TrialPlacement placement : {TrialPlacement::Markers, TrialPlacement::SubjectMotion}) {
        FullShoulderTrialOptions options;
        options.cutoff_Hz = 0;
        options.placement = placement;
        options.modelStart_s = 1.5;
        const FullShoulderTrial trial =
            makeFullShoulderTrial(*s_model, *s_state, markers, "synthetic.trc", options);
        ASSERT_EQ(trial.targets.size(), 5u);
        EXPECT_FALSE(trial.mirrored);
        EXPECT_LT(trial.worstThoraxResidual_m, 1e-9);
        EXPECT_NEAR(trial.duration_s, 0.4, 1e-12);
        const auto elevation_deg = [](const Pose& q) {
            return std::acos(-(0.5 * (q.em + q.el) - q.gh).normalized().y()) * 180 / M_PI;
        };
        EXPECT_NEAR(trial.startElevation_deg, elevation_deg(armRaised(0)), 1e-6);
        EXPECT_NEAR(trial.maxElevation_deg, elevation_deg(armRaised(0.4)), 1e-6);
        for (double t : {0.0, 0.1, 0.25, 0.4}) {
            const Pose q = armRaised(t);
            const std::vector<Eigen::Vector3d> expected = {q.em, q.el, q.aa, q.ts, q.ai};
            for (int l = 0; l < 5; ++l)
                EXPECT_LT((targetAt(trial, l, 1.5 + t) - expected[l]).norm(), 1e-6)
                    << trial.targets[l].landmark.name << " at " << t << " s, placement "
                    << static_cast<int>(placement);
        }
        // before the window the targets hold its first frame
        EXPECT_LT((targetAt(trial, 0, 0.5) - rest().em).norm(), 1e-6);
        EXPECT_EQ(trial.targets[2].weight, options.scapulaWeight);
    }
}

// A trial of the other arm is mirrored onto the model's side.
TEST_F(FullShoulderTrialTest, OtherSideIsMirrored) {
    FullShoulderTrialOptions options;
    options.cutoff_Hz = 0;
    options.placement = TrialPlacement::Markers;
    const FullShoulderTrial trial = makeFullShoulderTrial(
        *s_model, *s_state, makeMarkers(frameTimes(), armRaised, true), "left.trc", options);
    EXPECT_TRUE(trial.mirrored);
    const Pose q = armRaised(0.3);
    EXPECT_LT((targetAt(trial, 0, 0.3) - q.em).norm(), 1e-6);
    EXPECT_LT((targetAt(trial, 4, 0.3) - q.ai).norm(), 1e-6);
}

// A scapula gliding on the thorax about the model's own AC joint (ScapulaGlide) and a humerus
// carried by it: reachable by the model's girdle, so that the girdle fit can find it again.
TEST_F(FullShoulderTrialTest, GirdleFitFollowsAReachableGlide) {
    const FullShoulderScapularPlane plane = calcFullShoulderScapularPlane(*s_model, *s_state);
    const double maxTheta = 0.3;
    const ScapulaGlide glide(*s_model, *s_state, plane.axis_G, maxTheta);
    const RestLandmarks r = rest();
    // the glide relative to its start (its polynomials leave a tiny turn at theta = 0) about
    // the AC ball's centre
    const SimTK::SimbodyMatterSubsystem& matter = s_model->getMatterSubsystem();
    const SimTK::MobilizedBody& scapula = matter.getMobilizedBody(s_model->getBodyIndex("scapula"));
    const SimTK::MobilizedBody& clavicle =
        matter.getMobilizedBody(s_model->getBodyIndex("clavicle"));
    const Eigen::Vector3d o =
        toEigen((clavicle.getBodyTransform(*s_state) * scapula.getInboardFrame(*s_state)).p());
    const Eigen::Matrix3d R_0 = glide.calcRotation(0);
    const auto relative = [&](double theta) {
        return Eigen::Matrix3d(glide.calcRotation(theta) * R_0.transpose());
    };
    const auto glided = [&](double t) {
        const Eigen::Matrix3d R = relative(maxTheta * t / 0.4);
        const auto move = [&](const Eigen::Vector3d& p) {
            return Eigen::Vector3d(o + R * (p - o));
        };
        const Eigen::Vector3d gh = move(r.gh);
        return Pose{
            gh, gh + R * (r.em - r.gh), gh + R * (r.el - r.gh), move(r.aa), move(r.ts), move(r.ai)};
    };
    const MarkerTrajectories markers = makeMarkers(frameTimes(), glided);
    const Eigen::Matrix3d R_end = relative(maxTheta);
    const double glideAngle_deg = std::acos(0.5 * (R_end.trace() - 1)) * 180 / M_PI;
    // Without the contact and ligament terms the fit must find the glide itself: it is a
    // rotation about the AC joint alone.
    FullShoulderTrialOptions exact;
    exact.cutoff_Hz = 0;
    exact.contactWeight = 1e-9;
    exact.liftOffWeight = 1e-9;
    const FullShoulderTrial free =
        makeFullShoulderTrial(*s_model, *s_state, markers, "glide.trc", exact);
    EXPECT_NEAR(free.maxScapulaRotation_deg, glideAngle_deg, 1e-6);
    EXPECT_LT(free.worstScapulaFit_m, 1e-6);
    for (double t : {0.0, 0.2, 0.4}) {
        const Pose q = glided(t);
        const std::vector<Eigen::Vector3d> expected = {q.em, q.el, q.aa, q.ts, q.ai};
        for (int l = 0; l < 5; ++l)
            EXPECT_LT((targetAt(free, l, t) - expected[l]).norm(), 1e-6)
                << free.targets[l].landmark.name << " at " << t << " s";
    }
    // With them (the defaults) the fit gives up some of the glide to keep the scapula out of
    // the thorax, which the glide enters, and the bones keep their shapes.
    FullShoulderTrialOptions options;
    options.cutoff_Hz = 0;
    const FullShoulderTrial trial =
        makeFullShoulderTrial(*s_model, *s_state, markers, "glide.trc", options);
    std::printf(
        "glide of %.1f deg: scapula targets within %.3f mm of it; contact points enter "
        "the thorax or lift off by up to %.3f mm (the glide's own distance change "
        "%.3f mm)\n",
        glideAngle_deg, 1e3 * trial.worstScapulaFit_m, 1e3 * trial.worstContactDistanceChange_m,
        1e3 * glide.getWorstDistanceChange_m());
    EXPECT_LT(trial.worstScapulaFit_m, 10e-3);
    for (double t : {0.0, 0.2, 0.4}) {
        std::vector<Eigen::Vector3d> got;
        for (int l = 0; l < 5; ++l)
            got.push_back(targetAt(trial, l, t));
        EXPECT_NEAR((got[2] - got[3]).norm(), (r.aa - r.ts).norm(), 1e-6);
        EXPECT_NEAR((got[3] - got[4]).norm(), (r.ts - r.ai).norm(), 1e-6);
        EXPECT_NEAR((got[2] - got[4]).norm(), (r.aa - r.ai).norm(), 1e-6);
        EXPECT_NEAR((got[0] - got[1]).norm(), (r.em - r.el).norm(), 1e-6);
    }
}

TEST_F(FullShoulderTrialTest, BadInputIsReportedWithTheFileAndTheName) {
    const MarkerTrajectories markers = makeMarkers(frameTimes(), armRaised);
    const auto message = [&](const FullShoulderTrialOptions& options) {
        try {
            makeFullShoulderTrial(*s_model, *s_state, markers, "synthetic.trc", options);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    FullShoulderTrialOptions unknown;
    unknown.inferiorAngle = "AI_scapula";
    EXPECT_NE(message(unknown).find("synthetic.trc"), std::string::npos) << message(unknown);
    EXPECT_NE(message(unknown).find("'AI_scapula'"), std::string::npos) << message(unknown);
    FullShoulderTrialOptions window;
    window.start_s = 0.395;
    window.end_s = 0.5;
    EXPECT_NE(message(window).find("fewer than 4 frames"), std::string::npos) << message(window);
    FullShoulderTrialOptions reversed;
    reversed.start_s = 0.3;
    reversed.end_s = 0.1;
    EXPECT_NE(message(reversed).find("must come after"), std::string::npos);
    FullShoulderTrialOptions weight;
    weight.scapulaWeight = -1;
    EXPECT_NE(message(weight).find("scapula weight"), std::string::npos);
    FullShoulderTrialOptions landmark;
    landmark.scapulaLandmarks = {"AA", "PC"};
    EXPECT_NE(message(landmark).find("'PC'"), std::string::npos) << message(landmark);
    FullShoulderTrialOptions acromion;
    acromion.scapulaLandmarks = {"AA"};
    const FullShoulderTrial onlyAa =
        makeFullShoulderTrial(*s_model, *s_state, markers, "synthetic.trc", acromion);
    ASSERT_EQ(onlyAa.targets.size(), 3u);
    EXPECT_EQ(onlyAa.targets[2].landmark.name, "AA");
    FullShoulderTrialOptions contact;
    contact.contactWeight = 0;
    EXPECT_NE(message(contact).find("contact weight"), std::string::npos);
    EXPECT_THROW(makeFullShoulderTrial(*s_model, *s_state, "/no/such/trial.trc"), Error);
}

}  // namespace
}  // namespace shellmuscle
