#include "dynobs_ros/bag_stream.hpp"

#include <dynobs_msgs/ImageBoxArray.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <map>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/stereo_pass.hpp"
#include "dynobs_ros/bag_contents.hpp"
#include "dynobs_ros/bag_errors.hpp"
#include "dynobs_ros/bag_poses.hpp"
#include "dynobs_ros/conversions.hpp"

namespace dynobs::ros1 {
namespace {

std::string StampText(const ros::Time& t) { return dynobs::StampText(t.sec, t.nsec); }

}  // namespace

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
    StereoPass<ImageMessage> pass{RecordingOptions{}};

    void Open();
    void Restart();
    bool AddNext(StereoPairer<ImageMessage>& pairer);
    std::optional<StereoFrame> NextFrame();
    std::optional<StereoFrame> MakeFrame(const ImageMessage& left, const ImageMessage& right);
    cv::Mat Decode(const ImageMessage& image, const std::string& topic,
                   const ImageSize& size) const;
    void DecidePoses();
};

void BagStream::Impl::Open() {
    OpenBag(bag, path);
    topics = ReadTopics(bag, path, options);
    model = ReadCamera(bag, path, options, topics);
    CheckPrincipalPoint(path + ": " + options.left_info(), model.camera);
    messages.push_back(PairingNote(path, options));
    messages.push_back(CameraNote(path, options, model));
    DecidePoses();
    if (!options.people_topic.empty()) {
        people = ReadPeople(bag, path, options.people_topic);
        messages.push_back(PeopleNote(path, options.people_topic, people.size()));
    }
    expected = ReadingBag(path, [&] {
        rosbag::View left(bag, rosbag::TopicQuery(options.left_topic));
        return static_cast<size_t>(left.size());
    });
    Restart();
    pass.ReadFirst([this](auto& pairer) { return AddNext(pairer); },
                   [this](const auto& l, const auto& r) { return MakeFrame(l, r); }, path, options,
                   "tf " + options.world_frame + " -> " + topics.left_frame);
}

void BagStream::Impl::DecidePoses() {
    poses.emplace(bag, path);
    has_poses =
        !topics.left_frame.empty() && poses->Connects(options.world_frame, topics.left_frame);
    messages.push_back(has_poses ? TfPosesNote(path, options.world_frame, topics.left_frame,
                                               poses->dynamic_transforms(),
                                               poses->static_transforms())
                                 : NoTfPosesNote(path, options, topics.left_frame));
    if (poses->refused_transforms() > 0)
        messages.push_back(RefusedTransformsNote(path, "tf2", poses->refused_transforms()));
}

void BagStream::Impl::Restart() {
    ReadingBag(path, [&] {
        view = std::make_unique<rosbag::View>(bag, rosbag::TopicQuery(std::vector<std::string>{
                                                       options.left_topic, options.right_topic}));
        it = view->begin();
    });
    pass = StereoPass<ImageMessage>(options);
}

bool BagStream::Impl::AddNext(StereoPairer<ImageMessage>& pairer) {
    return ReadingBag(path, [&] {
        if (it == view->end()) return false;
        const rosbag::MessageInstance& m = *it;
        const bool left = m.getTopic() == options.left_topic;
        ImageMessage image = ReadImage(m, path, left ? topics.left_type : topics.right_type);
        const std::int64_t stamp = static_cast<std::int64_t>(image.header().stamp.toNSec());
        pairer.Add(left, stamp, std::move(image));
        ++it;
        return true;
    });
}

std::optional<StereoFrame> BagStream::Impl::NextFrame() {
    return pass.Next([this](auto& pairer) { return AddNext(pairer); },
                     [this](const auto& l, const auto& r) { return MakeFrame(l, r); });
}

cv::Mat BagStream::Impl::Decode(const ImageMessage& image, const std::string& topic,
                                const ImageSize& size) const {
    cv::Mat mat = image.Decode(path + ": " + topic);
    CheckImageSize(mat, size.width, size.height, path, topic, size.info_topic,
                   StampText(image.header().stamp));
    return mat;
}

std::optional<StereoFrame> BagStream::Impl::MakeFrame(const ImageMessage& left,
                                                      const ImageMessage& right) {
    const ros::Time& stamp = left.header().stamp;
    const std::string& frame_id = left.header().frame_id;
    std::optional<StereoFrame> frame = pass.PosedFrame(
        ToSeconds(stamp), StampText(stamp), model, has_poses,
        [&] { return poses->At(options.world_frame, frame_id, stamp, options.pose_tolerance_s); },
        path, options, "tf '" + options.world_frame + "' -> '" + frame_id + "'");
    if (!frame) return std::nullopt;
    const cv::Mat l = Decode(left, options.left_topic, topics.left_size);  // the left one first
    SetFrameImages(*frame, l, Decode(right, options.right_topic, topics.right_size), model, path,
                   options);
    if (const auto boxes = people.find(static_cast<std::int64_t>(stamp.toNSec()));
        boxes != people.end())
        frame->people = boxes->second;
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

std::optional<StereoFrame> BagStream::Next() { return impl_->NextFrame(); }

void BagStream::Rewind() { impl_->Restart(); }
size_t BagStream::expected_frames() const { return impl_->expected; }
const PinholeCamera& BagStream::camera() const { return impl_->model.camera; }
bool BagStream::has_poses() const { return impl_->has_poses; }
std::vector<std::string> BagStream::messages() const { return impl_->messages; }
const std::string& BagStream::name() const { return impl_->path; }
const BagOptions& BagStream::options() const { return impl_->options; }

std::string BagStream::PassSummary() const { return impl_->pass.Summary(impl_->path); }

}  // namespace dynobs::ros1
