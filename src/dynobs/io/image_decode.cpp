#include "dynobs/io/image_decode.hpp"

#include <algorithm>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "dynobs/io/errors.hpp"

namespace dynobs {
namespace {

struct Encoding {
    int type;        ///< the OpenCV type of the pixels as they come
    int conversion;  ///< to mono8 or bgr8; -1: none
};

const std::map<std::string, Encoding>& Encodings() {
    static const std::map<std::string, Encoding> encodings{
        {"mono8", {CV_8UC1, -1}},   {"bgr8", {CV_8UC3, -1}},
        {"rgb8", {CV_8UC3, cv::COLOR_RGB2BGR}}, {"bgra8", {CV_8UC4, cv::COLOR_BGRA2BGR}},
        {"rgba8", {CV_8UC4, cv::COLOR_RGBA2BGR}}, {"mono16", {CV_16UC1, -1}},
        {"16UC1", {CV_16UC1, -1}},  {"32FC1", {CV_32FC1, -1}}};
    return encodings;
}

/// An image that is not 8 bits deep scaled to 8 bits from its min..max.
cv::Mat ScaledTo8Bits(const cv::Mat& image) {
    if (image.depth() == CV_8U) return image;
    cv::Mat out;
    cv::normalize(image, out, 0, 255, cv::NORM_MINMAX, CV_8U);
    return out;
}

}  // namespace

bool IsDecodableEncoding(const std::string& encoding) { return Encodings().count(encoding) > 0; }

cv::Mat DecodeRawImage(const RawImageView& image, const std::string& topic) {
    if (image.width == 0 || image.height == 0)
        throw InputError(topic + ": image of size " + std::to_string(image.width) + "x" +
                         std::to_string(image.height));
    const auto it = Encodings().find(image.encoding);
    if (it == Encodings().end())
        throw InputError(topic + ": field 'encoding': unknown image encoding '" + image.encoding +
                         "'");
    const Encoding& e = it->second;
    const size_t row_bytes = size_t{image.width} * CV_ELEM_SIZE(e.type);
    if (image.step < row_bytes || image.size < size_t{image.step} * image.height)
        throw InputError(topic + ": field 'data': " + std::to_string(image.size) + " bytes for " +
                         std::to_string(image.width) + "x" + std::to_string(image.height) + " " +
                         image.encoding + " with step " + std::to_string(image.step));
    const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width), e.type,
                       const_cast<std::uint8_t*>(image.data), image.step);
    cv::Mat pixels = view.clone();
    if (image.is_bigendian && CV_ELEM_SIZE1(e.type) > 1) {  // the bytes of each value reversed
        const size_t n = CV_ELEM_SIZE1(e.type);
        for (int r = 0; r < pixels.rows; ++r)
            for (std::uint8_t* p = pixels.ptr(r); p < pixels.ptr(r) + row_bytes; p += n)
                std::reverse(p, p + n);
    }
    if (e.conversion >= 0) cv::cvtColor(pixels, pixels, e.conversion);
    return ScaledTo8Bits(pixels);
}

cv::Mat DecodeCompressedImage(const std::uint8_t* data, std::size_t size,
                              const std::string& format, const std::string& topic) {
    if (size == 0) throw InputError(topic + ": empty compressed image");
    cv::Mat decoded;
    try {
        const std::vector<std::uint8_t> bytes(data, data + size);
        decoded = cv::imdecode(bytes, cv::IMREAD_ANYCOLOR);
    } catch (const cv::Exception& e) {
        throw InputError(topic + ": cannot decode the compressed image (" + e.what() + ")");
    }
    if (decoded.empty())
        throw InputError(topic + ": cannot decode the compressed image (format '" + format + "')");
    if (decoded.channels() == 4) cv::cvtColor(decoded, decoded, cv::COLOR_BGRA2BGR);
    return ScaledTo8Bits(decoded);
}

}  // namespace dynobs
