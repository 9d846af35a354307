#include "dynobs_ros2/ros2_messages.hpp"

#include <functional>
#include <map>

namespace dynobs::ros2 {
namespace {

using Codec = std::function<std::vector<std::uint8_t>(const std::uint8_t*, std::size_t)>;

template <typename T>
std::pair<std::string, Codec> Entry() {
    return {ShortTypeName(T::kTypeName), [](const std::uint8_t* data, std::size_t size) {
                return Encode(Decode<T>(data, size));
            }};
}

const std::map<std::string, Codec, std::less<>>& Codecs() {
    static const std::map<std::string, Codec, std::less<>> codecs{Entry<Time>(),
                                                                  Entry<Duration>(),
                                                                  Entry<Header>(),
                                                                  Entry<ColorRGBA>(),
                                                                  Entry<Point>(),
                                                                  Entry<Vector3>(),
                                                                  Entry<Quaternion>(),
                                                                  Entry<Pose>(),
                                                                  Entry<Transform>(),
                                                                  Entry<TransformStamped>(),
                                                                  Entry<PoseWithCovariance>(),
                                                                  Entry<Twist>(),
                                                                  Entry<TwistWithCovariance>(),
                                                                  Entry<Image>(),
                                                                  Entry<CompressedImage>(),
                                                                  Entry<RegionOfInterest>(),
                                                                  Entry<CameraInfo>(),
                                                                  Entry<PointField>(),
                                                                  Entry<PointCloud2>(),
                                                                  Entry<TFMessage>(),
                                                                  Entry<Odometry>(),
                                                                  Entry<MapMetaData>(),
                                                                  Entry<OccupancyGrid>(),
                                                                  Entry<UVCoordinate>(),
                                                                  Entry<MeshFile>(),
                                                                  Entry<Marker>(),
                                                                  Entry<MarkerArray>(),
                                                                  Entry<TrackedObject>(),
                                                                  Entry<TrackedObjectArray>(),
                                                                  Entry<ImageBox>(),
                                                                  Entry<ImageBoxArray>()};
    return codecs;
}

}  // namespace

bool HasMessageCodec(std::string_view type_name) {
    return Codecs().count(ShortTypeName(type_name)) != 0;
}

std::vector<std::uint8_t> Reencode(std::string_view type_name, const std::uint8_t* data,
                                   std::size_t size) {
    const auto found = Codecs().find(ShortTypeName(type_name));
    if (found == Codecs().end()) {
        throw InputError("CDR: ROS 2 message type '" + std::string(type_name) +
                         "' is not one dynobs decodes");
    }
    return found->second(data, size);
}

}  // namespace dynobs::ros2
