#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/GaussLegendreRule.h>

#include <cmath>

namespace shellmuscle {

GaussLegendreRule::GaussLegendreRule(int numPoints) {
    if (numPoints < 1 || numPoints > 64)
        throw Error("GaussLegendreRule: the number of points must be in [1, 64], got " +
                    std::to_string(numPoints));
    const int n = numPoints;
    m_nodes.assign(n, 0.0);
    m_weights.assign(n, 2.0);
    if (n == 1)
        return;
    // Legendre polynomial P_n(x) and its derivative by the three-term recurrence.
    const auto legendre = [n](double x, double& dp) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= n; ++k) {
            const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
            p0 = p1;
            p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        return p1;
    };
    for (int i = 0; i < n / 2; ++i) {
        // Initial guess for the i-th largest root, then Newton on P_n.
        double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int iter = 0; iter < 100; ++iter) {
            const double dx = legendre(x, dp) / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16)
                break;
        }
        legendre(x, dp);
        const double w = 2.0 / ((1.0 - x * x) * dp * dp);
        m_nodes[i] = -x;
        m_nodes[n - 1 - i] = x;
        m_weights[i] = w;
        m_weights[n - 1 - i] = w;
    }
    if (n % 2 == 1) {
        double dp = 1.0;
        legendre(0.0, dp);
        m_nodes[n / 2] = 0.0;
        m_weights[n / 2] = 2.0 / (dp * dp);
    }
}

}  // namespace shellmuscle
