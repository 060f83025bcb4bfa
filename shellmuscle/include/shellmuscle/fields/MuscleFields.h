#pragma once
/// @file
/// The spatially varying parameters of a muscle shell: tendon ratio, fibre direction, activation
/// scale, thickness and maximum stress as textures over the surface's parameter square, sampled
/// into the per-quadrature-point ShellMaterialParameters of a ShellModel.

#include <shellmuscle/fields/LaplaceFibreField.h>
#include <shellmuscle/fields/Texture.h>
#include <shellmuscle/geometry/BSplineSurface.h>
#include <shellmuscle/material/ShellMaterial.h>
#include <shellmuscle/shell/ShellModel.h>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>

namespace shellmuscle {

/// How the channels of a fibre-direction texture encode a vector.
enum class FibreDirectionEncoding {
    /// Colour: channels (R, G, B) in [0, 1] give the components (2R - 1, 2G - 1, 2B - 1), the usual
    /// normal-map encoding (an image cannot hold negative values).
    Rgb,
    /// The channels are the signed components themselves (for function textures).
    Signed,
};

/// Textures and default values of the per-point parameters of one muscle.
///
/// Coordinates: a texture is sampled at the normalised parameters s = (u - u0)/(u1 - u0) and
/// t = (v - v0)/(v1 - v0) of the surface's knot domain [u0, u1] x [v0, v1]; for images s runs
/// along the image x axis (left to right) and t along the image y axis from the top row (see
/// Texture).
///
/// Fields (channel 0 of a 1- or 2-channel texture unless said otherwise):
/// - tendon ratio r in [0, 1] (0 muscle belly, 1 tendon; grayscale images: white is tendon);
/// - activation scale in [0, 1] (1 intact, 0 paralysed); stored as the paralysed fraction
///   1 - scale in ShellMaterialParameters::extra[MuscleShellMaterial::kParalysisSlot], so that the
///   activation set later on the model keeps the paralysis;
/// - thickness (m) = thicknessScale_m * value, > 0;
/// - maximum isometric stress (Pa) = sigmaMaxScale_Pa * value, >= 0;
/// - fibre direction: 3 channels (4 with alpha, ignored) read as a vector d (see
///   FibreDirectionEncoding) in the reference basis (A1/|A1|, A2/|A2|, N) of the point; the normal
///   component is dropped (projection on the tangent plane) and the rest normalised in the
///   reference metric, giving contravariant components f^a = (d1/|A1|, d2/|A2|) / norm. A
///   direction with no tangential part is an error.
/// Without a fibre texture the direction comes from a LaplaceFibreField if one is set, otherwise
/// along the parametric direction from the origin edge to the insertion edge (default UMin to
/// UMax): f = A1/|A1| or A2/|A2|, with the sign pointing to the insertion.
///
/// Sharp boundaries: a C1 basis cannot carry a jump of strain, so a sharp muscle–tendon boundary
/// (a step in the tendon ratio) rings in the strains unless it lies on a knot line made C0 by a
/// repeated knot (BSplineSurface::insertKnotU/V); otherwise blend it over a few elements.
///
/// Validation: image textures must have at least 2 x 2 pixels (and exactly the size set with
/// setRequiredImageSize, if any) and the channel count the field needs; sampled values outside a
/// field's range throw. All errors are shellmuscle::Error naming the texture and the field.
class MuscleFields {
public:
    MuscleFields() = default;

    // -- Values used where no texture is given ----------------------------------------------
    /// Shell thickness (m), > 0. Default 5e-3 m.
    void setThickness_m(double thickness_m);
    /// Maximum isometric stress (Pa), >= 0. Default 3e5 Pa (Blemker et al. 2005).
    void setSigmaMax_Pa(double sigmaMax_Pa);
    /// Activation written into every point by applyTo (in [0, 1]). Default 0.
    void setActivation(double activation);
    /// Tendon ratio everywhere when there is no tendon texture (in [0, 1]). Default 0.
    void setTendonRatio(double tendonRatio);

    // -- Textures ------------------------------------------------------------------------------
    void setTendonRatioTexture(Texture texture);
    void setActivationScaleTexture(Texture texture);
    /// thickness = scale_m * value
    void setThicknessTexture(Texture texture, double scale_m = 1.0);
    /// sigma_max = scale_Pa * value
    void setSigmaMaxTexture(Texture texture, double scale_Pa = 1.0);
    void setFibreDirectionTexture(Texture texture,
                                  FibreDirectionEncoding encoding = FibreDirectionEncoding::Rgb);
    /// Fibre direction from a Laplace field (used when no fibre texture is set). The field must
    /// have been solved on the same reference surface the parameters are sampled on.
    void setFibreDirectionField(std::shared_ptr<const LaplaceFibreField> field);
    /// Parametric fibre direction from the origin to the insertion edge (opposite edges).
    /// @throws shellmuscle::Error if the edges are not opposite
    void setFibreDirectionFromEdges(ShellEdge originEdge, ShellEdge insertionEdge);
    /// Requires every image texture (set before or after) to have exactly this size in pixels.
    void setRequiredImageSize(int width, int height);

    // -- Sampling ---------------------------------------------------------------------------------
    /// Parameters at (u, v) of the reference surface (allocation-free apart from errors).
    /// @throws shellmuscle::Error on out-of-range sampled values or an unusable direction
    ShellMaterialParameters calcParameters(const BSplineSurface& reference, double u,
                                           double v) const;
    /// Writes calcParameters at every quadrature point of the model (its reference surface).
    /// @throws shellmuscle::Error as calcParameters, naming the quadrature point
    void applyTo(ShellModel& model) const;
    /// Sets the activation of every quadrature point of the model (the paralysed fraction from
    /// the activation-scale texture is kept).
    static void setModelActivation(ShellModel& model, double activation);

    /// Normalised texture coordinates (s, t) of (u, v) on a surface.
    static Eigen::Vector2d calcTextureCoordinates(const BSplineSurface& surface, double u,
                                                  double v);
    /// Fibre direction (contravariant, unit in the reference metric) at (u, v).
    Eigen::Vector2d calcFibreDirection(const BSplineSurface& reference, double u, double v) const;

private:
    void checkImage(const Texture& texture, const std::string& field, int minChannels,
                    int maxChannels) const;
    double sampleInRange(const std::optional<Texture>& texture, const std::string& field, double s,
                         double t, double lo, double hi) const;

    double m_thickness_m = 5e-3;
    double m_sigmaMax_Pa = 3e5;
    double m_activation = 0.0;
    double m_tendonRatio = 0.0;
    std::optional<Texture> m_tendon, m_activationScale, m_thickness, m_sigmaMax, m_fibre;
    double m_thicknessScale_m = 1.0, m_sigmaMaxScale_Pa = 1.0;
    FibreDirectionEncoding m_encoding = FibreDirectionEncoding::Rgb;
    std::shared_ptr<const LaplaceFibreField> m_laplace;
    ShellEdge m_origin = ShellEdge::UMin, m_insertion = ShellEdge::UMax;
    int m_requiredWidth = 0, m_requiredHeight = 0;
};

}  // namespace shellmuscle
