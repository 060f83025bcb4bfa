#include "VerifyRegistry.h"

#include "support/SharedData.h"

#include <cmath>
#include <iostream>

namespace shellmuscle::verify {

std::vector<Check>& registry() {
    static std::vector<Check> checks;
    return checks;
}

Row match(const std::string& check, double reference, double computed, double tolerance,
          double scale) {
    Row row;
    row.check = check;
    row.reference = reference;
    row.computed = computed;
    row.tolerance = tolerance;
    const double s = scale > 0 ? scale : std::abs(reference);
    row.relError = s > 0 ? std::abs(computed - reference) / s : std::abs(computed - reference);
    row.passed = std::isfinite(computed) && row.relError <= tolerance;
    row.status = row.passed ? "pass" : "FAIL";
    return row;
}

Row bound(const std::string& check, double boundValue, double computed) {
    Row row;
    row.check = check;
    row.reference = boundValue;
    row.computed = computed;
    row.tolerance = 1.0;
    row.relError = boundValue > 0 ? computed / boundValue : computed;
    row.passed = std::isfinite(computed) && computed <= boundValue;
    row.status = row.passed ? "pass" : "FAIL";
    return row;
}

bool hasSharedData(const std::filesystem::path& path, const std::string& what,
                   std::vector<Row>& rows) {
    if (std::filesystem::exists(path))
        return true;
    const std::string message = test::describeMissingSharedData(path);
    if (test::isContinuousIntegration()) {
        Row row;
        row.check = what;
        row.passed = false;
        row.status = "ERROR: " + message;
        rows.push_back(row);
    } else {
        std::cerr << "shellmuscle-verify: note: " << message << ": " << what << " skipped\n";
    }
    return false;
}

}  // namespace shellmuscle::verify
