#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/activities/ShoulderActivity.h>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

namespace {

constexpr double kRadPerDeg = M_PI / 180;

ActivityPosture posture(double fraction, double plane, double elevation, double axial,
                        double elbow) {
    return ActivityPosture{fraction, {plane, elevation, axial, elbow}};
}

// Postures are the peaks of each task as reported by the references (rounded to 5 deg); the
// timing (reach, hold, return) is the project's. ISB angles: plane of elevation 0 = frontal
// plane, 90 = sagittal (forward); axial rotation positive internal.
std::vector<ShoulderActivityDefinition> makeLibrary() {
    const std::string isb = "angles as defined by Wu et al. 2005 (ISB, J Biomech 38:981-992)";
    const std::string vanAndel =
        "van Andel et al. 2008, Complete 3D kinematics of upper extremity functional tasks, "
        "Gait Posture 27:120-127";
    const std::string magermans =
        "Magermans et al. 2005, Requirements for upper extremity motions during activities of "
        "daily living, Clin Biomech 20:591-599";
    const std::string namdari =
        "Namdari et al. 2012, Defining functional shoulder range of motion for activities of "
        "daily living, J Shoulder Elbow Surg 21:1177-1183";
    std::vector<ShoulderActivityDefinition> lib;
    auto add = [&lib](std::string name, std::string title, std::string description,
                      std::string reference, double duration_s,
                      std::vector<ActivityPosture> keyframes, bool scapular = false) {
        ShoulderActivityDefinition d;
        d.name = std::move(name);
        d.title = std::move(title);
        d.description = std::move(description);
        d.reference = std::move(reference);
        d.defaultDuration_s = duration_s;
        d.keyframes = std::move(keyframes);
        d.scapularPlaneAbduction = scapular;
        lib.push_back(std::move(d));
    };
    add("abduction", "scapular-plane abduction",
        "the arm raised from the side to 90 deg in the scapular plane and held there (the "
        "end-to-end abduction of the reduced shoulder)",
        "scapular plane about 30-40 deg anterior of the frontal plane (Ludewig et al. 2009, J "
        "Bone Joint Surg Am 91:378-389); " +
            isb,
        3, {posture(0, 0, 0, 0, 0), posture(1, 34, 90, 0, 0)}, true);
    add("frontal_abduction", "frontal-plane abduction",
        "the arm raised sideways to 90 deg in the frontal plane and lowered again", isb, 4,
        {posture(0, 0, 0, 0, 0), posture(0.5, 0, 90, 0, 0), posture(1, 0, 0, 0, 0)});
    add("forward_flexion", "forward flexion",
        "the arm raised forward to 90 deg in the sagittal plane and lowered again", isb, 4,
        {posture(0, 0, 0, 0, 0), posture(0.5, 90, 90, 0, 0), posture(1, 0, 0, 0, 0)});
    add("external_rotation", "external rotation, arm at the side",
        "the humerus turned 45 deg outward about its long axis with the arm at the side, and "
        "back (elbow flexed 90 deg)",
        namdari + "; " + isb, 3,
        {posture(0, 0, 0, 0, 0), posture(0.5, 0, 0, -45, 90), posture(1, 0, 0, 0, 0)});
    add("internal_rotation", "internal rotation, arm at the side",
        "the humerus turned 45 deg inward about its long axis with the arm at the side, and "
        "back (elbow flexed 90 deg)",
        namdari + "; " + isb, 3,
        {posture(0, 0, 0, 0, 0), posture(0.5, 0, 0, 45, 90), posture(1, 0, 0, 0, 0)});
    add("comb_hair", "combing hair",
        "the hand brought to the back of the head: elevation 105 deg in an anterior plane with "
        "external rotation, held, and back",
        vanAndel + "; " + magermans, 5,
        {posture(0, 0, 0, 0, 0), posture(0.4, 55, 105, -35, 120), posture(0.6, 55, 105, -35, 120),
         posture(1, 0, 0, 0, 0)});
    add("drink", "drinking (hand to mouth)",
        "a cup brought to the mouth: elevation 45 deg in front of the body, elbow flexed, and "
        "back",
        vanAndel + "; " + magermans, 4,
        {posture(0, 0, 0, 0, 0), posture(0.4, 70, 45, 10, 125), posture(0.6, 70, 45, 10, 125),
         posture(1, 0, 0, 0, 0)});
    add("reach_forward", "reaching forward",
        "the hand reaching forward to shoulder height with the elbow almost straight, and back",
        magermans + "; " + isb, 4,
        {posture(0, 0, 0, 0, 0), posture(0.45, 85, 80, 0, 15), posture(0.55, 85, 80, 0, 15),
         posture(1, 0, 0, 0, 0)});
    add("reach_across", "reaching across to the opposite shoulder",
        "the hand brought to the opposite shoulder: elevation 70 deg, horizontal adduction "
        "(plane of elevation 120 deg), internal rotation, and back",
        vanAndel + "; " + namdari, 4,
        {posture(0, 0, 0, 0, 0), posture(0.4, 120, 70, 30, 130), posture(0.6, 120, 70, 30, 130),
         posture(1, 0, 0, 0, 0)});
    add("back_pocket", "hand to back pocket",
        "the hand brought to the back pocket: elevation 35 deg behind the frontal plane (plane "
        "of elevation -60 deg) with internal rotation, and back",
        vanAndel + "; " + namdari, 4,
        {posture(0, 0, 0, 0, 0), posture(0.4, -60, 35, 50, 60), posture(0.6, -60, 35, 50, 60),
         posture(1, 0, 0, 0, 0)});
    return lib;
}

// minimum-jerk blend s(x) on [0, 1] and its first two derivatives in x
void calcBlend(double x, double& s, double& ds, double& dds) {
    x = std::clamp(x, 0.0, 1.0);
    const double x2 = x * x, x3 = x2 * x;
    s = x3 * (10 - 15 * x + 6 * x2);
    ds = 30 * x2 * (1 - 2 * x + x2);
    dds = 60 * x * (1 - 3 * x + 2 * x2);
}

}  // namespace

const char* toString(ActivityDof dof) {
    switch (dof) {
        case ActivityDof::PlaneOfElevation:
            return "plane_of_elevation";
        case ActivityDof::Elevation:
            return "elevation";
        case ActivityDof::AxialRotation:
            return "axial_rotation";
        case ActivityDof::ElbowFlexion:
            return "elbow_flexion";
    }
    return "unknown";
}

const std::array<ActivityRange, kNumActivityDofs>& getAnatomicalActivityRanges() {
    static const std::array<ActivityRange, kNumActivityDofs> ranges = {
        ActivityRange{-90, 150}, ActivityRange{0, 180}, ActivityRange{-90, 90},
        ActivityRange{0, 150}};
    return ranges;
}

std::array<ActivityRange, kNumActivityDofs> ShoulderActivityDefinition::calcRanges() const {
    std::array<ActivityRange, kNumActivityDofs> r;
    for (int d = 0; d < kNumActivityDofs; ++d) {
        r[d] = ActivityRange{1e300, -1e300};
        for (const ActivityPosture& p : keyframes) {
            r[d].min_deg = std::min(r[d].min_deg, p.angles_deg[d]);
            r[d].max_deg = std::max(r[d].max_deg, p.angles_deg[d]);
        }
    }
    return r;
}

bool ShoulderActivityDefinition::usesDof(ActivityDof dof) const {
    const ActivityRange r = calcRanges()[static_cast<int>(dof)];
    return r.max_deg > r.min_deg;
}

const std::vector<ShoulderActivityDefinition>& getBuiltInActivities() {
    static const std::vector<ShoulderActivityDefinition> library = makeLibrary();
    return library;
}

const ShoulderActivityDefinition& findBuiltInActivity(const std::string& name) {
    std::string known;
    for (const ShoulderActivityDefinition& d : getBuiltInActivities()) {
        if (d.name == name)
            return d;
        known += (known.empty() ? "" : ", ") + d.name;
    }
    throw Error("unknown activity '" + name + "' (built-in activities: " + known + ")");
}

ShoulderActivity::ShoulderActivity(ShoulderActivityDefinition definition, double duration_s,
                                   double amplitude)
    : m_definition(std::move(definition)), m_duration_s(duration_s), m_amplitude(amplitude) {
    const std::vector<ActivityPosture>& k = m_definition.keyframes;
    const std::string who = "activity '" + m_definition.name + "'";
    if (k.size() < 2)
        throw Error(who + ": needs at least two keyframes");
    if (k.front().timeFraction != 0 || k.back().timeFraction != 1)
        throw Error(who + ": keyframes must run from time fraction 0 to 1");
    for (size_t i = 1; i < k.size(); ++i)
        if (!(k[i].timeFraction > k[i - 1].timeFraction))
            throw Error(who + ": keyframe time fractions must increase");
    for (double a : k.front().angles_deg)
        if (a != 0)
            throw Error(who + ": the first posture must be the arm at the side (all angles 0)");
    if (!(duration_s > 0))
        throw Error(who + ": the duration must be > 0 s (got " + std::to_string(duration_s) + ")");
    if (!(amplitude > 0 && amplitude <= 1.5))
        throw Error(who + ": the amplitude must be in (0, 1.5] (got " + std::to_string(amplitude) +
                    ")");
}

void ShoulderActivity::calcAngles(double time_s, std::array<double, kNumActivityDofs>& q_rad,
                                  std::array<double, kNumActivityDofs>& qd_radps,
                                  std::array<double, kNumActivityDofs>& qdd_radps2) const {
    const std::vector<ActivityPosture>& k = m_definition.keyframes;
    const double f = std::clamp(time_s / m_duration_s, 0.0, 1.0);
    size_t i = 0;
    while (i + 2 < k.size() && f > k[i + 1].timeFraction)
        ++i;
    const double span_s = (k[i + 1].timeFraction - k[i].timeFraction) * m_duration_s;
    double s = 0, ds = 0, dds = 0;
    calcBlend((time_s - k[i].timeFraction * m_duration_s) / span_s, s, ds, dds);
    if (time_s <= 0 || time_s >= m_duration_s)
        ds = dds = 0;
    const double scale = m_amplitude * kRadPerDeg;
    for (int d = 0; d < kNumActivityDofs; ++d) {
        const double a = k[i].angles_deg[d], b = k[i + 1].angles_deg[d];
        q_rad[d] = scale * (a + (b - a) * s);
        qd_radps[d] = scale * (b - a) * ds / span_s;
        qdd_radps2[d] = scale * (b - a) * dds / (span_s * span_s);
    }
}

}  // namespace shellmuscle
