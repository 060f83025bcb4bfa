#include "support/MuscleSubsystemRigs.h"

#include <shellmuscle/bodies/mesh/MeshPrimitives.h>
#include <shellmuscle/bodies/mesh/VtpReader.h>
#include <shellmuscle/bodies/skeleton/MuscleSceneVtpWriter.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace shellmuscle {
namespace {

namespace fs = std::filesystem;

TEST(MuscleSceneVtpWriter, WritesMusclesAndBonesAsASeries) {
    rigs::WrapRig rig(false, 0.02, 0.01, 16, 2);
    const fs::path dir = fs::temp_directory_path() / "shellmuscle_scene_vtp_test";
    fs::remove_all(dir);
    MuscleSceneVtpWriter writer(rig.muscles, dir.string(), "arm", 21, 5);
    SimTK::State state = rig.system.realizeTopology();
    writer.addBone("arm bone", rig.arm, MeshPrimitives::makeBox(Eigen::Vector3d(0.05, 0.01, 0.01)));
    rig.muscles.setActivation(state, 0, 0.5);
    for (int i = 0; i < 2; ++i) {
        state.updTime() = 0.01 * i;
        rig.matter.getMobilizedBody(rig.arm).setOneQ(state, 0, -0.5 * i);
        rig.muscles.acceptSolution(state);
        writer.writeFrame(state);
    }
    EXPECT_EQ(writer.getNumFrames(), 2);
    for (const char* file : {"arm_wrapped_strip_00000.vtp", "arm_wrapped_strip_00001.vtp",
                             "arm_arm_bone_00000.vtp", "arm_arm_bone_00001.vtp"})
        EXPECT_TRUE(fs::exists(dir / file)) << file;
    std::ifstream index(writer.getIndexPath());
    std::stringstream text;
    text << index.rdbuf();
    EXPECT_NE(
        text.str().find("timestep=\"0.01\" group=\"\" part=\"1\" file=\"arm_arm_bone_00001.vtp\""),
        std::string::npos)
        << text.str();
    // the muscle file reads back with the tessellation and the fields
    const TriangleMesh mesh = readVtpPolyData((dir / "arm_wrapped_strip_00001.vtp").string());
    EXPECT_EQ(mesh.getNumVertices(), 21 * 5);
    EXPECT_EQ(mesh.getNumTriangles(), 2 * 20 * 4);
    std::vector<std::pair<std::string, Eigen::VectorXd>> fields;
    writer.calcMuscleMesh(state, 0, fields);
    ASSERT_EQ(fields.size(), 4u);
    EXPECT_EQ(fields[0].first, "activation");
    EXPECT_NEAR(fields[0].second.maxCoeff(), 0.5, 1e-12);
    EXPECT_GT(fields[1].second.minCoeff(), 1.0);  // wrapped: stretched everywhere
    EXPECT_GT(fields[2].second.minCoeff(), 0.0);  // fibre stress
    EXPECT_GT(fields[3].second.maxCoeff(), 1e2);  // contact pressure on the cylinder (Pa)
    EXPECT_EQ(fields[3].second.minCoeff(), 0.0);  // and none on the free spans
    std::ifstream muscleFile(dir / "arm_wrapped_strip_00001.vtp");
    std::stringstream muscleText;
    muscleText << muscleFile.rdbuf();
    for (const char* name :
         {"activation", "fibre_stretch", "fibre_stress_Pa", "contact_pressure_Pa"})
        EXPECT_NE(muscleText.str().find(name), std::string::npos) << name;
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shellmuscle
