// Suite "skeleton": imported OpenSim models (thoracoscapular subject and generic models of Seth
// et al. 2019, DAS3) built as a ShoulderModel Simbody system, holding the hanging arm (rows of
// SkeletonDynamicsChecks.cpp: GH force vs weight below GH, penetration, contact, drift).
//
// The thorax meshes of these models are open, non-manifold and self-intersecting, so they give
// no signed distance. The stand-in contact surface is an ellipsoid with axes along the ISB thorax
// axes (ThoraxEllipsoidStandIn): the least-squares fit (EllipsoidFit::calcAxisAligned) to the
// thorax mesh vertices, then scaled about its centre so that the closest scapulothoracic contact
// point just touches it in the rest posture (scale = smallest ellipsoidal radius of the points).
// The ribcage fit alone leaves the medial border 2-4 cm outside (the mesh includes spine and
// sternum, and the models' scapula sits on the ribs' outer surface, not on a mean surface through
// them). Rows: the fit's RMS distance (<= 3 cm: the mesh is ribcage-shaped) and the scale (within
// 0.8-1.5: the stand-in is still that ribcage, not an arbitrary surface), then the hanging-arm
// rows. Rows are produced only when the shared data folder is present.

#include "SkeletonHangingArm.h"
#include "VerifyRegistry.h"
#include "support/SharedData.h"

#include <shellmuscle/bodies/model/ThoraxEllipsoidStandIn.h>
#include <shellmuscle/bodies/opensim/OpenSimShoulderImporter.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace shellmuscle::verify {
namespace {

namespace fs = std::filesystem;
const fs::path kData = shellmuscle::test::getSharedDataDir();
constexpr double kMaxFitRms_m = 0.03;

std::vector<Row> runCase(const std::string& label, const std::string& file, const Options& options,
                         const std::string& meshFolder = "") {
    const fs::path path = kData / file;
    if (std::vector<Row> missing;
        !hasSharedData(path, label + ": imported hanging-arm rows", missing))
        return missing;
    OpenSimShoulderImportOptions importOptions;
    if (!meshFolder.empty())
        importOptions.readOptions.geometrySearchPaths.push_back((kData / meshFolder).string());
    const ShoulderModelDescription description =
        OpenSimShoulderImporter(importOptions).importFile(path.string());
    const ThoraxEllipsoidStandIn m = ThoraxEllipsoidStandIn::calcFromDescription(description);
    const Eigen::Vector3d r = m.surface->getRadii_m();
    std::cerr << "shellmuscle-verify: " << label << " thorax stand-in: fit to " << m.fit.numPoints
              << " vertices, centre (" << m.fit.centre_m.transpose() << ") m, radii ("
              << m.fit.radii_m.transpose() << ") m, RMS " << m.fit.rmsDistance_m << " m, max "
              << m.fit.maxDistance_m << " m; scale " << m.scale << " -> radii (" << r.transpose()
              << ") m\n";
    std::vector<Row> rows;
    rows.push_back(bound(label + ": thorax mesh RMS distance from the fitted ellipsoid (m)",
                         kMaxFitRms_m, m.fit.rmsDistance_m));
    rows.push_back(match(label + ": stand-in scale to touch the scapula (within 0.8-1.5)", 1.15,
                         m.scale, 0.35 / 1.15));
    for (double load_kg : {0.0, 2.0})
        for (const Row& row :
             calcHangingArmRows(label, description, {{bone::kThorax, m.surface}}, load_kg, options))
            rows.push_back(row);
    return rows;
}

SHELLMUSCLE_VERIFY_CHECK("skeleton", "imported thoracoscapular subject model: hanging arm",
                         [](const Options& o) {
                             return runCase("thoracoscapular subject (ellipsoid thorax)",
                                            "thoracoscapular-seth2019/TSM_subject_noWeight.osim",
                                            o);
                         });
SHELLMUSCLE_VERIFY_CHECK("skeleton", "imported thoracoscapular generic model: hanging arm",
                         [](const Options& o) {
                             return runCase(
                                 "thoracoscapular generic (ellipsoid thorax)",
                                 "opensim-core-thoracoscapular/ThoracoscapularShoulderModel.osim",
                                 o, "thoracoscapular-seth2019");
                         });
SHELLMUSCLE_VERIFY_CHECK("skeleton", "imported DAS3 model: hanging arm", [](const Options& o) {
    return runCase("DAS3 (ellipsoid thorax)", "das3-arm-model/das4_v4.osim", o);
});

}  // namespace
}  // namespace shellmuscle::verify
