#pragma once
/// Image messages (ROS 1 or ROS 2 sensor_msgs Image and CompressedImage) decoded as the pipeline
/// takes them: mono8 for one-channel encodings, bgr8 for colour; 16-bit and float mono images
/// scaled to 8 bits from their min..max, as cv_bridge's visualisation does. Free of ROS.
#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

namespace dynobs {

/// The fields of a sensor_msgs Image; `data` is borrowed.
struct RawImageView {
    std::string encoding;  ///< sensor_msgs/image_encodings name: "mono8", "rgb8", ...
    std::uint32_t width{0}, height{0};  ///< [px]
    std::uint32_t step{0};              ///< bytes per row
    bool is_bigendian{false};
    const std::uint8_t* data{nullptr};
    std::size_t size{0};  ///< bytes at data
};

/// True for the encodings DecodeRawImage knows: mono8, bgr8, rgb8, bgra8, rgba8, mono16, 16UC1,
/// 32FC1.
bool IsDecodableEncoding(const std::string& encoding);

/// The image as the pipeline takes it (a copy). InputError "topic: ..." for a zero size, an
/// encoding IsDecodableEncoding does not know, or fewer bytes than step * height.
cv::Mat DecodeRawImage(const RawImageView& image, const std::string& topic);

/// A CompressedImage (PNG, JPEG: whatever cv::imdecode reads) as DecodeRawImage gives it;
/// InputError "topic: ..." for empty or undecodable bytes (naming `format`).
cv::Mat DecodeCompressedImage(const std::uint8_t* data, std::size_t size,
                              const std::string& format, const std::string& topic);

}  // namespace dynobs
