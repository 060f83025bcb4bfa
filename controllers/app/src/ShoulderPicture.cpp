#include <shellmuscle/Error.h>
#include <shellmuscle/app/ShoulderPicture.h>

#include <plplot/plplot.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace shellmuscle::app {

namespace {

struct Facet {
    double depth;  // along the view direction, larger = nearer the viewer
    double x[3], y[3];
    int r, g, b;
};

// blue (activation 0) -> red (activation 1) through white-ish purple
void activationColour(double a, int& r, int& g, int& b) {
    a = std::clamp(a, 0.0, 1.0);
    r = static_cast<int>(std::lround(40 + 215 * a));
    g = static_cast<int>(std::lround(90 * (1 - a) + 40 * a));
    b = static_cast<int>(std::lround(220 * (1 - a) + 40 * a));
}

// muscle facets are drawn as if this much nearer (m): the sheets lie on the bones
constexpr double kMuscleDepthBias_m = 2e-3;

void addFacets(const TriangleMesh& mesh, const Eigen::VectorXd* values, int r0, int g0, int b0,
               const Eigen::Matrix3d& R_VG, std::vector<Facet>& facets) {
    const Eigen::Vector3d light = Eigen::Vector3d(0.3, 0.5, 1).normalized();  // view frame
    for (int t = 0; t < mesh.getNumTriangles(); ++t) {
        Eigen::Vector3d p[3];
        for (int i = 0; i < 3; ++i)
            p[i] = R_VG * mesh.vertices_m.col(mesh.triangles(i, t));
        const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
        if (n.norm() == 0)
            continue;
        // two-sided Lambert shade: sheets are seen from both sides
        const double shade = 0.35 + 0.65 * std::abs(n.normalized().dot(light));
        int r = r0, g = g0, b = b0;
        if (values) {
            double a = 0;
            for (int i = 0; i < 3; ++i)
                a += (*values)[mesh.triangles(i, t)] / 3;
            activationColour(a, r, g, b);
        }
        Facet f;
        f.depth = (p[0].z() + p[1].z() + p[2].z()) / 3 + (values ? kMuscleDepthBias_m : 0);
        for (int i = 0; i < 3; ++i) {
            f.x[i] = p[i].x();
            f.y[i] = p[i].y();
        }
        f.r = static_cast<int>(r * shade);
        f.g = static_cast<int>(g * shade);
        f.b = static_cast<int>(b * shade);
        facets.push_back(f);
    }
}

}  // namespace

std::vector<PictureView> makeShoulderViews(bool left) {
    const double side = left ? -1 : 1;
    return {
        PictureView{"front", Eigen::Vector3d(1, 0, 0.35 * side).normalized(),
                    Eigen::Vector3d::UnitY()},
        PictureView{"side", Eigen::Vector3d(0.25, 0, side).normalized(), Eigen::Vector3d::UnitY()}};
}

void writeShoulderPicture(const ShoulderScene& scene, const PictureView& view,
                          const std::string& path, int width, int height) {
    // view frame V: x right on the picture, y up, z towards the viewer
    const Eigen::Vector3d z = view.viewDirection_G.normalized();
    const Eigen::Vector3d x = view.up_G.cross(z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d R_VG;
    R_VG.row(0) = x.transpose();
    R_VG.row(1) = y.transpose();
    R_VG.row(2) = z.transpose();
    std::vector<Facet> facets;
    for (const TriangleMesh& b : scene.bones)
        addFacets(b, nullptr, 225, 215, 190, R_VG, facets);
    for (size_t m = 0; m < scene.muscles.size(); ++m)
        addFacets(scene.muscles[m], &scene.muscleValues[m], 0, 0, 0, R_VG, facets);
    if (facets.empty())
        throw Error(path + ": nothing to draw");
    // frame the muscles and the bones near them: the humeral head and scapula, not the ribs
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const TriangleMesh& m : scene.muscles)
        for (int i = 0; i < m.getNumVertices(); ++i) {
            const Eigen::Vector3d p = R_VG * m.vertices_m.col(i);
            xmin = std::min(xmin, p.x());
            xmax = std::max(xmax, p.x());
            ymin = std::min(ymin, p.y());
            ymax = std::max(ymax, p.y());
        }
    if (xmin > xmax)
        for (const Facet& f : facets)
            for (int i = 0; i < 3; ++i) {
                xmin = std::min(xmin, f.x[i]);
                xmax = std::max(xmax, f.x[i]);
                ymin = std::min(ymin, f.y[i]);
                ymax = std::max(ymax, f.y[i]);
            }
    const double pad = 0.15 * std::max(xmax - xmin, ymax - ymin);
    xmin -= pad;
    xmax += pad;
    ymin -= pad;
    ymax += pad;
    std::sort(facets.begin(), facets.end(),
              [](const Facet& a, const Facet& b) { return a.depth < b.depth; });

    const std::string device =
        std::filesystem::path(path).extension() == ".svg" ? "svgcairo" : "pngcairo";
    plsdev(device.c_str());
    plsfnam(path.c_str());
    plspage(0, 0, width, height, 0, 0);
    plscolbg(255, 255, 255);
    plscmap0n(16);
    plinit();
    plscol0(1, 0, 0, 0);
    plcol0(1);
    plenv(xmin, xmax, ymin, ymax, 1, -2);  // equal scales, no box
    std::ostringstream title;
    title.precision(3);
    title << "t = " << scene.time_s << " s, " << view.name << " view";
    pllab("", "", title.str().c_str());
    for (const Facet& f : facets) {
        plscol0(15, f.r, f.g, f.b);
        plcol0(15);
        PLFLT px[3] = {f.x[0], f.x[1], f.x[2]}, py[3] = {f.y[0], f.y[1], f.y[2]};
        plfill(3, px, py);
    }
    // activation scale: a row of boxes along the bottom
    const int boxes = 10;
    const double bw = (xmax - xmin) * 0.4 / boxes, bh = (ymax - ymin) * 0.03;
    const double bx = xmin + 0.05 * (xmax - xmin), by = ymin + 0.03 * (ymax - ymin);
    for (int i = 0; i < boxes; ++i) {
        int r, g, b;
        activationColour((i + 0.5) / boxes, r, g, b);
        plscol0(15, r, g, b);
        plcol0(15);
        PLFLT px[4] = {bx + i * bw, bx + (i + 1) * bw, bx + (i + 1) * bw, bx + i * bw};
        PLFLT py[4] = {by, by, by + bh, by + bh};
        plfill(4, px, py);
    }
    plcol0(1);
    plschr(0, 0.8);
    plptex(bx, by + 2.2 * bh, 1, 0, 0, "activation 0");
    plptex(bx + boxes * bw, by + 2.2 * bh, 1, 0, 1, "1");
    plend();
    if (!std::filesystem::exists(path) || std::filesystem::file_size(path) == 0)
        throw Error(path + ": PLplot (" + device + ") did not write the picture");
}

}  // namespace shellmuscle::app
