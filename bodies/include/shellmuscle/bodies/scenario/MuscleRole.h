#pragma once
/// @file
/// Anatomical roles of muscles (supraspinatus, pectoralis major's parts, ...) found by name in
/// any muscle set: the default model's ("supraspinatus") and the imported thoracoscapular
/// model's segments ("Supraspinatus_A", "PectoralisMajorThorax_M").

#include <string>
#include <vector>

namespace shellmuscle {

/// A muscle (all its segments) that a scenario names.
enum class MuscleRole {
    Supraspinatus,              ///< SSP
    Infraspinatus,              ///< ISP
    TeresMinor,                 ///< TM
    Subscapularis,              ///< SSC
    Deltoid,                    ///< all three parts
    SerratusAnterior,           ///< SA
    PectoralisMajorClavicular,  ///< PMC
    PectoralisMajorSternal,     ///< PMS (the sternocostal, "thorax", segments)
};

/// "SSP", "ISP", "TM", "SSC", "DELT", "SA", "PMC", "PMS".
const char* getMuscleRoleAbbreviation(MuscleRole role);

/// The names in `muscleNames` that belong to `role`, in their order: the name lower-cased and
/// without '_', '-' and spaces starts with one of the role's stems ("supraspinatus";
/// "pectoralismajorclavic"; "pectoralismajorthorax", "pectoralismajorstern", ...).
std::vector<std::string> findMusclesOfRole(MuscleRole role,
                                           const std::vector<std::string>& muscleNames);

}  // namespace shellmuscle
