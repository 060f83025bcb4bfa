#pragma once
/// @file
/// A field over a surface's parameter square, given by an image or a function: how muscle
/// parameters (tendon ratio, fibre direction, activation scale, thickness, maximum stress) vary
/// over the surface.

#include <shellmuscle/fields/Image.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace shellmuscle {

/// A vector-valued field of 1–4 channels over normalised parameters (s, t) in [0, 1]^2, where s
/// runs along the surface's u direction and t along v (each rescaled from the knot domain).
///
/// Orientation of image textures: s along the image x axis (left to right), t along the image y
/// axis (top row to bottom row), i.e. pixel (0, 0) is at s = t = 0. Pixel centres sit at
/// ((x + 0.5)/width, (y + 0.5)/height); values between them are bilinearly interpolated and
/// clamped to the edge pixels outside. Channel values of images are in [0, 1].
class Texture {
public:
    using Function = std::function<void(double s, double t, double* values)>;

    /// @throws shellmuscle::Error if the image is empty or has an unsupported channel count
    static Texture fromImage(Image image, const std::string& name);
    /// Reads a PNG file. @throws shellmuscle::Error naming the file if it cannot be read
    static Texture fromPngFile(const std::string& path);
    /// `function` fills numChannels values at (s, t); it must be thread-safe.
    static Texture fromFunction(int numChannels, Function function, const std::string& name);
    /// The same values everywhere.
    static Texture constant(const std::vector<double>& values,
                            const std::string& name = "constant");

    int getNumChannels() const { return m_channels; }
    const std::string& getName() const { return m_name; }
    bool isImage() const { return m_image != nullptr; }
    /// Size in pixels of an image texture; 0 for function and constant textures.
    int getImageWidth() const { return m_image ? m_image->width : 0; }
    int getImageHeight() const { return m_image ? m_image->height : 0; }

    /// Samples all channels at (s, t) into values[0 .. getNumChannels()-1]; s, t are clamped to
    /// [0, 1]. Allocation-free.
    void sample(double s, double t, double* values) const;
    /// Channel 0 at (s, t).
    double sampleScalar(double s, double t) const;

    /// @throws shellmuscle::Error saying which field needs how many channels
    void requireChannels(int numChannels, const std::string& fieldName) const;
    /// For image textures: requires at least minWidth x minHeight pixels.
    /// @throws shellmuscle::Error naming the texture and its size
    void requireMinimumSize(int minWidth, int minHeight, const std::string& fieldName) const;

private:
    Texture() = default;
    std::string m_name;
    int m_channels = 0;
    std::shared_ptr<const Image> m_image;
    Function m_function;
    std::vector<double> m_constant;
};

}  // namespace shellmuscle
