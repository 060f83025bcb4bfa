#include <shellmuscle/Error.h>
#include <shellmuscle/fields/Image.h>

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

namespace shellmuscle {

namespace {

struct FileCloser {
    void operator()(FILE* f) const {
        if (f)
            std::fclose(f);
    }
};
using FilePtr = std::unique_ptr<FILE, FileCloser>;

// libpng reports errors through longjmp; we turn them into messages and rethrow in C++ scope.
[[noreturn]] void pngError(png_structp png, png_const_charp message) {
    auto* text = static_cast<std::string*>(png_get_error_ptr(png));
    *text = message ? message : "unknown libpng error";
    png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

}  // namespace

Image Image::readPng(const std::string& path) {
    FilePtr file(std::fopen(path.c_str(), "rb"));
    if (!file)
        throw Error("Cannot open image '" + path + "': no such file or not readable");
    unsigned char signature[8] = {};
    if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
        throw Error("Image '" + path + "' is not a PNG file");

    std::string message;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, pngError, pngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw Error("Cannot read image '" + path + "': out of memory");
    }
    Image image;
    std::vector<unsigned char> buffer;
    std::vector<png_bytep> rows;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw Error("Image '" + path + "' is corrupt: " + message);
    }
    png_init_io(png, file.get());
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    const png_uint_32 width = png_get_image_width(png, info);
    const png_uint_32 height = png_get_image_height(png, info);
    const int colorType = png_get_color_type(png, info);
    int bitDepth = png_get_bit_depth(png, info);
    // Expand palettes and low bit depths to 8-bit gray/RGB(A); keep 16-bit samples as they are.
    if (colorType == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(png);
    if (bitDepth == 16)
        png_set_swap(png);  // little-endian 16-bit samples in memory
    png_read_update_info(png, info);
    bitDepth = png_get_bit_depth(png, info);
    const int channels = png_get_channels(png, info);
    const size_t rowBytes = png_get_rowbytes(png, info);
    // a header's size is checked before the memory for it is taken: a few bytes can claim 1e12
    // pixels
    if (static_cast<double>(width) * height * channels > static_cast<double>(kMaxSamples)) {
        message = std::to_string(width) + " x " + std::to_string(height) + " pixels of " +
                  std::to_string(channels) + " channels are more than the " +
                  std::to_string(kMaxSamples) + " samples an image may have";
        png_longjmp(png, 1);
    }
    buffer.resize(rowBytes * height);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y)
        rows[y] = buffer.data() + y * rowBytes;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);

    if (width == 0 || height == 0)
        throw Error("Image '" + path + "' is empty");
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    image.channels = channels;
    image.data.resize(static_cast<size_t>(width) * height * channels);
    for (png_uint_32 y = 0; y < height; ++y) {
        for (size_t i = 0; i < static_cast<size_t>(width) * channels; ++i) {
            float value;
            if (bitDepth == 16) {
                const unsigned char* p = rows[y] + 2 * i;
                value = static_cast<float>(p[0] | (p[1] << 8)) / 65535.0f;
            } else {
                value = static_cast<float>(rows[y][i]) / 255.0f;
            }
            image.data[y * static_cast<size_t>(width) * channels + i] = value;
        }
    }
    return image;
}

void Image::writePng(const std::string& path, int bits) const {
    if (width <= 0 || height <= 0 || channels < 1 || channels > 4 ||
        data.size() != static_cast<size_t>(width) * height * channels)
        throw Error("Cannot write image '" + path + "': the image is empty or inconsistent");
    if (bits != 8 && bits != 16)
        throw Error("Cannot write image '" + path + "': bits must be 8 or 16");
    FilePtr file(std::fopen(path.c_str(), "wb"));
    if (!file)
        throw Error("Cannot write image '" + path + "': cannot open the file for writing");
    std::string message;
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, pngError, pngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_write_struct(&png, &info);
        throw Error("Cannot write image '" + path + "': out of memory");
    }
    const int bytesPerSample = bits / 8;
    std::vector<unsigned char> buffer(static_cast<size_t>(width) * height * channels *
                                      bytesPerSample);
    for (size_t i = 0; i < data.size(); ++i) {
        const double v = std::clamp(static_cast<double>(data[i]), 0.0, 1.0);
        if (bits == 8) {
            buffer[i] = static_cast<unsigned char>(std::lround(v * 255.0));
        } else {
            const long s = std::lround(v * 65535.0);
            buffer[2 * i] = static_cast<unsigned char>(s >> 8);  // PNG is big-endian
            buffer[2 * i + 1] = static_cast<unsigned char>(s & 0xff);
        }
    }
    std::vector<png_bytep> rows(height);
    for (int y = 0; y < height; ++y)
        rows[y] = buffer.data() + static_cast<size_t>(y) * width * channels * bytesPerSample;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw Error("Cannot write image '" + path + "': " + message);
    }
    static const int kColorTypes[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                      PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    png_init_io(png, file.get());
    png_set_IHDR(png, info, width, height, bits, kColorTypes[channels - 1], PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
}

}  // namespace shellmuscle
