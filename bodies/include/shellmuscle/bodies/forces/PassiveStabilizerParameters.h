#pragma once
/// @file
/// Parameters of the passive structures that keep the shoulder skeleton together when the muscles
/// are off: joint capsules (rotational spring-dampers on SC, AC, GH), the soft glenohumeral
/// ball-and-socket (translational spring-damper) and the compliant scapulothoracic contact. The
/// conoid and trapezoid ligaments carry their own parameters in the model description.
///
/// The defaults are engineering choices for a stable passive model, not measured tissue values:
/// they hold the clavicle, scapula and hanging arm within a few degrees of the rest posture under
/// gravity with a 2 kg hand load (and the humeral head within a fraction of a millimetre of its
/// socket). Capsule damping on SC and AC is small on purpose: the clavicle's
/// inertia about its long axis is tiny (about 5e-6 kg m^2), so a damping of c N m s/rad there is
/// a decay rate of c / 5e-6 1/s that an explicit integrator must resolve; its spin mode against
/// the capsule stiffness (about 5000 rad/s) already sets the RK-Merson step (about 0.7 ms).

namespace shellmuscle {

/// A joint capsule as an isotropic rotational spring-damper about the rest posture. With the
/// rotation angle phi of the child relative to its rest orientation in the parent (rad, in
/// [0, pi]) and unit axis a, the elastic torque on the child is -k (phi - phiNeutral) a when
/// phi > phiNeutral and zero inside the neutral zone; its potential energy is
/// k (phi - phiNeutral)^2 / 2. The damping torque -c (w_child - w_parent) is always active.
struct JointCapsuleParameters {
    double stiffness_Nmprad = 0;  ///< k (N m/rad), >= 0
    double neutralZone_rad = 0;   ///< phiNeutral (rad), in [0, pi); 0 = plain torsional spring
    double damping_Nmsprad = 0;   ///< c (N m s/rad), >= 0
};

/// The soft glenohumeral joint: a linear, isotropic translational spring-damper between the
/// humeral head centre (on the humerus) and its socket location on the scapula (where the head
/// centre sits in the rest posture). Force on the humerus: -k r - c r_dot with r the head centre
/// minus the socket location and r_dot its rate in the scapula frame.
/// The stiffness stands for the two cartilage layers between head and glenoid, each a millimetre
/// or two thick and compressed by a few percent under joint forces of the order of body weight:
/// the head moves by tenths of a millimetre, not millimetres. A softer spring lets the head
/// translate by the joint force over k (3.5 mm at 700 N for 2e5 N/m), which absolute humerus
/// targets cannot follow by turning the arm, and which on the free girdle makes the
/// inverse-controlled closed loop diverge (docs/results.md, "Full shoulder").
struct GlenohumeralTranslationParameters {
    double stiffness_Npm = 2e6;  ///< k (N/m), > 0: 0.35 mm head translation under 700 N
    /// c (N s/m), >= 0: damping ratio 0.14-0.18 for an arm of 5.7-3.7 kg (95-117 Hz).
    double damping_Nspm = 950;
};

/// Compliant, frictionless scapulothoracic contact, per contact point of the scapula (Hunt and
/// Crossley 1975): with penetration delta = -distance > 0 of the point into the thorax surface
/// and penetration rate delta_dot, the normal force is
///     f = k delta^1.5 (1 + c delta_dot),  clipped at f >= 0 (no adhesion),
/// along the thorax surface's outward normal on the scapula, the opposite on the thorax.
/// Potential energy k delta^2.5 / 2.5.
struct ScapulothoracicContactParameters {
    double stiffness_Npm1p5 = 2e7;  ///< k (N/m^1.5), > 0: 632 N per point at 1 mm
    double dissipation_spm = 2.0;   ///< c (s/m), >= 0: +20 % force at 0.1 m/s approach
};

/// All passive stabilisers of the shoulder skeleton.
struct PassiveStabilizerParameters {
    /// Sternoclavicular capsule: carries the moment of shoulder girdle and arm about SC
    /// (100 N m/rad, no neutral zone, 0.02 N m s/rad).
    JointCapsuleParameters sternoclavicular{100.0, 0.0, 0.02};
    /// Acromioclavicular capsule, besides the conoid and trapezoid ligaments (50 N m/rad, no
    /// neutral zone, 0.02 N m s/rad).
    JointCapsuleParameters acromioclavicular{50.0, 0.0, 0.02};
    /// Glenohumeral capsule: rotation of the humerus relative to the scapula (5 N m/rad, no
    /// neutral zone, 0.5 N m s/rad).
    JointCapsuleParameters glenohumeral{5.0, 0.0, 0.5};
    GlenohumeralTranslationParameters glenohumeralTranslation;
    ScapulothoracicContactParameters scapulothoracicContact;

    /// The same stiffnesses with every damping coefficient (capsules, GH spring, contact)
    /// multiplied by `factor` (>= 0). Ligament damping lives in the model description.
    PassiveStabilizerParameters withDampingScaledBy(double factor) const {
        PassiveStabilizerParameters p = *this;
        p.sternoclavicular.damping_Nmsprad *= factor;
        p.acromioclavicular.damping_Nmsprad *= factor;
        p.glenohumeral.damping_Nmsprad *= factor;
        p.glenohumeralTranslation.damping_Nspm *= factor;
        p.scapulothoracicContact.dissipation_spm *= factor;
        return p;
    }
    /// The same stiffnesses with every damping coefficient set to zero.
    PassiveStabilizerParameters withoutDamping() const { return withDampingScaledBy(0); }
};

}  // namespace shellmuscle
