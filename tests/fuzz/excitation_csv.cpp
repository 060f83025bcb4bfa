// Fuzz target: the excitation table reader (ExcitationTable::readCsv) and a look-up in the table
// it gives.
#include "FuzzInput.h"

#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/forward/ForwardController.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = shellmuscle::fuzz::writeInput(data, size, ".csv");
    try {
        const shellmuscle::ExcitationTable table = shellmuscle::ExcitationTable::readCsv(path);
        for (size_t c = 0; c < table.getNames().size(); ++c)
            (void)table.calcExcitation(static_cast<int>(c), 0.5);
    } catch (const shellmuscle::Error&) {
    }
    return 0;
}
