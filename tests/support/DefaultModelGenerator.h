#pragma once
/// @file
/// The program that makes shellmuscle's embedded default shoulder model (assets/default_model/):
/// bone meshes generated from published anatomical dimensions, ISB frames and landmarks, joints,
/// ligaments, glenoid, scapulothoracic contact points and segment inertias for a 75 kg adult male,
/// right side. No third-party mesh or coordinate is used.

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>

#include <string>

namespace shellmuscle {

/// Generates the default shoulder model.
///
/// Each bone is an implicit solid (smooth unions of ellipsoids, capsules and boxes placed from
/// the anatomical dimensions listed in DefaultModelGenerator.cpp and
/// assets/default_model/README.md) meshed by marching tetrahedra, coarsened and projected back onto
/// the implicit surface, so every mesh is closed, 2-manifold and outward-oriented. Bones are
/// expressed in their ISB frames (Wu et al. 2005, J Biomech 38:981): thorax origin IJ (X anterior,
/// Y up, Z right), clavicle origin SC, scapula origin AA, humerus origin GH; the forearm-and-hand
/// segment has the ISB forearm axes with its origin at the elbow flexion centre. The rest posture
/// (arm hanging, palm forward) places the scapula at 35 deg internal rotation, 5 deg upward
/// rotation and 10 deg anterior tilt (the resting averages reviewed by Struyf et al. 2011) on the
/// thorax. Masses and inertias follow de Leva (1996) for the humerus and forearm-and-hand segments.
///
/// Generation is deterministic and takes about a second.
class DefaultModelGenerator {
public:
    /// Total body mass the segment masses are scaled from (kg).
    static constexpr double kBodyMass_kg = 75.0;

    /// The whole description, meshes included, bones in their ISB frames (SI units).
    ShoulderModelDescription calcDescription() const;

    /// Writes model.json and one OBJ mesh per bone into directory (created if missing), in the
    /// format ModelJson reads.
    /// @throws shellmuscle::Error if the directory or a file cannot be written
    void writeAssets(const std::string& directory) const;
};

}  // namespace shellmuscle
