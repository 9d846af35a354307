/// The top-down plot draws ground truth and tracks where they are.
#include "dynobs/viz/track_plot.hpp"

#include <gtest/gtest.h>

namespace dynobs {
namespace {

int CountPixels(const cv::Mat& img, const std::function<bool(const cv::Vec3b&)>& pred) {
    int n = 0;
    for (int r = 0; r < img.rows; ++r)
        for (int c = 0; c < img.cols; ++c) n += pred(img.at<cv::Vec3b>(r, c)) ? 1 : 0;
    return n;
}

bool Saturated(const cv::Vec3b& p) {
    return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 100;
}

TEST(TrackPlot, DrawsGroundTruthAndTracksOnAWhiteSquare) {
    TrackPlotInput in;
    in.title = "t";
    for (int f = 0; f < 20; ++f) {
        in.ground_truth.push_back({f, 1, 0.1 * f, 0.0});
        in.tracks.push_back({f, 7, 0.1 * f, 1.0});
    }
    const cv::Mat empty = PlotTracksTopDown(TrackPlotInput{}, 300);
    const cv::Mat img = PlotTracksTopDown(in, 300);
    ASSERT_EQ(img.size(), cv::Size(300, 300));
    EXPECT_EQ(CountPixels(empty, Saturated), 0);
    EXPECT_GT(CountPixels(img, Saturated), 50);  // the coloured track
    // The ground-truth line y = 0 lies below the track line y = 1 (image y grows downwards).
    int gt_row = -1, track_row = -1;
    const int col = 150;
    for (int r = 0; r < img.rows; ++r) {
        const cv::Vec3b p = img.at<cv::Vec3b>(r, col);
        if (p[0] < 80 && p[1] < 80 && p[2] < 80) gt_row = r;
        if (Saturated(p) && track_row < 0) track_row = r;
    }
    ASSERT_GE(gt_row, 0);
    ASSERT_GE(track_row, 0);
    EXPECT_GT(gt_row, track_row);
}

TEST(TrackPlot, FloorAndCeilingOfTheMapAreNotDrawn) {
    TrackPlotInput floor, wall;
    for (int i = 0; i < 100; ++i) {
        floor.static_map.emplace_back(0.05f * i - 2.5f, 0.5f, 0.0f);
        wall.static_map.emplace_back(0.05f * i - 2.5f, 0.5f, 1.0f);
    }
    const auto grey = [](const cv::Vec3b& p) { return p[0] == 170 && p[1] == 170 && p[2] == 170; };
    // The same fitted extent for all three (no trajectories); the text has grey edges too.
    const int none = CountPixels(PlotTracksTopDown(TrackPlotInput{}, 300), grey);
    EXPECT_EQ(CountPixels(PlotTracksTopDown(floor, 300), grey), none);
    EXPECT_GT(CountPixels(PlotTracksTopDown(wall, 300), grey), none + 20);
}

}  // namespace
}  // namespace dynobs
