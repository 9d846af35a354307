#include "dynobs_ros/bag_stream.hpp"

#include <dynobs_msgs/ImageBoxArray.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>

#include "dynobs/io/errors.hpp"
#include "dynobs_ros/bag_contents.hpp"
#include "dynobs_ros/bag_errors.hpp"
#include "dynobs_ros/bag_poses.hpp"
#include "dynobs_ros/conversions.hpp"
#include "dynobs_ros/stereo_pairing.hpp"

namespace dynobs::ros1 {
namespace {

std::string Seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g s", s);
    return text;
}

std::string SizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

std::string StampText(const ros::Time& t) {
    char text[32];
    std::snprintf(text, sizeof text, "%u.%09u", t.sec, t.nsec);
    return text;
}

}  // namespace

std::string InfoTopicOf(const std::string& image_topic) {
    std::string topic = image_topic;
    const std::string transport = "/compressed";
    if (topic.size() > transport.size() &&
        topic.compare(topic.size() - transport.size(), transport.size(), transport) == 0)
        topic.resize(topic.size() - transport.size());
    const size_t slash = topic.rfind('/');
    return (slash == std::string::npos ? std::string() : topic.substr(0, slash + 1)) +
           "camera_info";
}

std::string Validate(const BagOptions& o) {
    if (o.left_topic.empty() || o.right_topic.empty()) return "left_topic, right_topic: needed";
    if (o.left_topic == o.right_topic) return "left_topic and right_topic must differ";
    if (o.world_frame.empty()) return "world_frame must not be empty";
    if (!(std::isfinite(o.max_stereo_dt_s) && o.max_stereo_dt_s >= 0.0 && o.max_stereo_dt_s <= 1.0))
        return "max_stereo_dt_s must be in [0, 1] s";
    if (!(std::isfinite(o.pose_tolerance_s) && o.pose_tolerance_s >= 0.0))
        return "pose_tolerance_s must be a non-negative number of seconds";
    if (o.queue_size < 1) return "queue_size must be at least 1";
    return {};
}

struct BagStream::Impl {
    std::string path;
    BagOptions options;
    rosbag::Bag bag;
    BagTopics topics;
    StereoCameraModel model;
    std::optional<BagPoses> poses;
    bool has_poses{false};
    std::map<std::int64_t, std::vector<Box2D>> people;
    size_t expected{0};
    std::vector<std::string> messages;
    // The pass: the view in record order, the pairing, what was left out.
    std::unique_ptr<rosbag::View> view;
    rosbag::View::iterator it;
    StereoPairer<ImageMessage> pairer{{}};
    size_t pairs{0}, frames{0}, no_pose{0};
    std::optional<StereoFrame> first;  ///< read by the constructor, returned by the first Next

    void Open();
    void Restart();
    std::optional<StereoPairer<ImageMessage>::Pair> NextPair();
    std::optional<StereoFrame> NextFrame();
    std::optional<StereoFrame> MakeFrame(const ImageMessage& left, const ImageMessage& right);
    cv::Mat Decode(const ImageMessage& image, const std::string& topic,
                   const ImageSize& size) const;
    void DecidePoses();
    [[noreturn]] void NoPair() const;
};

void BagStream::Impl::Open() {
    OpenBag(bag, path);
    topics = ReadTopics(bag, path, options);
    model = ReadCamera(bag, path, options, topics);
    CheckPrincipalPoint(path + ": " + options.left_info(), model.camera);
    messages.push_back(path + ": stereo pairs of " + options.left_topic + " and " +
                       options.right_topic + " at " +
                       (options.max_stereo_dt_s > 0.0
                            ? "the nearest header stamps within " + Seconds(options.max_stereo_dt_s)
                            : std::string("equal header stamps")));
    messages.push_back(CameraNote(path, options, model));
    DecidePoses();
    if (!options.people_topic.empty()) {
        people = ReadPeople(bag, path, options.people_topic);
        messages.push_back(path + ": people boxes of " + options.people_topic + " (" +
                           std::to_string(people.size()) +
                           " messages), matched to the left images by stamp");
    }
    expected = ReadingBag(path, [&] {
        rosbag::View left(bag, rosbag::TopicQuery(options.left_topic));
        return static_cast<size_t>(left.size());
    });
    Restart();
    first = NextFrame();
    if (!first && pairs == 0) NoPair();
    if (!first)
        throw InputError(path + ": no frame has a pose (tf " + options.world_frame + " -> " +
                         topics.left_frame + " at the left image stamps)");
}

void BagStream::Impl::DecidePoses() {
    poses.emplace(bag, path);
    const std::string edge = "'" + options.world_frame + "' -> '" + topics.left_frame + "'";
    has_poses =
        !topics.left_frame.empty() && poses->Connects(options.world_frame, topics.left_frame);
    if (has_poses)
        messages.push_back(path + ": poses from tf " + edge + " at each left image stamp (" +
                           std::to_string(poses->dynamic_transforms()) + " transforms on /tf, " +
                           std::to_string(poses->static_transforms()) + " on /tf_static)");
    else if (topics.left_frame.empty())
        messages.push_back(path + ": " + options.left_topic +
                           " has no header.frame_id: the poses come from the stereo odometry");
    else
        messages.push_back(path + ": no transform " + edge +
                           " in /tf, /tf_static: the poses come from the stereo odometry "
                           "(--world-frame names another world frame)");
    if (poses->refused_transforms() > 0)
        messages.push_back(path + ": tf2 refused " + std::to_string(poses->refused_transforms()) +
                           " transforms of /tf, /tf_static (NaN, a frame its own parent, not a "
                           "unit quaternion, a repeated stamp)");
}

[[noreturn]] void BagStream::Impl::NoPair() const {
    const auto gap = pairer.nearest_unpaired_gap_ns();
    const std::string nearest =
        gap ? "the nearest left/right stamp difference is " + Seconds(*gap * 1e-9)
            : "no right image to compare with";
    const std::string hint =
        gap ? "; --max-stereo-dt S pairs the nearest stamps within S >= " + Seconds(*gap * 1e-9)
            : "";
    throw InputError(path + ": " + options.left_topic + " and " + options.right_topic +
                     ": unsynchronisable stamps: no left image has a right image " +
                     (options.max_stereo_dt_s > 0.0 ? "within " + Seconds(options.max_stereo_dt_s)
                                                    : std::string("of the same header stamp")) +
                     " (" + nearest + ")" + (options.max_stereo_dt_s > 0.0 ? "" : hint));
}

void BagStream::Impl::Restart() {
    ReadingBag(path, [&] {
        view = std::make_unique<rosbag::View>(bag, rosbag::TopicQuery(std::vector<std::string>{
                                                       options.left_topic, options.right_topic}));
        it = view->begin();
    });
    StereoPairingConfig pairing;
    pairing.max_dt_ns = std::llround(options.max_stereo_dt_s * 1e9);
    pairing.queue_size = static_cast<size_t>(options.queue_size);
    pairer = StereoPairer<ImageMessage>(pairing);
    pairs = frames = no_pose = 0;
    first.reset();
}

std::optional<StereoPairer<ImageMessage>::Pair> BagStream::Impl::NextPair() {
    return ReadingBag(path, [&]() -> std::optional<StereoPairer<ImageMessage>::Pair> {
        while (true) {
            if (auto pair = pairer.Next(it == view->end())) return pair;
            if (it == view->end()) return std::nullopt;
            const rosbag::MessageInstance& m = *it;
            const bool left = m.getTopic() == options.left_topic;
            ImageMessage image = ReadImage(m, path, left ? topics.left_type : topics.right_type);
            const std::int64_t stamp = static_cast<std::int64_t>(image.header().stamp.toNSec());
            if (left)
                pairer.AddLeft(stamp, std::move(image));
            else
                pairer.AddRight(stamp, std::move(image));
            ++it;
        }
    });
}

std::optional<StereoFrame> BagStream::Impl::NextFrame() {
    while (auto pair = NextPair()) {
        ++pairs;
        if (auto frame = MakeFrame(pair->left.value, pair->right.value)) {
            ++frames;
            return frame;
        }
    }
    return std::nullopt;
}

cv::Mat BagStream::Impl::Decode(const ImageMessage& image, const std::string& topic,
                                const ImageSize& size) const {
    cv::Mat mat = image.Decode(path + ": " + topic);
    if (mat.cols != size.width || mat.rows != size.height)
        throw InputError(path + ": " + topic + ": image of " + SizeText(mat.cols, mat.rows) +
                         " at stamp " + StampText(image.header().stamp) +
                         ", but its camera_info (" + size.info_topic + ") says " +
                         SizeText(size.width, size.height));
    return mat;
}

std::optional<StereoFrame> BagStream::Impl::MakeFrame(const ImageMessage& left,
                                                      const ImageMessage& right) {
    const ros::Time& stamp = left.header().stamp;
    StereoFrame frame;
    frame.time_s = ToSeconds(stamp);
    frame.camera = model.camera;
    frame.image_name = StampText(stamp);
    frame.has_pose = has_poses;
    if (has_poses) {
        const BagPoses::Lookup pose =
            poses->At(options.world_frame, left.header().frame_id, stamp, options.pose_tolerance_s);
        if (!pose.T_target_source && options.skip_frames_without_pose) {
            ++no_pose;
            return std::nullopt;
        }
        if (!pose.T_target_source)
            throw InputError(path + ": no pose for the frame at t = " + Seconds(frame.time_s) +
                             " (" + options.left_topic + "): tf '" + options.world_frame +
                             "' -> '" + left.header().frame_id + "': " + pose.error +
                             "; run with --skip-missing-poses to skip such frames");
        frame.T_world_camera = RectifiedPose(*pose.T_target_source, model);
    }
    cv::Mat l = Decode(left, options.left_topic, topics.left_size);
    cv::Mat r = Decode(right, options.right_topic, topics.right_size);
    if (l.channels() != r.channels())
        throw InputError(path + ": " + options.right_topic + ": " + std::to_string(r.channels()) +
                         " channels but " + options.left_topic + " has " +
                         std::to_string(l.channels()));
    if (model.maps) {
        cv::remap(l, frame.left, model.maps->left1, model.maps->left2, cv::INTER_LINEAR);
        cv::remap(r, frame.right, model.maps->right1, model.maps->right2, cv::INTER_LINEAR);
    } else {
        frame.left = l;
        frame.right = r;
    }
    if (const auto boxes = people.find(static_cast<std::int64_t>(stamp.toNSec()));
        boxes != people.end())
        frame.people = boxes->second;
    return frame;
}

BagStream::BagStream(const std::string& bag_path, const BagOptions& options)
    : impl_(std::make_unique<Impl>()) {
    impl_->path = bag_path;
    impl_->options = options;
    if (const std::string error = Validate(options); !error.empty())
        throw InputError(bag_path + ": bag options: " + error);
    impl_->Open();
}

BagStream::~BagStream() = default;

std::optional<StereoFrame> BagStream::Next() {
    if (impl_->first) {
        std::optional<StereoFrame> frame = std::move(impl_->first);
        impl_->first.reset();
        return frame;
    }
    return impl_->NextFrame();
}

void BagStream::Rewind() { impl_->Restart(); }
size_t BagStream::expected_frames() const { return impl_->expected; }
const PinholeCamera& BagStream::camera() const { return impl_->model.camera; }
bool BagStream::has_poses() const { return impl_->has_poses; }
std::vector<std::string> BagStream::messages() const { return impl_->messages; }
const std::string& BagStream::name() const { return impl_->path; }
const BagOptions& BagStream::options() const { return impl_->options; }

std::string BagStream::PassSummary() const {
    const Impl& i = *impl_;
    std::string text = i.path + ": " + std::to_string(i.frames) + " frames; " +
                       std::to_string(i.pairer.left_dropped()) + " left and " +
                       std::to_string(i.pairer.right_dropped()) + " right images without a partner";
    if (i.no_pose > 0) text += "; " + std::to_string(i.no_pose) + " frames without a pose skipped";
    return text;
}

}  // namespace dynobs::ros1
