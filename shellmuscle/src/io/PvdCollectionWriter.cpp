#include <shellmuscle/Error.h>
#include <shellmuscle/io/PvdCollectionWriter.h>
#include <shellmuscle/io/XmlEscape.h>

#include "io/TextFile.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace shellmuscle {

PvdCollectionWriter::PvdCollectionWriter(std::string context) : m_context(std::move(context)) {}

void PvdCollectionWriter::addDataSet(double time_s, const std::string& file, int part) {
    if (!std::isfinite(time_s))
        throw Error(m_context + ": time of '" + file + "' is not finite");
    m_dataSets.push_back({time_s, part, file});
}

std::string PvdCollectionWriter::toString() const {
    std::ostringstream out;
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const DataSet& d : m_dataSets)
        out << "    <DataSet timestep=\"" << d.time_s << "\" group=\"\" part=\"" << d.part
            << "\" file=\"" << escapeXml(d.file) << "\"/>\n";
    out << "  </Collection>\n"
        << "</VTKFile>\n";
    return out.str();
}

void PvdCollectionWriter::write(const std::string& path) const {
    io::writeTextFile(path, toString(), m_context);
}

}  // namespace shellmuscle
