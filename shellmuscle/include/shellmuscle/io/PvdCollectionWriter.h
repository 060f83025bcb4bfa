#pragma once
/// @file
/// The one writer of ParaView collections (.pvd): a time series of .vtp files, one part per
/// object.

#include <string>
#include <vector>

namespace shellmuscle {

/// A ParaView collection: data sets with their time (s), part (the object they show) and file.
/// File names are written as given, so make them relative to the .pvd's folder. Times are
/// written with 17 significant digits.
class PvdCollectionWriter {
public:
    /// @param context  names the collection in error messages
    explicit PvdCollectionWriter(std::string context);

    /// Adds a data set. @throws shellmuscle::Error if the time is not finite (naming the file)
    void addDataSet(double time_s, const std::string& file, int part = 0);
    int getNumDataSets() const { return static_cast<int>(m_dataSets.size()); }

    /// The whole file as text.
    std::string toString() const;
    /// Writes (or rewrites) the collection.
    /// @throws shellmuscle::Error naming the path if it cannot be written
    void write(const std::string& path) const;

private:
    struct DataSet {
        double time_s;
        int part;
        std::string file;
    };
    std::string m_context;
    std::vector<DataSet> m_dataSets;
};

}  // namespace shellmuscle
