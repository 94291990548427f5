// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/pfm.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace quadrobot::vision {
namespace {

// Larger dimensions than this are certainly a corrupt header, not an image (the biggest
// Middlebury full-size scenes are about 3000 x 2000).
constexpr int kMaxPfmDimension = 1 << 16;

[[noreturn]] void fail(const std::filesystem::path &file, const std::string &what) {
    throw std::runtime_error(file.string() + ": " + what);
}

std::string readToken(std::istream &in) {
    std::string token;
    in >> token;
    return token;
}

} // namespace

cv::Mat readPfm(const std::filesystem::path &file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        fail(file, "cannot open PFM file");
    const std::string magic = readToken(in);
    int channels = 0;
    if (magic == "Pf")
        channels = 1;
    else if (magic == "PF")
        channels = 3;
    else
        fail(file, "not a PFM file (magic '" + magic.substr(0, 8) + "', expected Pf or PF)");

    const std::string widthText = readToken(in);
    const std::string heightText = readToken(in);
    const std::string scaleText = readToken(in);
    int width = 0;
    int height = 0;
    double scale = 0.0;
    try {
        std::size_t used = 0;
        width = std::stoi(widthText, &used);
        if (used != widthText.size())
            throw std::invalid_argument("width");
        height = std::stoi(heightText, &used);
        if (used != heightText.size())
            throw std::invalid_argument("height");
        scale = std::stod(scaleText, &used);
        if (used != scaleText.size())
            throw std::invalid_argument("scale");
    } catch (const std::exception &) {
        fail(file, "malformed PFM header '" + widthText + " " + heightText + " " + scaleText + "'");
    }
    if (width <= 0 || height <= 0 || width > kMaxPfmDimension || height > kMaxPfmDimension)
        fail(file, "implausible PFM size " + widthText + "x" + heightText);
    if (!std::isfinite(scale) || scale == 0.0)
        fail(file, "PFM scale must be a non-zero number (its sign gives the byte order), got " +
                       scaleText);
    // Exactly one whitespace byte separates the header from the binary body.
    if (!std::isspace(in.get()))
        fail(file, "PFM header not followed by whitespace");

    const bool fileLittle = scale < 0.0;
    const bool hostLittle = std::endian::native == std::endian::little;
    const std::size_t rowBytes = static_cast<std::size_t>(width) * channels * sizeof(float);
    // A header may promise more than the file holds: refuse before allocating the image (a
    // 4.6 GB allocation for a few-byte file was found by the pfm fuzzer).
    const std::streampos bodyStart = in.tellg();
    in.seekg(0, std::ios::end);
    const std::streamoff available = in.tellg() - bodyStart;
    in.seekg(bodyStart);
    if (bodyStart < 0 || available < 0 ||
        static_cast<std::size_t>(available) < rowBytes * static_cast<std::size_t>(height))
        fail(file, "PFM body truncated: expected " + std::to_string(rowBytes * height) +
                       " bytes of float data, the file has " +
                       std::to_string(std::max<std::streamoff>(available, 0)));
    cv::Mat image(height, width, CV_32FC(channels));
    for (int row = height - 1; row >= 0; --row) { // PFM rows run bottom-to-top
        in.read(reinterpret_cast<char *>(image.ptr(row)), static_cast<std::streamsize>(rowBytes));
        if (static_cast<std::size_t>(in.gcount()) != rowBytes)
            fail(file, "PFM body truncated: expected " + std::to_string(rowBytes * height) +
                           " bytes of float data");
        if (fileLittle != hostLittle) {
            auto *words = reinterpret_cast<std::uint32_t *>(image.ptr(row));
            for (std::size_t i = 0; i < rowBytes / 4; ++i)
                words[i] = __builtin_bswap32(words[i]);
        }
    }
    return image;
}

void writePfm(const std::filesystem::path &file, const cv::Mat &image, bool littleEndian) {
    if (image.empty() || (image.type() != CV_32FC1 && image.type() != CV_32FC3))
        fail(file, "writePfm needs a non-empty CV_32FC1 or CV_32FC3 image");
    std::ofstream out(file, std::ios::binary);
    if (!out)
        fail(file, "cannot create PFM file");
    out << (image.channels() == 1 ? "Pf" : "PF") << '\n'
        << image.cols << ' ' << image.rows << '\n'
        << (littleEndian ? "-1" : "1") << '\n';
    const bool hostLittle = std::endian::native == std::endian::little;
    const std::size_t count = static_cast<std::size_t>(image.cols) * image.channels();
    std::vector<std::uint32_t> row(count);
    for (int y = image.rows - 1; y >= 0; --y) {
        std::memcpy(row.data(), image.ptr(y), count * 4);
        if (littleEndian != hostLittle)
            for (auto &word : row)
                word = __builtin_bswap32(word);
        out.write(reinterpret_cast<const char *>(row.data()),
                  static_cast<std::streamsize>(count * 4));
    }
    if (!out)
        fail(file, "failed writing PFM file");
}

} // namespace quadrobot::vision
