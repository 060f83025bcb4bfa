#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/BSplineBasis.h>

#include <algorithm>

namespace shellmuscle {

BSplineBasis::BSplineBasis(KnotVector knots) : m_knots(std::move(knots)) {}

void BSplineBasis::calcNonZero(double u, int numDerivatives, int& span,
                               BasisDerivatives& ders) const {
    // The NURBS Book, algorithm A2.3, with fixed-size scratch arrays.
    const int p = m_knots.getDegree();
    const int nd = std::min(numDerivatives, kMaxBasisDerivative);
    const std::vector<double>& t = m_knots.getKnots();
    span = m_knots.findSpan(u);
    u = std::clamp(u, m_knots.getDomainStart(), m_knots.getDomainEnd());

    double ndu[kMaxBSplineDegree + 1][kMaxBSplineDegree + 1];
    double left[kMaxBSplineDegree + 1], right[kMaxBSplineDegree + 1];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - t[span + 1 - j];
        right[j] = t[span + j] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
            const double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    ders.setZero(nd + 1, p + 1);
    for (int j = 0; j <= p; ++j)
        ders(0, j) = ndu[j][p];
    const int ndNonZero = std::min(nd, p);  // derivatives above the degree vanish

    double a[2][kMaxBSplineDegree + 1];
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= ndNonZero; ++k) {
            double d = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = (rk >= -1) ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            ders(k, r) = d;
            std::swap(s1, s2);
        }
    }
    // Multiply by p! / (p-k)!.
    double factor = p;
    for (int k = 1; k <= ndNonZero; ++k) {
        for (int j = 0; j <= p; ++j)
            ders(k, j) *= factor;
        factor *= (p - k);
    }
}

std::vector<double> BSplineBasis::calcAll(double u, int derivativeOrder) const {
    if (derivativeOrder < 0 || derivativeOrder > kMaxBasisDerivative)
        throw Error("BSplineBasis::calcAll: derivative order must be 0, 1 or 2");
    std::vector<double> all(getNumBasis(), 0.0);
    int span = 0;
    BasisDerivatives ders;
    calcNonZero(u, derivativeOrder, span, ders);
    const int p = getDegree();
    for (int j = 0; j <= p; ++j)
        all[span - p + j] = ders(derivativeOrder, j);
    return all;
}

}  // namespace shellmuscle
