// The built-in activities against measured joint angles: the UE-ADL database (Huang 2021, San
// Francisco State University; ../shared/data/ue-adl-database, read by path), participant ADL001,
// five trials per side of forward reaching (F), reaching across (A), drinking (D) and combing hair
// (C), processed angles in degrees at 100 Hz from the finger-velocity onset to offset.
//
// What can be compared. The database does not state its angle conventions (Euler sequences,
// segment frames), and its "Shoulder flexion-extension" sits near -37 deg in the start posture
// (hands on the table), so its zero is not ISB's; our activities start with the arm hanging
// (elevation 0), the database's with the hand on the table. So the checks use what does not
// depend on the shoulder's zero:
// - elbow flexion, a hinge with 0 = extended, at the task's peak posture (the target of the
//   reaches, the highest flexion of drinking and combing);
// - shoulder excursions (max - min over a trial): ours start lower, so each activity's elevation
//   range is at least the measured flexion excursion, and combing hair has the largest excursion
//   in both; reaching across has the largest horizontal adduction excursion in the data and the
//   largest plane-of-elevation range in the library.
// The data cannot run through `shellmuscle run` as an input: the angles have no model whose
// coordinates they are, and the raw markers are technical clusters, not the bony landmarks (EM,
// EL) the targets need. The database's reaching across ends on a table target across the body
// with the elbow extended, ours at the opposite shoulder with the elbow flexed: its elbow is not
// compared.

#include <shellmuscle/controllers/activities/ShoulderActivity.h>

#include <support/SharedData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

using namespace shellmuscle;
namespace fs = std::filesystem;

namespace {

// Our peak postures are population means rounded to 5 deg (van Andel 2008, Magermans 2005),
// whose between-subject SDs of the peak angles are 10-15 deg; one subject may lie a little beyond
// one SD of the mean.
constexpr double kElbowTolerance_deg = 20;

const char* const kFlexion = "Shoulder flexion-extension";
const char* const kHorizontal = "Shoulder horiz abd-adduction";
const char* const kElbow = "elbow flexion-extension";

// one trial: columns by header name
using Trial = std::map<std::string, std::vector<double>>;

Trial readTrial(const fs::path& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    {
        std::stringstream header(line);
        for (std::string n; std::getline(header, n, ',');)
            names.push_back(n);
    }
    Trial t;
    while (std::getline(in, line)) {
        std::stringstream row(line);
        std::string field;
        for (size_t c = 0; c < names.size() && std::getline(row, field, ','); ++c)
            t[names[c]].push_back(std::stod(field));
    }
    return t;
}

// the ten trials (five left, five right) of a task letter
std::vector<Trial> readTask(char task) {
    std::vector<Trial> out;
    for (char side : {'L', 'R'})
        for (int k = 1; k <= 5; ++k) {
            const fs::path p =
                test::getSharedDataPath(std::string("ue-adl-database/ADL001/angles/ADL001") + task +
                                        side + std::to_string(k) + "angles.csv");
            EXPECT_TRUE(fs::exists(p)) << p;
            if (fs::exists(p))
                out.push_back(readTrial(p));
        }
    return out;
}

// mean over the trials of f(column)
template <class F>
double meanOver(const std::vector<Trial>& trials, const std::string& column, F f) {
    double sum = 0;
    for (const Trial& t : trials) {
        const std::vector<double>& v = t.at(column);
        sum += f(v);
    }
    return sum / trials.size();
}

double maxOf(const std::vector<double>& v) {
    return *std::max_element(v.begin(), v.end());
}
double minOf(const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
}
double excursionOf(const std::vector<double>& v) {
    return maxOf(v) - minOf(v);
}

double getRange_deg(const std::string& activity, ActivityDof dof) {
    const ActivityRange r = findBuiltInActivity(activity).calcRanges()[static_cast<int>(dof)];
    return r.max_deg - r.min_deg;
}
double getPeak_deg(const std::string& activity, ActivityDof dof) {
    return findBuiltInActivity(activity).calcRanges()[static_cast<int>(dof)].max_deg;
}

struct Task {
    char letter;
    std::string activity;
};
const std::vector<Task> kTasks = {
    {'F', "reach_forward"}, {'A', "reach_across"}, {'D', "drink"}, {'C', "comb_hair"}};

class UeAdlJointAngles : public ::testing::Test {
protected:
    void SetUp() override {
        SHELLMUSCLE_REQUIRE_SHARED_DATA(test::getSharedDataPath("ue-adl-database/ADL001/angles"));
        for (const Task& t : kTasks) {
            m_trials[t.letter] = readTask(t.letter);
            ASSERT_EQ(m_trials[t.letter].size(), 10u) << t.letter;
            for (const Trial& trial : m_trials[t.letter])
                for (const char* c : {kFlexion, kHorizontal, kElbow}) {
                    ASSERT_TRUE(trial.count(c)) << t.letter << ": no column " << c;
                    ASSERT_GT(trial.at(c).size(), 50u) << t.letter << " " << c;
                }
        }
    }
    std::map<char, std::vector<Trial>> m_trials;
};

}  // namespace

TEST_F(UeAdlJointAngles, ElbowAtThePeakPostureAgreesWithTheMeasured) {
    // the reach ends with the elbow almost straight; drinking and combing at their highest flexion
    const double reach = meanOver(m_trials['F'], kElbow, minOf);
    const double drink = meanOver(m_trials['D'], kElbow, maxOf);
    const double comb = meanOver(m_trials['C'], kElbow, maxOf);
    const double reachOurs = getPeak_deg("reach_forward", ActivityDof::ElbowFlexion);
    const double drinkOurs = getPeak_deg("drink", ActivityDof::ElbowFlexion);
    const double combOurs = getPeak_deg("comb_hair", ActivityDof::ElbowFlexion);
    std::cout << "elbow at the peak posture (deg), measured mean of 10 trials vs the library: "
              << "reach forward " << reach << " vs " << reachOurs << ", drink " << drink << " vs "
              << drinkOurs << ", comb hair " << comb << " vs " << combOurs << "\n";
    EXPECT_NEAR(reachOurs, reach, kElbowTolerance_deg);
    EXPECT_NEAR(drinkOurs, drink, kElbowTolerance_deg);
    EXPECT_NEAR(combOurs, comb, kElbowTolerance_deg);
    // the file letters are the tasks SOURCE.md infers them to be: the reach ends extended,
    // combing flexes the elbow most
    EXPECT_LT(reach, drink);
    EXPECT_LT(drink, comb);
    EXPECT_LT(reachOurs, drinkOurs);
}

TEST_F(UeAdlJointAngles, ShoulderExcursionsAgreeWithTheMeasured) {
    std::map<std::string, double> flexion, horizontal;
    for (const Task& t : kTasks) {
        flexion[t.activity] = meanOver(m_trials[t.letter], kFlexion, excursionOf);
        horizontal[t.activity] = meanOver(m_trials[t.letter], kHorizontal, excursionOf);
        const double elevation = getRange_deg(t.activity, ActivityDof::Elevation);
        std::cout << t.activity << ": measured flexion excursion " << flexion[t.activity]
                  << " deg, horizontal abd-adduction excursion " << horizontal[t.activity]
                  << " deg; library elevation range " << elevation << " deg, plane range "
                  << getRange_deg(t.activity, ActivityDof::PlaneOfElevation) << " deg\n";
        // ours start with the arm hanging, below the database's start on the table
        EXPECT_GE(elevation, flexion[t.activity]) << t.activity;
    }
    // combing hair raises the arm most, in the data and in the library
    for (const Task& t : kTasks) {
        if (t.activity == "comb_hair")
            continue;
        EXPECT_GT(flexion["comb_hair"], flexion[t.activity]) << t.activity;
        EXPECT_GT(getRange_deg("comb_hair", ActivityDof::Elevation),
                  getRange_deg(t.activity, ActivityDof::Elevation))
            << t.activity;
        // reaching across swings the arm across the body most
        if (t.activity != "reach_across") {
            EXPECT_GT(horizontal["reach_across"], horizontal[t.activity]) << t.activity;
            EXPECT_GT(getRange_deg("reach_across", ActivityDof::PlaneOfElevation),
                      getRange_deg(t.activity, ActivityDof::PlaneOfElevation))
                << t.activity;
        }
    }
}
