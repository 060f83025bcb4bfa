// Builds against the installed core alone: a flat St.Venant-Kirchhoff membrane strip stretched by
// a prescribed end displacement, solved by Newton. Its reaction must be E t w eps (uniaxial
// stress with free sides, small strain), which proves headers, library and exported target work
// without Simbody.
#if __has_include(<Simbody.h>)
#error "Simbody's headers are on the include path of a core-only consumer"
#endif

#include <shellmuscle/geometry/BSplinePrimitives.h>
#include <shellmuscle/material/StVenantKirchhoffShellMaterial.h>
#include <shellmuscle/shell/ShellDofMap.h>
#include <shellmuscle/shell/ShellModel.h>
#include <shellmuscle/shell/ShellNewtonSolver.h>

#include <cmath>
#include <iostream>
#include <memory>

int main() {
    using namespace shellmuscle;
    const double length = 0.1, width = 0.02, thickness = 1e-3, E = 1e6, strain = 1e-4;
    BSplineSurface strip = makeRectangle(length, width, 2, 2);
    strip = strip.refine(4, 1);
    ShellMaterialParameters parameters;
    parameters.thickness_m = thickness;
    ShellModelOptions options;
    options.bending = false;
    ShellModel model(strip, std::make_shared<StVenantKirchhoffShellMaterial>(E, 0.0), parameters,
                     options);
    ShellDofMap dofs(model);
    // membrane in its plane: every z fixed; the end u = 0 fixed in x, one point also in y; the
    // end u = 1 pulled along x
    for (int k = 0; k < model.getNumControlPoints(); ++k)
        dofs.fix(k, 2);
    const std::vector<int> start = model.getEdgeControlPoints(ShellEdge::UMin);
    const std::vector<int> end = model.getEdgeControlPoints(ShellEdge::UMax);
    for (int k : start)
        dofs.fix(k, 0);
    dofs.fix(start.front(), 1);
    for (int k : end)
        dofs.setPrescribedDisplacement(k, 0, strain * length);
    ShellNewtonSolver solver(std::move(model), std::move(dofs));
    const ShellNewtonReport report = solver.solve();
    solver.assemble(false);
    double reaction = 0;
    for (int k : end)
        reaction += solver.getFullGradient()(0, k);
    const double expected = E * thickness * width * strain;
    std::cout << "converged " << report.converged << " in " << report.iterations
              << " iterations; end reaction " << reaction << " N, expected " << expected << " N\n";
    return report.converged && std::abs(reaction - expected) < 1e-3 * expected ? 0 : 1;
}
