#include "dynobs_ros2/mcap_stream.hpp"

#include "dynobs/io/calibration.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/stereo_pass.hpp"
#include "dynobs_ros2/mcap_contents.hpp"

namespace dynobs::ros2 {

std::string Validate(const McapOptions& o) {
    if (std::string error = Validate(static_cast<const RecordingOptions&>(o)); !error.empty())
        return error;
    if (o.left_info() == o.right_info())
        return "left_info_topic and right_info_topic must differ (both " + o.left_info() + ")";
    if (!o.people_topic.empty() && (o.people_topic == o.left_topic ||
                                    o.people_topic == o.right_topic))
        return "people_topic must not be an image topic";
    if (o.odom_topic == o.left_topic || o.odom_topic == o.right_topic)
        return "odom_topic must not be an image topic";
    return {};
}

struct McapStream::Impl {
    enum class Poses { kNone, kTf, kOdometry };

    std::string path;
    McapOptions options;
    std::optional<McapRecording> recording;
    McapContents contents;
    StereoCameraModel model;
    Poses poses{Poses::kNone};
    std::vector<std::string> messages;
    // The pass: the recording in log-time order, the pairing, what was left out.
    StereoPass<Ros2Image> pass{RecordingOptions{}};

    void Open();
    void DecidePoses();
    void Restart();
    bool AddNext(StereoPairer<Ros2Image>& pairer);
    std::optional<StereoFrame> NextFrame();
    std::optional<StereoFrame> MakeFrame(const Ros2Image& left, const Ros2Image& right);
    cv::Mat Decode(const Ros2Image& image, const std::string& topic, const CameraInfo& info,
                   const std::string& info_topic) const;
};

void McapStream::Impl::Open() {
    recording.emplace(path);
    contents = ReadContents(*recording, options);
    model = CameraOf(contents, options, path);
    CheckPrincipalPoint(path + ": " + options.left_info(), model.camera);
    messages.push_back(PairingNote(path, options));
    messages.push_back(CameraNote(path, options, model));
    if (!options.people_topic.empty())
        messages.push_back(PeopleNote(path, options.people_topic, contents.people.size()));
    DecidePoses();
    Restart();
    pass.ReadFirst([this](auto& pairer) { return AddNext(pairer); },
                   [this](const auto& l, const auto& r) { return MakeFrame(l, r); }, path, options,
                   (poses == Poses::kTf ? "tf " + options.world_frame
                                        : options.odom_topic + " " + contents.odom_frame) +
                       " -> " + contents.left_frame);
}

void McapStream::Impl::DecidePoses() {
    const std::string& frame = contents.left_frame;
    const TfBuffer& tf = contents.tf;
    if (!frame.empty() && tf.Connects(options.world_frame, frame)) {
        poses = Poses::kTf;
        messages.push_back(TfPosesNote(path, options.world_frame, frame, tf.dynamic_transforms(),
                                       tf.static_transforms()));
    } else if (!options.odom_topic.empty()) {
        const std::string odom = "topic '" + options.odom_topic + "' (--odom-topic)";
        if (frame.empty())
            throw InputError(path + ": " + options.left_topic + " has no header.frame_id: the " +
                             odom + " poses cannot be put on the camera");
        if (!contents.odometry.Connects(contents.odom_frame, frame))
            throw InputError(path + ": " + odom + ": its frames '" + contents.odom_frame +
                             "' -> '" + contents.odom_child + "' do not reach the left image's "
                             "frame '" + frame + "' through /tf_static");
        poses = Poses::kOdometry;
        messages.push_back(path + ": no transform '" + options.world_frame + "' -> '" + frame +
                           "' in /tf, /tf_static: poses from " + options.odom_topic + " ('" +
                           contents.odom_frame + "' -> '" + contents.odom_child + "', " +
                           std::to_string(contents.odometry_messages) +
                           " messages) and /tf_static '" + contents.odom_child + "' -> '" +
                           frame + "' at each left image stamp");
        if (contents.odometry_refused > 0)
            messages.push_back(path + ": " + std::to_string(contents.odometry_refused) + " of " +
                               options.odom_topic + "'s poses refused (NaN, not a unit "
                               "quaternion, a repeated stamp, another frame)");
    } else {
        messages.push_back(NoTfPosesNote(path, options, frame));
    }
    if (tf.refused_transforms() > 0)
        messages.push_back(RefusedTransformsNote(path, "the tf buffer", tf.refused_transforms()));
}

void McapStream::Impl::Restart() {
    recording->Select({options.left_topic, options.right_topic});
    pass = StereoPass<Ros2Image>(options);
}

bool McapStream::Impl::AddNext(StereoPairer<Ros2Image>& pairer) {
    const std::optional<RecordedMessage> m = recording->Next();
    if (!m) return false;
    const bool left = m->topic() == options.left_topic;
    Ros2Image image = ReadImage(*recording, *m, left ? contents.left_type : contents.right_type);
    const std::int64_t stamp = StampNs(image.header.stamp, path);  // checked by ReadImage
    pairer.Add(left, stamp, std::move(image));
    return true;
}

std::optional<StereoFrame> McapStream::Impl::NextFrame() {
    return pass.Next([this](auto& pairer) { return AddNext(pairer); },
                     [this](const auto& l, const auto& r) { return MakeFrame(l, r); });
}

cv::Mat McapStream::Impl::Decode(const Ros2Image& image, const std::string& topic,
                                 const CameraInfo& info, const std::string& info_topic) const {
    cv::Mat mat = image.Decode(path + ": " + topic);
    CheckImageSize(mat, static_cast<int>(info.width), static_cast<int>(info.height), path, topic,
                   info_topic, StampText(image.header.stamp.sec, image.header.stamp.nanosec));
    return mat;
}

std::optional<StereoFrame> McapStream::Impl::MakeFrame(const Ros2Image& left,
                                                       const Ros2Image& right) {
    const Time& stamp = left.header.stamp;
    const bool tf = poses == Poses::kTf;
    const std::string& target = tf ? options.world_frame : contents.odom_frame;
    const std::string& source = left.header.frame_id;
    std::optional<StereoFrame> frame = pass.PosedFrame(
        StampSeconds(stamp.sec, stamp.nanosec), StampText(stamp.sec, stamp.nanosec), model,
        poses != Poses::kNone,
        [&] {
            return (tf ? contents.tf : contents.odometry)
                .At(target, source, StampNs(stamp, path), options.pose_tolerance_s);
        },
        path, options, (tf ? "tf '" : options.odom_topic + " '") + target + "' -> '" + source + "'");
    if (!frame) return std::nullopt;
    if (const auto boxes = contents.people.find(StampNs(stamp, path));
        boxes != contents.people.end())
        frame->people = boxes->second;
    const cv::Mat l = Decode(left, options.left_topic, contents.left_info, options.left_info());
    SetFrameImages(*frame, l,
                   Decode(right, options.right_topic, contents.right_info, options.right_info()),
                   model, path, options);
    return frame;
}

McapStream::McapStream(const std::string& path, const McapOptions& options)
    : impl_(std::make_unique<Impl>()) {
    impl_->path = path;
    impl_->options = options;
    if (const std::string error = Validate(options); !error.empty())
        throw InputError(path + ": recording options: " + error);
    impl_->Open();
}

McapStream::~McapStream() = default;

std::optional<StereoFrame> McapStream::Next() { return impl_->NextFrame(); }

void McapStream::Rewind() { impl_->Restart(); }
size_t McapStream::expected_frames() const { return impl_->contents.left_images; }
const PinholeCamera& McapStream::camera() const { return impl_->model.camera; }
bool McapStream::has_poses() const { return impl_->poses != Impl::Poses::kNone; }
std::vector<std::string> McapStream::messages() const { return impl_->messages; }
const std::string& McapStream::name() const { return impl_->path; }
const McapOptions& McapStream::options() const { return impl_->options; }

std::string McapStream::PassSummary() const { return impl_->pass.Summary(impl_->path); }

}  // namespace dynobs::ros2
