#pragma once
/// @file
/// What `shellmuscle info` prints about a model: bones, joints, muscles, landmarks, strengths.

#include <ostream>
#include <string>

namespace shellmuscle::app {

/// Describes "default" (the embedded model with its muscle definitions) or an OpenSim `.osim`
/// file (imported: bones, joints, landmarks, line-muscle paths with their maximum isometric
/// forces) on `out`. For the default model a muscle's strength is its capacity
/// sigma_max t w (ReducedShoulderOptions::sigmaMax_Pa, the definition's thickness, w the length
/// of its insertion curve, at least 6 mm).
/// @throws shellmuscle::Error for an unknown model or a file that cannot be read
void printModelInfo(const std::string& model, std::ostream& out);

}  // namespace shellmuscle::app
