#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/mesh/VtpWriter.h>
#include <shellmuscle/bodies/skeleton/MuscleSceneVtpWriter.h>
#include <shellmuscle/io/SurfaceVtpWriter.h>
#include <shellmuscle/simbody/SimbodyEigen.h>

#include <filesystem>
#include <iomanip>
#include <sstream>

namespace shellmuscle {

namespace {

std::string sanitize(const std::string& name) {
    std::string out = name;
    for (char& c : out)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
            c = '_';
    return out;
}

}  // namespace

MuscleSceneVtpWriter::MuscleSceneVtpWriter(const ShellMuscleSubsystem& muscles,
                                           std::string directory, std::string prefix, int gridU,
                                           int gridV)
    : m_muscles(muscles),
      m_directory(std::move(directory)),
      m_prefix(std::move(prefix)),
      m_gridU(gridU),
      m_gridV(gridV),
      m_index("MuscleSceneVtpWriter") {
    if (gridU < 2 || gridV < 2)
        throw Error("MuscleSceneVtpWriter: grid needs at least 2 x 2 points, got " +
                    std::to_string(gridU) + " x " + std::to_string(gridV));
    std::error_code error;
    std::filesystem::create_directories(m_directory, error);
    if (error)
        throw Error("MuscleSceneVtpWriter: cannot create folder '" + m_directory +
                    "': " + error.message());
}

void MuscleSceneVtpWriter::addBone(const std::string& name, SimTK::MobilizedBodyIndex body,
                                   TriangleMesh mesh_B) {
    m_bones.push_back({name, body, std::move(mesh_B)});
}

TriangleMesh MuscleSceneVtpWriter::calcMuscleMesh(
    const SimTK::State& state, int m,
    std::vector<std::pair<std::string, Eigen::VectorXd>>& fields) const {
    const ShellMuscle& muscle = m_muscles.getMuscle(m);
    const ShellMuscleSolution& solution = m_muscles.getSolution(state, m);
    const BSplineSurface& reference = muscle.getReferenceSurface();
    const MuscleShellMaterial& material = *muscle.getMaterial();
    const ShellContactOptions& contact = muscle.getContactOptions();
    const double u0 = reference.getKnotsU().getDomainStart(),
                 u1 = reference.getKnotsU().getDomainEnd();
    const double v0 = reference.getKnotsV().getDomainStart(),
                 v1 = reference.getKnotsV().getDomainEnd();
    const int n = m_gridU * m_gridV;
    TriangleMesh mesh;
    mesh.source = "muscle " + muscle.getName();
    mesh.vertices_m.resize(3, n);
    Eigen::VectorXd activation(n), stretch(n), stress(n), pressure(n);
    const size_t numAttachments = muscle.getAttachments().size();
    for (int j = 0; j < m_gridV; ++j) {
        for (int i = 0; i < m_gridU; ++i) {
            const int k = i + m_gridU * j;
            const double u = u0 + (u1 - u0) * i / (m_gridU - 1);
            const double v = v0 + (v1 - v0) * j / (m_gridV - 1);
            const SurfaceDerivatives d0 = reference.calcDerivatives(u, v);
            const SurfaceDerivatives d = reference.calcDerivatives(u, v, solution.x_G);
            mesh.vertices_m.col(k) = d.x;
            ShellMaterialParameters p = muscle.getFields().calcParameters(reference, u, v);
            p.activation = solution.activation;
            ShellSectionState section;
            section.hasBending = false;
            section.A = Eigen::Vector3d(d0.xu.dot(d0.xu), d0.xv.dot(d0.xv), d0.xu.dot(d0.xv));
            section.a = Eigen::Vector3d(d.xu.dot(d.xu), d.xv.dot(d.xv), d.xu.dot(d.xv));
            const double lambda = MuscleShellMaterial::calcFibreStretch(section, p);
            activation[k] =
                solution.activation * (1.0 - p.extra[MuscleShellMaterial::kParalysisSlot]);
            stretch[k] = lambda;
            stress[k] = material.calcFibreStress(lambda, p).total;
            double pk = 0;
            for (size_t c = 0; c < muscle.getContactBodies().size(); ++c) {
                const SimTK::Transform& X_GB = solution.X_GB[numAttachments + c];
                const SimTK::Vec3 p_B = ~X_GB * toVec3(d.x);
                const ContactQuery q =
                    muscle.getContactBodies()[c].surface->findSignedDistance(toEigen(p_B));
                pk += ShellContactTerm::calcPressure(q.distance_m - muscle.getContactOffset_m(),
                                                     contact.stiffness_Pa_per_m,
                                                     contact.smoothingWidth_m);
            }
            pressure[k] = pk;
        }
    }
    mesh.triangles = SurfaceVtpWriter::calcGridTriangles(m_gridU, m_gridV);
    fields = {{"activation", activation},
              {"fibre_stretch", stretch},
              {"fibre_stress_Pa", stress},
              {"contact_pressure_Pa", pressure}};
    return mesh;
}

void MuscleSceneVtpWriter::writeFrame(const SimTK::State& state) {
    std::ostringstream frame;
    frame << std::setw(5) << std::setfill('0') << m_frame;
    int part = 0;
    for (int m = 0; m < m_muscles.getNumMuscles(); ++m, ++part) {
        std::vector<std::pair<std::string, Eigen::VectorXd>> fields;
        const TriangleMesh mesh = calcMuscleMesh(state, m, fields);
        VtpWriter writer(mesh);
        for (const auto& [name, values] : fields)
            writer.addPointScalars(name, values);
        const std::string file = m_prefix + "_" + sanitize(m_muscles.getMuscle(m).getName()) + "_" +
                                 frame.str() + ".vtp";
        writer.write((std::filesystem::path(m_directory) / file).string());
        m_index.addDataSet(state.getTime(), file, part);
    }
    const SimTK::SimbodyMatterSubsystem& matter =
        SimTK::MultibodySystem::downcast(m_muscles.getSystem()).getMatterSubsystem();
    for (const Bone& bone : m_bones) {
        const SimTK::Transform& X_GB = matter.getMobilizedBody(bone.body).getBodyTransform(state);
        TriangleMesh mesh = bone.mesh;
        for (int k = 0; k < mesh.getNumVertices(); ++k) {
            mesh.vertices_m.col(k) = toEigen(X_GB * toVec3(mesh.vertices_m.col(k)));
        }
        const std::string file = m_prefix + "_" + sanitize(bone.name) + "_" + frame.str() + ".vtp";
        VtpWriter(mesh).write((std::filesystem::path(m_directory) / file).string());
        m_index.addDataSet(state.getTime(), file, part++);
    }
    ++m_frame;
    m_index.write(getIndexPath());
}

std::string MuscleSceneVtpWriter::getIndexPath() const {
    return (std::filesystem::path(m_directory) / (m_prefix + ".pvd")).string();
}

}  // namespace shellmuscle
