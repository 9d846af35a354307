/// src/dynobs/messages: what the ROS 1 and ROS 2 front ends publish of a frame's results, free
/// of ROS: the occupancy values, the tracks, the classified cloud's point layout, the markers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "dynobs/messages/result_content.hpp"
#include "dynobs/messages/result_markers.hpp"
#include "dynobs/messages/stereo_content.hpp"
#include "result_fixtures.hpp"

namespace dynobs {
namespace {

/// The fixture's frame with a covariance that tells rows from columns.
FrameResult TwoObjectResult() {
    FrameResult r = test::TwoObjectResult();
    r.objects[0].covariance(0, 1) = 0.002;
    return r;
}

TEST(ResultContent, OccupancyValuesAreOccupancyValueOfEveryCostAndUnknownIsMinusOne) {
    GridLayer layer;
    layer.width = 256;
    layer.height = 2;
    for (int row = 0; row < 2; ++row)
        for (int c = 0; c < 256; ++c) {
            layer.cost.push_back(static_cast<std::uint8_t>(c));
            layer.observed.push_back(static_cast<std::uint8_t>(row));
        }
    const std::vector<std::int8_t> values = OccupancyValues(layer);
    ASSERT_EQ(values.size(), 512u);
    for (int c = 0; c < 256; ++c) {
        EXPECT_EQ(values[static_cast<size_t>(c)], -1) << c;
        EXPECT_EQ(values[static_cast<size_t>(256 + c)],
                  OccupancyValue(static_cast<std::uint8_t>(c), true))
            << c;
    }
    EXPECT_EQ(OccupancyValue(0, true), 0);
    EXPECT_EQ(OccupancyValue(252, true), 98);
    EXPECT_EQ(OccupancyValue(253, true), 99);
    EXPECT_EQ(OccupancyValue(254, true), 100);
    layer.observed.clear();  // a layer built by hand: every cell observed
    EXPECT_EQ(OccupancyValues(layer)[0], 0);
}

TEST(ResultContent, TrackRecordsAreTheObjectsThenTheLostTracksAtTheirPrediction) {
    const std::vector<TrackRecord> tracks = TrackRecords(TwoObjectResult());
    ASSERT_EQ(tracks.size(), 2u);
    const TrackRecord& p = tracks[0];
    EXPECT_EQ(p.id, 7);
    EXPECT_EQ(p.object_class, static_cast<std::uint8_t>(ObjectClass::kPerson));
    EXPECT_DOUBLE_EQ(p.position.x(), 1.05);
    EXPECT_FLOAT_EQ(static_cast<float>(p.position.z()), 1.f);  // the centroid's height
    EXPECT_DOUBLE_EQ(p.covariance[1], 0.002);                  // row-major (0, 1)
    EXPECT_DOUBLE_EQ(p.covariance[4], 0.0);
    EXPECT_FLOAT_EQ(static_cast<float>(p.box_max.z()), 1.5f);
    EXPECT_EQ(p.point_count, 2u);
    EXPECT_FALSE(p.lost);
    const TrackRecord& l = tracks[1];
    EXPECT_EQ(l.id, 3);
    EXPECT_TRUE(l.lost);
    EXPECT_EQ(l.object_class, static_cast<std::uint8_t>(ObjectClass::kDynamic));
    EXPECT_EQ(l.box_min, l.position);
    EXPECT_EQ(l.point_count, 0u);
}

TEST(ResultContent, CloudPointsAreAlignedAndCarryColourTrackAndClass) {
    const CloudPoints cloud = ClassifiedCloudPoints(TwoObjectResult());
    EXPECT_EQ(cloud.point_step, 24u);
    EXPECT_EQ(cloud.width, 3u);
    ASSERT_EQ(cloud.data.size(), 72u);
    for (const CloudField& f : cloud.fields)
        EXPECT_EQ(f.offset % (f.datatype == CloudField::kUint8 ? 1 : 4), 0u) << f.name;
    float x = 0.f;
    std::int32_t track = 0;
    std::memcpy(&x, cloud.data.data(), 4);
    std::memcpy(&track, cloud.data.data() + 16, 4);
    EXPECT_FLOAT_EQ(x, 1.f);
    EXPECT_EQ(track, 7);
    EXPECT_EQ(cloud.data[20], static_cast<std::uint8_t>(ObjectClass::kPerson));
    EXPECT_EQ(cloud.data[14], 30) << "rgb packed b, g, r: the person's red";
    std::memcpy(&track, cloud.data.data() + 48 + 16, 4);
    EXPECT_EQ(track, -1);
    EXPECT_EQ(cloud.data[48 + 20], static_cast<std::uint8_t>(ObjectClass::kUncertain));
    EXPECT_EQ(cloud.data[23], 0) << "padding is zero";
}

TEST(ResultContent, MarkersClearFirstThenBoxLabelArrowOfAMovingObjectAndTheLostDisc) {
    ResultMarkers builder;
    const std::vector<SceneMarker> markers = builder.Build(TwoObjectResult());
    ASSERT_EQ(markers.size(), 5u);
    EXPECT_EQ(markers[0].action, SceneMarker::kDeleteAll);
    EXPECT_EQ(markers[1].type, SceneMarker::kCube);
    EXPECT_EQ(markers[1].ns, "boxes");
    EXPECT_FLOAT_EQ(markers[1].colour.a, 0.35f);
    EXPECT_EQ(markers[2].text, "7 person");
    EXPECT_EQ(markers[3].type, SceneMarker::kArrow);
    ASSERT_EQ(markers[3].points.size(), 2u);
    EXPECT_DOUBLE_EQ(markers[3].points[1].x(), 1.05 + 0.8);
    EXPECT_EQ(markers[4].ns, "lost");
    EXPECT_EQ(markers[4].id, 3);
    FrameResult later = TwoObjectResult();
    later.time_s = 3.0;
    later.objects[0].filtered_position = {1.5, 2.0};
    const std::vector<SceneMarker> next = builder.Build(later);
    const auto trail = std::find_if(next.begin(), next.end(),
                                    [](const SceneMarker& m) { return m.ns == "trails"; });
    ASSERT_NE(trail, next.end()) << "a moving track seen twice has a trail";
    EXPECT_EQ(trail->type, SceneMarker::kLineStrip);
}

TEST(StereoContent, RightCameraInfoHasMinusFxTimesTheBaselineAndTheNamesTheReferenceWriters) {
    const PinholeCamera camera = test::TestCamera();
    const CameraInfoMatrices left = RectifiedCameraInfo(camera, false);
    const CameraInfoMatrices right = RectifiedCameraInfo(camera, true);
    EXPECT_DOUBLE_EQ(left.p[3], 0.0);
    EXPECT_DOUBLE_EQ(right.p[3], -36.0);
    EXPECT_EQ(right.d, std::vector<double>(5, 0.0));
    EXPECT_DOUBLE_EQ(right.k[2], 160.0);
    const StereoRecordingNames names;  // tools/ros2-reference/write-reference.mjs's
    EXPECT_EQ(names.left_image, "/stereo/left/image_rect");
    EXPECT_EQ(names.right_info, "/stereo/right/camera_info");
    EXPECT_EQ(names.left_frame, "stereo_left_optical");
    EXPECT_EQ(RawImageEncoding(cv::Mat(2, 2, CV_8UC3)), "bgr8");
    EXPECT_EQ(RawImageEncoding(cv::Mat(2, 2, CV_16UC1)), "");
    EXPECT_EQ(EncodePng(cv::Mat(2, 2, CV_8UC1, cv::Scalar(9)), "t").format,
              "mono8; png compressed ");
}

}  // namespace
}  // namespace dynobs
