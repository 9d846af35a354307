#pragma once
/// Pictures of a frame: the left image with the classified objects, and an MP4 sink for the
/// pictures (the bird's-eye view is in birds_eye.hpp). Every picture colours objects with
/// ClassColour (palette.hpp), the project's one palette.
#include <deque>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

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
