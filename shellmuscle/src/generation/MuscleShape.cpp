#include <shellmuscle/Error.h>
#include <shellmuscle/generation/MuscleShape.h>

namespace shellmuscle {

MuscleShape parseMuscleShape(const std::string& text) {
    if (text == "broadToBroad")
        return MuscleShape::BroadToBroad;
    if (text == "broadToNarrow")
        return MuscleShape::BroadToNarrow;
    if (text == "narrowToNarrow")
        return MuscleShape::NarrowToNarrow;
    throw Error("unknown muscle shape '" + text +
                "' (expected broadToBroad, broadToNarrow or narrowToNarrow)");
}

const char* getMuscleShapeName(MuscleShape shape) {
    switch (shape) {
        case MuscleShape::BroadToBroad:
            return "broadToBroad";
        case MuscleShape::BroadToNarrow:
            return "broadToNarrow";
        case MuscleShape::NarrowToNarrow:
            return "narrowToNarrow";
    }
    return "?";
}

MuscleResolution getMuscleResolution(MuscleShape shape) {
    MuscleResolution r;
    switch (shape) {
        case MuscleShape::BroadToBroad:
            r.numControlAlong = 9;
            r.numControlAcross = 7;
            r.numSamplesAlong = 27;
            r.numSamplesAcross = 21;
            break;
        case MuscleShape::BroadToNarrow:
            r.numControlAlong = 10;
            r.numControlAcross = 6;
            r.numSamplesAlong = 30;
            r.numSamplesAcross = 18;
            break;
        case MuscleShape::NarrowToNarrow:
            r.numControlAlong = 9;
            r.numControlAcross = 4;
            r.numSamplesAlong = 27;
            r.numSamplesAcross = 12;
            break;
    }
    return r;
}

}  // namespace shellmuscle
