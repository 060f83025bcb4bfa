#include "ThoracoscapularMuscles.h"

#include "support/SharedData.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <set>
#include <sstream>

namespace shellmuscle::verify {

std::filesystem::path getThoracoscapularModelFile() {
    return test::getSharedDataPath("thoracoscapular-seth2019/TSM_subject_noWeight.osim");
}

ThoracoscapularMuscles loadThoracoscapularMuscles(const std::vector<std::string>& requested,
                                                  const DefaultMuscleOptions& options) {
    // the rest pose of the generation: 0 degrees of elevation (the file's default is 18
    // degrees); the other coordinates keep their defaults
    OpenSimShoulderImportOptions importOptions;
    importOptions.coordinateOverrides["shoulder_elv"] = 0.0;
    std::vector<std::string> names = requested;
    // SHELLMUSCLE_TSM_MUSCLES=A,B,... generates only those paths (to iterate on a few; the rows
    // of the others are then absent, so a filtered run is no full verification)
    if (const char* only = std::getenv("SHELLMUSCLE_TSM_MUSCLES"); only && *only) {
        std::set<std::string> wanted;
        std::stringstream list(only);
        for (std::string item; std::getline(list, item, ',');)
            wanted.insert(item);
        names.erase(std::remove_if(names.begin(), names.end(),
                                   [&](const std::string& n) { return !wanted.count(n); }),
                    names.end());
        std::cerr << "shellmuscle-verify: note: SHELLMUSCLE_TSM_MUSCLES: only " << names.size()
                  << " thoracoscapular paths\n";
    }
    return loadImportedSurfaceMuscles(getThoracoscapularModelFile().string(), importOptions, names,
                                      options, "thoracoscapular");
}

}  // namespace shellmuscle::verify
