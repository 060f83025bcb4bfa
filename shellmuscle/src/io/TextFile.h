#pragma once
// Writing a whole text file at once, shared by the io writers.

#include <shellmuscle/Error.h>

#include <fstream>
#include <string>

namespace shellmuscle::io {

// Writes `text` to `path`; the error names `context` and the path.
inline void writeTextFile(const std::string& path, const std::string& text,
                          const std::string& context) {
    std::ofstream out(path, std::ios::binary);
    if (!out)
        throw Error(context + ": cannot open '" + path + "' for writing");
    out << text;
    out.close();
    if (!out)
        throw Error(context + ": writing '" + path + "' failed");
}

}  // namespace shellmuscle::io
