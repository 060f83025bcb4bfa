#include <shellmuscle/Error.h>
#include <shellmuscle/generation/MuscleAttachmentCurves.h>
#include <shellmuscle/generation/MuscleGenerationSheet.h>
#include <shellmuscle/generation/MuscleGenerator.h>
#include <shellmuscle/generation/MuscleInflation.h>
#include <shellmuscle/generation/MuscleInitialPath.h>
#include <shellmuscle/generation/MuscleRelease.h>
#include <shellmuscle/generation/MuscleRetryPolicy.h>
#include <shellmuscle/generation/MuscleSurfaceFit.h>
#include <shellmuscle/generation/Polyline.h>

#include <chrono>

namespace shellmuscle {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// Points per fibre at which the rest fibre lengths are measured.
constexpr int kNumFibreLengthPoints = 64;

// Rest fibre length (m) along u at each of nB equally spaced v.
std::vector<double> calcRestFibreLengths(const BSplineSurface& rest, int nB) {
    std::vector<double> lengths;
    for (int b = 0; b < nB; ++b) {
        const double v = double(b) / (nB - 1);
        double length = 0;
        Eigen::Vector3d prev = rest.calcPoint(0.0, v);
        for (int k = 1; k <= kNumFibreLengthPoints; ++k) {
            const Eigen::Vector3d x = rest.calcPoint(double(k) / kNumFibreLengthPoints, v);
            length += (x - prev).norm();
            prev = x;
        }
        lengths.push_back(length);
    }
    return lengths;
}

}  // namespace

MuscleGenerator::MuscleGenerator(std::vector<MuscleGeneratorBone> bones,
                                 const MuscleGeneratorOptions& options)
    : m_bones(std::move(bones)), m_options(options) {
    if (options.degree < 2)
        throw Error("MuscleGenerator: degree must be >= 2");
    if (!(options.sheetShearModulus_Pa > 0) || !(options.sheetThickness_m > 0) ||
        !(options.contactStiffness_Pa_per_m > 0) || !(options.contactGap_m >= 0) ||
        !(options.narrowWidth_m > 0) || options.numLoadSteps < 1 || options.pathIterations < 0 ||
        !(options.attachmentBand_m >= 0) || options.attachmentBandIterations < 0 ||
        !(options.attachmentFitTolerance_m > 0) || !(options.fitFairing >= 0) ||
        !(options.retryCurvature_per_m >= 0) || !(options.retryPenetration_m > 0) ||
        !(options.retrySheetThickness_m > 0) || options.retryContactSidePoints < 0 ||
        options.contactSidePoints < 0)
        throw Error("MuscleGenerator: invalid options (moduli, widths and steps must be positive)");
}

GeneratedMuscle MuscleGenerator::generate(const MuscleSegmentDefinition& definition) const {
    return generate(definition, getMuscleResolution(definition.shape));
}

GeneratedMuscle MuscleGenerator::generate(const MuscleSegmentDefinition& def,
                                          const MuscleResolution& res) const {
    // 7. the tries of the retry policy, each a generation of its own with the options it sets
    const MuscleRetryPolicy retry(m_bones, m_options);
    const MuscleRetryPolicy::Generate generateWith = [&](const MuscleGeneratorOptions& options) {
        return MuscleGenerator(m_bones.getBones(), options).generate(def, res);
    };
    if (retry.triesThickerSheet())
        return retry.generateWithThickerSheet(generateWith);
    if (retry.triesLoweredPath())
        return retry.generateWithLoweredPath(def, generateWith);
    return generateOnce(def, res);
}

GeneratedMuscle MuscleGenerator::generateOnce(const MuscleSegmentDefinition& def,
                                              const MuscleResolution& res) const {
    const auto start = Clock::now();
    const std::string where = "MuscleGenerator: muscle '" + def.name + "': ";
    const int p = m_options.degree;
    if (res.numControlAlong < p + 1 || res.numControlAcross < p + 1 ||
        res.numSamplesAlong < res.numControlAlong || res.numSamplesAcross < res.numControlAcross)
        throw Error(where + "resolution too small for the degree");
    if (!(def.thickness_m > 0))
        throw Error(where + "thickness must be positive");

    GeneratedMuscle out;
    out.name = def.name;
    out.generationSheetThickness_m = m_options.sheetThickness_m;
    out.shape = def.shape;
    out.originBone = def.origin.bone;
    out.insertionBone = def.insertion.bone;
    out.contactBones = m_bones.findContactBones(def.contactBones);

    // 1. attachment curves in G
    MuscleAttachmentCurves::Curves curves =
        MuscleAttachmentCurves(m_bones, m_options).calcCurves(def);
    out.originCurve_G = std::move(curves.origin_G);
    out.insertionCurve_G = std::move(curves.insertion_G);
    // knots across: those of the category, refined where an attachment edge cannot follow its
    // curve; they set the samples across of the path
    const KnotVector knotsV =
        MuscleSurfaceFit::calcKnotsAcross(out.originCurve_G, out.insertionCurve_G, res, m_options);
    const int numAcross = MuscleSurfaceFit::calcNumSamplesAcross(knotsV, res.numSamplesAcross);

    // 2. initial path around the bones
    const auto pathStart = Clock::now();
    const MuscleInitialPath path(m_bones, m_options, def, out.originCurve_G, out.insertionCurve_G,
                                 res.numSamplesAlong, numAcross, out.contactBones);
    out.pathPush = path.getPush();
    out.initialPath_G = path.getGrid_G();
    out.numPathAlong = path.getNumAlong();
    out.numPathAcross = path.getNumAcross();
    out.pathTime_s = secondsSince(pathStart);

    // 3. surface fit
    const auto fitStart = Clock::now();
    const MuscleSurfaceFit fit(m_bones, m_options, def.name, path, out.originCurve_G,
                               out.insertionCurve_G, knotsV, res.numControlAlong, out.contactBones);
    if (fit.isFlipped()) {
        out.originCurve_G = out.originCurve_G.rowwise().reverse().eval();
        out.insertionCurve_G = out.insertionCurve_G.rowwise().reverse().eval();
    }
    out.fittedSurface = std::make_shared<const BSplineSurface>(fit.getSurface());
    out.fitTime_s = secondsSince(fitStart);
    out.originControlPoints = fit.getOriginControlPoints();
    out.insertionControlPoints = fit.getInsertionControlPoints();

    BSplineSurface rest = fit.getSurface();
    if (m_options.runMechanics) {
        const auto mechStart = Clock::now();
        MuscleGenerationSheet sheet(m_bones, m_options, def.name, path, fit, out.contactBones);
        out.generationTautness = sheet.getTautness();
        try {
            // 4. inflation off the bones with contact
            const std::vector<double> stagesLeft = MuscleInflation(m_options).inflate(sheet, out);
            // 5. release onto the bones, settling by contact
            const MuscleRetryPolicy retry(m_bones, m_options);
            rest.setControlPoints(MuscleRelease(m_options, retry).release(sheet, stagesLeft, out));
            out.mechanicsConverged = true;
        } catch (const ConvergenceError& e) {
            // the fitted surface stays the rest state; the failure is reported, not hidden
            out.mechanicsConverged = false;
            out.releasedLoadFactor = 1.0;  // nothing was released onto the rest state
            out.mechanicsMessage = where + "generation solve failed: " + e.what();
        }
        out.mechanicsTime_s = secondsSince(mechStart);
    }
    out.restSurface = std::make_shared<const BSplineSurface>(rest);

    // 6. fibre field and rest fibre lengths on the rest state
    out.fibreField =
        std::make_shared<const LaplaceFibreField>(rest, ShellEdge::UMin, ShellEdge::UMax);
    out.restFibreLength_m = calcRestFibreLengths(rest, out.numPathAcross);
    out.totalTime_s = secondsSince(start);
    return out;
}

MuscleGenerationMetrics MuscleGenerator::calcMetrics(const GeneratedMuscle& muscle) const {
    return MuscleGenerationMetrics::calc(muscle, m_bones);
}

double MuscleGenerator::calcMinDistanceNear(const GeneratedMuscle& muscle, const std::string& bone,
                                            const Eigen::Vector3d& centre_G,
                                            double radius_m) const {
    return MuscleGenerationMetrics::calcMinDistanceNear(muscle, m_bones, bone, centre_G, radius_m);
}

Eigen::Matrix3Xd MuscleGenerator::makeGuidedLines(const Eigen::Matrix3Xd& origin,
                                                  const Eigen::Matrix3Xd& guide,
                                                  const Eigen::Matrix3Xd& insertion, int nA,
                                                  std::vector<int>* guideIndex) {
    return MuscleInitialPath::makeGuidedLines(origin, guide, insertion, nA, guideIndex);
}

Eigen::Matrix3Xd MuscleGenerator::resamplePolyline(const Eigen::Matrix3Xd& polyline, int count) {
    return Polyline::resample(polyline, count);
}

Eigen::Matrix3Xd MuscleGenerator::smoothWithinBand(const Eigen::Matrix3Xd& curve_G,
                                                   const ContactSurface& surface,
                                                   const Eigen::Isometry3d& X_GB, double band_m,
                                                   int iterations) {
    return MuscleAttachmentCurves::smoothWithinBand(curve_G, surface, X_GB, band_m, iterations);
}

KnotVector MuscleGenerator::refineKnotsForCurves(const std::vector<Eigen::Matrix3Xd>& curves,
                                                 const KnotVector& initial, double tolerance_m,
                                                 int maxNumBasis) {
    return MuscleSurfaceFit::refineKnotsForCurves(curves, initial, tolerance_m, maxNumBasis);
}

Eigen::Matrix3Xd MuscleGenerator::fitCurveWithinTolerance(const BSplineBasis& basis,
                                                          const Eigen::Matrix3Xd& curve,
                                                          double tolerance_m) {
    return MuscleSurfaceFit::fitCurveWithinTolerance(basis, curve, tolerance_m);
}

double MuscleGenerator::calcDistanceToPolyline(const Eigen::Vector3d& p,
                                               const Eigen::Matrix3Xd& line) {
    return Polyline::calcDistance(p, line);
}

}  // namespace shellmuscle
