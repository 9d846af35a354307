#pragma once
/// Pictures of a frame: the left image with the classified objects, a bird's-eye view of the
/// aggregated cost grid (paper Section III-H) with the tracks, and an MP4 sink for both. Every
/// picture colours objects with ClassColour (writers.hpp), the project's one palette.
#include <deque>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "dynobs/core/cost_grid.hpp"
#include "dynobs/pipeline/pipeline.hpp"

namespace dynobs {

/// ClassColour(c) as an OpenCV BGR colour.
cv::Scalar ClassColourBgr(ObjectClass c);

/// The rectified left image (grey or BGR, dimmed so the colours stand out) with each object's
/// points projected in its class colour, the rectangle around its projected points and an
/// "id class" label, plus the people boxes (rectified left pixels). `camera` is the image's
/// camera; a differently sized image is drawn in the camera's pixels scaled to the image.
cv::Mat DrawImageOverlay(const cv::Mat& left_rectified, const FrameResult& result,
                         const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
                         const std::vector<Box2D>& people = {});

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

/// MP4 file ("mp4v" codec) of BGR frames of one size.
class VideoSink {
public:
    /// Opens `path` (ending in .mp4); throws InputError (a std::runtime_error) naming the file
    /// when it cannot, e.g. a missing folder or an OpenCV build without an MP4 writer.
    VideoSink(const std::string& path, double fps, cv::Size frame_size);
    /// Appends a CV_8UC3 (or CV_8UC1) frame of the size given; throws InputError otherwise.
    void Write(const cv::Mat& frame);
    /// Finishes the file; also done by the destructor.
    void Close() { writer_.release(); }
    int frames_written() const { return frames_written_; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    cv::Size size_;
    cv::VideoWriter writer_;
    int frames_written_{0};
};

}  // namespace dynobs
