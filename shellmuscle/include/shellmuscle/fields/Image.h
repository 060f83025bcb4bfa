#pragma once
/// @file
/// A floating-point raster image read from (or written to) PNG with libpng, the storage of image
/// textures.

#include <string>
#include <vector>

namespace shellmuscle {

/// Pixels as floats in [0, 1]; pixel (x, y) with x to the right and y down from the top-left
/// corner, channel c at data[(y * width + x) * channels + c]. 1 channel = gray, 2 = gray+alpha,
/// 3 = RGB, 4 = RGBA. 8- and 16-bit PNG files are read without colour or gamma conversion of the
/// stored values.
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> data;

    float at(int x, int y, int c) const {
        return data[(static_cast<size_t>(y) * width + x) * channels + c];
    }
    float& at(int x, int y, int c) {
        return data[(static_cast<size_t>(y) * width + x) * channels + c];
    }

    /// The most samples (width x height x channels) readPng() accepts: 2^26, e.g. 8192 x 8192
    /// gray or 4096 x 4096 RGBA (256 MB as floats), far more than a muscle's texture needs.
    static constexpr long long kMaxSamples = 1LL << 26;

    /// @throws shellmuscle::Error naming the file if it is missing, not a PNG, corrupt, or larger
    /// than kMaxSamples
    static Image readPng(const std::string& path);
    /// Writes 8-bit (bits = 8) or 16-bit PNG; values are clamped to [0, 1].
    /// @throws shellmuscle::Error if the file cannot be written or the image is empty
    void writePng(const std::string& path, int bits = 8) const;
};

}  // namespace shellmuscle
