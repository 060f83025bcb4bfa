#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/opensim/OpenSimFunction.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

OpenSimFunction OpenSimFunction::makeConstant(double value) {
    OpenSimFunction f;
    f.m_type = Type::Constant;
    f.m_coefficients = {value};
    return f;
}

OpenSimFunction OpenSimFunction::makeLinear(double slope, double intercept) {
    OpenSimFunction f;
    f.m_type = Type::Linear;
    f.m_coefficients = {slope, intercept};
    return f;
}

OpenSimFunction OpenSimFunction::makePolynomial(std::vector<double> coefficients) {
    OpenSimFunction f;
    f.m_type = Type::Polynomial;
    f.m_coefficients = coefficients.empty() ? std::vector<double>{0.0} : std::move(coefficients);
    return f;
}

OpenSimFunction OpenSimFunction::makeMultiplier(double scale, OpenSimFunction inner) {
    OpenSimFunction f;
    f.m_type = Type::Multiplier;
    f.m_scale = scale;
    f.m_inner = std::make_shared<const OpenSimFunction>(std::move(inner));
    return f;
}

OpenSimFunction OpenSimFunction::makeSine(double amplitude, double omega, double phase,
                                          double offset) {
    OpenSimFunction f;
    f.m_type = Type::Sine;
    f.m_coefficients = {amplitude, omega, phase, offset};
    return f;
}

OpenSimFunction OpenSimFunction::makeKnotted(Type type, std::vector<double> x,
                                             std::vector<double> y, const std::string& where) {
    const std::string at = where.empty() ? std::string() : where + ": ";
    if (type != Type::PiecewiseLinear && type != Type::PiecewiseConstant &&
        type != Type::SimmSpline && type != Type::NaturalCubicSpline)
        throw Error(at + "makeKnotted() needs a piecewise or spline function type");
    OpenSimFunction f;
    f.m_type = type;
    f.m_coefficients.clear();
    if (x.size() != y.size())
        throw Error(at + f.getTypeName() + " has " + std::to_string(x.size()) + " x and " +
                    std::to_string(y.size()) + " y values");
    const std::size_t minKnots = type == Type::PiecewiseConstant ? 1 : 2;
    if (x.size() < minKnots)
        throw Error(at + f.getTypeName() + " needs at least " + std::to_string(minKnots) +
                    " knots, has " + std::to_string(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw Error(at + f.getTypeName() + " knot " + std::to_string(i) + " is not finite");
        if (i > 0 && !(x[i] > x[i - 1]))
            throw Error(at + f.getTypeName() + " x values must increase strictly (knot " +
                        std::to_string(i) + ")");
    }
    f.m_x = std::move(x);
    f.m_y = std::move(y);
    f.calcSplineCoefficients();
    return f;
}

OpenSimFunction OpenSimFunction::makeUnsupported(std::string typeName, std::string where) {
    OpenSimFunction f;
    f.m_type = Type::Unsupported;
    f.m_unsupportedType = std::move(typeName);
    f.m_where = std::move(where);
    return f;
}

std::string OpenSimFunction::getTypeName() const {
    switch (m_type) {
        case Type::Constant:
            return "Constant";
        case Type::Linear:
            return "LinearFunction";
        case Type::Polynomial:
            return "PolynomialFunction";
        case Type::Multiplier:
            return "MultiplierFunction";
        case Type::Sine:
            return "Sine";
        case Type::PiecewiseLinear:
            return "PiecewiseLinearFunction";
        case Type::PiecewiseConstant:
            return "PiecewiseConstantFunction";
        case Type::SimmSpline:
            return "SimmSpline";
        case Type::NaturalCubicSpline:
            return "NaturalCubicSpline";
        case Type::Unsupported:
            return m_unsupportedType;
    }
    return "?";
}

bool OpenSimFunction::isSupported() const {
    if (m_type == Type::Unsupported)
        return false;
    if (m_type == Type::Multiplier)
        return m_inner && m_inner->isSupported();
    return true;
}

bool OpenSimFunction::isConstant() const {
    switch (m_type) {
        case Type::Constant:
            return true;
        case Type::Linear:
            return m_coefficients[0] == 0.0;
        case Type::Polynomial:
            return std::all_of(m_coefficients.begin(), m_coefficients.end() - 1,
                               [](double c) { return c == 0.0; });
        case Type::Multiplier:
            return m_scale == 0.0 || (m_inner && m_inner->isConstant());
        case Type::Sine:
            return m_coefficients[0] == 0.0 || m_coefficients[1] == 0.0;
        default:
            return m_y.size() == 1 ||
                   std::all_of(m_y.begin(), m_y.end(), [&](double v) { return v == m_y.front(); });
    }
}

// Second derivatives M_k of the spline at the knots from the tridiagonal continuity equations
// plus the end conditions of the type; then the cubic coefficients of each piece.
void OpenSimFunction::calcSplineCoefficients() {
    const std::size_t n = m_x.size();
    m_b.assign(n, 0.0);
    m_c.assign(n, 0.0);
    m_d.assign(n, 0.0);
    if (n < 2)
        return;
    std::vector<double> h(n - 1), slope(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        h[i] = m_x[i + 1] - m_x[i];
        slope[i] = (m_y[i + 1] - m_y[i]) / h[i];
    }
    if (m_type == Type::PiecewiseLinear || m_type == Type::PiecewiseConstant || n == 2) {
        for (std::size_t i = 0; i + 1 < n; ++i)
            m_b[i] = slope[i];
        m_b[n - 1] = slope[n - 2];
        if (m_type == Type::PiecewiseConstant)
            std::fill(m_b.begin(), m_b.end(), 0.0);
        return;
    }

    Eigen::MatrixXd A =
        Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    for (std::size_t i = 1; i + 1 < n; ++i) {
        A(i, i - 1) = h[i - 1];
        A(i, i) = 2.0 * (h[i - 1] + h[i]);
        A(i, i + 1) = h[i];
        rhs(i) = 6.0 * (slope[i] - slope[i - 1]);
    }
    const Eigen::Index last = static_cast<Eigen::Index>(n - 1);
    if (m_type == Type::NaturalCubicSpline) {
        A(0, 0) = 1.0;
        A(last, last) = 1.0;
    } else if (n == 3) {
        // Constant second derivative: the parabola through the three knots.
        A(0, 0) = -1.0;
        A(0, 1) = 1.0;
        A(last, last - 1) = -1.0;
        A(last, last) = 1.0;
    } else {
        // The spline's end third derivatives equal those of the cubics through the first and the
        // last four knots: 6 times their third divided differences.
        const auto thirdDividedDifference = [&](std::size_t k) {
            const double d01 = slope[k], d12 = slope[k + 1], d23 = slope[k + 2];
            const double d012 = (d12 - d01) / (m_x[k + 2] - m_x[k]);
            const double d123 = (d23 - d12) / (m_x[k + 3] - m_x[k + 1]);
            return (d123 - d012) / (m_x[k + 3] - m_x[k]);
        };
        A(0, 0) = -1.0;
        A(0, 1) = 1.0;
        rhs(0) = 6.0 * h[0] * thirdDividedDifference(0);
        A(last, last - 1) = -1.0;
        A(last, last) = 1.0;
        rhs(last) = 6.0 * h[n - 2] * thirdDividedDifference(n - 4);
    }
    const Eigen::VectorXd M = A.partialPivLu().solve(rhs);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const double Mk = M(static_cast<Eigen::Index>(k)),
                     Mk1 = M(static_cast<Eigen::Index>(k + 1));
        m_b[k] = slope[k] - h[k] * (2.0 * Mk + Mk1) / 6.0;
        m_c[k] = Mk / 2.0;
        m_d[k] = (Mk1 - Mk) / (6.0 * h[k]);
    }
    // At the last knot: the slope and curvature of the last piece, for extrapolation.
    m_b[n - 1] = slope[n - 2] + h[n - 2] * (M(last - 1) + 2.0 * M(last)) / 6.0;
    m_c[n - 1] = M(last) / 2.0;
}

std::size_t OpenSimFunction::findInterval(double x) const {
    // Index k of the piece [x_k, x_k+1] holding x (callers handle x outside the knots).
    const auto it = std::upper_bound(m_x.begin(), m_x.end(), x);
    const std::size_t k = static_cast<std::size_t>(it - m_x.begin());
    return k == 0 ? 0 : std::min(k - 1, m_x.size() - 2);
}

double OpenSimFunction::calcValue(double x) const {
    switch (m_type) {
        case Type::Constant:
            return m_coefficients[0];
        case Type::Linear:
            return m_coefficients[0] * x + m_coefficients[1];
        case Type::Polynomial: {
            double v = 0;
            for (double c : m_coefficients)
                v = v * x + c;
            return v;
        }
        case Type::Multiplier:
            return m_scale * m_inner->calcValue(x);
        case Type::Sine:
            return m_coefficients[0] * std::sin(m_coefficients[1] * x + m_coefficients[2]) +
                   m_coefficients[3];
        case Type::PiecewiseConstant: {
            if (x <= m_x.front())
                return m_y.front();
            if (x >= m_x.back())
                return m_y.back();
            return m_y[findInterval(x)];
        }
        case Type::PiecewiseLinear:
        case Type::SimmSpline:
        case Type::NaturalCubicSpline: {
            const std::size_t n = m_x.size();
            if (x < m_x.front())
                return m_y.front() + (x - m_x.front()) * m_b.front();
            if (x > m_x.back())
                return m_y.back() + (x - m_x.back()) * m_b[n - 1];
            const std::size_t k = findInterval(x);
            const double dx = x - m_x[k];
            return m_y[k] + dx * (m_b[k] + dx * (m_c[k] + dx * m_d[k]));
        }
        case Type::Unsupported:
            break;
    }
    throw Error(m_where + (m_where.empty() ? "" : ": ") + "OpenSim function type '" +
                m_unsupportedType + "' is not supported");
}

double OpenSimFunction::calcDerivative(double x, int order) const {
    if (order != 1 && order != 2)
        throw Error("OpenSimFunction::calcDerivative: order must be 1 or 2, got " +
                    std::to_string(order));
    switch (m_type) {
        case Type::Constant:
            return 0.0;
        case Type::Linear:
            return order == 1 ? m_coefficients[0] : 0.0;
        case Type::Polynomial: {
            // Horner on the derivative polynomial(s).
            const std::size_t degree = m_coefficients.size() - 1;
            double v = 0;
            for (std::size_t i = 0; i + order <= degree; ++i) {
                const double power = static_cast<double>(degree - i);
                const double factor = order == 1 ? power : power * (power - 1);
                v = v * x + factor * m_coefficients[i];
            }
            return v;
        }
        case Type::Multiplier:
            return m_scale * m_inner->calcDerivative(x, order);
        case Type::Sine: {
            const double a = m_coefficients[0], w = m_coefficients[1], p = m_coefficients[2];
            return order == 1 ? a * w * std::cos(w * x + p) : -a * w * w * std::sin(w * x + p);
        }
        case Type::PiecewiseConstant:
            return 0.0;
        case Type::PiecewiseLinear:
        case Type::SimmSpline:
        case Type::NaturalCubicSpline: {
            const std::size_t n = m_x.size();
            if (x < m_x.front())
                return order == 1 ? m_b.front() : 0.0;
            if (x > m_x.back())
                return order == 1 ? m_b[n - 1] : 0.0;
            const std::size_t k = findInterval(x);
            const double dx = x - m_x[k];
            return order == 1 ? m_b[k] + dx * (2.0 * m_c[k] + 3.0 * dx * m_d[k])
                              : 2.0 * m_c[k] + 6.0 * dx * m_d[k];
        }
        case Type::Unsupported:
            break;
    }
    throw Error(m_where + (m_where.empty() ? "" : ": ") + "OpenSim function type '" +
                m_unsupportedType + "' is not supported");
}

}  // namespace shellmuscle
