#include <shellmuscle/bodies/scenario/MuscleRole.h>

#include <algorithm>
#include <cctype>

namespace shellmuscle {

namespace {

std::vector<std::string> getStems(MuscleRole role) {
    switch (role) {
        case MuscleRole::Supraspinatus:
            return {"supraspinatus"};
        case MuscleRole::Infraspinatus:
            return {"infraspinatus"};
        case MuscleRole::TeresMinor:
            return {"teresminor"};
        case MuscleRole::Subscapularis:
            return {"subscapularis"};
        case MuscleRole::Deltoid:
            return {"deltoid"};
        case MuscleRole::SerratusAnterior:
            return {"serratusanterior", "serratusant"};
        case MuscleRole::PectoralisMajorClavicular:
            return {"pectoralismajorclavic"};
        case MuscleRole::PectoralisMajorSternal:
            return {"pectoralismajorthorax", "pectoralismajorstern", "pectoralismajorcost",
                    "pectoralismajorabdom"};
    }
    return {};
}

std::string normalise(const std::string& name) {
    std::string out;
    for (char c : name)
        if (c != '_' && c != '-' && c != ' ')
            out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace

const char* getMuscleRoleAbbreviation(MuscleRole role) {
    switch (role) {
        case MuscleRole::Supraspinatus:
            return "SSP";
        case MuscleRole::Infraspinatus:
            return "ISP";
        case MuscleRole::TeresMinor:
            return "TM";
        case MuscleRole::Subscapularis:
            return "SSC";
        case MuscleRole::Deltoid:
            return "DELT";
        case MuscleRole::SerratusAnterior:
            return "SA";
        case MuscleRole::PectoralisMajorClavicular:
            return "PMC";
        case MuscleRole::PectoralisMajorSternal:
            return "PMS";
    }
    return "?";
}

std::vector<std::string> findMusclesOfRole(MuscleRole role,
                                           const std::vector<std::string>& muscleNames) {
    const std::vector<std::string> stems = getStems(role);
    std::vector<std::string> out;
    for (const std::string& name : muscleNames) {
        const std::string n = normalise(name);
        if (std::any_of(stems.begin(), stems.end(),
                        [&](const std::string& s) { return n.rfind(s, 0) == 0; }))
            out.push_back(name);
    }
    return out;
}

}  // namespace shellmuscle
