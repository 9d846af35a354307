#include "dynobs_ros2/foxglove_json.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "dynobs/io/number_text.hpp"
#include "dynobs/messages/result_content.hpp"

namespace dynobs::ros2 {
namespace {

constexpr std::uint64_t kNsPerS = 1'000'000'000;
constexpr int kInt8 = 2;  ///< foxglove.NumericType INT8

std::string Num(double v) { return JsonNumber(v); }

std::string Time(std::uint64_t ns) {
    return "{\"sec\":" + std::to_string(ns / kNsPerS) +
           ",\"nsec\":" + std::to_string(ns % kNsPerS) + "}";
}
std::string Xyz(const Eigen::Vector3d& v) {
    return "{\"x\":" + Num(v.x()) + ",\"y\":" + Num(v.y()) + ",\"z\":" + Num(v.z()) + "}";
}
std::string Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
    return "{\"position\":" + Xyz(p) + ",\"orientation\":{\"x\":" + Num(q.x()) +
           ",\"y\":" + Num(q.y()) + ",\"z\":" + Num(q.z()) + ",\"w\":" + Num(q.w()) + "}}";
}
std::string Colour(const MarkerColour& c) {
    return "{\"r\":" + Num(c.r) + ",\"g\":" + Num(c.g) + ",\"b\":" + Num(c.b) +
           ",\"a\":" + Num(c.a) + "}";
}

/// The primitive of one marker as "KIND":[{...}] (KIND the SceneEntity's array).
std::string PrimitiveOf(const SceneMarker& m) {
    const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
    const std::string colour = ",\"color\":" + Colour(m.colour);
    switch (m.type) {
        case SceneMarker::kCube:
            return "\"cubes\":[{\"pose\":" + Pose(m.position, identity) +
                   ",\"size\":" + Xyz(m.scale) + colour + "}]";
        case SceneMarker::kCylinder:
            return "\"cylinders\":[{\"pose\":" + Pose(m.position, identity) +
                   ",\"size\":" + Xyz(m.scale) + ",\"bottom_scale\":1,\"top_scale\":1" + colour +
                   "}]";
        case SceneMarker::kTextViewFacing:
            return "\"texts\":[{\"pose\":" + Pose(m.position, identity) +
                   ",\"billboard\":true,\"font_size\":" + Num(m.scale.z()) +
                   ",\"scale_invariant\":false" + colour + ",\"text\":" + JsonString(m.text) + "}]";
        case SceneMarker::kArrow: {
            if (m.points.size() != 2) return "";
            const Eigen::Vector3d d = m.points[1] - m.points[0];
            const double length = d.norm();
            const double head = std::min(0.3 * length, 2.0 * m.scale.y());
            const Eigen::Quaterniond q =
                length > 0.0 ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), d)
                             : identity;
            return "\"arrows\":[{\"pose\":" + Pose(m.points[0], q) +
                   ",\"shaft_length\":" + Num(length - head) +
                   ",\"shaft_diameter\":" + Num(m.scale.x()) + ",\"head_length\":" + Num(head) +
                   ",\"head_diameter\":" + Num(m.scale.y()) + colour + "}]";
        }
        case SceneMarker::kLineStrip: {
            std::string points;
            for (const Eigen::Vector3d& p : m.points)
                points += (points.empty() ? "" : ",") + Xyz(p);
            return "\"lines\":[{\"type\":0,\"pose\":" + Pose(Eigen::Vector3d::Zero(), identity) +
                   ",\"thickness\":" + Num(m.scale.x()) +
                   ",\"scale_invariant\":false,\"points\":[" + points + "]" + colour +
                   ",\"colors\":[],\"indices\":[]}]";
        }
        default:
            return "";
    }
}

}  // namespace

std::string Base64(const std::uint8_t* bytes, std::size_t size) {
    static const char* const kAlphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((size + 2) / 3 * 4);
    for (std::size_t i = 0; i < size; i += 3) {
        const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) |
                                (i + 1 < size ? std::uint32_t{bytes[i + 1]} << 8 : 0) |
                                (i + 2 < size ? std::uint32_t{bytes[i + 2]} : 0);
        out += kAlphabet[(n >> 18) & 63];
        out += kAlphabet[(n >> 12) & 63];
        out += i + 1 < size ? kAlphabet[(n >> 6) & 63] : '=';
        out += i + 2 < size ? kAlphabet[n & 63] : '=';
    }
    return out;
}

std::string FoxgloveGridJson(const GridLayer& layer, std::uint64_t time_ns,
                             const std::string& frame_id) {
    const std::vector<std::int8_t> values = OccupancyValues(layer);
    const Eigen::Vector3d origin(layer.origin_x_m, layer.origin_y_m, 0.0);
    return "{\"timestamp\":" + Time(time_ns) + ",\"frame_id\":" + JsonString(frame_id) +
           ",\"pose\":" + Pose(origin, Eigen::Quaterniond::Identity()) +
           ",\"column_count\":" + std::to_string(layer.width) +
           ",\"cell_size\":{\"x\":" + Num(layer.resolution_m) +
           ",\"y\":" + Num(layer.resolution_m) + "},\"row_stride\":" + std::to_string(layer.width) +
           ",\"cell_stride\":1,\"fields\":[{\"name\":\"occupancy\",\"offset\":0,\"type\":" +
           std::to_string(kInt8) + "}],\"data\":\"" +
           Base64(reinterpret_cast<const std::uint8_t*>(values.data()), values.size()) + "\"}";
}

std::string FoxgloveSceneJson(const std::vector<SceneMarker>& markers, std::uint64_t time_ns,
                              const std::string& frame_id) {
    std::string deletions, entities;
    for (const SceneMarker& m : markers) {
        if (m.action == SceneMarker::kDeleteAll) {
            deletions += (deletions.empty() ? "" : ",") + std::string("{\"timestamp\":") +
                         Time(time_ns) + ",\"type\":1,\"id\":\"\"}";
            continue;
        }
        const std::string primitive = PrimitiveOf(m);
        if (primitive.empty()) continue;
        entities += (entities.empty() ? "" : ",") + std::string("{\"timestamp\":") + Time(time_ns) +
                    ",\"frame_id\":" + JsonString(frame_id) +
                    ",\"id\":" + JsonString(m.ns + "/" + std::to_string(m.id)) +
                    ",\"lifetime\":{\"sec\":0,\"nsec\":0},\"frame_locked\":false,\"metadata\":[]," +
                    primitive + "}";
    }
    return "{\"deletions\":[" + deletions + "],\"entities\":[" + entities + "]}";
}

}  // namespace dynobs::ros2
