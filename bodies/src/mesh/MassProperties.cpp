#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/MassProperties.h>
#include <shellmuscle/bodies/mesh/MeshCheck.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

namespace shellmuscle {

MassProperties MassProperties::calcUnitDensity(const TriangleMesh& mesh) {
    MeshCheck::calc(mesh).requireClosedOutwardSurface("compute mass properties");
    // Integrate about the vertex mean: sums of large, nearly cancelling terms would otherwise
    // lose digits for a bone far from its frame origin.
    const Eigen::Vector3d o = mesh.vertices_m.rowwise().mean();
    double volume = 0;
    Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();   // integral of x dV
    Eigen::Matrix3d secondMoment = Eigen::Matrix3d::Zero();  // integral of x x^T dV
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        const Eigen::Vector3d a = mesh.vertices_m.col(mesh.triangles(0, t)) - o;
        const Eigen::Vector3d b = mesh.vertices_m.col(mesh.triangles(1, t)) - o;
        const Eigen::Vector3d c = mesh.vertices_m.col(mesh.triangles(2, t)) - o;
        // Tetrahedron (0, a, b, c): signed volume, centroid s/4, second moment as in the header.
        const double v = a.dot(b.cross(c)) / 6.0;
        const Eigen::Vector3d s = a + b + c;
        volume += v;
        firstMoment += v * s / 4.0;
        secondMoment += (v / 20.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() +
                                      s * s.transpose());
    }
    if (!(volume > 0)) {
        throw Error("Mesh '" + mesh.source + "': cannot compute mass properties: enclosed volume " +
                    std::to_string(volume) + " m^3 is not positive");
    }
    MassProperties props;
    props.m_volume_m3 = volume;
    props.m_density_kgpm3 = 1;
    props.m_mass_kg = volume;
    const Eigen::Vector3d centroid_o = firstMoment / volume;
    props.m_p_BCentroid_m = o + centroid_o;
    // Covariance about the centroid, then I = tr(C) 1 - C.
    const Eigen::Matrix3d C = secondMoment - volume * centroid_o * centroid_o.transpose();
    Eigen::Matrix3d I = C.trace() * Eigen::Matrix3d::Identity() - C;
    props.m_I_BCentroid_kgm2 = 0.5 * (I + I.transpose());
    return props;
}

MassProperties MassProperties::calcFromDensity(const TriangleMesh& mesh, double density_kgpm3) {
    if (!(density_kgpm3 > 0) || !std::isfinite(density_kgpm3)) {
        throw Error("Mesh '" + mesh.source + "': density must be positive and finite, got " +
                    std::to_string(density_kgpm3) + " kg/m^3");
    }
    MassProperties props = calcUnitDensity(mesh);
    props.m_density_kgpm3 = density_kgpm3;
    props.m_mass_kg = density_kgpm3 * props.m_volume_m3;
    props.m_I_BCentroid_kgm2 *= density_kgpm3;
    return props;
}

MassProperties MassProperties::calcFromMass(const TriangleMesh& mesh, double mass_kg) {
    if (!(mass_kg > 0) || !std::isfinite(mass_kg)) {
        throw Error("Mesh '" + mesh.source + "': mass must be positive and finite, got " +
                    std::to_string(mass_kg) + " kg");
    }
    MassProperties props = calcUnitDensity(mesh);
    props.m_density_kgpm3 = mass_kg / props.m_volume_m3;
    props.m_mass_kg = mass_kg;
    props.m_I_BCentroid_kgm2 *= props.m_density_kgpm3;
    return props;
}

Eigen::Matrix3d MassProperties::calcInertiaAboutOrigin_B_kgm2() const {
    const Eigen::Vector3d& p = m_p_BCentroid_m;
    return m_I_BCentroid_kgm2 +
           m_mass_kg * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
}

void MassProperties::calcPrincipalInertia(Eigen::Vector3d& moments_kgm2,
                                          Eigen::Matrix3d& R_BP) const {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m_I_BCentroid_kgm2);
    moments_kgm2 = solver.eigenvalues();
    R_BP = solver.eigenvectors();
    if (R_BP.determinant() < 0)
        R_BP.col(2) = -R_BP.col(2);
}

}  // namespace shellmuscle
