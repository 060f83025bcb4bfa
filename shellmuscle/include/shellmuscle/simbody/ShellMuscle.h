#pragma once
/// @file
/// The description of one surface muscle for ShellMuscleSubsystem: its shell (reference surface,
/// muscle material, textures), the control points attached to bones, the bones it may touch, its
/// activation dynamics and solver settings.

#include <shellmuscle/contact/ContactSurface.h>
#include <shellmuscle/contact/ShellContactTerm.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/geometry/BSplineSurface.h>
#include <shellmuscle/material/ActivationDynamics.h>
#include <shellmuscle/material/MuscleShellMaterial.h>
#include <shellmuscle/muscle/MuscleShellStepper.h>
#include <shellmuscle/shell/ShellModel.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// Control points of a muscle fixed in one bone frame.
struct ShellMuscleAttachment {
    SimTK::MobilizedBodyIndex body;
    /// Control-point indices of the shell.
    std::vector<int> controlPoints;
    /// Station of each control point in the bone frame B, p_BQ (m), computed from the rest pose.
    std::vector<SimTK::Vec3> stations_B;
    /// Pose of the body in the rest configuration the reference surface is drawn in.
    SimTK::Transform X_GB_rest;
};

/// A rigid surface (a bone, or a stand-in) that the muscle may touch.
struct ShellMuscleContactBody {
    SimTK::MobilizedBodyIndex body;
    /// Signed-distance surface in the body frame B.
    std::shared_ptr<const ContactSurface> surface;
    std::string name;
};

/// One surface muscle, a value: ShellMuscleSubsystem::addMuscle copies it.
///
/// The reference surface is the stress-free shell, expressed in ground at a rest configuration
/// of the skeleton; addAttachment() takes each bone's pose X_GB in that configuration and stores
/// the attached control points as stations fixed in the bone. The first attachment is the
/// origin, the second the insertion (more are allowed, e.g. a muscle with two heads). The
/// line-equivalent length is measured along the mid fibre curve v = (v0 + v1)/2 from u0 to u1, so
/// the origin should be at u = u0 (ShellEdge::UMin) and the insertion at u = u1.
class ShellMuscle {
public:
    /// @param name       used in messages and outputs (non-empty)
    /// @param reference  stress-free surface in ground at the rest configuration (m)
    /// @param material   the muscle material (not null)
    /// @param fields     textures and default per-point values (sampled on `reference`)
    /// @param options    shell options; membrane only (bending = false) by default, as in the
    ///                   surface-muscle model this library follows
    /// @throws shellmuscle::Error on an empty name, a null material or invalid fields
    ShellMuscle(std::string name, BSplineSurface reference,
                std::shared_ptr<const MuscleShellMaterial> material, MuscleFields fields,
                const ShellModelOptions& options = makeDefaultShellOptions());

    /// Membrane shell (no bending) with full Gauss integration.
    static ShellModelOptions makeDefaultShellOptions();
    /// Newton settings used for muscles: full Newton (no tangent reuse, so that a solve is a
    /// deterministic function of its warm start), safeguard line search, residual tolerance 1e-10.
    static ShellNewtonOptions makeDefaultNewtonOptions();

    /// Fixes `controlPoints` in `body`, whose pose in the rest configuration is X_GB_rest.
    /// @throws shellmuscle::Error for an invalid body index, an empty list, an index out of range
    ///         or a control point already attached
    ShellMuscle& addAttachment(SimTK::MobilizedBodyIndex body, const SimTK::Transform& X_GB_rest,
                               const std::vector<int>& controlPoints);
    /// Attaches the first numRows rows of control points along an edge (1 = the edge only; 2
    /// also fixes the tangent across the edge).
    ShellMuscle& attachEdge(ShellEdge edge, int numRows, SimTK::MobilizedBodyIndex body,
                            const SimTK::Transform& X_GB_rest);
    /// Lets the shell touch `surface`, fixed in `body`.
    /// @throws shellmuscle::Error for a null surface or invalid body
    ShellMuscle& addContactBody(SimTK::MobilizedBodyIndex body,
                                std::shared_ptr<const ContactSurface> surface, std::string name);
    /// Penalty law of the contact (ShellContactTerm) and the offset of the mid-surface from the
    /// bones (m, >= 0). Default: ShellContactOptions defaults and half the thickness at the
    /// centre (u, v) of the reference surface, so that the shell's face touches the bone.
    /// @throws shellmuscle::Error on a negative or non-finite offset
    ShellMuscle& setContactOptions(const ShellContactOptions& options, double offset_m);

    /// @throws shellmuscle::Error on invalid parameters (see ActivationDynamics)
    ShellMuscle& setActivationDynamics(const ActivationDynamicsParameters& parameters);
    ShellMuscle& setNewtonOptions(const ShellNewtonOptions& options);
    /// Continuation: when an attached control point would move farther than this from the last
    /// accepted solution (m, > 0), the bone poses are sub-stepped (interpolated from the accepted
    /// ones) so that no Newton solve starts farther than this from its target. Default 5 mm.
    /// @throws shellmuscle::Error if not positive
    ShellMuscle& setMaxContinuationStep_m(double step_m);
    /// Predictor of each solve: before a Newton solve toward new bone poses, every control point
    /// of the start shape moves by the attachment bones' rigid motions, blended with weights
    /// 1 / d^2 of its distance d to each attachment's control points in the reference surface.
    /// Newton then starts from a sheet that has followed the bones rather than one whose attached
    /// rows alone have jumped. Where that start is worse (a slack strip kinked by ends turning
    /// about a joint between them, a wrapped sheet carried into its obstacle) and the solve
    /// fails, it is repeated from the unpredicted start
    /// (ShellMuscleSubsystem::getNumPredictorFallbacks). Default on.
    ShellMuscle& setFollowBonesPredictor(bool on);
    /// Time stepping of the muscle's shell with its tissue mass (ShellMuscleScheme::
    /// LinearizedImplicit): density, gravity on the muscle, solves per step, sub-steps.
    /// @throws shellmuscle::Error on invalid options (see MuscleStepOptions)
    ShellMuscle& setStepOptions(const MuscleStepOptions& options);
    /// Activation of the default state (in [0, 1]). Default: the minimum activation.
    ShellMuscle& setDefaultActivation(double activation);

    const std::string& getName() const { return m_name; }
    /// A copy of this muscle under another name.
    /// @throws shellmuscle::Error on an empty name
    ShellMuscle withName(std::string name) const;
    const BSplineSurface& getReferenceSurface() const { return m_reference; }
    const std::shared_ptr<const MuscleShellMaterial>& getMaterial() const { return m_material; }
    const MuscleFields& getFields() const { return m_fields; }
    const ShellModelOptions& getShellOptions() const { return m_shellOptions; }
    const ShellNewtonOptions& getNewtonOptions() const { return m_newtonOptions; }
    const std::vector<ShellMuscleAttachment>& getAttachments() const { return m_attachments; }
    const std::vector<ShellMuscleContactBody>& getContactBodies() const { return m_contacts; }
    const ActivationDynamics& getActivationDynamics() const { return m_activation; }
    double getMaxContinuationStep_m() const { return m_maxContinuationStep_m; }
    const MuscleStepOptions& getStepOptions() const { return m_stepOptions; }
    bool getFollowBonesPredictor() const { return m_followBonesPredictor; }
    double getDefaultActivation() const;
    const ShellContactOptions& getContactOptions() const { return m_contactOptions; }
    double getContactOffset_m() const { return m_contactOffset_m; }

private:
    std::string m_name;
    BSplineSurface m_reference;
    std::shared_ptr<const MuscleShellMaterial> m_material;
    MuscleFields m_fields;
    ShellModelOptions m_shellOptions;
    ShellNewtonOptions m_newtonOptions = makeDefaultNewtonOptions();
    std::vector<ShellMuscleAttachment> m_attachments;
    std::vector<ShellMuscleContactBody> m_contacts;
    ActivationDynamics m_activation;
    double m_maxContinuationStep_m = 5e-3;
    MuscleStepOptions m_stepOptions;
    bool m_followBonesPredictor = true;
    double m_defaultActivation = -1;  // < 0: the minimum activation
    ShellContactOptions m_contactOptions;
    double m_contactOffset_m = 0;
};

}  // namespace shellmuscle
