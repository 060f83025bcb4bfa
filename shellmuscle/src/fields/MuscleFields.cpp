#include <shellmuscle/Error.h>
#include <shellmuscle/fields/MuscleFields.h>
#include <shellmuscle/material/MuscleShellMaterial.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace shellmuscle {

namespace {

bool areOpposite(ShellEdge a, ShellEdge b) {
    auto isU = [](ShellEdge e) { return e == ShellEdge::UMin || e == ShellEdge::UMax; };
    return a != b && isU(a) == isU(b);
}

std::string formatPoint(double s, double t) {
    std::ostringstream out;
    out << "(s, t) = (" << s << ", " << t << ")";
    return out.str();
}

void requireInRange(double value, double lo, double hi, const char* what) {
    if (!(value >= lo && value <= hi))
        throw Error(std::string("MuscleFields: ") + what + " must be in [" + std::to_string(lo) +
                    ", " + std::to_string(hi) + "], got " + std::to_string(value));
}

}  // namespace

void MuscleFields::setThickness_m(double thickness_m) {
    if (!(thickness_m > 0) || !std::isfinite(thickness_m))
        throw Error("MuscleFields: thickness must be positive, got " + std::to_string(thickness_m) +
                    " m");
    m_thickness_m = thickness_m;
}

void MuscleFields::setSigmaMax_Pa(double sigmaMax_Pa) {
    if (!(sigmaMax_Pa >= 0) || !std::isfinite(sigmaMax_Pa))
        throw Error("MuscleFields: maximum stress must be >= 0, got " +
                    std::to_string(sigmaMax_Pa) + " Pa");
    m_sigmaMax_Pa = sigmaMax_Pa;
}

void MuscleFields::setActivation(double activation) {
    requireInRange(activation, 0, 1, "activation");
    m_activation = activation;
}

void MuscleFields::setTendonRatio(double tendonRatio) {
    requireInRange(tendonRatio, 0, 1, "tendon ratio");
    m_tendonRatio = tendonRatio;
}

void MuscleFields::checkImage(const Texture& texture, const std::string& field, int minChannels,
                              int maxChannels) const {
    if (texture.getNumChannels() < minChannels || texture.getNumChannels() > maxChannels)
        throw Error("MuscleFields: texture '" + texture.getName() + "' for " + field + " has " +
                    std::to_string(texture.getNumChannels()) + " channel(s); " + field + " needs " +
                    (minChannels == maxChannels
                         ? std::to_string(minChannels)
                         : std::to_string(minChannels) + " to " + std::to_string(maxChannels)));
    texture.requireMinimumSize(2, 2, field);
    if (texture.isImage() && m_requiredWidth > 0 &&
        (texture.getImageWidth() != m_requiredWidth ||
         texture.getImageHeight() != m_requiredHeight))
        throw Error("MuscleFields: texture '" + texture.getName() + "' for " + field + " is " +
                    std::to_string(texture.getImageWidth()) + "x" +
                    std::to_string(texture.getImageHeight()) + " pixels; this muscle's textures " +
                    "must be " + std::to_string(m_requiredWidth) + "x" +
                    std::to_string(m_requiredHeight));
}

void MuscleFields::setTendonRatioTexture(Texture texture) {
    checkImage(texture, "tendon ratio", 1, 2);
    m_tendon = std::move(texture);
}

void MuscleFields::setActivationScaleTexture(Texture texture) {
    checkImage(texture, "activation scale", 1, 2);
    m_activationScale = std::move(texture);
}

void MuscleFields::setThicknessTexture(Texture texture, double scale_m) {
    checkImage(texture, "thickness", 1, 2);
    if (!(scale_m > 0) || !std::isfinite(scale_m))
        throw Error("MuscleFields: thickness texture scale must be positive, got " +
                    std::to_string(scale_m));
    m_thickness = std::move(texture);
    m_thicknessScale_m = scale_m;
}

void MuscleFields::setSigmaMaxTexture(Texture texture, double scale_Pa) {
    checkImage(texture, "maximum stress", 1, 2);
    if (!(scale_Pa > 0) || !std::isfinite(scale_Pa))
        throw Error("MuscleFields: maximum-stress texture scale must be positive, got " +
                    std::to_string(scale_Pa));
    m_sigmaMax = std::move(texture);
    m_sigmaMaxScale_Pa = scale_Pa;
}

void MuscleFields::setFibreDirectionTexture(Texture texture, FibreDirectionEncoding encoding) {
    if (encoding == FibreDirectionEncoding::Rgb)
        checkImage(texture, "fibre direction (RGB)", 3, 4);
    else
        checkImage(texture, "fibre direction (signed components)", 2, 3);
    m_fibre = std::move(texture);
    m_encoding = encoding;
}

void MuscleFields::setFibreDirectionField(std::shared_ptr<const LaplaceFibreField> field) {
    if (!field)
        throw Error("MuscleFields: the Laplace fibre field is null");
    m_laplace = std::move(field);
}

void MuscleFields::setFibreDirectionFromEdges(ShellEdge originEdge, ShellEdge insertionEdge) {
    if (!areOpposite(originEdge, insertionEdge))
        throw Error(
            "MuscleFields: a parametric fibre direction needs opposite origin and "
            "insertion edges (UMin/UMax or VMin/VMax); use a LaplaceFibreField otherwise");
    m_origin = originEdge;
    m_insertion = insertionEdge;
}

void MuscleFields::setRequiredImageSize(int width, int height) {
    if (width < 2 || height < 2)
        throw Error("MuscleFields: the required image size must be at least 2x2, got " +
                    std::to_string(width) + "x" + std::to_string(height));
    m_requiredWidth = width;
    m_requiredHeight = height;
    const std::pair<const std::optional<Texture>*, const char*> textures[] = {
        {&m_tendon, "tendon ratio"},
        {&m_activationScale, "activation scale"},
        {&m_thickness, "thickness"},
        {&m_sigmaMax, "maximum stress"},
        {&m_fibre, "fibre direction"}};
    for (const auto& [texture, field] : textures)
        if (*texture)
            checkImage(**texture, field, (*texture)->getNumChannels(),
                       (*texture)->getNumChannels());
}

Eigen::Vector2d MuscleFields::calcTextureCoordinates(const BSplineSurface& surface, double u,
                                                     double v) {
    const KnotVector& ku = surface.getKnotsU();
    const KnotVector& kv = surface.getKnotsV();
    return Eigen::Vector2d((u - ku.getDomainStart()) / (ku.getDomainEnd() - ku.getDomainStart()),
                           (v - kv.getDomainStart()) / (kv.getDomainEnd() - kv.getDomainStart()));
}

double MuscleFields::sampleInRange(const std::optional<Texture>& texture, const std::string& field,
                                   double s, double t, double lo, double hi) const {
    const double value = texture->sampleScalar(s, t);
    if (!(value >= lo && value <= hi))
        throw Error("MuscleFields: texture '" + texture->getName() + "' for " + field + " gives " +
                    std::to_string(value) + " at " + formatPoint(s, t) + "; expected a value in [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return value;
}

Eigen::Vector2d MuscleFields::calcFibreDirection(const BSplineSurface& reference, double u,
                                                 double v) const {
    if (!m_fibre && m_laplace) {
        const BSplineSurface& s = m_laplace->getSurface();
        if (s.getNumU() != reference.getNumU() || s.getNumV() != reference.getNumV() ||
            s.getDegreeU() != reference.getDegreeU() || s.getDegreeV() != reference.getDegreeV())
            throw Error(
                "MuscleFields: the Laplace fibre field was solved on a different surface "
                "(control net or degrees differ)");
        return m_laplace->calcDirection(u, v);
    }
    const SurfaceDerivatives d = reference.calcDerivatives(u, v);
    const double length1 = d.xu.norm(), length2 = d.xv.norm();
    if (!(length1 > 0) || !(length2 > 0))
        throw Error("MuscleFields: the reference surface is degenerate at (u, v) = (" +
                    std::to_string(u) + ", " + std::to_string(v) + "); no fibre direction");
    if (!m_fibre) {
        const bool alongU = (m_origin == ShellEdge::UMin || m_origin == ShellEdge::UMax);
        const bool positive = (m_origin == ShellEdge::UMin || m_origin == ShellEdge::VMin);
        const double sign = positive ? 1.0 : -1.0;
        return alongU ? Eigen::Vector2d(sign / length1, 0) : Eigen::Vector2d(0, sign / length2);
    }
    const Eigen::Vector2d st = calcTextureCoordinates(reference, u, v);
    double c[4] = {0, 0, 0, 0};
    m_fibre->sample(st[0], st[1], c);
    Eigen::Vector3d dir(c[0], c[1], m_fibre->getNumChannels() >= 3 ? c[2] : 0.0);
    if (m_encoding == FibreDirectionEncoding::Rgb)
        dir = 2.0 * dir - Eigen::Vector3d::Ones();
    if (!dir.allFinite())
        throw Error("MuscleFields: fibre direction texture '" + m_fibre->getName() +
                    "' is not finite at " + formatPoint(st[0], st[1]));
    // Tangential part in the unit basis (A1/|A1|, A2/|A2|), then contravariant components.
    const Eigen::Vector2d f(dir[0] / length1, dir[1] / length2);
    const Eigen::Vector3d tangent = f[0] * d.xu + f[1] * d.xv;
    const double tangentLength = tangent.norm();
    if (!(tangentLength > 1e-3 * std::max(dir.norm(), 1e-300)) || dir.norm() < 1e-6)
        throw Error("MuscleFields: fibre direction texture '" + m_fibre->getName() + "' gives " +
                    "a vector with no tangential part at " + formatPoint(st[0], st[1]) +
                    " (zero or along the normal)");
    return f / tangentLength;
}

ShellMaterialParameters MuscleFields::calcParameters(const BSplineSurface& reference, double u,
                                                     double v) const {
    const Eigen::Vector2d st = calcTextureCoordinates(reference, u, v);
    const double s = st[0], t = st[1];
    ShellMaterialParameters p;
    p.activation = m_activation;
    p.tendonRatio = m_tendon ? sampleInRange(m_tendon, "tendon ratio", s, t, 0, 1) : m_tendonRatio;
    p.extra[MuscleShellMaterial::kParalysisSlot] =
        m_activationScale ? 1.0 - sampleInRange(m_activationScale, "activation scale", s, t, 0, 1)
                          : 0.0;
    if (m_thickness) {
        p.thickness_m = m_thicknessScale_m * sampleInRange(m_thickness, "thickness", s, t, 0,
                                                           std::numeric_limits<double>::max());
        if (!(p.thickness_m > 0))
            throw Error("MuscleFields: texture '" + m_thickness->getName() +
                        "' gives zero thickness at " + formatPoint(s, t));
    } else {
        p.thickness_m = m_thickness_m;
    }
    p.sigmaMax_Pa = m_sigmaMax
                        ? m_sigmaMaxScale_Pa * sampleInRange(m_sigmaMax, "maximum stress", s, t, 0,
                                                             std::numeric_limits<double>::max())
                        : m_sigmaMax_Pa;
    p.fibreDirection = calcFibreDirection(reference, u, v);
    return p;
}

void MuscleFields::applyTo(ShellModel& model) const {
    const BSplineSurface& reference = model.getReferenceSurface();
    if (!m_fibre && m_laplace) {
        const Eigen::Matrix3Xd& a = m_laplace->getSurface().getControlPoints();
        const Eigen::Matrix3Xd& b = reference.getControlPoints();
        const double size = (b.rowwise().maxCoeff() - b.rowwise().minCoeff()).norm();
        if (a.cols() != b.cols() || (a - b).cwiseAbs().maxCoeff() > 1e-9 * size)
            throw Error(
                "MuscleFields: the Laplace fibre field was solved on a different surface "
                "than the model's reference surface");
    }
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q) {
        const ShellQuadraturePoint& point = model.getQuadraturePoint(q);
        try {
            model.updParameters(q) = calcParameters(reference, point.u, point.v);
        } catch (const Error& e) {
            throw Error(std::string(e.what()) + " (quadrature point " + std::to_string(q) +
                        " at (u, v) = (" + std::to_string(point.u) + ", " +
                        std::to_string(point.v) + "))");
        }
    }
}

void MuscleFields::setModelActivation(ShellModel& model, double activation) {
    requireInRange(activation, 0, 1, "activation");
    for (int q = 0; q < model.getNumQuadraturePoints(); ++q)
        model.updParameters(q).activation = activation;
}

}  // namespace shellmuscle
