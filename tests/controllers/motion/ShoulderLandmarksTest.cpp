// Shoulder-model landmarks as controller landmarks, and registering the thorax markers of the
// thoracoscapular ABD01.trc (when present) onto the model's thorax landmarks.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/PrimitiveShoulderDescription.h>
#include <shellmuscle/controllers/motion/RigidRegistration.h>
#include <shellmuscle/controllers/motion/ShoulderLandmarks.h>
#include <shellmuscle/controllers/motion/TrcFile.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-12;
// the subject is not the model: registered thorax markers within 3 cm of the model's landmarks
constexpr double kMaxRegistrationResidual_m = 0.03;

class ShoulderLandmarksFixture : public ::testing::Test {
protected:
    void SetUp() override {
        model_ = std::make_unique<ShoulderModel>(makePrimitiveShoulderDescription(),
                                                 makePrimitiveShoulderContactSurfaces());
        state_ = model_->initializeState();
        landmarks_ = makeShoulderLandmarks(*model_);
    }
    std::unique_ptr<ShoulderModel> model_;
    SimTK::State state_;
    std::vector<Landmark> landmarks_;
};

TEST_F(ShoulderLandmarksFixture, LandmarksMatchTheModel) {
    ASSERT_GE(landmarks_.size(), 4u);
    for (const BoneDescription& bone : model_->getDescription().bones) {
        for (const auto& [name, p] : bone.landmarks_B_m) {
            const Eigen::Vector3d expected =
                model_->findLandmarkLocationInGround(state_, bone.name, name);
            int uses = 0;
            for (const BoneDescription& other : model_->getDescription().bones) {
                uses += static_cast<int>(other.landmarks_B_m.count(name));
            }
            const std::string qualified = uses > 1 ? bone.name + "/" + name : name;
            const Eigen::Vector3d got =
                findLandmarkLocations(*model_, state_, landmarks_, {qualified}).front();
            EXPECT_NEAR((got - expected).norm(), 0, kTolerance) << name;
        }
    }
    EXPECT_THROW(findLandmarkLocations(*model_, state_, landmarks_, {"XX"}), Error);
}

TEST_F(ShoulderLandmarksFixture, RegistersAbd01ThoraxMarkers) {
    const std::string path =
        shellmuscle::test::getSharedDataPath("thoracoscapular-seth2019/markers/ABD01.trc").string();
    SHELLMUSCLE_REQUIRE_SHARED_DATA(path);
    MarkerTrajectories markers = readTrcFile(path);
    const std::vector<Eigen::Vector3d> p =
        findLandmarkLocations(*model_, state_, landmarks_, {"IJ", "C7", "PX", "T8"});
    // the file's thorax markers: IJ, the IJ-C7 midpoint and the PX-T8 midpoint
    const RigidTransform X =
        registerToModel(markers, {"ij", "centijc7", "centpxt8"},
                        {p[0], 0.5 * (p[0] + p[1]), 0.5 * (p[2] + p[3])}, 0, 10);
    std::printf("ABD01 thorax registration: RMS residual %.2f mm\n", 1e3 * X.rmsResidual_m);
    EXPECT_NEAR(X.R.determinant(), 1.0, 1e-12);
    EXPECT_LE(X.rmsResidual_m, kMaxRegistrationResidual_m);
    // the registered IJ marker lies within the residual bound of the model's IJ
    const int ij = markers.getMarkerIndex("ij");
    EXPECT_LE((markers.getPositions_m(ij).col(0) - p[0]).norm(), kMaxRegistrationResidual_m);
}

}  // namespace
}  // namespace shellmuscle
