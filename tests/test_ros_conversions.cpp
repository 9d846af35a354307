/// ros/src/dynobs_ros: the conversions between ROS 1 messages and the pipeline's types, and the
/// node's parameters. No roscore: pure functions over messages.
#include <cv_bridge/cv_bridge.h>
#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <opencv2/imgcodecs.hpp>

#include "dynobs/io/errors.hpp"
#include "dynobs_ros/conversions.hpp"
#include "dynobs_ros/node_params.hpp"
#include "dynobs_ros/result_messages.hpp"

namespace dynobs::ros1 {
namespace {

PinholeCamera Camera() {
    PinholeCamera c;
    c.fx = c.fy = 300.0;
    c.cx = 160.0;
    c.cy = 120.0;
    c.width = 320;
    c.height = 240;
    c.baseline_m = 0.12;
    return c;
}

template <typename F>
std::string ErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(RosConversions, CameraInfoRoundTripGivesTheRectifiedCameraAndItsBaseline) {
    const PinholeCamera c = Camera();
    const StereoCameraModel m = CameraFromInfo(MakeCameraInfo(c, false), MakeCameraInfo(c, true),
                                               false, "test");
    EXPECT_DOUBLE_EQ(m.camera.fx, c.fx);
    EXPECT_DOUBLE_EQ(m.camera.cy, c.cy);
    EXPECT_EQ(m.camera.width, c.width);
    EXPECT_NEAR(m.camera.baseline_m, c.baseline_m, 1e-12);
    EXPECT_FALSE(m.maps.has_value());
}

TEST(RosConversions, BadCameraInfoNamesTheField) {
    const PinholeCamera c = Camera();
    sensor_msgs::CameraInfo left = MakeCameraInfo(c, false), right = MakeCameraInfo(c, true);
    EXPECT_NE(ErrorOf([&] { CameraFromInfo(left, left, false, "cams"); }).find("'P'"),
              std::string::npos);  // the left info twice: no baseline
    sensor_msgs::CameraInfo zero = left;
    zero.P.fill(0.0);
    EXPECT_NE(ErrorOf([&] { CameraFromInfo(zero, right, false, "cams"); }).find("uncalibrated"),
              std::string::npos);
    sensor_msgs::CameraInfo small = right;
    small.width = 100;
    EXPECT_NE(ErrorOf([&] { CameraFromInfo(left, small, false, "cams"); }).find("'width'"),
              std::string::npos);
    sensor_msgs::CameraInfo fisheye = left;
    fisheye.distortion_model = "equidistant";
    EXPECT_NE(ErrorOf([&] { CameraFromInfo(fisheye, right, true, "cams"); })
                  .find("distortion_model"),
              std::string::npos);
}

TEST(RosConversions, RectifyingWithIdentityRAndZeroDistortionKeepsThePixels) {
    const PinholeCamera c = Camera();
    const StereoCameraModel m = CameraFromInfo(MakeCameraInfo(c, false), MakeCameraInfo(c, true),
                                               true, "test");
    ASSERT_TRUE(m.maps.has_value());
    cv::Mat image(c.height, c.width, CV_8UC1);
    cv::randu(image, 0, 255);
    cv::Mat rectified;
    cv::remap(image, rectified, m.maps->left1, m.maps->left2, cv::INTER_LINEAR);
    const cv::Rect inner(2, 2, c.width - 4, c.height - 4);
    EXPECT_EQ(cv::norm(image(inner), rectified(inner), cv::NORM_INF), 0.0);
    EXPECT_TRUE(m.R_rect_raw.isIdentity(1e-12));
}

TEST(RosConversions, ImagesOfEveryEncodingBecomeGreyOrBgr) {
    cv::Mat grey(8, 10, CV_8UC1, cv::Scalar(77));
    std_msgs::Header h;
    EXPECT_EQ(ImageToMat(*cv_bridge::CvImage(h, "mono8", grey).toImageMsg(), "t").type(), CV_8UC1);
    cv::Mat rgb(8, 10, CV_8UC3, cv::Scalar(10, 20, 30));
    const cv::Mat bgr = ImageToMat(*cv_bridge::CvImage(h, "rgb8", rgb).toImageMsg(), "t");
    ASSERT_EQ(bgr.type(), CV_8UC3);
    EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));  // channels swapped to BGR
    cv::Mat deep(8, 10, CV_16UC1);
    for (int i = 0; i < deep.rows * deep.cols; ++i) deep.at<uint16_t>(i) = static_cast<uint16_t>(1000 + 10 * i);
    const cv::Mat scaled = ImageToMat(*cv_bridge::CvImage(h, "mono16", deep).toImageMsg(), "t");
    ASSERT_EQ(scaled.type(), CV_8UC1);
    double lo = 0, hi = 0;
    cv::minMaxLoc(scaled, &lo, &hi);
    EXPECT_EQ(lo, 0.0);
    EXPECT_EQ(hi, 255.0);  // the 16-bit range spread over 8 bits, not saturated

    sensor_msgs::CompressedImage png;
    png.format = "png";
    cv::imencode(".png", grey, png.data);
    const cv::Mat decoded = ImageToMat(png, "t");
    EXPECT_EQ(cv::norm(decoded, grey, cv::NORM_INF), 0.0);
}

TEST(RosConversions, BrokenImagesAreInputErrorsNamingTheTopic) {
    sensor_msgs::Image msg;
    msg.width = 10;
    msg.height = 8;
    msg.encoding = "mono8";
    msg.step = 10;
    msg.data.resize(40);  // half the bytes
    EXPECT_NE(ErrorOf([&] { ImageToMat(msg, "/left"); }).find("/left: field 'data'"),
              std::string::npos);
    msg.data.resize(80);
    msg.encoding = "no_such_encoding";
    EXPECT_NE(ErrorOf([&] { ImageToMat(msg, "/left"); }).find("encoding"), std::string::npos);
    sensor_msgs::CompressedImage junk;
    junk.data = {1, 2, 3};
    EXPECT_NE(ErrorOf([&] { ImageToMat(junk, "/left/compressed"); }).find("/left/compressed"),
              std::string::npos);
}

TEST(RosConversions, OccupancyFollowsCostmap2dAndUnknownIsMinusOne) {
    EXPECT_EQ(OccupancyValue(0, true), 0);
    EXPECT_EQ(OccupancyValue(1, true), 1);
    EXPECT_EQ(OccupancyValue(252, true), 98);
    EXPECT_EQ(OccupancyValue(253, true), 99);
    EXPECT_EQ(OccupancyValue(254, true), 100);
    EXPECT_EQ(OccupancyValue(0, false), -1);
    GridLayer layer;
    layer.width = 256;
    layer.height = 2;
    layer.resolution_m = 0.1;
    layer.origin_x_m = -3.0;
    layer.origin_y_m = 4.0;
    for (int row = 0; row < 2; ++row)
        for (int c = 0; c < 256; ++c) {
            layer.cost.push_back(static_cast<std::uint8_t>(c));
            layer.observed.push_back(static_cast<std::uint8_t>(row));
        }
    std_msgs::Header header;
    header.frame_id = "world";
    const nav_msgs::OccupancyGrid grid = MakeOccupancyGrid(layer, header);
    EXPECT_EQ(grid.info.width, 256u);
    EXPECT_DOUBLE_EQ(grid.info.origin.position.x, -3.0);
    EXPECT_FLOAT_EQ(grid.info.resolution, 0.1f);
    for (int c = 0; c < 256; ++c) {
        EXPECT_EQ(grid.data[static_cast<size_t>(c)], -1) << c;
        EXPECT_EQ(grid.data[static_cast<size_t>(256 + c)],
                  OccupancyValue(static_cast<std::uint8_t>(c), true))
            << c;
    }
}

FrameResult TwoObjectResult() {
    FrameResult r;
    r.time_s = 2.5;
    r.filtered = {{1.f, 2.f, 0.5f}, {1.1f, 2.f, 1.5f}, {5.f, 0.f, 1.f}};
    r.point_labels = {0, 0, -1};
    TrackedObject person;
    person.track_id = 7;
    person.object_class = ObjectClass::kPerson;
    person.cluster = MakeCluster(r.filtered, {0, 1});
    person.filtered_position = {1.05, 2.0};
    person.velocity = {0.8, -0.1};
    person.covariance = Eigen::Matrix4d::Identity() * 0.01;
    r.objects.push_back(person);
    MovingObject lost;
    lost.track_id = 3;
    lost.position = {4.0, 1.0};
    lost.lost = true;
    r.lost.push_back(lost);
    return r;
}

TEST(RosConversions, TracksCarryClassStateBoxAndTheLostOnes) {
    std_msgs::Header header;
    header.frame_id = "world";
    const dynobs_msgs::TrackedObjectArray msg = MakeTracks(TwoObjectResult(), header);
    ASSERT_EQ(msg.objects.size(), 2u);
    const dynobs_msgs::TrackedObject& p = msg.objects[0];
    EXPECT_EQ(p.id, 7);
    EXPECT_EQ(p.object_class, dynobs_msgs::TrackedObject::PERSON);
    EXPECT_DOUBLE_EQ(p.position.x, 1.05);
    EXPECT_DOUBLE_EQ(p.velocity.x, 0.8);
    EXPECT_DOUBLE_EQ(p.covariance[0], 0.01);
    EXPECT_DOUBLE_EQ(p.covariance[1], 0.0);
    EXPECT_FLOAT_EQ(static_cast<float>(p.box_max.z), 1.5f);
    EXPECT_EQ(p.point_count, 2u);
    EXPECT_FALSE(p.lost);
    EXPECT_EQ(msg.objects[1].id, 3);
    EXPECT_TRUE(msg.objects[1].lost);
    EXPECT_EQ(msg.objects[1].point_count, 0u);
}

TEST(RosConversions, CloudHasAClassPerPointAndUnclusteredPointsAreUncertain) {
    std_msgs::Header header;
    const sensor_msgs::PointCloud2 cloud = MakeClassifiedCloud(TwoObjectResult(), header);
    ASSERT_EQ(cloud.width * cloud.height, 3u);
    // Every field of every point aligned to its size (a reader casts the bytes to the type).
    EXPECT_EQ(cloud.point_step % 4, 0u);
    for (const sensor_msgs::PointField& f : cloud.fields) {
        const uint32_t size = f.datatype == sensor_msgs::PointField::UINT8 ? 1 : 4;
        EXPECT_EQ(f.offset % size, 0u) << f.name;
    }
    EXPECT_EQ(cloud.row_step, cloud.point_step * cloud.width);
    EXPECT_EQ(cloud.data.size(), cloud.row_step * cloud.height);
    sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x");
    sensor_msgs::PointCloud2ConstIterator<uint8_t> cls(cloud, "class");
    sensor_msgs::PointCloud2ConstIterator<int32_t> track(cloud, "track_id");
    EXPECT_FLOAT_EQ(*x, 1.f);
    EXPECT_EQ(*cls, dynobs_msgs::TrackedObject::PERSON);
    EXPECT_EQ(*track, 7);
    cls += 2;
    track += 2;
    EXPECT_EQ(*cls, dynobs_msgs::TrackedObject::UNCERTAIN);
    EXPECT_EQ(*track, -1);
}

TEST(RosConversions, MarkersClearFirstThenBoxLabelArrowOfAMovingObjectAndTheLostTrack) {
    MarkerBuilder builder;
    std_msgs::Header header;
    const visualization_msgs::MarkerArray markers = builder.Build(TwoObjectResult(), header);
    ASSERT_GE(markers.markers.size(), 4u);
    EXPECT_EQ(markers.markers[0].action, visualization_msgs::Marker::DELETEALL);
    int arrows = 0, boxes = 0, lost = 0;
    for (const auto& m : markers.markers) {
        if (m.action != visualization_msgs::Marker::ADD) continue;
        arrows += m.type == visualization_msgs::Marker::ARROW;
        boxes += m.type == visualization_msgs::Marker::CUBE;
        lost += m.ns == "lost" && m.id == 3;
    }
    EXPECT_EQ(boxes, 1);
    EXPECT_EQ(arrows, 1);
    EXPECT_EQ(lost, 1) << "the predicted position of the lost track";
}

TEST(RosNodeParams, ConfigKeysAreNamespacedParametersAndNodeOptionsAreOwnFields) {
    XmlRpc::XmlRpcValue tree;
    tree["world_frame"] = std::string("odom");
    tree["queue_size"] = 3;
    tree["stereo"]["num_disparities"] = 64;
    tree["filter"]["max_depth_m"] = 6;  // an int for a double key
    tree["motion"]["kalman"]["process_noise"] = 1.5;
    const NodeParams p = ParamsFromTree(tree, "/dynobs");
    EXPECT_EQ(p.options.world_frame, "odom");
    EXPECT_EQ(p.options.queue_size, 3);
    EXPECT_EQ(p.config.stereo.num_disparities, 64);
    EXPECT_DOUBLE_EQ(p.config.filter.max_depth_m, 6.0);
    EXPECT_DOUBLE_EQ(p.config.motion.kalman.process_noise, 1.5);
    EXPECT_EQ(ParamsFromTree(XmlRpc::XmlRpcValue(), "/dynobs").config.stereo.num_disparities,
              PipelineConfig{}.stereo.num_disparities);
}

TEST(RosNodeParams, TheNodesGridRollsUnlessTheParameterSaysOtherwise) {
    EXPECT_EQ(ParamsFromTree(XmlRpc::XmlRpcValue(), "/dynobs").config.cost_grid.rolling, "on");
    XmlRpc::XmlRpcValue fixed;
    fixed["cost_grid"]["rolling"] = std::string("off");
    EXPECT_EQ(ParamsFromTree(fixed, "/dynobs").config.cost_grid.rolling, "off");
}

TEST(RosNodeParams, BadParametersStopTheNodeWithTheKeysMessage) {
    const auto error = [](XmlRpc::XmlRpcValue tree) {
        return ErrorOf([&] { ParamsFromTree(tree, "/dynobs"); });
    };
    XmlRpc::XmlRpcValue typo;
    typo["stereo"]["num_disparitiez"] = 64;
    EXPECT_NE(error(typo).find("did you mean 'stereo.num_disparities'"), std::string::npos)
        << error(typo);
    XmlRpc::XmlRpcValue bad;
    bad["stereo"]["num_disparities"] = -3;
    EXPECT_NE(error(bad).find("stereo.num_disparities"), std::string::npos) << error(bad);
    EXPECT_EQ(error(bad).find("/dynobs:1"), std::string::npos) << "no line of YAML never seen";
    XmlRpc::XmlRpcValue type;
    type["tf_timeout_s"] = std::string("soon");
    EXPECT_NE(error(type).find("~tf_timeout_s: expects a number"), std::string::npos);
    XmlRpc::XmlRpcValue range;
    range["queue_size"] = 0;
    EXPECT_NE(error(range).find("~queue_size"), std::string::npos);
    XmlRpc::XmlRpcValue nan;
    nan["filter"]["max_depth_m"] = std::nan("");
    EXPECT_NE(error(nan).find("finite"), std::string::npos);
}

}  // namespace
}  // namespace dynobs::ros1
