#include "dynobs_ros/bag_writer.hpp"

#include <cv_bridge/cv_bridge.h>
#include <dynobs_msgs/ImageBoxArray.h>
#include <sensor_msgs/CompressedImage.h>
#include <tf2_msgs/TFMessage.h>

#include "dynobs/io/errors.hpp"
#include "dynobs/messages/message_fill.hpp"
#include "dynobs_ros/conversions.hpp"

namespace dynobs::ros1 {
namespace {

geometry_msgs::TransformStamped Transform(const ros::Time& stamp, const std::string& parent,
                                          const std::string& child, const Eigen::Isometry3d& T) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = parent;
    t.child_frame_id = child;
    t.transform = ToTransformMsg(T);
    return t;
}

}  // namespace

StereoBagWriter::StereoBagWriter(const std::string& path, const PinholeCamera& camera,
                                 const StereoBagOptions& options, bool replace)
    : file_(path, replace, /*compress=*/false), camera_(camera), options_(options) {}

void StereoBagWriter::WriteImage(const std::string& topic, const std::string& frame,
                                 const ros::Time& stamp, const cv::Mat& image) {
    const std::string encoding = RawImageEncoding(image);
    if (encoding.empty())
        throw InputError(file_.path() + ": " + topic + ": images must be CV_8UC1 or CV_8UC3");
    std_msgs::Header header;
    header.stamp = stamp;
    header.frame_id = frame;
    if (!options_.compressed) {
        file_.Write(topic, stamp, *cv_bridge::CvImage(header, encoding, image).toImageMsg());
        return;
    }
    PngImage png = EncodePng(image, file_.path() + ": " + topic);
    sensor_msgs::CompressedImage msg;
    msg.header = header;
    msg.format = png.format;
    msg.data = std::move(png.data);
    file_.Write(topic + "/compressed", stamp, msg);
}

void StereoBagWriter::Add(double time_s, const cv::Mat& left, const cv::Mat& right,
                          const Eigen::Isometry3d& T_world_left, const std::vector<Box2D>* people) {
    const ros::Time stamp = ToRosTime(time_s, file_.path() + ": frame " + std::to_string(frames_));
    tf2_msgs::TFMessage tf;
    if (frames_ == 0) {
        Eigen::Isometry3d T_left_right = Eigen::Isometry3d::Identity();
        T_left_right.translation().x() = camera_.baseline_m;
        tf.transforms = {Transform(stamp, options_.left_frame, options_.right_frame, T_left_right)};
        file_.Write("/tf_static", stamp, tf);
    }
    tf.transforms = {Transform(stamp, options_.world_frame, options_.left_frame, T_world_left)};
    file_.Write("/tf", stamp, tf);
    for (const bool is_right : {false, true}) {
        sensor_msgs::CameraInfo info = MakeCameraInfo(camera_, is_right);
        info.header.stamp = stamp;
        info.header.frame_id = is_right ? options_.right_frame : options_.left_frame;
        const std::string& image_topic = is_right ? options_.right_image : options_.left_image;
        file_.Write(is_right ? options_.right_info : options_.left_info, stamp, info);
        WriteImage(image_topic, info.header.frame_id, stamp, is_right ? right : left);
    }
    if (people) {
        std_msgs::Header header;
        header.stamp = stamp;
        header.frame_id = options_.left_frame;
        file_.Write(options_.people, stamp,
                    FillImageBoxes<dynobs_msgs::ImageBoxArray>(*people, header));
    }
    ++frames_;
}

}  // namespace dynobs::ros1
