#include <shellmuscle/Error.h>
#include <shellmuscle/controllers/study/StudyStatistics.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace shellmuscle {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireSameLength(size_t a, size_t b, const char* what) {
    if (a != b)
        throw Error(std::string(what) + ": series of different lengths (" + std::to_string(a) +
                    " and " + std::to_string(b) + ")");
}

// Ranks 1..n, tied values sharing their mean rank.
std::vector<double> calcRanks(const std::vector<double>& x) {
    std::vector<size_t> order(x.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
    std::vector<double> rank(x.size());
    for (size_t i = 0; i < order.size();) {
        size_t j = i;
        while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]])
            ++j;
        const double mean = 0.5 * static_cast<double>(i + j) + 1;
        for (size_t k = i; k <= j; ++k)
            rank[order[k]] = mean;
        i = j + 1;
    }
    return rank;
}

}  // namespace

MeanSdMax calcMeanSdMax(const std::vector<double>& values) {
    MeanSdMax out;
    out.count = static_cast<int>(values.size());
    if (values.empty()) {
        out.mean = out.sd = out.max = kNaN;
        return out;
    }
    double sum = 0;
    out.max = -std::numeric_limits<double>::infinity();
    for (double v : values) {
        sum += v;
        out.max = std::max(out.max, v);
    }
    out.mean = sum / values.size();
    double squares = 0;
    for (double v : values)
        squares += (v - out.mean) * (v - out.mean);
    out.sd = values.size() > 1 ? std::sqrt(squares / (values.size() - 1)) : 0;
    return out;
}

double calcSpearmanCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
    requireSameLength(x.size(), y.size(), "Spearman correlation");
    if (x.size() < 2)
        return kNaN;
    const std::vector<double> rx = calcRanks(x), ry = calcRanks(y);
    const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / rx.size();
    const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / ry.size();
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t i = 0; i < rx.size(); ++i) {
        sxy += (rx[i] - mx) * (ry[i] - my);
        sxx += (rx[i] - mx) * (rx[i] - mx);
        syy += (ry[i] - my) * (ry[i] - my);
    }
    if (sxx == 0 || syy == 0)
        return kNaN;
    return sxy / std::sqrt(sxx * syy);
}

double calcCoactivationShare(const std::vector<double>& signal,
                             const std::vector<double>& reference, double threshold) {
    requireSameLength(signal.size(), reference.size(), "co-activation share");
    int active = 0, both = 0;
    for (size_t i = 0; i < signal.size(); ++i)
        if (reference[i] >= threshold) {
            ++active;
            if (signal[i] >= threshold)
                ++both;
        }
    return active == 0 ? kNaN : 100.0 * both / active;
}

}  // namespace shellmuscle
