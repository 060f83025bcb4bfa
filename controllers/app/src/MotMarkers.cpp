#include <shellmuscle/Error.h>
#include <shellmuscle/app/MotMarkers.h>
#include <shellmuscle/bodies/opensim/OpenSimKinematics.h>

#include <cmath>

namespace shellmuscle::app {

std::set<std::string> findTranslationalCoordinates(const OpenSimModel& model) {
    std::set<std::string> translations, rotations;
    for (const OpenSimJoint& j : model.joints) {
        if (j.type == "CustomJoint") {
            for (const OpenSimTransformAxis& a : j.spatialTransform)
                for (const std::string& c : a.coordinates)
                    (a.isRotation ? rotations : translations).insert(c);
        } else if (j.type == "SliderJoint") {
            translations.insert(j.coordinates.begin(), j.coordinates.end());
        } else if ((j.type == "FreeJoint" && j.coordinates.size() == 6) ||
                   (j.type == "PlanarJoint" && j.coordinates.size() == 3)) {
            const size_t first = j.type == "FreeJoint" ? 3 : 1;
            translations.insert(j.coordinates.begin() + first, j.coordinates.end());
        }
    }
    for (const std::string& r : rotations)
        translations.erase(r);
    return translations;
}

MarkerTrajectories calcMotMarkerTrajectories(const OpenSimModel& model, const MotTable& mot,
                                             std::vector<std::string>* notes) {
    const OpenSimKinematics kinematics(model);
    const std::set<std::string> translations = findTranslationalCoordinates(model);
    std::vector<int> columns;
    std::vector<std::string> names;
    std::string unknown;
    for (size_t c = 0; c < mot.labels.size(); ++c) {
        if (model.findCoordinate(mot.labels[c])) {
            columns.push_back(static_cast<int>(c));
            names.push_back(mot.labels[c]);
        } else {
            unknown += (unknown.empty() ? "" : ", ") + mot.labels[c];
        }
    }
    if (columns.empty())
        throw Error(mot.path + ": no column is a coordinate of " + model.sourcePath);
    if (notes && !unknown.empty())
        notes->push_back(mot.path +
                         ": columns that are no coordinate of the model, ignored: " + unknown);
    const OpenSimCoordinateValues defaults = kinematics.calcDefaultCoordinateValues();
    const int F = static_cast<int>(mot.times_s.size());
    std::vector<Eigen::Matrix3Xd> positions(model.markers.size(), Eigen::Matrix3Xd(3, F));
    std::vector<std::string> markerNames;
    for (const OpenSimMarker& m : model.markers)
        markerNames.push_back(m.name);
    for (int k = 0; k < F; ++k) {
        OpenSimCoordinateValues q = defaults;
        for (size_t i = 0; i < columns.size(); ++i) {
            const double v = mot.values(k, columns[i]);
            q[names[i]] = mot.inDegrees && !translations.count(names[i]) ? v * M_PI / 180 : v;
        }
        std::vector<std::string> warnings;
        const std::map<std::string, Eigen::Isometry3d> poses =
            kinematics.calcBodyPosesInGround(q, &warnings);
        for (size_t m = 0; m < model.markers.size(); ++m) {
            Eigen::Isometry3d X_BaseFrame;
            const OpenSimFrame& base =
                kinematics.findBaseFrame(model.markers[m].frame, X_BaseFrame);
            const auto pose = poses.find(base.path);
            if (pose == poses.end())
                throw Error(model.where(model.markers[m].line) + ": marker '" +
                            model.markers[m].name + "' is on " + base.path +
                            ", which the kinematics cannot place" +
                            (warnings.empty() ? std::string() : ": " + warnings.front()));
            positions[m].col(k) = pose->second * X_BaseFrame * model.markers[m].location_m;
        }
    }
    return MarkerTrajectories(markerNames, mot.times_s, positions, mot.path);
}

}  // namespace shellmuscle::app
