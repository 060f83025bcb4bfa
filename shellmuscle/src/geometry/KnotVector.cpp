#include <shellmuscle/Error.h>
#include <shellmuscle/geometry/KnotVector.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shellmuscle {

namespace {
std::string describe(int degree, const std::vector<double>& knots) {
    std::ostringstream out;
    out << "degree " << degree << " [";
    for (size_t i = 0; i < knots.size(); ++i)
        out << (i ? " " : "") << knots[i];
    out << "]";
    return out.str();
}
}  // namespace

KnotVector::KnotVector(int degree, std::vector<double> knots)
    : m_degree(degree), m_knots(std::move(knots)) {
    const std::string what = "Invalid knot vector " + describe(m_degree, m_knots) + ": ";
    if (m_degree < 1)
        throw Error(what + "the degree must be at least 1");
    if (m_degree > 8)
        throw Error(what + "degrees above 8 are not supported");
    const int m = static_cast<int>(m_knots.size());
    if (m < 2 * (m_degree + 1))
        throw Error(what + "needs at least " + std::to_string(2 * (m_degree + 1)) +
                    " knots for degree " + std::to_string(m_degree) + ", got " + std::to_string(m));
    for (int i = 0; i < m; ++i) {
        if (!std::isfinite(m_knots[i]))
            throw Error(what + "knot " + std::to_string(i) + " is not finite");
        if (i > 0 && m_knots[i] < m_knots[i - 1])
            throw Error(what + "knot " + std::to_string(i) + " decreases");
    }
    if (!(getDomainEnd() > getDomainStart()))
        throw Error(what + "the domain is empty");
    // Interior knots repeated more than p times would make the basis discontinuous.
    for (int i = m_degree + 1; i < getNumBasis();) {
        int j = i;
        while (j + 1 < getNumBasis() && m_knots[j + 1] == m_knots[i])
            ++j;
        if (j - i + 1 > m_degree)
            throw Error(what + "interior knot " + std::to_string(m_knots[i]) + " is repeated " +
                        std::to_string(j - i + 1) + " times (at most the degree is allowed)");
        i = j + 1;
    }
}

KnotVector KnotVector::openUniform(int degree, int numElements, double start, double end) {
    if (numElements < 1)
        throw Error("KnotVector::openUniform: numElements must be at least 1");
    if (!(end > start))
        throw Error("KnotVector::openUniform: end must be greater than start");
    std::vector<double> knots;
    knots.reserve(numElements + 2 * degree + 1);
    for (int i = 0; i < degree; ++i)
        knots.push_back(start);
    for (int e = 0; e <= numElements; ++e)
        knots.push_back(e == numElements ? end : start + (end - start) * e / numElements);
    for (int i = 0; i < degree; ++i)
        knots.push_back(end);
    return KnotVector(degree, std::move(knots));
}

KnotVector KnotVector::uniform(int degree, int numBasis) {
    if (numBasis < degree + 1)
        throw Error("KnotVector::uniform: numBasis must be at least degree + 1");
    const int m = numBasis + degree + 1;
    // Knots are chosen so that the domain [t_p, t_n] is [0, 1].
    const double h = 1.0 / (numBasis - degree);
    std::vector<double> knots(m);
    for (int i = 0; i < m; ++i)
        knots[i] = (i - degree) * h;
    return KnotVector(degree, std::move(knots));
}

bool KnotVector::isOpen() const {
    const int m = size();
    for (int i = 1; i <= m_degree; ++i)
        if (m_knots[i] != m_knots[0] || m_knots[m - 1 - i] != m_knots[m - 1])
            return false;
    return true;
}

int KnotVector::findSpan(double u) const {
    const int n = getNumBasis();
    if (u >= m_knots[n]) {
        int span = n - 1;
        while (span > m_degree && m_knots[span] == m_knots[span + 1])
            --span;
        return span;
    }
    if (u <= m_knots[m_degree]) {
        int span = m_degree;
        while (span < n - 1 && m_knots[span] == m_knots[span + 1])
            ++span;
        return span;
    }
    // upper_bound finds the first knot > u; the span starts one before it.
    const auto it = std::upper_bound(m_knots.begin() + m_degree, m_knots.begin() + n + 1, u);
    return static_cast<int>(it - m_knots.begin()) - 1;
}

std::vector<double> KnotVector::getBreakpoints() const {
    std::vector<double> points;
    for (int i = m_degree; i <= getNumBasis(); ++i)
        if (points.empty() || m_knots[i] > points.back())
            points.push_back(m_knots[i]);
    return points;
}

int KnotVector::getMultiplicity(double u) const {
    return static_cast<int>(std::count(m_knots.begin(), m_knots.end(), u));
}

std::vector<double> KnotVector::getGrevilleAbscissae() const {
    std::vector<double> g(getNumBasis());
    for (int i = 0; i < getNumBasis(); ++i) {
        double sum = 0;
        for (int k = 1; k <= m_degree; ++k)
            sum += m_knots[i + k];
        g[i] = sum / m_degree;
    }
    return g;
}

std::string KnotVector::toString() const {
    return describe(m_degree, m_knots);
}

}  // namespace shellmuscle
