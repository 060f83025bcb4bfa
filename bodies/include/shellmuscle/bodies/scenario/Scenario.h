#pragma once
/// @file
/// Clinical scenarios as values: paralysis, rotator-cuff tears, reverse shoulder arthroplasty and
/// pectoralis-major transfer, composable, applied to a model description and its muscles before
/// any Simbody system is built (applyScenario, ScenarioModel.h).

#include <shellmuscle/bodies/scenario/MuscleRole.h>

#include <string>
#include <variant>
#include <vector>

namespace shellmuscle {

/// Activation scale `activationScale` on every muscle of `role` (or the muscle named `muscle`),
/// in the texture region s in [s0, s1], t in [t0, t1] of its normalised parameters (s along the
/// fibres from the origin, t across; the whole muscle by default; MuscleFields' convention).
/// 0 is a complete paralysis (no active stress there); passive stress is unchanged.
struct MuscleParalysis {
    MuscleRole role = MuscleRole::Infraspinatus;
    /// A single muscle by name instead of a role (empty = the role).
    std::string muscle;
    double s0 = 0, s1 = 1, t0 = 0, t1 = 1;
    /// Activation scale in the region, in [0, 1] (1 intact).
    double activationScale = 0;
};

/// Tendon tear: the insertion of every muscle of the listed roles is detached from the humerus.
/// The torn muscle is removed from the model: a retracted, detached tendon transmits no force to
/// the humerus, and with its insertion free the sheet would have no equilibrium to solve for; its
/// pull on its origin (the scapula, through a retracted belly) is neglected.
struct TendonTear {
    std::vector<MuscleRole> roles;
};

/// Reverse shoulder arthroplasty of the Grammont type (Boileau et al. 2005, J Shoulder Elbow Surg
/// 14:147S): a hemispherical glenosphere without a neck on the glenoid, so the centre of rotation
/// (COR) lies on the glenoid face, medial of the native head centre, and a cup on the humerus that
/// lowers and medialises the humerus. Offsets are along the glenoid's axes (medial = -n_ScNormal,
/// inferior = -e_ScSuperior) in the rest posture. The muscles that insert on the humerus are
/// regenerated against the moved humerus (see applyScenario).
struct ReverseArthroplasty {
    /// Glenosphere radius (m): 18 mm, the 36 mm standard size of the Grammont (Delta III)
    /// design; it becomes the joint's head radius and the rim radii of the glenoid.
    double glenosphereRadius_m = 0.018;
    /// Medial offset of the COR from the native head centre (m, >= 0); < 0 (default) = onto the
    /// glenoid face: the native centre's height above the face along n (24.8 mm on the default
    /// model), Grammont's COR at the glenoid surface.
    double centreMedialOffset_m = -1;
    /// Inferior offset of the COR (m); < 0 (default) = the glenosphere flush with the inferior
    /// rim (inferior placement against scapular notching): rim half-height minus the glenosphere
    /// radius, measured from the glenoid centre, minus the native centre's own superior offset.
    double centreInferiorOffset_m = -1;
    /// Medial translation of the humerus with its cup (m, >= 0): 9.2 mm, the mean humeral
    /// medialisation measured after RSA (J Shoulder Elbow Surg 2018, S1058-2746(18)30382-3).
    double humerusMedialOffset_m = 9.2e-3;
    /// Lowering of the humerus (m, >= 0): 13 mm, from the acromiohumeral distance of about 10 mm
    /// of a healthy shoulder to the 23 mm average after RSA (systematic review, PMC3997774).
    double humerusInferiorOffset_m = 13e-3;
};

/// Pectoralis-major transfer for an irreparable subscapularis tear: the insertion of the chosen
/// parts of the pectoralis major moved onto the subscapularis footprint (the insertion curves of
/// every subscapularis segment, in their order; each transferred part gets the whole footprint)
/// and their surfaces regenerated. The subscapularis itself is torn (removed) when the scenario
/// also lists the tear, as the clinical indication implies; the transfer alone leaves it.
struct PectoralisMajorTransfer {
    enum class Part { Clavicular, Sternal, Both };
    Part part = Part::Clavicular;
};

/// One modification of a scenario.
using ScenarioModification =
    std::variant<MuscleParalysis, TendonTear, ReverseArthroplasty, PectoralisMajorTransfer>;

/// A named list of modifications, applied in order. Empty = the healthy shoulder.
class Scenario {
public:
    Scenario() = default;
    explicit Scenario(std::string name) : m_name(std::move(name)) {}

    const std::string& getName() const { return m_name; }
    const std::vector<ScenarioModification>& getModifications() const { return m_modifications; }
    bool isHealthy() const { return m_modifications.empty(); }

    /// Appends a modification; returns *this so that scenarios compose in one expression.
    Scenario& add(ScenarioModification modification);
    /// This scenario's modifications followed by `other`'s, named "<name>+<other name>".
    Scenario combinedWith(const Scenario& other) const;

    /// One line per modification with its parameters (SI units), for logs and cache keys.
    std::string describe() const;

    /// The predefined scenarios by name (listed by getPredefinedNames()): "healthy";
    /// "paralysis_isp", "paralysis_sa" (serratus anterior), "paralysis_isp_lower" (the inferior
    /// half, t > 0.5, of the infraspinatus); tears "tear_ssp", "tear_ssp_isp", "tear_ssp_ssc",
    /// "tear_ssc", "tear_massive" (SSP + ISP + SSC); "rsa" (intact cuff) and "rsa_<tear>" for each
    /// tear (e.g. "rsa_tear_ssp"); "transfer_pmc", "transfer_pms", "transfer_pm" (clavicular,
    /// sternal, both parts, each with the SSC tear).
    /// @throws shellmuscle::Error for an unknown name, listing the known ones
    static Scenario makePredefined(const std::string& name);
    static std::vector<std::string> getPredefinedNames();

private:
    std::string m_name = "healthy";
    std::vector<ScenarioModification> m_modifications;
};

}  // namespace shellmuscle
