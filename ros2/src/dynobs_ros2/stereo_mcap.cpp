#include "dynobs_ros2/stereo_mcap.hpp"

#include "dynobs/messages/message_fill.hpp"
#include "dynobs_ros2/ros2_conversions.hpp"

namespace dynobs::ros2 {

StereoMcapWriter::StereoMcapWriter(const std::string& path, const PinholeCamera& camera,
                                   const StereoMcapOptions& options, bool replace)
    : file_(path, replace), camera_(camera), options_(options) {}

void StereoMcapWriter::Add(double time_s, const cv::Mat& left, const cv::Mat& right,
                           const Eigen::Isometry3d& T_world_left,
                           const std::vector<Box2D>* people) {
    const std::string where = file_.path() + ": frame " + std::to_string(frames_);
    const std::uint64_t ns = ToNanoseconds(time_s, where);
    const StereoMcapOptions& o = options_;
    if (frames_ == 0) {
        Eigen::Isometry3d T_left_right = Eigen::Isometry3d::Identity();
        T_left_right.translation().x() = camera_.baseline_m;
        TFMessage tf;
        tf.transforms = {MakeTransform(MakeHeader(ns, o.left_frame), o.right_frame, T_left_right)};
        file_.Write("/tf_static", ns, tf, /*latched=*/true);
    }
    TFMessage tf;
    tf.transforms = {MakeTransform(MakeHeader(ns, o.world_frame), o.left_frame, T_world_left)};
    file_.Write("/tf", ns, tf);
    const Header left_header = MakeHeader(ns, o.left_frame);
    const Header right_header = MakeHeader(ns, o.right_frame);
    if (o.compressed) {
        file_.Write(o.left_image + "/compressed", ns, ToPngImage(left, left_header, where));
        file_.Write(o.right_image + "/compressed", ns, ToPngImage(right, right_header, where));
    } else {
        file_.Write(o.left_image, ns, ToImage(left, left_header, where));
        file_.Write(o.right_image, ns, ToImage(right, right_header, where));
    }
    file_.Write(o.left_info, ns, MakeCameraInfo(camera_, false, left_header));
    file_.Write(o.right_info, ns, MakeCameraInfo(camera_, true, right_header));
    if (people) file_.Write(o.people, ns, FillImageBoxes<ImageBoxArray>(*people, left_header));
    ++frames_;
}

}  // namespace dynobs::ros2
