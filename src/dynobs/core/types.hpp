#pragma once
/// Plain types shared by the core modules. Frames: the world frame has z up and the ground at
/// z = 0; camera frames follow OpenCV (x right, y down, z forward). Transforms are named
/// T_target_source, so p_world = T_world_camera * p_camera.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dynobs {

using Cloud = std::vector<Eigen::Vector3f>;

/// Rectified pinhole camera of the left image at a given resolution.
struct PinholeCamera {
    double fx{0.0}, fy{0.0};  ///< focal lengths [px]
    double cx{0.0}, cy{0.0};  ///< principal point [px]
    int width{0}, height{0};  ///< image size [px]
    double baseline_m{0.0};   ///< stereo baseline [m] (0 for a mono camera)

    /// The same camera for an image scaled by 1/factor (used for the downsampled disparity).
    PinholeCamera Downsampled(int factor) const;
    /// Pixel (u, v) of a camera-frame point, or nullopt when it is behind the camera.
    std::optional<Eigen::Vector2f> Project(const Eigen::Vector3f& p_camera) const;
    /// True when the pixel lies inside the image.
    bool Contains(const Eigen::Vector2f& uv) const;
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const PinholeCamera& camera);

/// Axis-aligned image box in pixels of the rectified left image (x, y = top-left corner).
struct Box2D {
    float x{0.f}, y{0.f}, w{0.f}, h{0.f};
    float score{1.f};  ///< detector confidence in [0, 1]
    int track_id{-1};  ///< box track id B_{t,k}; -1 when not tracked
    bool Contains(const Eigen::Vector2f& uv) const {
        return uv.x() >= x && uv.x() < x + w && uv.y() >= y && uv.y() < y + h;
    }
};

/// A cluster C^i_t: indices into the filtered cloud h^s of its frame.
struct Cluster {
    std::vector<int> indices;
    Eigen::Vector3f centroid{Eigen::Vector3f::Zero()};  ///< mean of the points, world frame [m]
    Eigen::Vector3f min{Eigen::Vector3f::Zero()};       ///< bounding box, world frame [m]
    Eigen::Vector3f max{Eigen::Vector3f::Zero()};
    /// Where it stands, x-y [m] (ground_position.hpp); unset: the centroid's x-y.
    std::optional<Eigen::Vector2f> ground_position;
    Eigen::Vector2f GroundXy() const { return ground_position.value_or(centroid.head<2>()); }
};

/// Computes centroid and bounding box of the given indices of `points`.
Cluster MakeCluster(const Cloud& points, std::vector<int> indices);

/// Clusters as one label per point: label >= 0 is a cluster index, kNoise is no cluster.
inline constexpr int kNoise = -1;
std::vector<Cluster> ClustersFromLabels(const Cloud& points, const std::vector<int>& labels);

enum class ObjectClass : std::uint8_t { kStatic, kDynamic, kUncertain, kPerson };
/// "static", "dynamic", "uncertain", "person".
const char* ToString(ObjectClass c);

/// True for the classes that move (dynamic and person).
inline bool IsMoving(ObjectClass c) {
    return c == ObjectClass::kDynamic || c == ObjectClass::kPerson;
}

}  // namespace dynobs
