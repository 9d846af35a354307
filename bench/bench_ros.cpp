/// The ROS node's own cost per frame (issue 14: at most 2 ms): converting the two incoming images
/// and building and serialising every output message with all outputs subscribed, on a frame of
/// the demo scene (752x480 grey pair, a person crossing, the pipeline's result after 28 frames).
/// What the node adds on top of the pipeline, apart from the transport itself.
#include <benchmark/benchmark.h>
#include <cv_bridge/cv_bridge.h>
#include <ros/serialization.h>
#include <sensor_msgs/image_encodings.h>

#include "bench_fixture.hpp"
#include "dynobs_ros/conversions.hpp"
#include "dynobs_ros/result_messages.hpp"

namespace dynobs::bench {
namespace {

/// The demo sequence up to kModuleFrame through a pipeline: the result and grid at that frame.
struct NodeInputs {
    std::unique_ptr<Pipeline> pipeline;
    StereoFrame frame;
    FrameResult result;
    sensor_msgs::Image left, right;
};

const NodeInputs& Inputs() {
    static const NodeInputs inputs = [] {
        NodeInputs in;
        in.pipeline = std::make_unique<Pipeline>(PipelineConfig{});
        const Sequence& seq = DemoSequence();
        const size_t last = static_cast<size_t>(kModuleFrame - kDemoFirstFrame);
        for (size_t i = 0; i <= last; ++i) in.result = in.pipeline->Process(seq.frames[i].stereo);
        in.frame = seq.frames[last].stereo;
        std_msgs::Header header;
        header.stamp = ros::Time(in.frame.time_s + 1.0);
        header.frame_id = "stereo_left_optical";
        in.left = *cv_bridge::CvImage(header, "mono8", in.frame.left).toImageMsg();
        in.right = *cv_bridge::CvImage(header, "mono8", in.frame.right).toImageMsg();
        return in;
    }();
    return inputs;
}

template <typename Msg>
size_t Serialised(const Msg& msg) {
    const ros::SerializedMessage bytes = ros::serialization::serializeMessage(msg);
    return bytes.num_bytes;
}

void BM_NodeImagesIn(benchmark::State& state) {
    const NodeInputs& in = Inputs();
    for (auto _ : state) {
        cv::Mat left = ros1::ImageToMat(in.left, "left"), right = ros1::ImageToMat(in.right, "right");
        benchmark::DoNotOptimize(left.data);
        benchmark::DoNotOptimize(right.data);
    }
}

/// Every output of a frame, built and serialised: state.range(0) selects one (0 tracks and
/// markers, 1 the four cost layers, 2 the cloud, 3 the overlay) or all (4).
void BM_NodeResultsOut(benchmark::State& state) {
    const NodeInputs& in = Inputs();
    std_msgs::Header header;
    header.stamp = in.left.header.stamp;
    header.frame_id = "world";
    const CostGrid& grid = in.pipeline->cost_grid();
    const int which = static_cast<int>(state.range(0));
    const auto wanted = [&](int output) { return which == output || which == 4; };
    size_t bytes = 0;
    for (auto _ : state) {
        bytes = 0;
        if (wanted(0)) {
            bytes += Serialised(ros1::MakeTracks(in.result, header));
            ros1::MarkerBuilder markers;  // fresh: the same frame again would grow the trails
            bytes += Serialised(markers.Build(in.result, header));
        }
        if (wanted(1)) {
            bytes += Serialised(ros1::MakeOccupancyGrid(grid.static_layer(), header));
            bytes += Serialised(ros1::MakeOccupancyGrid(grid.dynamic_layer(), header));
            bytes += Serialised(ros1::MakeOccupancyGrid(grid.uncertain_layer(in.result.time_s), header));
            bytes += Serialised(ros1::MakeOccupancyGrid(grid.Aggregate(in.result.time_s), header));
        }
        if (wanted(2)) bytes += Serialised(ros1::MakeClassifiedCloud(in.result, header));
        if (wanted(3)) bytes += Serialised(ros1::MakeOverlay(in.frame, in.result, header));
    }
    state.counters["bytes"] = static_cast<double>(bytes);
    state.counters["objects"] = static_cast<double>(in.result.objects.size());
    state.counters["points"] = static_cast<double>(in.result.filtered.size());
}

}  // namespace

BENCHMARK(BM_NodeImagesIn)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NodeResultsOut)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

}  // namespace dynobs::bench
