#pragma once
/// @file
/// Writes the surfaces of all muscles of a ShellMuscleSubsystem and the bones of the skeleton as a
/// VTK time series that ParaView opens: one .vtp file per object and frame, and one .pvd index
/// listing every file with its time and part.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>
#include <shellmuscle/io/PvdCollectionWriter.h>
#include <shellmuscle/simbody/ShellMuscleSubsystem.h>

#include <Simbody.h>

#include <string>
#include <utility>
#include <vector>

namespace shellmuscle {

/// Per frame, each muscle surface is tessellated on a uniform (u, v) grid of its solved shell,
/// with point fields
/// - activation: the muscle's activation times the activation scale of its texture (1 - paralysis);
/// - fibre_stretch: lambda = sqrt(a_ab f^a f^b / A_ab f^a f^b) at the point;
/// - fibre_stress_Pa: total nominal fibre stress (MuscleShellMaterial::calcFibreStress);
/// - contact_pressure_Pa: the penalty pressure of the muscle's contact law at the point's gap to
///   each contact body (summed; 0 without contact);
/// and each bone's mesh is written at its pose. Files are named <prefix>_<object>_<frame>.vtp
/// (object names with characters other than letters, digits, '-' and '_' replaced by '_') in the
/// output folder, and <prefix>.pvd lists them (DataSet timestep = time in s, part = object).
class MuscleSceneVtpWriter {
public:
    /// @param muscles    the subsystem (must outlive the writer); its topology must be realized
    /// @param directory  output folder (created if missing)
    /// @param gridU, gridV  tessellation points per muscle along u and v (>= 2)
    /// @throws shellmuscle::Error if the folder cannot be created or a grid count is below 2
    MuscleSceneVtpWriter(const ShellMuscleSubsystem& muscles, std::string directory,
                         std::string prefix = "scene", int gridU = 41, int gridV = 11);

    /// Adds a bone mesh (vertices in the body frame, m).
    void addBone(const std::string& name, SimTK::MobilizedBodyIndex body, TriangleMesh mesh_B);

    /// Writes one frame of every muscle and bone at `state` (Dynamics stage) and rewrites the
    /// .pvd index. @throws shellmuscle::Error if a file cannot be written
    void writeFrame(const SimTK::State& state);

    int getNumFrames() const { return m_frame; }
    /// Path of the .pvd index.
    std::string getIndexPath() const;

    /// The tessellated surface of muscle m at `state` with its point fields (for tests).
    TriangleMesh calcMuscleMesh(const SimTK::State& state, int m,
                                std::vector<std::pair<std::string, Eigen::VectorXd>>& fields) const;

private:
    struct Bone {
        std::string name;
        SimTK::MobilizedBodyIndex body;
        TriangleMesh mesh;
    };

    const ShellMuscleSubsystem& m_muscles;
    std::string m_directory, m_prefix;
    int m_gridU, m_gridV;
    std::vector<Bone> m_bones;
    PvdCollectionWriter m_index;
    int m_frame = 0;
};

}  // namespace shellmuscle
