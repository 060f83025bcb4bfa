#pragma once
// Registry of verification checks for shellmuscle-verify. Each check file registers the checks of
// one suite with SHELLMUSCLE_VERIFY_CHECK; main() runs the requested suites and prints CSV rows
//   suite,check,reference,computed,rel_error,tolerance,status

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace shellmuscle::verify {

/// One CSV row. `relError` is |computed - reference| / scale (scale = |reference| unless the
/// check says otherwise, e.g. a beam length); a row passes when relError <= tolerance.
/// For an upper bound ("penetration <= 1 mm") use bound(): reference is the bound and
/// relError is computed / bound, passing when <= 1.
struct Row {
    std::string suite;
    std::string check;
    double reference = 0;
    double computed = 0;
    double relError = 0;
    double tolerance = 0;
    bool passed = false;
    std::string status;  ///< "pass", "FAIL" or "ERROR: <message>"
};

/// A row comparing computed against reference, relative to |reference| or to `scale`.
Row match(const std::string& check, double reference, double computed, double tolerance,
          double scale = 0.0);
/// A row requiring computed <= bound (both >= 0).
Row bound(const std::string& check, double bound, double computed);

/// Whether the shared data `path` (a file or folder of ../shared/data, see support/SharedData.h)
/// exists. If not, `what` (the rows that need it) are left out: outside CI with a note on stderr,
/// in CI (CI=true) with an ERROR row named `what` appended to `rows`, so that the run fails.
bool hasSharedData(const std::filesystem::path& path, const std::string& what,
                   std::vector<Row>& rows);

/// Options from the command line that checks may read.
struct Options {
    bool quick = false;        ///< coarser meshes (smoke runs)
    bool convergence = false;  ///< also print mesh-convergence tables to stderr
};

using CheckFunction = std::function<std::vector<Row>(const Options&)>;

struct Check {
    std::string suite;
    std::string name;
    CheckFunction run;
};

std::vector<Check>& registry();

struct Registrar {
    Registrar(const std::string& suite, const std::string& name, CheckFunction run) {
        registry().push_back({suite, name, std::move(run)});
    }
};

}  // namespace shellmuscle::verify

#define SHELLMUSCLE_VERIFY_CONCAT2(a, b) a##b
#define SHELLMUSCLE_VERIFY_CONCAT(a, b) SHELLMUSCLE_VERIFY_CONCAT2(a, b)
/// Registers `function` (std::vector<Row>(const Options&)) as check `name` of `suite`.
#define SHELLMUSCLE_VERIFY_CHECK(suite, name, function)                      \
    static const ::shellmuscle::verify::Registrar SHELLMUSCLE_VERIFY_CONCAT( \
        shellmuscleVerifyRegistrar, __LINE__)(suite, name, function)
