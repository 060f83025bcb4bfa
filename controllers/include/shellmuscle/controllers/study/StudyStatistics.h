#pragma once
/// @file
/// The statistics of the scenario studies' tables: mean +/- SD (max), Spearman's rank
/// correlation, the share of time two signals are active together.

#include <vector>

namespace shellmuscle {

/// Mean, sample standard deviation (n - 1; 0 for one value) and maximum of a series; NaN for
/// an empty one.
struct MeanSdMax {
    double mean = 0, sd = 0, max = 0;
    int count = 0;
};
MeanSdMax calcMeanSdMax(const std::vector<double>& values);

/// Spearman's rho of two series of the same length (the Pearson correlation of their ranks, tied
/// values getting their mean rank); NaN when either series is constant or shorter than 2, as in
/// the dissertation's tables (a muscle that never activates has no correlation).
/// @throws shellmuscle::Error for series of different lengths
double calcSpearmanCorrelation(const std::vector<double>& x, const std::vector<double>& y);

/// Share (%) of the samples at which `reference` is active (>= threshold) during which `signal`
/// is active too: 100 |{signal >= th and reference >= th}| / |{reference >= th}|, NaN when the
/// reference is never active (Table 5.7 of the dissertation: a muscle active at the same time as
/// the intact subscapularis was, threshold 1 %).
/// @throws shellmuscle::Error for series of different lengths
double calcCoactivationShare(const std::vector<double>& signal,
                             const std::vector<double>& reference, double threshold = 0.01);

}  // namespace shellmuscle
