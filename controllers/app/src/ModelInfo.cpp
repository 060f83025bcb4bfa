#include <shellmuscle/Error.h>
#include <shellmuscle/app/ModelInfo.h>
#include <shellmuscle/bodies/model/DefaultMuscles.h>
#include <shellmuscle/bodies/model/DefaultShoulderModel.h>
#include <shellmuscle/bodies/model/MuscleDefinitionFile.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>
#include <shellmuscle/bodies/skeleton/ReducedShoulderModel.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>

namespace shellmuscle::app {

namespace {

void printDescription(const ShoulderModelDescription& d, std::ostream& out) {
    out << "model " << d.name << " (" << d.source << ")\n\nbones (mass, landmarks):\n";
    for (const BoneDescription& b : d.bones) {
        out << "  " << std::setw(9) << std::left << b.name << std::right << std::setw(7)
            << std::setprecision(3) << b.mass_kg << " kg, " << b.mesh.getNumTriangles()
            << " triangles, landmarks:";
        for (const auto& l : b.landmarks_B_m)
            out << " " << l.first;
        out << "\n";
    }
    out << "\njoints:\n"
        << "  sternoclavicular  ball " << d.sternoclavicular.parent << " -> "
        << d.sternoclavicular.child << "\n"
        << "  acromioclavicular ball " << d.acromioclavicular.parent << " -> "
        << d.acromioclavicular.child << "\n"
        << "  glenohumeral      ball scapula -> humerus (head radius "
        << 1e3 * d.humeralHead.radius_m << " mm; glenoid rim "
        << 1e3 * d.glenoid.rimRadiusSuperiorInferior_m << " x "
        << 1e3 * d.glenoid.rimRadiusAnteriorPosterior_m << " mm)\n"
        << "  elbow             hinge humerus -> forearm (default flexion "
        << d.elbow.flexion_rad * 180 / M_PI << " deg)\n";
    if (!d.ligaments.empty()) {
        out << "\nligaments:";
        for (const LigamentDescription& l : d.ligaments)
            out << " " << l.name;
        out << "\n";
    }
}

double calcCurveLength_m(const MuscleAttachmentCurve& c) {
    double length = 0;
    for (Eigen::Index i = 1; i < c.p_B_m.cols(); ++i)
        length += (c.p_B_m.col(i) - c.p_B_m.col(i - 1)).norm();
    return length;
}

}  // namespace

void printModelInfo(const std::string& model, std::ostream& out) {
    if (model == "default") {
        const ShoulderModelDescription d = loadDefaultShoulderModel();
        printDescription(d, out);
        const std::vector<MuscleSegmentDefinition> muscles =
            MuscleDefinitionFile::read(findDefaultMuscleDefinitionFile(), d);
        const double sigmaMax_Pa = ReducedShoulderOptions().sigmaMax_Pa;
        out << "\nsurface muscles (" << muscles.size() << ", " << findDefaultMuscleDefinitionFile()
            << "); strength = sigma_max t w at sigma_max " << sigmaMax_Pa / 1e6 << " MPa:\n";
        for (const MuscleSegmentDefinition& m : muscles) {
            const double w = std::max(calcCurveLength_m(m.insertion), 6e-3);
            out << "  " << std::setw(22) << std::left << m.name << std::right << " "
                << m.origin.bone << " -> " << m.insertion.bone << ", thickness "
                << 1e3 * m.thickness_m << " mm, insertion " << 1e3 * w << " mm, strength "
                << std::setprecision(4) << sigmaMax_Pa * m.thickness_m * w << " N\n"
                << std::setprecision(3);
        }
        out << "\nthe reduced shoulder of 'shellmuscle run' welds thorax, clavicle and scapula "
               "and puts the humerus on a ball at the glenohumeral centre\n";
        return;
    }
    if (!std::filesystem::exists(model))
        throw Error(model + ": no such file (use 'default' or an OpenSim .osim file)");
    const ShoulderModelDescription d = OpenSimShoulderImporter().importFile(model);
    printDescription(d, out);
    out << "\nline-muscle paths (" << d.musclePaths.size() << "; max isometric force):\n";
    for (const MusclePathDescription& p : d.musclePaths)
        out << "  " << std::setw(22) << std::left << p.name << std::right << " "
            << (p.pathPoints.empty() ? "?" : p.pathPoints.front().bone) << " -> "
            << (p.pathPoints.empty() ? "?" : p.pathPoints.back().bone) << ", "
            << p.maxIsometricForce_N << " N\n";
    if (!d.warnings.empty()) {
        out << "\nimport notes (" << d.warnings.size() << "):\n";
        for (const std::string& w : d.warnings)
            out << "  " << w << "\n";
    }
}

}  // namespace shellmuscle::app
