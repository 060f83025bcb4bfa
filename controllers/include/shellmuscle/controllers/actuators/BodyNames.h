#pragma once
/// @file
/// Names of a model's mobilized bodies, for the messages of the controllers' numerical guards
/// (Simbody's tree holds no body names; the models give them from their bones).

#include <Simbody.h>

#include <map>
#include <string>

namespace shellmuscle {

/// Names of mobilized bodies for messages (the bones of a model, e.g. "humerus"); a body
/// without a name is named by its index.
using BodyNames = std::map<SimTK::MobilizedBodyIndex, std::string>;

/// "body '<name>' (mobilized body <index>)", or "mobilized body <index>" for a body `names` does
/// not name.
inline std::string describeBody(SimTK::MobilizedBodyIndex body, const BodyNames& names) {
    const std::string index = "mobilized body " + std::to_string(static_cast<int>(body));
    const auto name = names.find(body);
    if (name == names.end())
        return index;
    return "body '" + name->second + "' (" + index + ")";
}

}  // namespace shellmuscle
