#pragma once
/// @file
/// One muscle's shell between rigid bones, without Simbody: the shell, its attachments and the
/// bones it touches, its static equilibrium at given bone poses (continuation from a warm start,
/// with the follow-the-bones predictor) and its time stepper.

#include <shellmuscle/contact/ContactSurface.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/geometry/BSplineSurface.h>
#include <shellmuscle/material/MuscleShellMaterial.h>
#include <shellmuscle/muscle/BoneMotion.h>
#include <shellmuscle/muscle/MuscleShellStepper.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// A rigid surface (a bone) the shell may touch, moving with one of the muscle's bones.
struct MuscleContactBody {
    /// The bone, an index into the muscle's BonePoses.
    int bone = 0;
    /// Signed-distance surface in the bone's frame (kept alive here).
    std::shared_ptr<const ContactSurface> surface;
    std::string name;
};

/// Settings of MuscleShell.
struct MuscleShellOptions {
    /// Newton settings of the static solves.
    ShellNewtonOptions newton;
    /// Penalty law of the contact and the offset of the mid-surface from the bones (m, >= 0).
    ShellContactOptions contact;
    double contactOffset_m = 0;
    /// Continuation: no static solve starts farther than this from its target (m, > 0), the bone
    /// poses are sub-stepped from the warm start's. Default 5 mm.
    double maxContinuationStep_m = 5e-3;
    /// Start each static solve from a shell moved with its bones (see solveStatic()).
    bool followBonesPredictor = true;
    /// Newton iterations a solve from the predicted start gets before it is repeated from the
    /// unpredicted one (>= 1). Default 100: warm-started solves take a few, hard ones hundreds.
    int predictorTryIterations = 100;
    /// The activation a solve from the unstressed reference starts at (the muscle's minimum).
    double minimumActivation = 0.01;
    /// The time stepping (updStepper()).
    MuscleStepOptions step;
};

/// Where a static solve starts: a solved shape and the bone poses it was solved at.
struct MuscleWarmStart {
    /// Control points (3 x N, m, G).
    Eigen::Matrix3Xd x_G;
    /// Poses of the muscle's bones that x_G was solved at.
    BonePoses X_GB;
    /// False when the contact bodies' poses are not known (the reference shape): continuation
    /// then uses their target poses throughout.
    bool haveContactPoses = false;
    /// True for the unstressed reference shell: a flat membrane without stress has no stiffness
    /// across its plane, so a solve from it first runs at the minimum activation (which tenses
    /// the fibres) and then goes to the requested activation.
    bool isReference = false;
};

/// What a static solve did.
struct MuscleStaticReport {
    /// Newton iterations over all continuation steps, continuation steps, final residual (N).
    int iterations = 0;
    int continuationSteps = 0;
    double residualNorm_N = 0;
};

/// The runtime of one muscle between bones indexed 0 .. nB - 1 (poses as BonePoses). Static
/// solves (solveStatic) and time steps (updStepper()) work on the same shell model; results are
/// left in the solver (getSolver(): positions, full gradient) and in the contact term's results.
/// Not thread-safe; different muscles are independent.
class MuscleShell {
public:
    /// @param reference    stress-free surface in ground at the rest configuration (m)
    /// @param attachments  control points fixed in bones (stations in the bones' frames)
    /// @param contacts     bodies the shell may touch
    /// @param numBones     nB, the size of the BonePoses passed in
    /// @throws shellmuscle::Error on indices out of range or invalid options
    MuscleShell(std::string name, const BSplineSurface& reference,
                std::shared_ptr<const MuscleShellMaterial> material, const MuscleFields& fields,
                const ShellModelOptions& shellOptions, int numBones,
                std::vector<MuscleBoneAttachment> attachments,
                std::vector<MuscleContactBody> contacts, const MuscleShellOptions& options);
    MuscleShell(const MuscleShell&) = delete;
    MuscleShell& operator=(const MuscleShell&) = delete;

    const std::string& getName() const { return m_name; }
    int getNumBones() const { return m_numBones; }
    const std::vector<MuscleBoneAttachment>& getAttachments() const { return m_attachments; }
    const std::vector<MuscleContactBody>& getContacts() const { return m_contacts; }
    const MuscleShellOptions& getOptions() const { return m_options; }

    /// The unstressed reference shell with its bones at their rest poses X_GB_rest (the contact
    /// bodies' poses unknown).
    MuscleWarmStart makeReferenceStart(const BonePoses& X_GB_rest) const;
    /// Static equilibrium at bone poses X_GB and activation a, from `start`. When an attached
    /// control point (or a contact body relative to the shell) would move farther than
    /// maxContinuationStep_m, the bone poses are interpolated (rotation about the fixed axis,
    /// straight translation) in equal sub-steps, each solved from the previous one; from the
    /// reference the bones move at the minimum activation first, then the activation goes to a in
    /// steps of at most 0.1. Predictor (followBonesPredictor): before each sub-step's solve every
    /// control point moves with the attachment bones, by their rigid motions over the sub-step
    /// blended with weights 1 / d^2 of its distance to each attachment in the reference shell;
    /// that start gets predictorTryIterations iterations without step halvings, failing which the
    /// sub-step is solved from the unpredicted start (getNumPredictorFallbacks()).
    /// @throws shellmuscle::ConvergenceError naming the muscle, time_s, continuation step,
    ///         activation and residual; the solver is then left at its last accepted sub-step
    MuscleStaticReport solveStatic(const BonePoses& X_GB, const MuscleWarmStart& start,
                                   double activation, double time_s);

    const ShellNewtonSolver& getSolver() const { return *m_solver; }
    ShellNewtonSolver& updSolver() { return *m_solver; }
    /// The contact term (null without contact bodies).
    ShellContactTerm* updContact() { return m_contact.get(); }
    const ShellContactTerm* getContact() const { return m_contact.get(); }
    /// Sets the contact bodies' poses from their bones' poses.
    void setContactPoses(const BonePoses& X_GB);
    /// The time stepper on this shell (made on first use).
    MuscleShellStepper& updStepper();

    long long getNumSolves() const { return m_numSolves; }
    long long getNumNewtonIterations() const { return m_numIterations; }
    /// Continuation steps whose solve from the predicted start failed and was repeated from the
    /// unpredicted one.
    long long getNumPredictorFallbacks() const { return m_numPredictorFallbacks; }

private:
    // weight of attachment i (row) for control point k (column), columns summing to 1
    static Eigen::MatrixXd calcFollowWeights(const Eigen::Matrix3Xd& x,
                                             const std::vector<MuscleBoneAttachment>& attachments);
    // the predictor for the continuation step from fraction `from` to `to` of the way from
    // start's poses to X_GB; false (nothing done) when no attachment bone moved
    bool predictFollowingBones(const MuscleWarmStart& start, const BonePoses& X_GB, double from,
                               double to);
    // solver.solve(1.0) from the current (predicted if `predicted`) start; a failed solve from a
    // predicted start is repeated from the unpredicted one
    ShellNewtonReport solveFrom(bool predicted, MuscleStaticReport& report);

    std::string m_name;
    int m_numBones;
    std::vector<MuscleBoneAttachment> m_attachments;
    std::vector<MuscleContactBody> m_contacts;
    MuscleShellOptions m_options;
    std::unique_ptr<ShellNewtonSolver> m_solver;
    std::shared_ptr<ShellContactTerm> m_contact;
    Eigen::MatrixXd m_followWeights;  // empty when the predictor is off
    // predictor workspace: the predicted start and the shape it was predicted from
    Eigen::Matrix3Xd m_predicted, m_unpredicted;
    std::unique_ptr<MuscleShellStepper> m_stepper;
    long long m_numSolves = 0, m_numIterations = 0, m_numPredictorFallbacks = 0;
};

}  // namespace shellmuscle
