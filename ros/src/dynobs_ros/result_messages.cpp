#include "dynobs_ros/result_messages.hpp"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <cstring>

#include "dynobs/viz/palette.hpp"
#include "dynobs/viz/visualization.hpp"

namespace dynobs::ros1 {
namespace {

geometry_msgs::Point ToPoint(double x, double y, double z) {
    geometry_msgs::Point p;
    p.x = x;
    p.y = y;
    p.z = z;
    return p;
}

geometry_msgs::Point ToPoint(const Eigen::Vector3f& v) { return ToPoint(v.x(), v.y(), v.z()); }

std_msgs::ColorRGBA Colour(ObjectClass c, float alpha) {
    const auto rgb = ClassColour(c);
    std_msgs::ColorRGBA colour;
    colour.r = rgb[0] / 255.f;
    colour.g = rgb[1] / 255.f;
    colour.b = rgb[2] / 255.f;
    colour.a = alpha;
    return colour;
}

visualization_msgs::Marker NewMarker(const std_msgs::Header& header, const char* ns, int id,
                                     int type) {
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    return m;
}

}  // namespace

std::int8_t OccupancyValue(std::uint8_t cost, bool observed) {
    if (!observed) return -1;
    if (cost == 0) return 0;
    if (cost >= kLethalCost) return 100;
    if (cost == kLethalCost - 1) return 99;
    return static_cast<std::int8_t>(1 + (97 * (cost - 1)) / 251);
}

nav_msgs::OccupancyGrid MakeOccupancyGrid(const GridLayer& layer, const std_msgs::Header& header) {
    nav_msgs::OccupancyGrid grid;
    grid.header = header;
    grid.info.map_load_time = header.stamp;
    grid.info.resolution = static_cast<float>(layer.resolution_m);
    grid.info.width = static_cast<uint32_t>(layer.width);
    grid.info.height = static_cast<uint32_t>(layer.height);
    grid.info.origin.position.x = layer.origin_x_m;
    grid.info.origin.position.y = layer.origin_y_m;
    grid.info.origin.orientation.w = 1.0;
    // OccupancyValue without branches or table lookups, in 16-bit lanes so that the compiler
    // vectorises it (the division by 251 a 16-bit multiply-high): 1 + 97 (c - 1) / 251 for c in
    // 1..252 (97 * 251 fits 16 bits), with the ends and 253 mapped apart. Checked against
    // OccupancyValue for every cost in the tests.
    const size_t n = layer.cost.size();
    grid.data.resize(n);
    std::int8_t* out = grid.data.data();
    const std::uint8_t* cost = layer.cost.data();
    for (size_t i = 0; i < n; ++i) {
        const std::uint16_t c = cost[i];
        const std::uint16_t below = static_cast<std::uint16_t>(c - (c != 0));  // c - 1, 0 for 0
        std::uint16_t v = static_cast<std::uint16_t>(1 + static_cast<std::uint16_t>(97 * below) / 251);
        v = c == 0 ? 0 : v;
        v = c == kLethalCost - 1 ? 99 : v;
        v = c >= kLethalCost ? 100 : v;
        out[i] = static_cast<std::int8_t>(v);
    }
    if (!layer.observed.empty()) {
        const std::uint8_t* observed = layer.observed.data();
        for (size_t i = 0; i < n; ++i) out[i] = observed[i] != 0 ? out[i] : std::int8_t{-1};
    }
    return grid;
}

dynobs_msgs::TrackedObjectArray MakeTracks(const FrameResult& result,
                                           const std_msgs::Header& header) {
    dynobs_msgs::TrackedObjectArray out;
    out.header = header;
    out.objects.reserve(result.objects.size() + result.lost.size());
    for (const TrackedObject& o : result.objects) {
        dynobs_msgs::TrackedObject t;
        t.id = o.track_id;
        t.object_class = static_cast<uint8_t>(o.object_class);
        t.position = ToPoint(o.filtered_position.x(), o.filtered_position.y(),
                             static_cast<double>(o.cluster.centroid.z()));
        t.velocity.x = o.velocity.x();
        t.velocity.y = o.velocity.y();
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) t.covariance[static_cast<size_t>(4 * r + c)] = o.covariance(r, c);
        t.box_min = ToPoint(o.cluster.min);
        t.box_max = ToPoint(o.cluster.max);
        t.point_count = static_cast<uint32_t>(o.cluster.indices.size());
        t.lost = false;
        out.objects.push_back(t);
    }
    for (const MovingObject& o : result.lost) {
        dynobs_msgs::TrackedObject t;
        t.id = o.track_id;
        t.object_class = dynobs_msgs::TrackedObject::DYNAMIC;
        t.position = ToPoint(o.position.x(), o.position.y(), 0.0);
        t.velocity.x = o.velocity.x();
        t.velocity.y = o.velocity.y();
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) t.covariance[static_cast<size_t>(4 * r + c)] = o.covariance(r, c);
        t.box_min = t.box_max = t.position;
        t.point_count = 0;
        t.lost = true;
        out.objects.push_back(t);
    }
    return out;
}

sensor_msgs::PointCloud2 MakeClassifiedCloud(const FrameResult& result,
                                             const std_msgs::Header& header) {
    sensor_msgs::PointCloud2 cloud;
    cloud.header = header;
    sensor_msgs::PointCloud2Modifier modifier(cloud);
    // track_id before class, and each point padded to a multiple of 4 bytes (24): every int32
    // and float32 of every point is aligned (setPointCloud2Fields packs the fields without
    // padding; an int32 at byte 17 is a misaligned read in every reader, UBSan found it).
    modifier.setPointCloud2Fields(6, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1,
                                  sensor_msgs::PointField::FLOAT32, "z", 1,
                                  sensor_msgs::PointField::FLOAT32, "rgb", 1,
                                  sensor_msgs::PointField::FLOAT32, "track_id", 1,
                                  sensor_msgs::PointField::INT32, "class", 1,
                                  sensor_msgs::PointField::UINT8);
    cloud.point_step = (cloud.point_step + 3) / 4 * 4;
    modifier.resize(result.filtered.size());
    sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z");
    sensor_msgs::PointCloud2Iterator<uint8_t> rgb(cloud, "rgb");
    sensor_msgs::PointCloud2Iterator<uint8_t> cls(cloud, "class");
    sensor_msgs::PointCloud2Iterator<int32_t> track(cloud, "track_id");
    for (size_t i = 0; i < result.filtered.size(); ++i, ++x, ++y, ++z, ++rgb, ++cls, ++track) {
        const Eigen::Vector3f& p = result.filtered[i];
        *x = p.x();
        *y = p.y();
        *z = p.z();
        const int label = i < result.point_labels.size() ? result.point_labels[i] : -1;
        const TrackedObject* o = label >= 0 ? &result.objects[static_cast<size_t>(label)] : nullptr;
        const ObjectClass c = o ? o->object_class : ObjectClass::kUncertain;
        const auto colour = o ? ClassColour(c) : kNoObjectColour;
        rgb[0] = colour[2];  // PCL's packed rgb: b, g, r, unused in memory order
        rgb[1] = colour[1];
        rgb[2] = colour[0];
        rgb[3] = 0;
        *cls = static_cast<uint8_t>(c);
        *track = o ? o->track_id : -1;
    }
    return cloud;
}

sensor_msgs::Image MakeOverlay(const StereoFrame& frame, const FrameResult& result,
                               const std_msgs::Header& header) {
    const cv::Mat overlay =
        DrawImageOverlay(frame.left, result, frame.camera, result.T_world_camera, result.people);
    return *cv_bridge::CvImage(header, sensor_msgs::image_encodings::BGR8, overlay).toImageMsg();
}

visualization_msgs::MarkerArray MarkerBuilder::Build(const FrameResult& result,
                                                     const std_msgs::Header& header) {
    trails_.Add(result);
    visualization_msgs::MarkerArray array;
    visualization_msgs::Marker clear = NewMarker(header, "dynobs", 0, 0);
    clear.action = visualization_msgs::Marker::DELETEALL;
    array.markers.push_back(clear);
    for (const TrackedObject& o : result.objects) {
        const Eigen::Vector3f centre = 0.5f * (o.cluster.min + o.cluster.max);
        const Eigen::Vector3f size = (o.cluster.max - o.cluster.min).cwiseMax(0.05f);
        visualization_msgs::Marker box =
            NewMarker(header, "boxes", o.track_id, visualization_msgs::Marker::CUBE);
        box.pose.position = ToPoint(centre);
        box.scale.x = size.x();
        box.scale.y = size.y();
        box.scale.z = size.z();
        box.color = Colour(o.object_class, 0.35f);
        array.markers.push_back(box);

        visualization_msgs::Marker label =
            NewMarker(header, "labels", o.track_id, visualization_msgs::Marker::TEXT_VIEW_FACING);
        label.pose.position = ToPoint(centre.x(), centre.y(), o.cluster.max.z() + 0.25);
        label.scale.z = 0.25;
        label.color = Colour(o.object_class, 1.f);
        label.text = std::to_string(o.track_id) + " " + ToString(o.object_class);
        array.markers.push_back(label);

        if (!IsMoving(o.object_class)) continue;
        visualization_msgs::Marker arrow =
            NewMarker(header, "velocities", o.track_id, visualization_msgs::Marker::ARROW);
        const double z = static_cast<double>(o.cluster.centroid.z());
        arrow.points.push_back(ToPoint(o.filtered_position.x(), o.filtered_position.y(), z));
        arrow.points.push_back(ToPoint(o.filtered_position.x() + o.velocity.x(),
                                       o.filtered_position.y() + o.velocity.y(), z));
        arrow.scale.x = 0.05;  // shaft diameter
        arrow.scale.y = 0.1;   // head diameter
        arrow.color = Colour(o.object_class, 1.f);
        array.markers.push_back(arrow);
    }
    for (const MovingObject& o : result.lost) {  // predicted through an occlusion
        visualization_msgs::Marker disc =
            NewMarker(header, "lost", o.track_id, visualization_msgs::Marker::CYLINDER);
        disc.pose.position = ToPoint(o.position.x(), o.position.y(), 0.05);
        disc.scale.x = disc.scale.y = 0.6;
        disc.scale.z = 0.1;
        disc.color = Colour(ObjectClass::kDynamic, 0.3f);
        array.markers.push_back(disc);
    }
    for (const auto& [id, samples] : trails_.trails()) {
        if (samples.size() < 2) continue;
        visualization_msgs::Marker trail =
            NewMarker(header, "trails", id, visualization_msgs::Marker::LINE_STRIP);
        trail.scale.x = 0.04;
        trail.color = Colour(samples.back().object_class, 0.8f);
        for (const auto& s : samples)
            trail.points.push_back(ToPoint(s.position.x(), s.position.y(), 0.05));
        array.markers.push_back(trail);
    }
    return array;
}

}  // namespace dynobs::ros1
