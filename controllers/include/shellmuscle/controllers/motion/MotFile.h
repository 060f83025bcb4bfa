#pragma once
/// @file
/// Reader of OpenSim motion and storage files (`.mot`, `.sto`): a header ending in `endheader`,
/// a row of column labels, then one row of numbers per time.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle {

/// The columns of a `.mot` / `.sto` file as written (no unit conversion: `inDegrees` says whether
/// the rotational columns are in degrees; which columns are rotational only the model knows).
struct MotTable {
    std::string path;
    std::vector<std::string> labels;  ///< data columns, without the time column
    Eigen::VectorXd times_s;          ///< one entry per row (s), non-decreasing
    Eigen::MatrixXd values;           ///< rows x labels
    bool inDegrees = false;           ///< the header's inDegrees=yes

    /// Index of column `label`, or -1.
    int findColumn(const std::string& label) const;
};

/// Reads `path`. Fields may be separated by tabs or spaces; the header may hold any lines before
/// `endheader` (version, nRows, nColumns, inDegrees, free text). The first label must be `time`.
/// @throws shellmuscle::Error naming the file and line for an unreadable file, a missing
///         `endheader` or label row, a row whose field count differs from the labels', a malformed
///         or non-finite number, a time beyond 1e7 s, or times that decrease.
MotTable readMotFile(const std::string& path);

}  // namespace shellmuscle
