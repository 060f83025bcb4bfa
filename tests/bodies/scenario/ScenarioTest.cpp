// Scenario values and applyScenario on the default model's description and definitions, with
// stand-in generated muscles (names and bones only: nothing here regenerates a muscle).

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/scenario/ScenarioModel.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace shellmuscle {
namespace {

constexpr double kTolerance = 1e-12;

bool contains(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

// The default description and definitions with a GeneratedMuscle per definition that carries
// only its name and bones (applyScenario reads no more unless it regenerates).
ScenarioInputs makeInputs(const std::vector<MuscleSegmentDefinition>& definitions) {
    ScenarioInputs in;
    in.modelName = "test";
    in.description = loadDefaultShoulderModel();
    in.definitions = definitions;
    for (const MuscleSegmentDefinition& d : definitions) {
        GeneratedMuscle g;
        g.name = d.name;
        g.originBone = d.origin.bone;
        g.insertionBone = d.insertion.bone;
        g.contactBones = d.contactBones;
        in.muscles.push_back(g);
    }
    return in;
}

// The default definitions of `names` (the reduced shoulder's by default).
ScenarioInputs makeDefaultInputs(
    const std::vector<std::string>& names = getDefaultCuffAndDeltoidMuscleNames()) {
    std::vector<MuscleSegmentDefinition> defs;
    for (const MuscleSegmentDefinition& d :
         MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), loadDefaultShoulderModel()))
        if (contains(names, d.name))
            defs.push_back(d);
    return makeInputs(defs);
}

TEST(MuscleRole, FindsSegmentsOfDefaultAndImportedNames) {
    const std::vector<std::string> names = {"supraspinatus",
                                            "Supraspinatus_A",
                                            "Supraspinatus_P",
                                            "subscapularis",
                                            "Subscapularis_M",
                                            "PectoralisMajorClavicle_S",
                                            "PectoralisMajorThorax_I",
                                            "PectoralisMajorThorax_M",
                                            "deltoid_middle",
                                            "TeresMajor",
                                            "teres_minor"};
    EXPECT_EQ(findMusclesOfRole(MuscleRole::Supraspinatus, names),
              (std::vector<std::string>{"supraspinatus", "Supraspinatus_A", "Supraspinatus_P"}));
    EXPECT_EQ(findMusclesOfRole(MuscleRole::PectoralisMajorClavicular, names),
              (std::vector<std::string>{"PectoralisMajorClavicle_S"}));
    EXPECT_EQ(findMusclesOfRole(MuscleRole::PectoralisMajorSternal, names),
              (std::vector<std::string>{"PectoralisMajorThorax_I", "PectoralisMajorThorax_M"}));
    EXPECT_EQ(findMusclesOfRole(MuscleRole::TeresMinor, names),
              (std::vector<std::string>{"teres_minor"}));
    EXPECT_TRUE(findMusclesOfRole(MuscleRole::SerratusAnterior, names).empty());
}

TEST(Scenario, PredefinedScenariosAreNamedAndDescribed) {
    for (const std::string& name : Scenario::getPredefinedNames()) {
        const Scenario s = Scenario::makePredefined(name);
        EXPECT_EQ(s.getName(), name);
        EXPECT_EQ(s.isHealthy(), name == "healthy") << name;
        EXPECT_FALSE(s.describe().empty());
    }
    EXPECT_EQ(Scenario::makePredefined("rsa_tear_ssp").getModifications().size(), 2u);
    try {
        Scenario::makePredefined("tear_deltoid");
        FAIL() << "no error for an unknown scenario";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("tear_ssc"), std::string::npos) << e.what();
    }
}

TEST(Scenario, CombinedScenarioKeepsBothModificationLists) {
    const Scenario s =
        Scenario::makePredefined("tear_ssp").combinedWith(Scenario::makePredefined("rsa"));
    EXPECT_EQ(s.getName(), "tear_ssp+rsa");
    ASSERT_EQ(s.getModifications().size(), 2u);
    EXPECT_TRUE(std::holds_alternative<TendonTear>(s.getModifications()[0]));
    EXPECT_TRUE(std::holds_alternative<ReverseArthroplasty>(s.getModifications()[1]));
}

TEST(ApplyScenario, HealthyKeepsEverything) {
    const ScenarioInputs in = makeDefaultInputs();
    const ScenarioModel m = applyScenario(Scenario::makePredefined("healthy"), in);
    ASSERT_EQ(m.muscles.size(), in.muscles.size());
    EXPECT_TRUE(m.activationScaleTextures.empty());
    EXPECT_TRUE(m.removedMuscles.empty());
    EXPECT_TRUE(m.regeneratedMuscles.empty());
    EXPECT_TRUE(m.description.getBone(bone::kHumerus)
                    .X_TB.isApprox(in.description.getBone(bone::kHumerus).X_TB, kTolerance));
}

TEST(ApplyScenario, RegionalParalysisScalesOnlyInsideItsRegion) {
    const ScenarioModel m =
        applyScenario(Scenario::makePredefined("paralysis_isp_lower"), makeDefaultInputs());
    ASSERT_EQ(m.activationScaleTextures.count("infraspinatus"), 1u);
    EXPECT_EQ(m.activationScaleTextures.size(), 1u);
    const Texture& t = m.activationScaleTextures.at("infraspinatus");
    EXPECT_EQ(t.sampleScalar(0.3, 0.2), 1.0);
    EXPECT_EQ(t.sampleScalar(0.3, 0.8), 0.0);
    EXPECT_EQ(m.muscles.size(), 7u);
}

TEST(ApplyScenario, PartialParalysesOfOneMuscleMultiply) {
    Scenario s("two");
    MuscleParalysis a;
    a.role = MuscleRole::Deltoid;
    a.activationScale = 0.5;
    MuscleParalysis b = a;
    b.s0 = 0.5;
    s.add(a).add(b);
    const ScenarioModel m = applyScenario(s, makeDefaultInputs());
    ASSERT_EQ(m.activationScaleTextures.size(), 3u);  // the three deltoid parts
    const Texture& t = m.activationScaleTextures.at("deltoid_middle");
    EXPECT_EQ(t.sampleScalar(0.2, 0.5), 0.5);
    EXPECT_EQ(t.sampleScalar(0.8, 0.5), 0.25);
}

TEST(ApplyScenario, TearRemovesTheTornMuscles) {
    const ScenarioModel m =
        applyScenario(Scenario::makePredefined("tear_ssp_ssc"), makeDefaultInputs());
    EXPECT_EQ(m.removedMuscles, (std::vector<std::string>{"supraspinatus", "subscapularis"}));
    ASSERT_EQ(m.muscles.size(), 5u);
    ASSERT_EQ(m.definitions.size(), 5u);
    for (const GeneratedMuscle& g : m.muscles) {
        EXPECT_FALSE(contains(m.removedMuscles, g.name));
        EXPECT_EQ(m.definitions[&g - &m.muscles[0]].name, g.name);
    }
}

TEST(ApplyScenario, MissingMuscleIsAnErrorOrANote) {
    const ScenarioInputs in = makeDefaultInputs();
    try {
        applyScenario(Scenario::makePredefined("paralysis_sa"), in);
        FAIL() << "no error for a missing serratus anterior";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no SA muscle"), std::string::npos) << e.what();
    }
    ScenarioOptions options;
    options.allowMissingMuscles = true;
    const ScenarioModel m = applyScenario(Scenario::makePredefined("paralysis_sa"), in, options);
    ASSERT_EQ(m.notes.size(), 1u);
    EXPECT_NE(m.notes[0].find("no SA muscle"), std::string::npos);
    // without the pectoralis major there is nothing to transfer
    EXPECT_THROW(applyScenario(Scenario::makePredefined("transfer_pmc"), in), Error);
}

TEST(ApplyScenario, ReverseArthroplastyMovesTheCentreAndTheHumerus) {
    const ScenarioInputs in = makeDefaultInputs();
    ScenarioOptions options;
    options.regenerate = false;
    const ScenarioModel m = applyScenario(Scenario::makePredefined("rsa"), in, options);
    const ShoulderModelDescription& d0 = in.description;
    const ShoulderModelDescription& d = m.description;
    const Eigen::Matrix3d& R_TSc = d0.getBone(bone::kScapula).X_TB.linear();
    const Eigen::Vector3d n_T = R_TSc * d0.glenoid.n_ScNormal;
    const Eigen::Vector3d s_T = R_TSc * d0.glenoid.e_ScSuperior;
    const Eigen::Vector3d face_T = d0.getBone(bone::kScapula).X_TB * d0.glenoid.p_ScCentre_m;
    const Eigen::Vector3d centre0_T = d0.getBone(bone::kHumerus).X_TB * d0.humeralHead.p_HCentre_m;
    const Eigen::Vector3d centre_T = d.getBone(bone::kHumerus).X_TB * d.humeralHead.p_HCentre_m;
    // the COR on the glenoid face, the 36 mm glenosphere flush with the inferior rim
    EXPECT_NEAR(n_T.dot(centre_T - face_T), 0, 1e-12);
    EXPECT_NEAR(s_T.dot(centre_T - face_T), -(0.019 - 0.018), 1e-12);
    EXPECT_NEAR(n_T.dot(centre0_T - centre_T), 0.0248, 0.001);
    EXPECT_EQ(d.humeralHead.radius_m, 0.018);
    // humerus and forearm 9.2 mm medial and 13 mm lower
    for (const char* b : {bone::kHumerus, bone::kForearm}) {
        const Eigen::Vector3d shift =
            d.getBone(b).X_TB.translation() - d0.getBone(b).X_TB.translation();
        EXPECT_NEAR(shift.dot(n_T), -9.2e-3, 1e-12) << b;
        EXPECT_NEAR(shift.dot(s_T), -13e-3, 1e-12) << b;
        EXPECT_TRUE(d.getBone(b).X_TB.linear().isApprox(d0.getBone(b).X_TB.linear()));
    }
    // every muscle of the reduced shoulder inserts on the humerus: all would be regenerated
    EXPECT_EQ(m.staleMuscles.size(), 7u);
    EXPECT_TRUE(m.regeneratedMuscles.empty());
    EXPECT_TRUE(m.reverseArthroplasty);
}

TEST(ApplyScenario, TransferMovesTheInsertionOntoTheSubscapularisFootprint) {
    // thoracoscapular-style segments, on the default model's bones
    const std::vector<MuscleSegmentDefinition> base =
        MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), loadDefaultShoulderModel());
    std::vector<MuscleSegmentDefinition> defs;
    for (const MuscleSegmentDefinition& d : base)
        if (d.name == "subscapularis" || d.name == "deltoid_anterior") {
            MuscleSegmentDefinition copy = d;
            copy.name = d.name == "subscapularis" ? "Subscapularis_S" : "PectoralisMajorClavicle_S";
            defs.push_back(copy);
        }
    MuscleSegmentDefinition sternal = defs[1];
    sternal.name = "PectoralisMajorThorax_M";
    defs.push_back(sternal);
    ScenarioOptions options;
    options.regenerate = false;
    const ScenarioInputs in = makeInputs(defs);
    const ScenarioModel m = applyScenario(Scenario::makePredefined("transfer_pmc"), in, options);
    EXPECT_EQ(m.removedMuscles, (std::vector<std::string>{"Subscapularis_S"}));
    EXPECT_EQ(m.transferredMuscles, (std::vector<std::string>{"PectoralisMajorClavicle_S"}));
    ASSERT_EQ(m.definitions.size(), 2u);
    const MuscleSegmentDefinition& pmc = m.definitions[0];
    EXPECT_EQ(pmc.insertion.bone, defs[0].insertion.bone);
    EXPECT_TRUE(pmc.insertion.p_B_m.isApprox(defs[0].insertion.p_B_m, kTolerance));
    EXPECT_TRUE(m.definitions[1].insertion.p_B_m.isApprox(defs[2].insertion.p_B_m, kTolerance));
    EXPECT_EQ(m.staleMuscles, (std::vector<std::string>{"PectoralisMajorClavicle_S"}));
    const ScenarioModel both = applyScenario(Scenario::makePredefined("transfer_pm"), in, options);
    EXPECT_EQ(both.transferredMuscles.size(), 2u);
}

}  // namespace
}  // namespace shellmuscle
