#pragma once
// The static hanging-arm rows of suite "skeleton", shared by the default, primitive and imported
// models (SkeletonDynamicsChecks.cpp, SkeletonImportedHangingChecks.cpp).

#include "VerifyRegistry.h"

#include <shellmuscle/bodies/skeleton/ShoulderModel.h>

#include <string>
#include <vector>

namespace shellmuscle::verify {

/// Numbers of the settled state, for rows that need them.
struct HangingArmReport {
    double weight_N = 0;       ///< weight of humerus, forearm + hand and load
    double ghForceUp_N = 0;    ///< GH force on the humerus along -gravity
    double penetration_m = 0;  ///< largest scapulothoracic penetration
    int pointsInContact = 0;
};

/// Builds the ShoulderModel, settles the hanging arm with `load_kg` in the hand and returns the
/// balance, penetration, contact and drift rows (names start with `label`).
std::vector<Row> calcHangingArmRows(const std::string& label,
                                    const ShoulderModelDescription& description,
                                    const ShoulderModel::ContactSurfaceMap& surfaces,
                                    double load_kg, const Options& options,
                                    HangingArmReport* report = nullptr);

}  // namespace shellmuscle::verify
