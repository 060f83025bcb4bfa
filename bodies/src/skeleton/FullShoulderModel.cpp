#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MeshContactSurfaces.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/skeleton/FullShoulderModel.h>

#include <shellmuscle/simbody/SimbodyEigen.h>

#include <algorithm>

namespace shellmuscle {

FullShoulderModel::FullShoulderModel(ShoulderModelDescription description,
                                     ShoulderModel::ContactSurfaceMap skeletonSurfaces,
                                     const std::vector<GeneratedMuscle>& muscles,
                                     const std::vector<MuscleSegmentDefinition>& definitions,
                                     const FullShoulderOptions& options)
    : m_options(options) {
    m_skeleton = std::make_unique<ShoulderModel>(std::move(description),
                                                 std::move(skeletonSurfaces), options.skeleton);
    m_muscles = std::make_unique<ShellMuscleSubsystem>(m_skeleton->updSystem());
    const ShoulderModelDescription& d = m_skeleton->getDescription();
    std::map<std::string, SimTK::MobilizedBodyIndex> bodies;
    for (const std::string& bone : m_skeleton->getBoneNames())
        bodies[bone] = m_skeleton->getBodyIndex(bone);
    if (options.surfaceMuscles) {
        m_muscleSurfaces = options.muscleContactSurfaces;
        m_notes = addSurfaceMuscles(*m_muscles, d, muscles, definitions, options.muscleNames,
                                    options, bodies, m_muscleSurfaces);
    } else {
        for (const std::string& name : options.muscleNames)
            if (std::none_of(muscles.begin(), muscles.end(),
                             [&](const GeneratedMuscle& m) { return m.name == name; }))
                throw Error("full shoulder of model '" + d.name + "': no generated muscle named '" +
                            name + "'");
    }
}

FullShoulderModel::~FullShoulderModel() = default;

std::unique_ptr<FullShoulderModel> FullShoulderModel::makeDefault(
    const FullShoulderOptions& options, const DefaultMuscleOptions& muscles) {
    ShoulderModelDescription d = loadDefaultShoulderModel();
    // the model's muscles only: the others of muscles.json are not generated
    const std::vector<GeneratedMuscle> generated =
        loadDefaultMuscles(d, withDefaultMuscleNames(muscles, options.muscleNames));
    const std::vector<MuscleSegmentDefinition> definitions =
        MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), d);
    ShoulderModel::ContactSurfaceMap surfaces = makeSkeletonContactSurfaces(d);
    return std::make_unique<FullShoulderModel>(std::move(d), std::move(surfaces), generated,
                                               definitions, options);
}

SimTK::State FullShoulderModel::initializeState() {
    return m_skeleton->initializeState();
}

StaticEquilibriumSolver::Result FullShoulderModel::settle(SimTK::State& state) const {
    StaticEquilibriumSolver::Options options;
    options.tolerance = 1e-6;
    return settle(state, options);
}

StaticEquilibriumSolver::Result FullShoulderModel::settle(
    SimTK::State& state, const StaticEquilibriumSolver::Options& options) const {
    return StaticEquilibriumSolver(getSystem(), options).solve(state);
}

SimTK::Vec3 FullShoulderModel::getLandmarkStation(const std::string& bone,
                                                  const std::string& name) const {
    getBodyIndex(bone);
    const BoneDescription& b = getDescription().getBone(bone);
    const auto it = b.landmarks_B_m.find(name);
    if (it == b.landmarks_B_m.end())
        throw Error("full shoulder of model '" + getDescription().name + "': bone '" + bone +
                    "' has no landmark '" + name + "'");
    return toVec3(it->second);
}

std::shared_ptr<const ContactSurface> FullShoulderModel::findMuscleContactSurface(
    const std::string& bone) const {
    const auto it = m_muscleSurfaces.find(bone);
    return it == m_muscleSurfaces.end() ? nullptr : it->second;
}

}  // namespace shellmuscle
