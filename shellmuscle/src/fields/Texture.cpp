#include <shellmuscle/Error.h>
#include <shellmuscle/fields/Texture.h>

#include <algorithm>
#include <cmath>

namespace shellmuscle {

Texture Texture::fromImage(Image image, const std::string& name) {
    if (image.width < 1 || image.height < 1)
        throw Error("Texture '" + name + "': the image is empty");
    if (image.channels < 1 || image.channels > 4)
        throw Error("Texture '" + name + "': images need 1 to 4 channels, got " +
                    std::to_string(image.channels));
    if (image.data.size() != static_cast<size_t>(image.width) * image.height * image.channels)
        throw Error("Texture '" + name + "': pixel data does not match " +
                    std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
                    std::to_string(image.channels));
    Texture texture;
    texture.m_name = name;
    texture.m_channels = image.channels;
    texture.m_image = std::make_shared<const Image>(std::move(image));
    return texture;
}

Texture Texture::fromPngFile(const std::string& path) {
    return fromImage(Image::readPng(path), path);
}

Texture Texture::fromFunction(int numChannels, Function function, const std::string& name) {
    if (numChannels < 1 || numChannels > 4)
        throw Error("Texture '" + name + "': 1 to 4 channels, got " + std::to_string(numChannels));
    if (!function)
        throw Error("Texture '" + name + "': the function is empty");
    Texture texture;
    texture.m_name = name;
    texture.m_channels = numChannels;
    texture.m_function = std::move(function);
    return texture;
}

Texture Texture::constant(const std::vector<double>& values, const std::string& name) {
    if (values.empty() || values.size() > 4)
        throw Error("Texture '" + name + "': 1 to 4 constant values, got " +
                    std::to_string(values.size()));
    for (double v : values)
        if (!std::isfinite(v))
            throw Error("Texture '" + name + "': constant value is not finite");
    Texture texture;
    texture.m_name = name;
    texture.m_channels = static_cast<int>(values.size());
    texture.m_constant = values;
    return texture;
}

void Texture::sample(double s, double t, double* values) const {
    s = std::clamp(s, 0.0, 1.0);
    t = std::clamp(t, 0.0, 1.0);
    if (m_image) {
        const Image& im = *m_image;
        // Continuous pixel coordinates with pixel centres at integers.
        const double x = std::clamp(s * im.width - 0.5, 0.0, im.width - 1.0);
        const double y = std::clamp(t * im.height - 0.5, 0.0, im.height - 1.0);
        const int x0 = std::min(static_cast<int>(x), im.width - 1);
        const int y0 = std::min(static_cast<int>(y), im.height - 1);
        const int x1 = std::min(x0 + 1, im.width - 1);
        const int y1 = std::min(y0 + 1, im.height - 1);
        const double fx = x - x0, fy = y - y0;
        for (int c = 0; c < m_channels; ++c) {
            const double top = (1 - fx) * im.at(x0, y0, c) + fx * im.at(x1, y0, c);
            const double bottom = (1 - fx) * im.at(x0, y1, c) + fx * im.at(x1, y1, c);
            values[c] = (1 - fy) * top + fy * bottom;
        }
    } else if (m_function) {
        m_function(s, t, values);
    } else {
        for (int c = 0; c < m_channels; ++c)
            values[c] = m_constant[c];
    }
}

double Texture::sampleScalar(double s, double t) const {
    double values[4];
    sample(s, t, values);
    return values[0];
}

void Texture::requireChannels(int numChannels, const std::string& fieldName) const {
    if (m_channels != numChannels)
        throw Error("Texture '" + m_name + "' for " + fieldName + " has " +
                    std::to_string(m_channels) + " channel(s); " + fieldName + " needs " +
                    std::to_string(numChannels));
}

void Texture::requireMinimumSize(int minWidth, int minHeight, const std::string& fieldName) const {
    if (m_image && (m_image->width < minWidth || m_image->height < minHeight))
        throw Error("Texture '" + m_name + "' for " + fieldName + " is " +
                    std::to_string(m_image->width) + "x" + std::to_string(m_image->height) +
                    " pixels; at least " + std::to_string(minWidth) + "x" +
                    std::to_string(minHeight) + " are needed");
}

}  // namespace shellmuscle
