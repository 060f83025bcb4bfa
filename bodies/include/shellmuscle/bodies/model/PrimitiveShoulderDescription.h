#pragma once
/// @file
/// A right shoulder built from simple shapes, for tests, benchmarks and examples that must not
/// depend on mesh files: an ellipsoidal thorax, rod-like clavicle, humerus and forearm, a plate
/// scapula, with plausible adult dimensions and masses (our own round numbers, not a data set).

#include <shellmuscle/bodies/model/ShoulderModelDescription.h>
#include <shellmuscle/contact/ContactSurface.h>

#include <map>
#include <memory>
#include <string>

namespace shellmuscle {

/// The primitive right-shoulder description. Frames follow ISB (Wu et al. 2005) built from the
/// model's own landmarks (thorax: origin IJ, Y up, Z right; clavicle: origin SC, Z to AC;
/// scapula: origin AA, Z from TS to AA; humerus: origin GH, Y from the epicondyle midpoint to GH);
/// the forearm + hand frame sits at the elbow centre, parallel to the humerus frame at zero
/// flexion. Only the thorax has a mesh (the ellipsoid below as an inscribed icosphere of 20480
/// triangles, vertices on the ellipsoid); masses (kg): clavicle 0.16, scapula 0.70, humerus 2.0,
/// forearm + hand 1.65. Scapulothoracic contact points lie 0.2 mm outside the thorax ellipsoid
/// in the rest posture; the conoid and trapezoid ligaments are just slack there.
ShoulderModelDescription makePrimitiveShoulderDescription();

/// The thorax of the primitive model: an ellipsoid (centre (-0.08, -0.15, 0) m in the thorax
/// frame, semi-axes 0.10, 0.20, 0.13 m along X, Y, Z). Keyed by bone name (bone::kThorax).
std::map<std::string, std::shared_ptr<const ContactSurface>> makePrimitiveShoulderContactSurfaces();

}  // namespace shellmuscle
