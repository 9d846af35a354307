#pragma once
/// Small synthetic ROS 1 bags written with librosbag for the bag tests: a textured stereo pair
/// per frame with camera_info and /tf, each part of which a test can leave out or break.
#include <cv_bridge/cv_bridge.h>
#include <rosbag/bag.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <string>

#include "dynobs_ros/conversions.hpp"

namespace dynobs::test {

struct SyntheticBag {
    int frames{10};
    double rate_hz{20.0};
    double start_s{100.0};  ///< stamp of the first frame [s]
    int width{320}, height{240};
    int info_width{320};         ///< camera_info's width (the images' unless a test breaks it)
    double right_offset_s{0.0};  ///< added to every right stamp [s]
    bool camera_info{true};      ///< write both camera_info topics
    bool right_image_as_string{false};     ///< std_msgs/String on the right image topic
    bool tf{true};                         ///< /tf world -> cam at every frame
    double tf_from_s{-1e9}, tf_to_s{1e9};  ///< /tf only for frame stamps in this range [s]
    std::string frame_id{"cam"};

    /// Writes the bag to `path` (plain rosbag: its connections have no dynobs callerid).
    void Write(const std::string& path) const {
        rosbag::Bag bag(path, rosbag::bagmode::Write);
        PinholeCamera camera;
        camera.fx = camera.fy = 200.0;
        camera.cx = (width - 1) / 2.0;
        camera.cy = (height - 1) / 2.0;
        camera.width = info_width;
        camera.height = height;
        camera.baseline_m = 0.1;
        cv::RNG rng(7);
        for (int i = 0; i < frames; ++i) {
            const double t = start_s + i / rate_hz;
            const ros::Time stamp(t), right_stamp(t + right_offset_s);
            const ros::Time record = std::max(stamp, ros::TIME_MIN);  // a bag has no time 0
            if (tf && t >= tf_from_s && t <= tf_to_s) {
                tf2_msgs::TFMessage msg;
                geometry_msgs::TransformStamped T;
                T.header.stamp = stamp;
                T.header.frame_id = "world";
                T.child_frame_id = frame_id;
                T.transform.translation.x = 0.05 * i;
                T.transform.rotation.w = 1.0;
                msg.transforms.push_back(T);
                bag.write("/tf", record, msg);
            }
            cv::Mat left(height, width, CV_8UC1);
            rng.fill(left, cv::RNG::UNIFORM, 0, 255);
            cv::Mat right = left.clone();
            std_msgs::Header header;
            header.stamp = stamp;
            header.frame_id = frame_id;
            bag.write("/cam/left/image_rect", record,
                      *cv_bridge::CvImage(header, "mono8", left).toImageMsg());
            header.stamp = right_stamp;
            if (right_image_as_string) {
                std_msgs::String s;
                s.data = "not an image";
                bag.write("/cam/right/image_rect", std::max(right_stamp, record), s);
            } else {
                bag.write("/cam/right/image_rect", std::max(right_stamp, record),
                          *cv_bridge::CvImage(header, "mono8", right).toImageMsg());
            }
            if (!camera_info) continue;
            for (const bool is_right : {false, true}) {
                sensor_msgs::CameraInfo info = ros1::MakeCameraInfo(camera, is_right);
                info.header = header;
                bag.write(is_right ? "/cam/right/camera_info" : "/cam/left/camera_info", record,
                          info);
            }
        }
    }
};

/// The options that name the synthetic bag's topics.
inline const char* kSyntheticTopics =
    "--left-topic /cam/left/image_rect --right-topic /cam/right/image_rect";

}  // namespace dynobs::test
