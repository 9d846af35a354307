#include "dynobs/messages/result_content.hpp"

#include <cstring>

#include "dynobs/viz/palette.hpp"
#include "dynobs/viz/visualization.hpp"

namespace dynobs {
namespace {

std::array<double, 16> RowMajor(const Eigen::Matrix4d& m) {
    std::array<double, 16> out{};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[static_cast<size_t>(4 * r + c)] = m(r, c);
    return out;
}

template <typename T>
void Put(std::uint8_t* point, std::uint32_t offset, T value) {
    std::memcpy(point + offset, &value, sizeof value);
}

}  // namespace

const std::vector<std::string>& ResultTopics() {
    static const std::vector<std::string> topics{
        "/dynobs/tracks",          "/dynobs/markers",           "/dynobs/costmap/static",
        "/dynobs/costmap/dynamic", "/dynobs/costmap/uncertain", "/dynobs/costmap/aggregated",
        "/dynobs/cloud",           "/dynobs/overlay",           "/tf"};
    return topics;
}

bool HasCameraPose(const FrameResult& result) {
    return !result.input.skip() && !result.odometry.initialising;
}

std::int8_t OccupancyValue(std::uint8_t cost, bool observed) {
    if (!observed) return -1;
    if (cost == 0) return 0;
    if (cost >= kLethalCost) return 100;
    if (cost == kLethalCost - 1) return 99;
    return static_cast<std::int8_t>(1 + (97 * (cost - 1)) / 251);
}

std::vector<std::int8_t> OccupancyValues(const GridLayer& layer) {
    // OccupancyValue without branches or table lookups, in 16-bit lanes so that the compiler
    // vectorises it (the division by 251 a 16-bit multiply-high): 1 + 97 (c - 1) / 251 for c in
    // 1..252 (97 * 251 fits 16 bits), with the ends and 253 mapped apart. Checked against
    // OccupancyValue for every cost in the tests.
    const size_t n = layer.cost.size();
    std::vector<std::int8_t> values(n);
    std::int8_t* out = values.data();
    const std::uint8_t* cost = layer.cost.data();
    for (size_t i = 0; i < n; ++i) {
        const std::uint16_t c = cost[i];
        const std::uint16_t below = static_cast<std::uint16_t>(c - (c != 0));  // c - 1, 0 for 0
        std::uint16_t v =
            static_cast<std::uint16_t>(1 + static_cast<std::uint16_t>(97 * below) / 251);
        v = c == 0 ? 0 : v;
        v = c == kLethalCost - 1 ? 99 : v;
        v = c >= kLethalCost ? 100 : v;
        out[i] = static_cast<std::int8_t>(v);
    }
    if (!layer.observed.empty()) {
        const std::uint8_t* observed = layer.observed.data();
        for (size_t i = 0; i < n; ++i) out[i] = observed[i] != 0 ? out[i] : std::int8_t{-1};
    }
    return values;
}

std::vector<TrackRecord> TrackRecords(const FrameResult& result) {
    std::vector<TrackRecord> out;
    out.reserve(result.objects.size() + result.lost.size());
    for (const TrackedObject& o : result.objects) {
        TrackRecord t;
        t.id = o.track_id;
        t.object_class = static_cast<std::uint8_t>(o.object_class);
        t.position = Eigen::Vector3d(o.filtered_position.x(), o.filtered_position.y(),
                                     static_cast<double>(o.cluster.centroid.z()));
        t.velocity = o.velocity;
        t.covariance = RowMajor(o.covariance);
        t.box_min = o.cluster.min.cast<double>();
        t.box_max = o.cluster.max.cast<double>();
        t.point_count = static_cast<std::uint32_t>(o.cluster.indices.size());
        out.push_back(t);
    }
    for (const MovingObject& o : result.lost) {
        TrackRecord t;
        t.id = o.track_id;
        t.object_class = static_cast<std::uint8_t>(ObjectClass::kDynamic);
        t.position = Eigen::Vector3d(o.position.x(), o.position.y(), 0.0);
        t.velocity = o.velocity;
        t.covariance = RowMajor(o.covariance);
        t.box_min = t.box_max = t.position;
        t.lost = true;
        out.push_back(t);
    }
    return out;
}

CloudPoints ClassifiedCloudPoints(const FrameResult& result) {
    CloudPoints cloud;
    cloud.fields = {{"x", 0, CloudField::kFloat32, 1},       {"y", 4, CloudField::kFloat32, 1},
                    {"z", 8, CloudField::kFloat32, 1},       {"rgb", 12, CloudField::kFloat32, 1},
                    {"track_id", 16, CloudField::kInt32, 1}, {"class", 20, CloudField::kUint8, 1}};
    cloud.point_step = 24;  // 21 bytes of fields, padded to a multiple of 4
    cloud.width = static_cast<std::uint32_t>(result.filtered.size());
    cloud.data.assign(size_t{cloud.point_step} * cloud.width, 0);
    for (size_t i = 0; i < result.filtered.size(); ++i) {
        std::uint8_t* point = cloud.data.data() + i * cloud.point_step;
        const Eigen::Vector3f& p = result.filtered[i];
        Put(point, 0, p.x());
        Put(point, 4, p.y());
        Put(point, 8, p.z());
        const int label = i < result.point_labels.size() ? result.point_labels[i] : -1;
        const TrackedObject* o = label >= 0 ? &result.objects[static_cast<size_t>(label)] : nullptr;
        const ObjectClass c = o ? o->object_class : ObjectClass::kUncertain;
        const auto colour = o ? ClassColour(c) : kNoObjectColour;
        point[12] = colour[2];  // PCL's packed rgb: b, g, r, unused in memory order
        point[13] = colour[1];
        point[14] = colour[0];
        Put(point, 16, static_cast<std::int32_t>(o ? o->track_id : -1));
        point[20] = static_cast<std::uint8_t>(c);
    }
    return cloud;
}

cv::Mat ResultOverlay(const StereoFrame& frame, const FrameResult& result) {
    return DrawImageOverlay(frame.left, result, frame.camera, result.T_world_camera, result.people);
}

}  // namespace dynobs
