#pragma once
/// @file
/// Shape category of a muscle segment and the discretisation it implies.

#include <string>

namespace shellmuscle {

/// Shape category of a muscle segment by the kind of its origin and insertion; it sets the
/// resampling and the number of control points across and along (getMuscleResolution()).
enum class MuscleShape {
    BroadToBroad,    ///< broad line to broad line (subscapularis, trapezius, serratus anterior)
    BroadToNarrow,   ///< fan (deltoid parts, pectoralis major, infraspinatus, supraspinatus)
    NarrowToNarrow,  ///< strap (teres minor, teres major, coracobrachialis)
};

/// Parses "broadToBroad", "broadToNarrow" or "narrowToNarrow".
/// @throws shellmuscle::Error naming the text otherwise
MuscleShape parseMuscleShape(const std::string& text);
const char* getMuscleShapeName(MuscleShape shape);

/// Discretisation of a generated surface. u runs along the muscle (origin at u = 0, insertion at
/// u = 1), v across it.
struct MuscleResolution {
    int numControlAlong = 8;    ///< control points along (u), >= degree + 1
    int numControlAcross = 6;   ///< control points across (v), >= degree + 1
    int numSamplesAlong = 24;   ///< points of the initial path along each fibre
    int numSamplesAcross = 15;  ///< points each attachment curve is resampled to
};

/// The resolution a category implies: fans and broad sheets get more control points across than
/// straps; every category has enough points along to wrap a humeral head.
MuscleResolution getMuscleResolution(MuscleShape shape);

}  // namespace shellmuscle
