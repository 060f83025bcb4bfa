#include <shellmuscle/Error.h>
#include <shellmuscle/simbody/ShellMuscle.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace shellmuscle {

namespace {
std::string where(const std::string& name) {
    return "ShellMuscle '" + name + "': ";
}
}  // namespace

ShellMuscle::ShellMuscle(std::string name, BSplineSurface reference,
                         std::shared_ptr<const MuscleShellMaterial> material, MuscleFields fields,
                         const ShellModelOptions& options)
    : m_name(std::move(name)),
      m_reference(std::move(reference)),
      m_material(std::move(material)),
      m_fields(std::move(fields)),
      m_shellOptions(options) {
    if (m_name.empty())
        throw Error("ShellMuscle: the name is empty");
    if (!m_material)
        throw Error(where(m_name) + "the material is null");
    // Sample the fields once so that bad textures are reported here, not at the first solve.
    ShellModel probe(m_reference, m_material, ShellMaterialParameters{}, m_shellOptions);
    m_fields.applyTo(probe);
    const KnotVector& ku = m_reference.getKnotsU();
    const KnotVector& kv = m_reference.getKnotsV();
    m_contactOffset_m =
        0.5 * m_fields
                  .calcParameters(m_reference, 0.5 * (ku.getDomainStart() + ku.getDomainEnd()),
                                  0.5 * (kv.getDomainStart() + kv.getDomainEnd()))
                  .thickness_m;
}

ShellMuscle& ShellMuscle::setContactOptions(const ShellContactOptions& options, double offset_m) {
    if (!(offset_m >= 0) || !std::isfinite(offset_m))
        throw Error(where(m_name) + "the contact offset must be >= 0, got " +
                    std::to_string(offset_m) + " m");
    ShellContactTerm check(options);  // validates the options
    m_contactOptions = options;
    m_contactOffset_m = offset_m;
    return *this;
}

ShellModelOptions ShellMuscle::makeDefaultShellOptions() {
    ShellModelOptions options;
    options.bending = false;
    return options;
}

ShellNewtonOptions ShellMuscle::makeDefaultNewtonOptions() {
    ShellNewtonOptions options;
    options.reuseTangent = false;
    options.lineSearch = ShellLineSearch::Safeguard;
    options.residualTolerance = 1e-10;
    options.maxIterations = 30;
    return options;
}

ShellMuscle& ShellMuscle::addAttachment(SimTK::MobilizedBodyIndex body,
                                        const SimTK::Transform& X_GB_rest,
                                        const std::vector<int>& controlPoints) {
    if (!body.isValid())
        throw Error(where(m_name) + "attachment to an invalid body index");
    if (controlPoints.empty())
        throw Error(where(m_name) + "attachment without control points");
    const int n = m_reference.getNumControlPoints();
    ShellMuscleAttachment attachment;
    attachment.body = body;
    attachment.X_GB_rest = X_GB_rest;
    const SimTK::Transform X_BG = ~X_GB_rest;
    for (int k : controlPoints) {
        if (k < 0 || k >= n)
            throw Error(where(m_name) + "control point " + std::to_string(k) +
                        " out of range (the shell has " + std::to_string(n) + ")");
        for (const ShellMuscleAttachment& other : m_attachments)
            if (std::find(other.controlPoints.begin(), other.controlPoints.end(), k) !=
                other.controlPoints.end())
                throw Error(where(m_name) + "control point " + std::to_string(k) +
                            " is attached twice");
        if (std::find(attachment.controlPoints.begin(), attachment.controlPoints.end(), k) !=
            attachment.controlPoints.end())
            continue;
        const Eigen::Vector3d p = m_reference.getControlPoints().col(k);
        attachment.controlPoints.push_back(k);
        attachment.stations_B.push_back(X_BG * SimTK::Vec3(p[0], p[1], p[2]));
    }
    m_attachments.push_back(std::move(attachment));
    return *this;
}

ShellMuscle& ShellMuscle::attachEdge(ShellEdge edge, int numRows, SimTK::MobilizedBodyIndex body,
                                     const SimTK::Transform& X_GB_rest) {
    if (numRows < 1)
        throw Error(where(m_name) + "attachEdge needs at least one row");
    ShellModel probe(m_reference, m_material, ShellMaterialParameters{}, m_shellOptions);
    std::vector<int> points;
    for (int row = 0; row < numRows; ++row)
        for (int k : probe.getEdgeControlPoints(edge, row))
            points.push_back(k);
    return addAttachment(body, X_GB_rest, points);
}

ShellMuscle& ShellMuscle::addContactBody(SimTK::MobilizedBodyIndex body,
                                         std::shared_ptr<const ContactSurface> surface,
                                         std::string name) {
    if (!body.isValid())
        throw Error(where(m_name) + "contact body '" + name + "' has an invalid index");
    if (!surface)
        throw Error(where(m_name) + "contact body '" + name + "' has no surface");
    m_contacts.push_back({body, std::move(surface), std::move(name)});
    return *this;
}

ShellMuscle& ShellMuscle::setActivationDynamics(const ActivationDynamicsParameters& parameters) {
    m_activation = ActivationDynamics(parameters);
    return *this;
}

ShellMuscle& ShellMuscle::setNewtonOptions(const ShellNewtonOptions& options) {
    m_newtonOptions = options;
    return *this;
}

ShellMuscle ShellMuscle::withName(std::string name) const {
    if (name.empty())
        throw Error(where(m_name) + "a copy needs a name");
    ShellMuscle copy = *this;
    copy.m_name = std::move(name);
    return copy;
}

ShellMuscle& ShellMuscle::setStepOptions(const MuscleStepOptions& options) {
    checkMuscleStepOptions(options, where(m_name));
    m_stepOptions = options;
    return *this;
}

ShellMuscle& ShellMuscle::setMaxContinuationStep_m(double step_m) {
    if (!(step_m > 0) || !std::isfinite(step_m))
        throw Error(where(m_name) + "the continuation step must be positive, got " +
                    std::to_string(step_m) + " m");
    m_maxContinuationStep_m = step_m;
    return *this;
}

ShellMuscle& ShellMuscle::setFollowBonesPredictor(bool on) {
    m_followBonesPredictor = on;
    return *this;
}

ShellMuscle& ShellMuscle::setDefaultActivation(double activation) {
    if (!(activation >= 0 && activation <= 1))
        throw Error(where(m_name) + "default activation must be in [0, 1], got " +
                    std::to_string(activation));
    m_defaultActivation = activation;
    return *this;
}

double ShellMuscle::getDefaultActivation() const {
    return m_defaultActivation < 0 ? m_activation.getParameters().minimumActivation
                                   : m_defaultActivation;
}

}  // namespace shellmuscle
