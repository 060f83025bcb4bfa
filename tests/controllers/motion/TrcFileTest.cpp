// Marker file readers: the thoracoscapular ABD01.trc against its own header (when the shared data
// is present), unit conversion, missing samples, and errors naming file and line.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/LandmarkTarget.h>
#include <shellmuscle/controllers/motion/TrcFile.h>

#include "support/SharedData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace shellmuscle {
namespace {

const std::string kAbd01 =
    shellmuscle::test::getSharedDataPath("thoracoscapular-seth2019/markers/ABD01.trc").string();

std::string writeFile(const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path) << text;
    return path;
}

const char* kHeader =
    "PathFileType\t4\t(X/Y/Z)\ttest.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
    "OrigNumFrames\n"
    "50\t50\t3\t2\tmm\t50\t1\t3\n"
    "Frame#\tTime\tA\t\t\tB\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n";

TEST(TrcFile, Abd01MatchesItsHeader) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kAbd01);
    TrcHeader header;
    const MarkerTrajectories m = readTrcFile(kAbd01, &header);
    EXPECT_EQ(m.getNumMarkers(), header.numMarkers);
    EXPECT_EQ(m.getNumFrames(), header.numFrames);
    EXPECT_NEAR(m.calcSampleRate_Hz(), header.dataRate_Hz, 1e-6 * header.dataRate_Hz);
    EXPECT_EQ(header.units, "mm");
    EXPECT_EQ(m.getMarkerNames().front(), "gu");
    // first sample of the first marker, -74.708 mm in the file
    EXPECT_NEAR(m.getPositions_m(0)(0, 0), -0.074708, 1e-12);
}

TEST(TrcFile, Abd01BecomesSmoothLandmarkTargets) {
    SHELLMUSCLE_REQUIRE_SHARED_DATA(kAbd01);
    MarkerTrajectories m = readTrcFile(kAbd01);
    m.fillGaps();
    m.lowPassFilter(6.0);
    // the elbow marker as the target of a humerus landmark (body index only names the landmark)
    const std::vector<Landmark> landmarks = {{"EL", SimTK::MobilizedBodyIndex(1), SimTK::Vec3(0)}};
    const std::vector<LandmarkTarget> targets = makeMarkerTargets(m, landmarks, {{"EL", "EpL"}});
    ASSERT_EQ(targets.size(), 1u);
    Eigen::Vector3d p, v, a;
    const int k = m.getMarkerIndex("EpL");
    for (int j = 10; j < m.getNumFrames() - 10; j += 50) {
        targets[0].target->calcTarget(m.getTimes_s()[j], p, v, a);
        EXPECT_NEAR((p - m.getPositions_m(k).col(j)).norm(), 0, 1e-9);
        EXPECT_TRUE(v.allFinite() && a.allFinite());
        EXPECT_LT(a.norm(), 50.0);  // filtered: no marker jitter amplified into accelerations
    }
}

TEST(TrcFile, ConvertsUnitsAndKeepsMissingSamples) {
    const std::string path =
        writeFile("shellmuscle_trc_units.trc", std::string(kHeader) +
                                                   "1\t0\t1\t2\t3\t4\t5\t6\n"
                                                   "2\t0.02\t1.5\t2.5\t3.5\t\t\t\n"
                                                   "3\t0.04\t2\t3\t4\n");
    const MarkerTrajectories m = readTrcFile(path);
    ASSERT_EQ(m.getNumMarkers(), 2);
    ASSERT_EQ(m.getNumFrames(), 3);
    EXPECT_NEAR(m.getPositions_m(1)(2, 0), 6e-3, 1e-15);
    EXPECT_TRUE(std::isnan(m.getPositions_m(1)(0, 1)));  // empty fields
    EXPECT_TRUE(std::isnan(m.getPositions_m(1)(0, 2)));  // short row
    EXPECT_EQ(m.countMissing(1), 2);
    EXPECT_EQ(m.countMissing(0), 0);
    EXPECT_NEAR(m.calcSampleRate_Hz(), 50.0, 1e-9);
}

void expectErrorMentioning(const std::string& path, const std::string& where) {
    try {
        readTrcFile(path);
        FAIL() << "no error for " << path;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
}

TEST(TrcFile, MalformedFilesNameFileAndLine) {
    const std::string bad =
        writeFile("shellmuscle_trc_bad.trc", std::string(kHeader) + "1\t0\t1\t2\t3\t4\t5\t6\n" +
                                                 "2\t0.02\t1\tx2\t3\t4\t5\t6\n");
    expectErrorMentioning(bad, bad + ":8:");
    const std::string wide =
        writeFile("shellmuscle_trc_wide.trc", std::string(kHeader) + "1\t0\t1\t2\t3\t4\t5\t6\t7\n");
    expectErrorMentioning(wide, wide + ":7:");
    std::string units = kHeader;
    units.replace(units.find("\tmm\t"), 4, "\tinch\t");
    const std::string inches = writeFile("shellmuscle_trc_inch.trc", units + "1\t0\t1\t2\t3\n");
    expectErrorMentioning(inches, inches + ":3:");
    const std::string backwards =
        writeFile("shellmuscle_trc_time.trc",
                  std::string(kHeader) + "1\t0.02\t1\t2\t3\t4\t5\t6\n2\t0.01\t1\t2\t3\t4\t5\t6\n");
    expectErrorMentioning(backwards, backwards + ":8:");
    expectErrorMentioning("/nonexistent/file.trc", "/nonexistent/file.trc");
}

TEST(TrcFile, NonFiniteAndAbsurdValuesNameFileAndLine) {
    // parseable values that used to pass: one 1e300 sample made every later Ipopt step fail
    const auto withRow2 = [](const std::string& name, const std::string& row) {
        return writeFile(name, std::string(kHeader) + "1\t0\t1\t2\t3\t4\t5\t6\n" + row);
    };
    for (const std::string& value : {"1e300", "nan", "NaN", "inf", "-inf", "200000"}) {
        const std::string path = withRow2(
            "shellmuscle_trc_" + std::to_string(value.size()) + value.substr(0, 1) + ".trc",
            "2\t0.02\t1\t2\t" + value + "\t4\t5\t6\n");
        expectErrorMentioning(path, path + ":8:");
    }
    const std::string time = withRow2("shellmuscle_trc_time_nan.trc", "2\tnan\t1\t2\t3\n");
    expectErrorMentioning(time, time + ":8:");
    const std::string late = withRow2("shellmuscle_trc_time_far.trc", "2\t1e300\t1\t2\t3\n");
    expectErrorMentioning(late, late + ":8:");
    // metres declared for millimetre data: the elbow 1.2 km from the origin
    std::string metres = kHeader;
    metres.replace(metres.find("\tmm\t"), 4, "\tm\t");
    const std::string wrongUnits =
        writeFile("shellmuscle_trc_units_m.trc", metres + "1\t0\t1200\t250\t30\n");
    expectErrorMentioning(wrongUnits, wrongUnits + ":7: coordinate 1200 is 1200 m");
    // a frame count beyond int
    std::string frames = kHeader;
    frames.replace(frames.find("50\t50\t3\t"), 8, "50\t50\t1e300\t");
    const std::string count = writeFile("shellmuscle_trc_count.trc", frames + "1\t0\t1\t2\t3\n");
    expectErrorMentioning(count, count + ":3: NumFrames");
}

TEST(MarkerCsvFile, ReadsNamedColumnsAndReportsBadRows) {
    const std::string path = writeFile("shellmuscle_markers.csv",
                                       "time,EM_x,EM_y,EM_z,EL_x,EL_y,EL_z\n"
                                       "0,1,2,3,4,5,6\n"
                                       "0.01,1,2,3,,,\n");
    const MarkerTrajectories m = readMarkerCsvFile(path, 1e-3);
    ASSERT_EQ(m.getNumMarkers(), 2);
    EXPECT_EQ(m.getMarkerNames()[1], "EL");
    EXPECT_NEAR(m.getPositions_m(1)(2, 0), 6e-3, 1e-15);
    EXPECT_EQ(m.countMissing(1), 1);
    const std::string bad =
        writeFile("shellmuscle_markers_bad.csv", "time,EM_x,EM_y,EM_z\n0,1,2,3\n0.01,1,2\n");
    try {
        readMarkerCsvFile(bad);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(bad + ":3:"), std::string::npos) << e.what();
    }
    const std::string header = writeFile("shellmuscle_markers_header.csv", "time,EM_x,EM_q,EM_z\n");
    EXPECT_THROW(readMarkerCsvFile(header), Error);
    for (const std::string& row : {"0.01,1,nan,3\n", "0.01,1,2,1e300\n", "inf,1,2,3\n"}) {
        const std::string absurd =
            writeFile("shellmuscle_markers_absurd.csv", "time,EM_x,EM_y,EM_z\n0,1,2,3\n" + row);
        try {
            readMarkerCsvFile(absurd, 1e-3);
            ADD_FAILURE() << "no error for " << row;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(absurd + ":3:"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace shellmuscle
