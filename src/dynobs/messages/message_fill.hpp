#pragma once
/// The results as messages of any ROS: templates over the message types that fill them from
/// result_content.hpp and result_markers.hpp. ROS 1's generated messages (ros/) and dynobs'
/// ROS 2 structs (ros2/) have the same field names for these types, so one piece of code fills
/// both: e.g. `FillOccupancyGrid<nav_msgs::OccupancyGrid>(layer, header)` in ROS 1 and
/// `FillOccupancyGrid<ros2::OccupancyGrid>(layer, header)` in ROS 2. Header-only, no ROS
/// include: each front end instantiates it with its own types.
#include <Eigen/Geometry>
#include <type_traits>
#include <utility>
#include <vector>

#include "dynobs/messages/result_content.hpp"
#include "dynobs/messages/result_markers.hpp"

namespace dynobs {

/// A geometry_msgs Point or Vector3 of `v`.
template <class PointMsg>
PointMsg ToPointMsg(const Eigen::Vector3d& v) {
    PointMsg p;
    p.x = v.x();
    p.y = v.y();
    p.z = v.z();
    return p;
}

/// A geometry_msgs Transform of T (translation and unit quaternion).
template <class TransformMsg>
TransformMsg FillTransform(const Eigen::Isometry3d& T) {
    TransformMsg t;
    t.translation.x = T.translation().x();
    t.translation.y = T.translation().y();
    t.translation.z = T.translation().z();
    const Eigen::Quaterniond q(T.rotation());
    t.rotation.x = q.x();
    t.rotation.y = q.y();
    t.rotation.z = q.z();
    t.rotation.w = q.w();
    return t;
}

/// A cost layer as a nav_msgs OccupancyGrid (OccupancyValues) in the header's frame.
template <class GridMsg, class HeaderMsg>
GridMsg FillOccupancyGrid(const GridLayer& layer, const HeaderMsg& header) {
    GridMsg grid;
    grid.header = header;
    grid.info.map_load_time = header.stamp;
    grid.info.resolution = static_cast<float>(layer.resolution_m);
    grid.info.width = static_cast<std::uint32_t>(layer.width);
    grid.info.height = static_cast<std::uint32_t>(layer.height);
    grid.info.origin.position.x = layer.origin_x_m;
    grid.info.origin.position.y = layer.origin_y_m;
    grid.info.origin.orientation.w = 1.0;
    grid.data = OccupancyValues(layer);
    return grid;
}

/// The frame's TrackRecords as a dynobs_msgs TrackedObjectArray.
template <class ArrayMsg, class HeaderMsg>
ArrayMsg FillTracks(const FrameResult& result, const HeaderMsg& header) {
    using Object = typename decltype(ArrayMsg::objects)::value_type;
    using Point = std::decay_t<decltype(Object::position)>;
    ArrayMsg out;
    out.header = header;
    for (const TrackRecord& r : TrackRecords(result)) {
        Object t;
        t.id = r.id;
        t.object_class = r.object_class;
        t.position = ToPointMsg<Point>(r.position);
        t.velocity.x = r.velocity.x();
        t.velocity.y = r.velocity.y();
        for (size_t i = 0; i < r.covariance.size(); ++i) t.covariance[i] = r.covariance[i];
        t.box_min = ToPointMsg<Point>(r.box_min);
        t.box_max = ToPointMsg<Point>(r.box_max);
        t.point_count = r.point_count;
        t.lost = r.lost;
        out.objects.push_back(t);
    }
    return out;
}

/// The classified cloud (ClassifiedCloudPoints) as a sensor_msgs PointCloud2: one row, little
/// endian, not dense.
template <class CloudMsg, class HeaderMsg>
CloudMsg FillClassifiedCloud(const FrameResult& result, const HeaderMsg& header) {
    using Field = typename decltype(CloudMsg::fields)::value_type;
    CloudPoints points = ClassifiedCloudPoints(result);
    CloudMsg cloud;
    cloud.header = header;
    for (const CloudField& f : points.fields) {
        Field field;
        field.name = f.name;
        field.offset = f.offset;
        field.datatype = f.datatype;
        field.count = f.count;
        cloud.fields.push_back(field);
    }
    cloud.height = 1;
    cloud.width = points.width;
    cloud.is_bigendian = false;
    cloud.point_step = points.point_step;
    cloud.row_step = points.point_step * points.width;
    cloud.data = std::move(points.data);
    cloud.is_dense = false;
    return cloud;
}

/// The SceneMarkers of a frame as a visualization_msgs MarkerArray, each with `header`.
template <class ArrayMsg, class HeaderMsg>
ArrayMsg FillMarkers(const std::vector<SceneMarker>& markers, const HeaderMsg& header) {
    using Marker = typename decltype(ArrayMsg::markers)::value_type;
    using Point = typename decltype(Marker::points)::value_type;
    ArrayMsg array;
    for (const SceneMarker& s : markers) {
        Marker m;
        m.header = header;
        m.ns = s.ns;
        m.id = s.id;
        m.type = s.type;
        m.action = s.action;
        m.pose.position = ToPointMsg<decltype(m.pose.position)>(s.position);
        m.pose.orientation.w = 1.0;
        m.scale = ToPointMsg<decltype(m.scale)>(s.scale);
        m.color.r = s.colour.r;
        m.color.g = s.colour.g;
        m.color.b = s.colour.b;
        m.color.a = s.colour.a;
        for (const Eigen::Vector3d& p : s.points) m.points.push_back(ToPointMsg<Point>(p));
        m.text = s.text;
        array.markers.push_back(m);
    }
    return array;
}

/// The messages of the first seven ResultTopics of a frame that `wants(topic)`, each handed to
/// `write(topic, message)` in topic order: the tracks, the markers, the static, dynamic,
/// uncertain and aggregated cost layers (the grid after the frame) and the classified cloud, all
/// with `header` (the world frame). A topic not wanted is not built. The overlay and /tf are the
/// front end's own (its image and transform types).
template <class TracksMsg, class MarkersMsg, class GridMsg, class CloudMsg, class HeaderMsg,
          class Wants, class Write>
void ForEachResultMessage(const FrameResult& result, const CostGrid& grid,
                          const std::vector<SceneMarker>& markers, const HeaderMsg& header,
                          Wants&& wants, Write&& write) {
    const std::vector<std::string>& topic = ResultTopics();
    if (wants(topic[0])) write(topic[0], FillTracks<TracksMsg>(result, header));
    if (wants(topic[1])) write(topic[1], FillMarkers<MarkersMsg>(markers, header));
    if (wants(topic[2])) write(topic[2], FillOccupancyGrid<GridMsg>(grid.static_layer(), header));
    if (wants(topic[3])) write(topic[3], FillOccupancyGrid<GridMsg>(grid.dynamic_layer(), header));
    if (wants(topic[4]))
        write(topic[4], FillOccupancyGrid<GridMsg>(grid.uncertain_layer(result.time_s), header));
    if (wants(topic[5]))
        write(topic[5], FillOccupancyGrid<GridMsg>(grid.Aggregate(result.time_s), header));
    if (wants(topic[6])) write(topic[6], FillClassifiedCloud<CloudMsg>(result, header));
}

/// Every one of the seven messages (a recording, which wants them all).
template <class TracksMsg, class MarkersMsg, class GridMsg, class CloudMsg, class HeaderMsg,
          class Write>
void ForEachResultMessage(const FrameResult& result, const CostGrid& grid,
                          const std::vector<SceneMarker>& markers, const HeaderMsg& header,
                          Write&& write) {
    ForEachResultMessage<TracksMsg, MarkersMsg, GridMsg, CloudMsg>(
        result, grid, markers, header, [](const std::string&) { return true; },
        std::forward<Write>(write));
}

/// People boxes as a dynobs_msgs ImageBoxArray [px].
template <class ArrayMsg, class HeaderMsg>
ArrayMsg FillImageBoxes(const std::vector<Box2D>& boxes, const HeaderMsg& header) {
    using Box = typename decltype(ArrayMsg::boxes)::value_type;
    ArrayMsg out;
    out.header = header;
    for (const Box2D& b : boxes) {
        Box box;
        box.x = b.x;
        box.y = b.y;
        box.width = b.w;
        box.height = b.h;
        box.score = b.score;
        out.boxes.push_back(box);
    }
    return out;
}

}  // namespace dynobs
