#pragma once
/// The bird's-eye view of a frame: the aggregated cost grid (paper Section III-H) with the
/// points, tracks, velocities and trails, in the colours of ClassColour (palette.hpp).
#include <deque>
#include <map>
#include <string>

#include <opencv2/core.hpp>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// Past world x-y positions of each moving track over the last duration_s, for the trails.
class BirdsEyeTrails {
public:
    struct Sample {
        double time_s{0.0};
        Eigen::Vector2d position{Eigen::Vector2d::Zero()};  ///< world x-y [m]
        ObjectClass object_class{ObjectClass::kDynamic};
    };
    /// duration_s > 0 [s].
    explicit BirdsEyeTrails(double duration_s = 5.0);
    /// Adds the moving objects (dynamic, person; Kalman x-y) and the lost tracks (predicted x-y,
    /// keeping the track's last class) at result.time_s and forgets samples older than
    /// duration_s. A time before the previous one (a new sequence) clears every trail.
    void Add(const FrameResult& result);
    const std::map<int, std::deque<Sample>>& trails() const { return trails_; }

private:
    double duration_s_;
    double last_time_s_;
    std::map<int, std::deque<Sample>> trails_;
};

struct BirdsEyeConfig {
    int size_px{600};          ///< side of the square image [px]
    double extent_m{12.0};     ///< side of the square of world shown [m]
    bool follow_camera{true};  ///< centre on the camera x-y, else on the centre of the grid
    double fov_range_m{5.0};   ///< length of the field-of-view wedge: the depth limit l_d [m]
    double arrow_time_s{1.0};  ///< a velocity arrow ends where the object is after this [s]
};

/// Empty string if valid, else a message naming the bad field.
std::string Validate(const BirdsEyeConfig& config);

/// The mapping of a bird's-eye image: world x to the right, world y up.
struct BirdsEyeView {
    Eigen::Vector2d center_m{Eigen::Vector2d::Zero()};  ///< world x-y at the image centre [m]
    double px_per_m{50.0};
    int size_px{600};
    /// Image coordinates (pixel (u, v) covers [u, u+1) x [v, v+1)) of world x-y [m].
    Eigen::Vector2d ToPixel(const Eigen::Vector2d& xy) const {
        return Eigen::Vector2d(xy.x() - center_m.x(), center_m.y() - xy.y()) * px_per_m +
               Eigen::Vector2d::Constant(0.5 * size_px);
    }
    /// World x-y [m] of image coordinates; the inverse of ToPixel.
    Eigen::Vector2d ToWorld(const Eigen::Vector2d& uv) const {
        const Eigen::Vector2d d = (uv - Eigen::Vector2d::Constant(0.5 * size_px)) / px_per_m;
        return {center_m.x() + d.x(), center_m.y() - d.y()};
    }
};
BirdsEyeView MakeBirdsEyeView(const BirdsEyeConfig& config, const GridLayer& grid,
                              const Eigen::Isometry3d& T_world_camera);

/// Top-down view (MakeBirdsEyeView): costs of `aggregate` as grey shading (brighter = costlier),
/// the filtered points by class, circles, ids and velocity arrows of moving and lost tracks,
/// trails, the camera with its horizontal field of view, a scale bar and a legend. CV_8UC3.
cv::Mat DrawBirdsEye(const FrameResult& result, const GridLayer& aggregate,
                     const Eigen::Isometry3d& T_world_camera, const BirdsEyeTrails& trails,
                     const PinholeCamera& camera, const BirdsEyeConfig& config = {});

}  // namespace dynobs
