#include <shellmuscle/Error.h>
#include <shellmuscle/fields/MuscleStrengthProfile.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace shellmuscle {

namespace {

// Sections across the sheet are measured as polylines of this many chords.
constexpr int kChordsAcross = 64;

double interpolate(const std::vector<double>& s, const std::vector<double>& values, double x) {
    x = std::clamp(x, s.front(), s.back());
    const auto it = std::upper_bound(s.begin(), s.end(), x);
    const size_t k = std::min<size_t>(std::max<size_t>(it - s.begin(), 1), s.size() - 1);
    const double w = (x - s[k - 1]) / (s[k] - s[k - 1]);
    return (1 - w) * values[k - 1] + w * values[k];
}

}  // namespace

MuscleStrengthProfile MuscleStrengthProfile::calc(const BSplineSurface& reference,
                                                  const MuscleShellMaterial& material,
                                                  const MuscleStrengthOptions& options,
                                                  const MuscleFields* fibres) {
    const MuscleStrengthOptions& o = options;
    if (!(o.maxIsometricForce_N > 0) || !std::isfinite(o.maxIsometricForce_N) ||
        !(o.sigmaMax_Pa > 0) || !(o.tendonStrainAtMaxForce > 0) || !(o.minWidth_m > 0))
        throw Error(
            "MuscleStrengthProfile: the maximum isometric force, sigma_max, the tendon strain "
            "and the minimum width must be positive");
    if (!(o.tendonFraction >= 0 && o.tendonFraction <= 0.8) ||
        !(o.transitionFraction > 0 && o.transitionFraction <= 0.5))
        throw Error("MuscleStrengthProfile: tendon fraction must be in [0, 0.8], got " +
                    std::to_string(o.tendonFraction) + ", transition fraction in (0, 0.5], got " +
                    std::to_string(o.transitionFraction));
    if (o.numSamples < 2)
        throw Error("MuscleStrengthProfile: at least 2 samples along u");
    MuscleStrengthProfile p;
    p.m_options = o;
    ShellMaterialParameters tendon;
    tendon.tendonRatio = 1;
    p.m_tendonStress_Pa = material.calcFibreStress(1 + o.tendonStrainAtMaxForce, tendon).total;

    const double u0 = reference.getKnotsU().getDomainStart(),
                 u1 = reference.getKnotsU().getDomainEnd();
    const double v0 = reference.getKnotsV().getDomainStart(),
                 v1 = reference.getKnotsV().getDomainEnd();
    const int n = o.numSamples;
    std::vector<double> arc(n, 0.0);
    Eigen::Vector3d previousMid = reference.calcPoint(u0, 0.5 * (v0 + v1));
    for (int i = 0; i < n; ++i) {
        const double s = static_cast<double>(i) / (n - 1);
        const double u = u0 + (u1 - u0) * s;
        // resultant direction of unit fibre stress over the section, weighted by the chords'
        // length across the fibres
        Eigen::Vector3d resultant = Eigen::Vector3d::Zero();
        Eigen::Vector3d previous = reference.calcPoint(u, v0);
        for (int j = 1; j <= kChordsAcross; ++j) {
            const Eigen::Vector3d x = reference.calcPoint(u, v0 + (v1 - v0) * j / kChordsAcross);
            const Eigen::Vector3d chord = x - previous;
            previous = x;
            const double vMid = v0 + (v1 - v0) * (j - 0.5) / kChordsAcross;
            const SurfaceDerivatives d = reference.calcDerivatives(u, vMid);
            const Eigen::Vector3d normal = d.xu.cross(d.xv).normalized();
            // without fibres they cross the section at right angles (towards the insertion)
            Eigen::Vector3d f_G = chord.cross(normal).normalized();
            if (f_G.dot(d.xu) < 0)
                f_G = -f_G;
            if (fibres) {
                const Eigen::Vector2d f = fibres->calcParameters(reference, u, vMid).fibreDirection;
                f_G = (f[0] * d.xu + f[1] * d.xv).normalized();
            }
            resultant += f_G * std::abs(f_G.cross(chord).dot(normal));
        }
        const double width = resultant.norm();
        const Eigen::Vector3d mid = reference.calcPoint(u, 0.5 * (v0 + v1));
        arc[i] = i == 0 ? 0.0 : arc[i - 1] + (mid - previousMid).norm();
        previousMid = mid;
        p.m_s.push_back(s);
        // a degenerate section (a corner) has no normal
        p.m_width_m.push_back(width >= o.minWidth_m ? width : o.minWidth_m);
    }
    p.m_length_m = arc.back();
    // tendon ratio: C1 smoothstep in arc length centred where the tendon begins
    const double centre = (1 - o.tendonFraction) * p.m_length_m;
    const double half = 0.5 * o.transitionFraction * p.m_length_m;
    for (int i = 0; i < n; ++i) {
        double r = 0;
        if (o.tendonFraction > 0) {
            const double x = std::clamp((arc[i] - (centre - half)) / (2 * half), 0.0, 1.0);
            r = x * x * (3 - 2 * x);
        }
        p.m_tendonRatio.push_back(r);
        const double capacity_Pa = (1 - r) * o.sigmaMax_Pa + r * p.m_tendonStress_Pa;
        p.m_thickness_m.push_back(o.maxIsometricForce_N / (p.m_width_m[i] * capacity_Pa));
    }
    return p;
}

double MuscleStrengthProfile::calcThickness_m(double s) const {
    return interpolate(m_s, m_thickness_m, s);
}

double MuscleStrengthProfile::calcTendonRatio(double s) const {
    return interpolate(m_s, m_tendonRatio, s);
}

void MuscleStrengthProfile::applyTo(MuscleFields& fields) const {
    const auto self = std::make_shared<const MuscleStrengthProfile>(*this);
    fields.setSigmaMax_Pa(m_options.sigmaMax_Pa);
    fields.setThicknessTexture(
        Texture::fromFunction(
            1, [self](double s, double, double* value) { *value = self->calcThickness_m(s); },
            "strength thickness"),
        1.0);
    fields.setTendonRatioTexture(Texture::fromFunction(
        1, [self](double s, double, double* value) { *value = self->calcTendonRatio(s); },
        "strength tendon ratio"));
}

}  // namespace shellmuscle
