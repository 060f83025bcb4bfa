#include "VerifyRegistry.h"

#include <cmath>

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

}  // namespace shellmuscle::verify
