#pragma once
/// @file
/// Off-screen pictures of the shoulder (bones and muscle surfaces coloured by activation) drawn
/// with PLplot: the triangles projected on a view plane, sorted back to front and filled with
/// a Lambert shade of their colour.

#include <shellmuscle/bodies/mesh/TriangleMesh.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace shellmuscle::app {

/// The shoulder at one time: meshes in ground (m), each muscle with a value per vertex in
/// [0, 1] (the activation) that picks its colour.
struct ShoulderScene {
    double time_s = 0;
    std::vector<TriangleMesh> bones;
    std::vector<TriangleMesh> muscles;
    std::vector<Eigen::VectorXd> muscleValues;
    std::vector<std::string> muscleNames;
};

/// A view: the camera looks along -viewDirection_G (from the viewer towards the scene), with
/// up_G up on the picture.
struct PictureView {
    std::string name;  ///< e.g. "front"
    Eigen::Vector3d viewDirection_G = Eigen::Vector3d::UnitX();
    Eigen::Vector3d up_G = Eigen::Vector3d::UnitY();
};

/// Anterior and lateral views of a right shoulder in thorax axes (x anterior, y up, z right);
/// `left` flips the lateral one.
std::vector<PictureView> makeShoulderViews(bool left);

/// Writes `path` (.png through PLplot's pngcairo driver, .svg through svgcairo) of `scene` in
/// `view`, width x height pixels, with a colour bar of the activation and the time as title.
/// @throws shellmuscle::Error if PLplot cannot write the file or the scene is empty
void writeShoulderPicture(const ShoulderScene& scene, const PictureView& view,
                          const std::string& path, int width = 800, int height = 800);

}  // namespace shellmuscle::app
