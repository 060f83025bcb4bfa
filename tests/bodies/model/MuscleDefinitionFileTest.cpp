#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/distance/MeshSignedDistance.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>

#include <gtest/gtest.h>

#include <set>

using namespace shellmuscle;

namespace {
constexpr double kOnSurface_m = 1e-6;
}

TEST(MuscleDefinitionFile, DefaultCurvesLieOnTheirBones) {
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    const auto defs = MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), model);
    std::set<std::string> names;
    for (const auto& d : defs)
        names.insert(d.name);
    for (const char* name : {"supraspinatus", "infraspinatus", "teres_minor", "subscapularis",
                             "deltoid_anterior", "deltoid_middle", "deltoid_posterior"})
        EXPECT_TRUE(names.count(name)) << name;
    for (const auto& d : defs) {
        for (const MuscleAttachmentCurve* c : {&d.origin, &d.insertion}) {
            const MeshSignedDistance distance(model.getBone(c->bone).mesh);
            ASSERT_GE(c->p_B_m.cols(), 1) << d.name;
            for (int k = 0; k < c->p_B_m.cols(); ++k)
                EXPECT_LT(std::abs(distance.findSignedDistance(c->p_B_m.col(k)).distance_m),
                          kOnSurface_m)
                    << d.name << " on " << c->bone << " point " << k;
        }
    }
}

TEST(MuscleDefinitionFile, ReportsBadInput) {
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    const std::string head =
        R"({"format": "shellmuscle-muscle-definitions", "formatVersion": 1, "muscles": [)";
    const std::string good =
        R"({"name": "m", "shape": "narrowToNarrow",
           "origin": {"bone": "scapula", "points": [{"landmarks": {"TS": 1.0}}]},
           "insertion": {"bone": "humerus", "points": [{"landmarks": {"GH": 1.0},
                          "offset_headRadii": [0, 1, 0]}]}})";
    EXPECT_NO_THROW(MuscleDefinitionFile::parse(head + good + "]}", "t.json", model));
    std::string bad = good;
    bad.replace(bad.find("\"TS\""), 4, "\"XX\"");
    try {
        MuscleDefinitionFile::parse(head + bad + "]}", "t.json", model);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/muscles/0/origin/points/0/landmarks"),
                  std::string::npos)
            << e.what();
    }
    bad = good;
    bad.replace(bad.find("narrowToNarrow"), 14, "round");
    EXPECT_THROW(MuscleDefinitionFile::parse(head + bad + "]}", "t.json", model), Error);
    // two muscles of one name: the second's name is the error
    try {
        MuscleDefinitionFile::parse(head + good + ", " + good + "]}", "t.json", model);
        FAIL() << "expected an error for a repeated name";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/muscles/1/name"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("/muscles/0"), std::string::npos) << e.what();
    }
    // strength fields: optional, PCSA positive, tendon fraction in [0, 0.8]
    const std::string strong = R"({"name": "m", "shape": "narrowToNarrow", "pcsa_m2": 0.0005,
           "tendonFraction": 0.3,)" +
                               good.substr(good.find("\"origin\""));
    const auto parsed = MuscleDefinitionFile::parse(head + strong + "]}", "t.json", model);
    ASSERT_EQ(parsed.size(), 1u);
    EXPECT_DOUBLE_EQ(parsed[0].pcsa_m2, 0.0005);
    EXPECT_DOUBLE_EQ(parsed[0].tendonFraction, 0.3);
    const auto plain = MuscleDefinitionFile::parse(head + good + "]}", "t.json", model);
    EXPECT_DOUBLE_EQ(plain[0].pcsa_m2, 0.0);
    EXPECT_DOUBLE_EQ(plain[0].tendonFraction, 0.2);
    for (const char* wrong : {"\"pcsa_m2\": 0.0005,", "\"tendonFraction\": 0.3,"}) {
        std::string b = strong;
        const std::string w = wrong;
        b.replace(b.find(w), w.size(),
                  w[1] == 'p' ? "\"pcsa_m2\": -1," : "\"tendonFraction\": 0.9,");
        EXPECT_THROW(MuscleDefinitionFile::parse(head + b + "]}", "t.json", model), Error) << b;
    }
    bad = good;
    bad.replace(bad.find("\"humerus\""), 9, "\"femur\"");
    EXPECT_THROW(MuscleDefinitionFile::parse(head + bad + "]}", "t.json", model), Error);
}

TEST(MuscleDefinitionFile, RejectsAbsurdValues) {
    // Parseable values beyond any anatomy: the error names the file and the JSON path.
    const ShoulderModelDescription model = loadDefaultShoulderModel();
    const std::string head =
        R"({"format": "shellmuscle-muscle-definitions", "formatVersion": 1, "muscles": [)";
    const std::string good =
        R"({"name": "m", "shape": "narrowToNarrow", "thickness_m": 0.01,
           "origin": {"bone": "scapula", "points": [{"landmarks": {"TS": 1.0}}]},
           "insertion": {"bone": "humerus", "points": [{"landmarks": {"GH": 1.0},
                          "offset_m": [0, 0.02, 0]}]}})";
    EXPECT_NO_THROW(MuscleDefinitionFile::parse(head + good + "]}", "t.json", model));
    const auto expectError = [&](const std::string& from, const std::string& to,
                                 const std::string& where) {
        std::string bad = good;
        bad.replace(bad.find(from), from.size(), to);
        try {
            MuscleDefinitionFile::parse(head + bad + "]}", "t.json", model);
            ADD_FAILURE() << "no error for " << to;
        } catch (const Error& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("t.json: " + where), std::string::npos) << message;
        }
    };
    // an offset of 1e300 m (it used to end on an arbitrary bone vertex), of 0.5 m; 1e400 is
    // beyond double's range (the JSON library's out_of_range, which used to escape as such)
    expectError("[0, 0.02, 0]", "[1e300, 0, 0]", "/muscles/0/insertion/points/0");
    expectError("[0, 0.02, 0]", "[0, 0.5, 0]", "/muscles/0/insertion/points/0");
    expectError("[0, 0.02, 0]", "[0, 1e400, 0]", "invalid JSON");
    // landmark weights that sum to 1 but put the point a kilometre away
    expectError(R"({"TS": 1.0})", R"({"TS": 1e4, "AI": -9999})", "/muscles/0/origin/points/0");
    expectError("0.01", "1e300", "/muscles/0/thickness_m");
}
