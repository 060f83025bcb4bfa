#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/actuators/LineMuscleActuatorModel.h>

#include <sstream>

namespace shellmuscle {

class LineMuscleActuatorModel::Implementation : public SimTK::Force::Custom::Implementation {
public:
    Implementation(const SimTK::SimbodyMatterSubsystem& matter,
                   const SimTK::GeneralForceSubsystem& forces)
        : m_matter(matter), m_forces(forces) {}

    // the unit vector from origin to insertion and the two points in ground
    void findLine(const SimTK::State& state, int i, SimTK::Vec3& p_GO, SimTK::Vec3& p_GI,
                  SimTK::UnitVec3& dir_G, double& length_m) const {
        const LineMuscle& m = muscles[i];
        p_GO = m_matter.getMobilizedBody(m.originBody).findStationLocationInGround(state, m.p_AO_m);
        p_GI =
            m_matter.getMobilizedBody(m.insertionBody).findStationLocationInGround(state, m.p_BI_m);
        const SimTK::Vec3 r = p_GI - p_GO;
        length_m = r.norm();
        if (!(length_m > 1e-12)) {
            std::ostringstream msg;
            msg << "LineMuscleActuatorModel: muscle '" << m.name
                << "' has zero length at t = " << state.getTime() << " s";
            throw Error(msg.str());
        }
        dir_G = SimTK::UnitVec3(r / length_m, true);
    }

    // tension pulls the insertion towards the origin and the origin towards the insertion
    void addInLineForce(const SimTK::State& state, int i, double tension_N,
                        SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
        SimTK::Vec3 p_GO, p_GI;
        SimTK::UnitVec3 dir_G;
        double length;
        findLine(state, i, p_GO, p_GI, dir_G, length);
        const LineMuscle& m = muscles[i];
        const SimTK::MobilizedBody& a = m_matter.getMobilizedBody(m.originBody);
        const SimTK::MobilizedBody& b = m_matter.getMobilizedBody(m.insertionBody);
        const SimTK::Vec3 f_G = tension_N * SimTK::Vec3(dir_G);
        a.applyForceToBodyPoint(state, m.p_AO_m, f_G, bodyForces);
        b.applyForceToBodyPoint(state, m.p_BI_m, -f_G, bodyForces);
    }

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        const SimTK::Vector& z = m_forces.getZ(state);
        for (int i = 0; i < static_cast<int>(muscles.size()); ++i) {
            const double a = z[zStart + i];
            addInLineForce(state, i, a * muscles[i].maxForce_N, bodyForces);
        }
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

    void realizeTopology(SimTK::State& state) const override {
        const int n = static_cast<int>(muscles.size());
        SimTK::Vector z0(n), e0(n);
        for (int i = 0; i < n; ++i) {
            z0[i] = muscles[i].dynamics.getParameters().minimumActivation;
            e0[i] = 0.0;
        }
        zStart = m_forces.allocateZ(state, z0);
        excitationIndex = m_forces.allocateDiscreteVariable(state, SimTK::Stage::Dynamics,
                                                            new SimTK::Value<SimTK::Vector>(e0));
        topologyRealized = true;
    }

    void realizeAcceleration(const SimTK::State& state) const override {
        const SimTK::Vector& z = m_forces.getZ(state);
        const SimTK::Vector& e = getExcitations(state);
        SimTK::Vector& zdot = m_forces.updZDot(state);
        for (int i = 0; i < static_cast<int>(muscles.size()); ++i) {
            zdot[zStart + i] = muscles[i].dynamics.calcActivationRate(e[i], z[zStart + i]);
        }
    }

    const SimTK::Vector& getExcitations(const SimTK::State& state) const {
        return SimTK::Value<SimTK::Vector>::downcast(
                   m_forces.getDiscreteVariable(state, excitationIndex))
            .get();
    }
    SimTK::Vector& updExcitations(SimTK::State& state) const {
        return SimTK::Value<SimTK::Vector>::updDowncast(
                   m_forces.updDiscreteVariable(state, excitationIndex))
            .upd();
    }

    void requireTopology(const char* what) const {
        if (!topologyRealized) {
            throw Error(std::string("LineMuscleActuatorModel::") + what +
                        ": realizeTopology() the System after adding muscles");
        }
    }

    const SimTK::SimbodyMatterSubsystem& m_matter;
    const SimTK::GeneralForceSubsystem& m_forces;
    std::vector<LineMuscle> muscles;
    mutable SimTK::ZIndex zStart;
    mutable SimTK::DiscreteVariableIndex excitationIndex;
    mutable bool topologyRealized = false;
    mutable SimTK::Vector_<SimTK::SpatialVec> scratchBodyForces;
    mutable SimTK::Vector scratchMobilityForces;
};

LineMuscleActuatorModel::LineMuscleActuatorModel(const SimTK::SimbodyMatterSubsystem& matter,
                                                 SimTK::GeneralForceSubsystem& forces)
    : m_impl(new Implementation(matter, forces)) {
    SimTK::Force::Custom(forces, m_impl);
}

int LineMuscleActuatorModel::addMuscle(const LineMuscle& muscle) {
    if (!(muscle.maxForce_N > 0)) {
        std::ostringstream msg;
        msg << "LineMuscleActuatorModel: muscle '" << muscle.name << "' needs maxForce_N > 0 (got "
            << muscle.maxForce_N << ")";
        throw Error(msg.str());
    }
    if (muscle.originBody == muscle.insertionBody) {
        throw Error("LineMuscleActuatorModel: muscle '" + muscle.name +
                    "' has its origin and insertion on the same body");
    }
    m_impl->muscles.push_back(muscle);
    m_impl->topologyRealized = false;
    m_impl->m_forces.invalidateSubsystemTopologyCache();
    return static_cast<int>(m_impl->muscles.size()) - 1;
}

const LineMuscle& LineMuscleActuatorModel::getMuscle(int i) const {
    return m_impl->muscles.at(i);
}

double LineMuscleActuatorModel::calcLength(const SimTK::State& state, int i) const {
    SimTK::Vec3 p_GO, p_GI;
    SimTK::UnitVec3 dir;
    double length;
    m_impl->findLine(state, i, p_GO, p_GI, dir, length);
    return length;
}

int LineMuscleActuatorModel::getNumActuators() const {
    return static_cast<int>(m_impl->muscles.size());
}

const std::string& LineMuscleActuatorModel::getActuatorName(int i) const {
    return m_impl->muscles.at(i).name;
}

void LineMuscleActuatorModel::setExcitations(SimTK::State& state,
                                             const Eigen::VectorXd& excitations) const {
    m_impl->requireTopology("setExcitations");
    const int n = getNumActuators();
    if (excitations.size() != n) {
        throw Error("LineMuscleActuatorModel::setExcitations: wrong number of excitations");
    }
    SimTK::Vector& e = m_impl->updExcitations(state);
    for (int i = 0; i < n; ++i) {
        e[i] = excitations[i];
    }
}

void LineMuscleActuatorModel::getExcitations(const SimTK::State& state,
                                             Eigen::VectorXd& excitations) const {
    m_impl->requireTopology("getExcitations");
    const SimTK::Vector& e = m_impl->getExcitations(state);
    excitations.resize(getNumActuators());
    for (int i = 0; i < getNumActuators(); ++i) {
        excitations[i] = e[i];
    }
}

void LineMuscleActuatorModel::setActivations(SimTK::State& state,
                                             const Eigen::VectorXd& activations) const {
    m_impl->requireTopology("setActivations");
    const int n = getNumActuators();
    if (activations.size() != n) {
        throw Error("LineMuscleActuatorModel::setActivations: wrong number of activations");
    }
    SimTK::Vector& z = m_impl->m_forces.updZ(state);
    for (int i = 0; i < n; ++i) {
        z[m_impl->zStart + i] = activations[i];
    }
}

void LineMuscleActuatorModel::getActivations(const SimTK::State& state,
                                             Eigen::VectorXd& activations) const {
    m_impl->requireTopology("getActivations");
    const SimTK::Vector& z = m_impl->m_forces.getZ(state);
    activations.resize(getNumActuators());
    for (int i = 0; i < getNumActuators(); ++i) {
        activations[i] = z[m_impl->zStart + i];
    }
}

void LineMuscleActuatorModel::calcGeneralizedForcesPerUnitActivation(
    const SimTK::State& state, Eigen::MatrixXd& tauPerActivation) const {
    const SimTK::SimbodyMatterSubsystem& matter = m_impl->m_matter;
    const int n = getNumActuators();
    const int nu = state.getNU();
    tauPerActivation.resize(nu, n);
    SimTK::Vector_<SimTK::SpatialVec>& bodyForces = m_impl->scratchBodyForces;
    SimTK::Vector& f = m_impl->scratchMobilityForces;
    bodyForces.resize(matter.getNumBodies());
    for (int i = 0; i < n; ++i) {
        bodyForces.setToZero();
        m_impl->addInLineForce(state, i, m_impl->muscles[i].maxForce_N, bodyForces);
        matter.multiplyBySystemJacobianTranspose(state, bodyForces, f);
        for (int j = 0; j < nu; ++j) {
            tauPerActivation(j, i) = f[j];
        }
    }
}

const ActivationDynamics& LineMuscleActuatorModel::getActivationDynamics(int i) const {
    return m_impl->muscles.at(i).dynamics;
}

}  // namespace shellmuscle
