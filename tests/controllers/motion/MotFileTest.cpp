// The .mot / .sto reader: a small file read back exactly, and each malformed or absurd input an
// error naming the file and line.

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/motion/MotFile.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace shellmuscle {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path) << text;
    return path;
}

const char* kHeader =
    "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
    "time\telbow_flexion\tshoulder_elv\n";

// The message of the Error that reading `text` throws ("" if none).
std::string readError(const std::string& text) {
    const std::string path = writeFile("mot_file_test.mot", text);
    try {
        readMotFile(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(MotFile, ReadsLabelsTimesAndValues) {
    const MotTable t = readMotFile(
        writeFile("mot_file_test_ok.mot", std::string(kHeader) + "0\t10\t-5.5\n0.01 11 -5\n"));
    ASSERT_EQ(t.labels.size(), 2u);
    EXPECT_EQ(t.labels[1], "shoulder_elv");
    EXPECT_TRUE(t.inDegrees);
    ASSERT_EQ(t.times_s.size(), 2);
    EXPECT_EQ(t.times_s[1], 0.01);
    EXPECT_EQ(t.values(0, 1), -5.5);
    EXPECT_EQ(t.values(1, 0), 11);
    EXPECT_EQ(t.findColumn("elbow_flexion"), 0);
    EXPECT_EQ(t.findColumn("time"), -1);
}

TEST(MotFile, NonFiniteValueNamesFileLineAndColumn) {
    for (const char* value : {"nan", "inf", "-inf", "1e999"}) {
        const std::string e =
            readError(std::string(kHeader) + "0\t10\t1\n0.01\t" + value + "\t1\n");
        EXPECT_NE(e.find("mot_file_test.mot:9:"), std::string::npos) << value << ": " << e;
        EXPECT_NE(e.find("elbow_flexion"), std::string::npos) << e;
    }
}

TEST(MotFile, AbsurdTimeIsAnError) {
    const std::string e = readError(std::string(kHeader) + "0\t10\t1\n1e300\t10\t1\n");
    EXPECT_NE(e.find("mot_file_test.mot:9: time 1e300 s is beyond"), std::string::npos) << e;
}

TEST(MotFile, MalformedFilesNameTheLine) {
    EXPECT_NE(readError("no header at all\n").find("no 'endheader'"), std::string::npos);
    EXPECT_NE(readError("endheader\nframe\ta\n").find("mot_file_test.mot:2: expected a row"),
              std::string::npos);
    EXPECT_NE(readError(std::string(kHeader) + "0\t1\n").find("mot_file_test.mot:8: 2 fields"),
              std::string::npos);
    EXPECT_NE(readError(std::string(kHeader) + "0\t1\tx\n").find("'x' in column 'shoulder_elv'"),
              std::string::npos);
    EXPECT_NE(readError(std::string(kHeader) + "1\t1\t1\n0.5\t1\t1\n").find("before the previous"),
              std::string::npos);
}

TEST(MotFile, MissingFileIsAnError) {
    EXPECT_THROW(readMotFile("/nonexistent/folder/trial.mot"), Error);
}

}  // namespace
}  // namespace shellmuscle
