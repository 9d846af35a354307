/// dynobs_node: the ROS 1 front end (docs/ros.md). Subscribes to a rectified (or raw) stereo pair
/// with its camera_info, synchronised by message_filters; takes the pose from tf2 or, without a
/// world frame, from the pipeline's stereo odometry; runs the pipelined runner (stereo of frame
/// t+1 beside the core of frame t) and publishes tracks, markers, the four cost layers, the
/// classified cloud and the overlay, stamped with the image time. A frame that arrives while the
/// previous one still waits replaces it (FrameMailbox): the node drops frames, never queues them.
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <boost/bind/bind.hpp>
#include <deque>
#include <memory>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "../../apps/front_end.hpp"
#include "dynobs/core/config_error.hpp"
#include "dynobs/io/dataset.hpp"
#include "dynobs/io/detector_factory.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/pipeline/frame_mailbox.hpp"
#include "dynobs/pipeline/pipelined_runner.hpp"
#include "dynobs_ros/conversions.hpp"
#include "dynobs_ros/node_params.hpp"
#include "dynobs_ros/result_messages.hpp"

namespace dynobs::ros1 {
namespace {

/// Publishers of the node's outputs, all in the private namespace.
struct Outputs {
    ros::Publisher tracks, markers, cloud, overlay;
    ros::Publisher grid_static, grid_dynamic, grid_uncertain, grid_aggregated;
};

/// A frame on its way through the pipeline with the stamp and frame of its images.
struct Stamp {
    double time_s{0.0};
    ros::Time stamp;
    std::string optical_frame;
    Eigen::Matrix3d R_rect_raw{Eigen::Matrix3d::Identity()};  ///< of the camera model used
};

class StereoNode {
public:
    StereoNode(ros::NodeHandle nh, ros::NodeHandle pnh, NodeParams params)
        : nh_(nh), pnh_(pnh), options_(std::move(params.options)), config_(params.config),
          pipeline_(MakePipeline(config_)), markers_(options_.trail_s) {
        if (options_.use_people_topic && config_.detect_people)
            throw InputError("ROS parameters of " + ros::this_node::getName() +
                             ": ~use_people_topic and ~detect_people exclude each other: the "
                             "boxes come from the topic or from the detector");
        if (!options_.world_frame.empty()) {
            tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(30.0));
            tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
        }
        out_.tracks = pnh_.advertise<dynobs_msgs::TrackedObjectArray>("tracks", 10);
        out_.markers = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 10);
        out_.cloud = pnh_.advertise<sensor_msgs::PointCloud2>("cloud", 2);
        out_.overlay = pnh_.advertise<sensor_msgs::Image>("overlay", 2);
        out_.grid_static = pnh_.advertise<nav_msgs::OccupancyGrid>("costmap/static", 2);
        out_.grid_dynamic = pnh_.advertise<nav_msgs::OccupancyGrid>("costmap/dynamic", 2);
        out_.grid_uncertain = pnh_.advertise<nav_msgs::OccupancyGrid>("costmap/uncertain", 2);
        out_.grid_aggregated = pnh_.advertise<nav_msgs::OccupancyGrid>("costmap/aggregated", 2);
        if (options_.use_people_topic)
            people_sub_ = nh_.subscribe("people", 30, &StereoNode::OnPeople, this);
        if (options_.compressed)
            Subscribe<sensor_msgs::CompressedImage>("/compressed");
        else
            Subscribe<sensor_msgs::Image>("");
        worker_ = std::thread([this] { Run(); });
    }

    ~StereoNode() {
        mailbox_.Close();
        if (worker_.joinable()) worker_.join();
        ROS_INFO("dynobs: %llu frames received, %llu processed, %llu dropped (the pipeline was "
                 "busy), %llu without a pose in time",
                 static_cast<unsigned long long>(received_),
                 static_cast<unsigned long long>(processed_),
                 static_cast<unsigned long long>(mailbox_.dropped()),
                 static_cast<unsigned long long>(no_pose_));
    }

    /// Non-zero once the pipeline failed (the node then shuts down).
    int exit_code() const { return exit_code_; }

private:
    template <typename ImageMsg>
    void Subscribe(const std::string& suffix) {
        using Info = sensor_msgs::CameraInfo;
        const uint32_t q = static_cast<uint32_t>(options_.queue_size);
        auto left = std::make_shared<message_filters::Subscriber<ImageMsg>>(
            nh_, "left/image_rect" + suffix, q);
        auto right = std::make_shared<message_filters::Subscriber<ImageMsg>>(
            nh_, "right/image_rect" + suffix, q);
        auto left_info = std::make_shared<message_filters::Subscriber<Info>>(nh_, "left/camera_info", q);
        auto right_info =
            std::make_shared<message_filters::Subscriber<Info>>(nh_, "right/camera_info", q);
        const auto callback =
            boost::bind(&StereoNode::OnStereoMessages<ImageMsg>, this, boost::placeholders::_1,
                        boost::placeholders::_2, boost::placeholders::_3, boost::placeholders::_4);
        if (options_.approximate_sync) {
            using Policy = message_filters::sync_policies::ApproximateTime<ImageMsg, ImageMsg, Info, Info>;
            auto sync = std::make_shared<message_filters::Synchronizer<Policy>>(
                Policy(q), *left, *right, *left_info, *right_info);
            sync->setMaxIntervalDuration(ros::Duration(options_.max_stereo_dt_s));
            sync->registerCallback(callback);
            keep_.push_back(sync);
        } else {
            using Policy = message_filters::sync_policies::ExactTime<ImageMsg, ImageMsg, Info, Info>;
            auto sync = std::make_shared<message_filters::Synchronizer<Policy>>(
                Policy(q), *left, *right, *left_info, *right_info);
            sync->registerCallback(callback);
            keep_.push_back(sync);
        }
        keep_.push_back(left);
        keep_.push_back(right);
        keep_.push_back(left_info);
        keep_.push_back(right_info);
        ROS_INFO("dynobs: subscribed to %s, %s and their camera_info (%s sync)",
                 left->getTopic().c_str(), right->getTopic().c_str(),
                 options_.approximate_sync ? "approximate" : "exact");
    }

    void OnPeople(const dynobs_msgs::ImageBoxArray::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(people_mutex_);
        people_.push_back(msg);
        while (people_.size() > 30) people_.pop_front();
    }

    /// The people boxes stamped as the left image (nearest within max_stereo_dt_s with
    /// approximate sync); none when they have not come (the frame is not held back for them).
    std::vector<Box2D> PeopleAt(const ros::Time& stamp) {
        std::lock_guard<std::mutex> lock(people_mutex_);
        const double tolerance = options_.approximate_sync ? options_.max_stereo_dt_s : 0.0;
        for (auto it = people_.rbegin(); it != people_.rend(); ++it)
            if (std::abs(((*it)->header.stamp - stamp).toSec()) <= tolerance)
                return ToBoxes(**it, people_sub_.getTopic());
        return {};
    }

    /// The camera model of these camera_info messages, made again only when they change.
    const StereoCameraModel& CameraModel(const sensor_msgs::CameraInfo& l,
                                         const sensor_msgs::CameraInfo& r) {
        const auto same = [](const sensor_msgs::CameraInfo& a, const sensor_msgs::CameraInfo& b) {
            return a.width == b.width && a.height == b.height && a.K == b.K && a.D == b.D &&
                   a.R == b.R && a.P == b.P && a.distortion_model == b.distortion_model;
        };
        if (!model_ || !same(l, left_info_) || !same(r, right_info_)) {
            const std::string where = "camera_info " + left_info_topic_ + " / " + right_info_topic_;
            model_ = CameraFromInfo(l, r, options_.rectify, where);
            RequireStereoFitsImages(config_.stereo, model_->camera.width, model_->camera.height,
                                    where);
            left_info_ = l;
            right_info_ = r;
        }
        return *model_;
    }

    template <typename ImageMsg>
    void OnStereoMessages(const boost::shared_ptr<const ImageMsg>& l,
                          const boost::shared_ptr<const ImageMsg>& r,
                          const sensor_msgs::CameraInfoConstPtr& li,
                          const sensor_msgs::CameraInfoConstPtr& ri) {
        OnStereo(*l, *r, *li, *ri);
    }

    template <typename ImageMsg>
    void OnStereo(const ImageMsg& l, const ImageMsg& r, const sensor_msgs::CameraInfo& li,
                  const sensor_msgs::CameraInfo& ri) {
        ++received_;
        StereoFrame frame;
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
        try {
            const StereoCameraModel& model = CameraModel(li, ri);
            cv::Mat left = ImageToMat(l, "left image"), right = ImageToMat(r, "right image");
            const cv::Size size(model.camera.width, model.camera.height);
            if (left.size() != size || right.size() != size)
                throw InputError("left/right image: size does not match camera_info's " +
                                 std::to_string(size.width) + "x" + std::to_string(size.height));
            if (model.maps) {
                cv::remap(left, frame.left, model.maps->left1, model.maps->left2, cv::INTER_LINEAR);
                cv::remap(right, frame.right, model.maps->right1, model.maps->right2,
                          cv::INTER_LINEAR);
            } else {
                frame.left = left;
                frame.right = right;
            }
            frame.camera = model.camera;
            frame.time_s = ToSeconds(l.header.stamp);
            if (options_.use_people_topic) frame.people = PeopleAt(l.header.stamp);
            frame.has_pose = false;
            if (tf_buffer_) {
                std::string error;
                if (!tf_buffer_->canTransform(options_.world_frame, l.header.frame_id,
                                              l.header.stamp,
                                              ros::Duration(options_.tf_timeout_s), &error)) {
                    ++no_pose_;
                    ROS_WARN_THROTTLE(5.0, "dynobs: frame at %.3f dropped: no transform %s -> %s "
                                           "within %.2f s (%s)",
                                      frame.time_s, options_.world_frame.c_str(),
                                      l.header.frame_id.c_str(), options_.tf_timeout_s,
                                      error.c_str());
                    return;
                }
                const geometry_msgs::TransformStamped T = tf_buffer_->lookupTransform(
                    options_.world_frame, l.header.frame_id, l.header.stamp);
                frame.T_world_camera = RectifiedPose(ToEigen(T.transform), model);
                frame.has_pose = true;
            }
            rotation = model.R_rect_raw;
        } catch (const InputError& e) {
            ROS_ERROR_THROTTLE(5.0, "dynobs: frame dropped: %s", e.what());
            return;
        } catch (const ConfigError& e) {
            Fail(e.what());
            return;
        }
        {
            std::lock_guard<std::mutex> lock(stamps_mutex_);
            stamps_.push_back({frame.time_s, l.header.stamp, l.header.frame_id, rotation});
            while (stamps_.size() > 64) stamps_.pop_front();
        }
        mailbox_.Put(std::move(frame));
    }

    void Fail(const std::string& what) {
        ROS_FATAL("dynobs: %s", what.c_str());
        exit_code_ = 1;
        mailbox_.Close();
        ros::shutdown();
    }

    /// The pipelined runner on this thread until the mailbox closes.
    void Run() {
        try {
            RunPipelined(
                *pipeline_, [this] { return mailbox_.Take(); },
                [this](const StereoFrame& frame, const FrameResult& result, const FrameTiming&) {
                    Publish(frame, result);
                });
        } catch (const std::exception& e) {
            Fail(e.what());
        }
    }

    void Publish(const StereoFrame& frame, const FrameResult& result) {
        ++processed_;
        Stamp stamp;
        {
            std::lock_guard<std::mutex> lock(stamps_mutex_);
            while (!stamps_.empty() && stamps_.front().time_s < frame.time_s) stamps_.pop_front();
            if (stamps_.empty() || stamps_.front().time_s != frame.time_s) return;
            stamp = stamps_.front();
        }
        std_msgs::Header header;
        header.stamp = stamp.stamp;
        header.frame_id = options_.world_frame.empty() ? options_.odometry_frame
                                                       : options_.world_frame;
        if (options_.world_frame.empty() && !result.input.skip() && !result.odometry.uncertain()) {
            // The stereo odometry's pose of the raw optical frame, for RViz and the user's tf.
            geometry_msgs::TransformStamped T;
            T.header = header;
            T.child_frame_id = stamp.optical_frame;
            Eigen::Isometry3d raw = result.T_world_camera;
            raw.linear() = result.T_world_camera.linear() * stamp.R_rect_raw;
            T.transform = ToTransformMsg(raw);
            tf_broadcaster_.sendTransform(T);
        }
        out_.tracks.publish(MakeTracks(result, header));
        out_.markers.publish(markers_.Build(result, header));
        const CostGrid& grid = pipeline_->cost_grid();
        if (out_.grid_static.getNumSubscribers() > 0)
            out_.grid_static.publish(MakeOccupancyGrid(grid.static_layer(), header));
        if (out_.grid_dynamic.getNumSubscribers() > 0)
            out_.grid_dynamic.publish(MakeOccupancyGrid(grid.dynamic_layer(), header));
        if (out_.grid_uncertain.getNumSubscribers() > 0)
            out_.grid_uncertain.publish(
                MakeOccupancyGrid(grid.uncertain_layer(result.time_s), header));
        if (out_.grid_aggregated.getNumSubscribers() > 0)
            out_.grid_aggregated.publish(MakeOccupancyGrid(grid.Aggregate(result.time_s), header));
        if (out_.cloud.getNumSubscribers() > 0)
            out_.cloud.publish(MakeClassifiedCloud(result, header));
        if (out_.overlay.getNumSubscribers() > 0) {
            std_msgs::Header image_header = header;
            image_header.frame_id = stamp.optical_frame;
            out_.overlay.publish(MakeOverlay(frame, result, image_header));
        }
        ROS_INFO_THROTTLE(10.0, "dynobs: %llu frames processed, %llu dropped, %zu objects now",
                          static_cast<unsigned long long>(processed_),
                          static_cast<unsigned long long>(mailbox_.dropped()),
                          result.objects.size());
    }

    ros::NodeHandle nh_, pnh_;
    NodeOptions options_;
    PipelineConfig config_;
    std::unique_ptr<Pipeline> pipeline_;
    MarkerBuilder markers_;
    Outputs out_;
    std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
    std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
    tf2_ros::TransformBroadcaster tf_broadcaster_;
    ros::Subscriber people_sub_;
    std::mutex people_mutex_;
    std::deque<dynobs_msgs::ImageBoxArray::ConstPtr> people_;
    std::vector<std::shared_ptr<void>> keep_;  ///< subscribers and synchroniser
    std::string left_info_topic_{"left/camera_info"}, right_info_topic_{"right/camera_info"};
    std::optional<StereoCameraModel> model_;
    sensor_msgs::CameraInfo left_info_, right_info_;
    std::mutex stamps_mutex_;
    std::deque<Stamp> stamps_;
    FrameMailbox<StereoFrame> mailbox_;
    std::thread worker_;
    std::atomic<unsigned long long> received_{0}, processed_{0}, no_pose_{0};
    std::atomic<int> exit_code_{0};
};

}  // namespace
}  // namespace dynobs::ros1

int main(int argc, char** argv) {
    ros::init(argc, argv, "dynobs");
    dynobs::cli::SetUpMallocForFrames();
    ros::NodeHandle nh, pnh("~");
    int code = 0;
    try {
        XmlRpc::XmlRpcValue tree;
        ros::param::get(pnh.getNamespace(), tree);  // stays invalid without any parameter
        dynobs::ros1::NodeParams params =
            dynobs::ros1::ParamsFromTree(tree, ros::this_node::getName());
        dynobs::cli::UseProcessThreads(params.config);
        dynobs::ros1::StereoNode node(nh, pnh, std::move(params));
        ros::spin();
        code = node.exit_code();
    } catch (const std::exception& e) {
        ROS_FATAL("dynobs: %s", e.what());
        return 1;
    }
    return code;
}
