#include "dynobs/viz/visualization.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "dynobs/io/errors.hpp"
#include "dynobs/viz/drawing.hpp"
#include "dynobs/viz/palette.hpp"

namespace dynobs {
namespace {

using namespace draw;

/// Projects the cluster's points, draws them and returns their bounding rectangle (may be empty).
cv::Rect DrawProjected(cv::Mat& img, const Cloud& points, const Cluster& cluster,
                       const PinholeCamera& camera, const Eigen::Isometry3f& T_camera_world,
                       const cv::Scalar& colour, int radius) {
    const double su = img.cols / double(camera.width), sv = img.rows / double(camera.height);
    cv::Rect box;
    for (const int i : cluster.indices) {
        if (i < 0 || static_cast<size_t>(i) >= points.size()) continue;
        const auto uv = camera.Project(T_camera_world * points[static_cast<size_t>(i)]);
        if (!uv || !camera.Contains(*uv)) continue;
        // Pixel centres stay pixel centres when the image has another size than the camera.
        const cv::Point p(cvRound((uv->x() + 0.5) * su - 0.5), cvRound((uv->y() + 0.5) * sv - 0.5));
        cv::circle(img, p, radius, colour, cv::FILLED);
        box = box.empty() ? cv::Rect(p, cv::Size(1, 1)) : box | cv::Rect(p, cv::Size(1, 1));
    }
    return box;
}

}  // namespace


cv::Scalar ClassColourBgr(ObjectClass c) { return Bgr(ClassColour(c)); }

cv::Mat DrawImageOverlay(const cv::Mat& left_rectified, const FrameResult& result,
                         const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
                         const std::vector<Box2D>& people) {
    cv::Mat img;
    ToBgr(left_rectified).convertTo(img, CV_8UC3, 0.6);  // dimmed: the class colours stand out
    if (camera.width <= 0 || camera.height <= 0) return img;
    const double su = img.cols / double(camera.width), sv = img.rows / double(camera.height);
    const double font = 0.45 * std::max(1.0, img.cols / 640.0);
    const int radius = std::max(1, img.cols / 640);
    const Eigen::Isometry3f T_camera_world = T_world_camera.inverse().cast<float>();
    std::vector<cv::Rect> boxes;  // labels go on top of every object's points, so come last
    for (const TrackedObject& o : result.objects) {
        const cv::Scalar colour = ClassColourBgr(o.object_class);
        boxes.push_back(
            DrawProjected(img, result.filtered, o.cluster, camera, T_camera_world, colour, radius));
        if (!boxes.back().empty()) cv::rectangle(img, boxes.back(), colour, 2);
    }
    for (size_t k = 0; k < boxes.size(); ++k) {
        const TrackedObject& o = result.objects[k];
        std::string text = std::to_string(o.track_id) + " " + ToString(o.object_class);
        if (IsMoving(o.object_class)) text += cv::format(" %.1f m/s", o.velocity.norm());
        if (!boxes[k].empty())
            Label(img, text, boxes[k].tl() - cv::Point(1, 1), font, ClassColourBgr(o.object_class),
                  kBlack);
    }
    const cv::Scalar person = ClassColourBgr(ObjectClass::kPerson);
    for (const Box2D& b : people) {
        const cv::Rect r(cvRound(b.x * su), cvRound(b.y * sv), cvRound(b.w * su),
                         cvRound(b.h * sv));
        cv::rectangle(img, r, person, 1);
        Label(img, cv::format("det %.2f", b.score), {r.x, r.y + r.height + 1}, font * 0.8, person,
              kBlack, true);
    }
    Label(img, cv::format("t = %.2f s", result.time_s), {0, int(22 * font / 0.45)}, font, kBlack,
          kTextColour);
    return img;
}

VideoSink::VideoSink(const std::string& path, double fps, cv::Size frame_size)
    : path_(path), size_(frame_size) {
    if (path.size() < 4 || path.compare(path.size() - 4, 4, ".mp4") != 0)
        throw InputError(path + ": a video file name must end in .mp4");
    if (!(fps > 0.0) || frame_size.width <= 0 || frame_size.height <= 0)
        throw InputError(path + ": a video needs fps > 0 and a non-empty frame size");
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (!folder.empty() && !std::filesystem::is_directory(folder))
        throw InputError(path + ": the folder '" + folder.string() + "' does not exist");
    const int fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
    writer_.open(path, cv::CAP_FFMPEG, fourcc, fps, frame_size, true);
    if (!writer_.isOpened()) writer_.open(path, fourcc, fps, frame_size, true);  // other backends
    if (!writer_.isOpened())
        throw InputError(path +
                         ": cannot open for writing an MP4 (mp4v) video (no permission, or "
                         "no MP4 writer in this OpenCV build)");
}

void VideoSink::Write(const cv::Mat& frame) {
    if (frame.size() != size_ || frame.depth() != CV_8U ||
        (frame.channels() != 1 && frame.channels() != 3))
        throw InputError(cv::format("%s: got a %dx%d frame of type %d, expected %dx%d 8-bit BGR",
                                    path_.c_str(), frame.cols, frame.rows, frame.type(),
                                    size_.width, size_.height));
    if (!writer_.isOpened()) throw InputError(path_ + ": video already closed");
    writer_.write(ToBgr(frame));
    ++frames_written_;
}

}  // namespace dynobs
