#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/VtpWriter.h>
#include <shellmuscle/io/PvdCollectionWriter.h>

namespace shellmuscle {

VtpWriter::VtpWriter(const TriangleMesh& mesh) : m_file("VtpWriter (mesh '" + mesh.source + "')") {
    if (!mesh.vertices_m.allFinite())
        throw Error("VtpWriter: mesh '" + mesh.source + "' has non-finite vertex coordinates");
    if (mesh.getNumTriangles() > 0 &&
        (mesh.triangles.minCoeff() < 0 || mesh.triangles.maxCoeff() >= mesh.getNumVertices())) {
        throw Error("VtpWriter: mesh '" + mesh.source + "' has vertex indices out of range");
    }
    m_file.setComment(mesh.source).setPoints(mesh.vertices_m).setTriangles(mesh.triangles);
}

VtpWriter& VtpWriter::addPointScalars(const std::string& name, const Eigen::VectorXd& values) {
    m_file.addPointScalars(name, values);
    return *this;
}

VtpWriter& VtpWriter::addPointVectors(const std::string& name, const Eigen::Matrix3Xd& values) {
    m_file.addPointVectors(name, values);
    return *this;
}

VtpWriter& VtpWriter::addCellScalars(const std::string& name, const Eigen::VectorXd& values) {
    m_file.addCellScalars(name, values);
    return *this;
}

VtpWriter& VtpWriter::addCellVectors(const std::string& name, const Eigen::Matrix3Xd& values) {
    m_file.addCellVectors(name, values);
    return *this;
}

std::string VtpWriter::toString() const {
    return m_file.toString();
}

void VtpWriter::write(const std::string& path) const {
    m_file.write(path);
}

void VtpWriter::writeCollection(const std::string& pvdPath,
                                const std::vector<std::pair<double, std::string>>& timeAndFile) {
    PvdCollectionWriter collection("VtpWriter::writeCollection '" + pvdPath + "'");
    for (const auto& [time, file] : timeAndFile)
        collection.addDataSet(time, file);
    collection.write(pvdPath);
}

}  // namespace shellmuscle
