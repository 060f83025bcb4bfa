#include <shellmuscle/generation/MuscleGenerationSheet.h>
#include <shellmuscle/material/NeoHookeanShellMaterial.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellModel.h>

#include "GenerationTrace.h"

#include <algorithm>
#include <utility>

namespace shellmuscle {

MuscleGenerationSheet::MuscleGenerationSheet(const MuscleBoneSet& bones,
                                             const MuscleGeneratorOptions& options,
                                             const std::string& muscleName,
                                             const MuscleInitialPath& path,
                                             const MuscleSurfaceFit& fit,
                                             const std::vector<std::string>& contactBones)
    : m_contactStiffness_Pa_per_m(options.contactStiffness_Pa_per_m) {
    const int p = options.degree;
    const int nA = path.getNumAlong(), nB = path.getNumAcross();
    const Eigen::Matrix3Xd& O = path.getOrigin_G();
    const Eigen::Matrix3Xd& I = path.getInsertion_G();
    const std::vector<double>& paramsU = fit.getParamsU();
    const BSplineSurface& fitted = fit.getSurface();
    ShellMaterialParameters params;
    params.thickness_m = options.sheetThickness_m;
    ShellModelOptions modelOptions;
    modelOptions.bending = true;
    modelOptions.numGaussU = p + 2;
    modelOptions.numGaussV = p + 2;
    // The sheet's stress-free state is pulled towards the straight lines between the
    // attachments, so that the sheet is taut: released from the pressure it wraps tightly
    // onto the bones instead of springing back to the initial path.
    // With a guide curve the lines run through it: the straight ones cut through the bone
    // feature the guide leads the path around, and a reference pulled into it makes the
    // released sheet slide back over that feature.
    Eigen::Matrix3Xd straight(3, nA * nB);
    for (int b = 0; b < nB; ++b)
        for (int a = 0; a < nA; ++a)
            straight.col(a + nA * b) = (1 - paramsU[a]) * O.col(b) + paramsU[a] * I.col(b);
    if (path.getGuide_G().cols() > 0)
        straight = MuscleInitialPath::makeGuidedLines(O, path.getGuide_G(), I, nA);
    m_newton.numLoadSteps = options.numLoadSteps;
    m_newton.maxIterations = 40;
    m_newton.maxStepHalvings = 6;
    if (options.backtracking)
        m_newton.lineSearch = ShellLineSearch::Backtracking;
    // the exact mesh distance has normals that jump across mesh edges, which stalls Newton
    // short of round-off; 1e-5 of the force scale still fixes the geometry to micrometres
    m_newton.residualTolerance = 1e-5;
    m_newton.incrementTolerance = 1e-6;
    m_contactOptions.stiffness_Pa_per_m = options.contactStiffness_Pa_per_m;
    m_contactOptions.smoothingWidth_m = options.contactSmoothingWidth_m;
    // mesh distances have a gradient that jumps across mesh edges: a finite-difference
    // curvature tangent there is noise, so only the n n^T part is kept
    m_contactOptions.curvatureTangent = options.contactCurvatureTangent;
    m_contactOptions.sidePointsPerElement = options.contactSidePoints;
    m_contact = std::make_shared<ShellContactTerm>(m_contactOptions);
    for (const auto& name : contactBones) {
        const MuscleGeneratorBone& bone = bones.getBone(name);
        const int i = m_contact->addBody(bone.getContactSurface(), options.contactGap_m, name);
        m_contact->setBodyPose(i, bone.X_GB.linear(), bone.X_GB.translation());
    }
    const double length =
        0.5 * ((O.col(0) - I.col(0)).norm() + (O.col(nB - 1) - I.col(nB - 1)).norm()) + 1e-3;
    const double pressure = options.inflationPressureScale * options.sheetShearModulus_Pa *
                            options.sheetThickness_m / length;
    m_pressureLoad = std::make_shared<ShellPressureLoad>(pressure);
    const std::vector<int> originRow = fit.getOriginControlPoints();
    const std::vector<int> insertionRow = fit.getInsertionControlPoints();
    // the sheet for a stress-free state a fraction beta of the way to the straight lines
    const auto makeSolver = [&](double beta) {
        const Eigen::Matrix3Xd blended = (1 - beta) * path.getGrid_G() + beta * straight;
        const BSplineSurface reference(fitted.getKnotsU(), fitted.getKnotsV(),
                                       fit.calcControlPointsThrough(blended));
        ShellModel model(reference,
                         std::make_shared<NeoHookeanShellMaterial>(options.sheetShearModulus_Pa, 2),
                         params, modelOptions);
        ShellDofMap dofs(model);
        for (int k : originRow)
            dofs.fix(k);
        for (int k : insertionRow)
            dofs.fix(k);
        auto made =
            std::make_unique<ShellNewtonSolver>(std::move(model), std::move(dofs), m_newton);
        made->addTerm(m_contact);
        made->addTerm(m_pressureLoad);
        return made;
    };
    // A fit with a cusp or a curl tighter than half the sheet thickness is outside the domain
    // of the shell model (a layer through the thickness with a non-positive metric): no solve
    // can start there (Newton fails before its first iteration). The sheet then starts from its
    // stress-free state and that is pulled further towards the straight lines (beta doubled, up
    // to 1) until it is a valid shell: the straight lines between the attachments are as smooth
    // as the attachment curves.
    double beta = options.tautness;
    for (;; beta = std::min(1.0, std::max(2 * beta, 0.05))) {
        m_solver = makeSolver(beta);
        m_solver->setPositions(fitted.getControlPoints());
        if (m_solver->assemble(false).valid)
            break;
        if (options.validStart) {
            m_solver->resetToReference();
            if (m_solver->assemble(false).valid)
                break;
        }
        if (!options.validStart || beta >= 1.0) {
            m_solver->setPositions(fitted.getControlPoints());
            break;  // the solve fails in the inflation and reports it
        }
    }
    m_tautness = beta;
    const GenerationTrace trace(muscleName);
    if (trace.isOn())
        trace.note(": tautness %g, start %s", beta,
                   (m_solver->getPositions() - fitted.getControlPoints()).norm() <=
                           1e-9 * fitted.getControlPoints().norm()
                       ? "fitted"
                       : "stress-free");
}

void MuscleGenerationSheet::setContactStage(double fraction) {
    m_contactOptions.stiffness_Pa_per_m = fraction * m_contactStiffness_Pa_per_m;
    m_contact->setOptions(m_contactOptions);
}

}  // namespace shellmuscle
