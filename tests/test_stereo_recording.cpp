/// The ROS-free pieces of reading a ROS recording (ROS 1 bag and ROS 2 MCAP alike): the options
/// and their checks, the camera_info topic convention, stamps as seconds, the camera of two
/// camera_info (CameraFromArrays) and the image decoding by encoding (DecodeRawImage,
/// DecodeCompressedImage).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "dynobs/io/errors.hpp"
#include "input_error.hpp"
#include "dynobs/io/image_decode.hpp"
#include "dynobs/io/stereo_camera_model.hpp"
#include "dynobs/io/stereo_recording.hpp"

namespace dynobs {
namespace {

using test::InputErrorOf;


CameraInfoArrays Info(bool right) {
    CameraInfoArrays a;
    a.width = 320;
    a.height = 240;
    a.distortion_model = "plumb_bob";
    a.D.assign(5, 0.0);
    a.K = {300, 0, 160, 0, 300, 120, 0, 0, 1};
    a.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    a.P = {300, 0, 160, right ? -300 * 0.12 : 0.0, 0, 300, 120, 0, 0, 0, 1, 0};
    return a;
}

TEST(StereoRecording, InfoTopicFollowsImageTransport) {
    EXPECT_EQ(InfoTopicOf("/stereo/left/image_rect"), "/stereo/left/camera_info");
    EXPECT_EQ(InfoTopicOf("/x/image_rect/compressed"), "/x/camera_info");
    EXPECT_EQ(InfoTopicOf("image"), "camera_info");
}

TEST(StereoRecording, ValidateNamesTheBadField) {
    RecordingOptions o;
    EXPECT_EQ(Validate(o), "");
    o.max_stereo_dt_s = 2.0;
    EXPECT_NE(Validate(o).find("max_stereo_dt_s"), std::string::npos);
    o = {};
    o.pose_tolerance_s = -1.0;
    EXPECT_NE(Validate(o).find("pose_tolerance_s"), std::string::npos);
}

TEST(StereoRecording, StampSecondsIsTheDoubleOfTheStampsDecimalText) {
    EXPECT_EQ(StampSeconds(10, 100000000), 10.1);
    EXPECT_EQ(StampSeconds(1700000000, 50000000), 1700000000.05);
    EXPECT_EQ(StampText(3, 5), "3.000000005");
}

TEST(StereoRecording, CameraOfRectifiedInfoHasTheBaselineOfTheRightP) {
    const StereoCameraModel m = CameraFromArrays(Info(false), Info(true), false, "cams");
    EXPECT_EQ(m.camera.fx, 300.0);
    EXPECT_EQ(m.camera.cx, 160.0);
    EXPECT_EQ(m.camera.width, 320);
    EXPECT_NEAR(m.camera.baseline_m, 0.12, 1e-15);
    EXPECT_FALSE(m.maps);
    const StereoCameraModel raw = CameraFromArrays(Info(false), Info(true), true, "cams");
    ASSERT_TRUE(raw.maps);
    EXPECT_EQ(raw.maps->left1.size(), cv::Size(320, 240));
}

TEST(StereoRecording, BadCameraInfoNamesTheField) {
    EXPECT_NE(InputErrorOf([] { CameraFromArrays(Info(false), Info(false), false, "cams"); })
                  .find("cams: field 'P'"),
              std::string::npos);
    CameraInfoArrays small = Info(true);
    small.width = 100;
    EXPECT_NE(InputErrorOf([&] { CameraFromArrays(Info(false), small, false, "cams"); })
                  .find("field 'width'"),
              std::string::npos);
    CameraInfoArrays fisheye = Info(false);
    fisheye.distortion_model = "equidistant";
    EXPECT_NE(InputErrorOf([&] { CameraFromArrays(fisheye, Info(true), true, "cams"); })
                  .find("distortion_model"),
              std::string::npos);
}

TEST(StereoRecording, RawImagesOfEachEncodingBecomeGreyOrBgr) {
    const std::vector<std::uint8_t> rgb{10, 20, 30, 40, 50, 60};
    const cv::Mat bgr = DecodeRawImage({"rgb8", 2, 1, 6, false, rgb.data(), rgb.size()}, "t");
    ASSERT_EQ(bgr.type(), CV_8UC3);
    EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));
    // mono16, big endian: 0x0100 = 256 and 0x0200 = 512 scale to 0 and 255.
    const std::vector<std::uint8_t> deep{1, 0, 2, 0};
    const cv::Mat grey = DecodeRawImage({"mono16", 2, 1, 4, true, deep.data(), deep.size()}, "t");
    ASSERT_EQ(grey.type(), CV_8UC1);
    EXPECT_EQ(grey.at<std::uint8_t>(0, 0), 0);
    EXPECT_EQ(grey.at<std::uint8_t>(0, 1), 255);
    EXPECT_TRUE(IsDecodableEncoding("mono8"));
    EXPECT_FALSE(IsDecodableEncoding("bayer_rggb8"));
}

TEST(StereoRecording, BrokenImagesAreInputErrorsNamingTheTopic) {
    const std::vector<std::uint8_t> half(40);
    EXPECT_NE(InputErrorOf([&] {
                  DecodeRawImage({"mono8", 10, 8, 10, false, half.data(), half.size()}, "/left");
              }).find("/left: field 'data'"),
              std::string::npos);
    EXPECT_NE(InputErrorOf([&] {
                  DecodeRawImage({"yuv9", 2, 2, 2, false, half.data(), half.size()}, "/left");
              }).find("/left: field 'encoding'"),
              std::string::npos);
    const std::vector<std::uint8_t> junk{1, 2, 3};
    EXPECT_NE(InputErrorOf([&] { DecodeCompressedImage(junk.data(), junk.size(), "png", "/c"); })
                  .find("/c: cannot decode"),
              std::string::npos);
    cv::Mat picture(8, 10, CV_8UC1, cv::Scalar(77));
    std::vector<std::uint8_t> png;
    cv::imencode(".png", picture, png);
    EXPECT_EQ(cv::norm(DecodeCompressedImage(png.data(), png.size(), "png", "/c"), picture,
                       cv::NORM_INF),
              0.0);
}

}  // namespace
}  // namespace dynobs
