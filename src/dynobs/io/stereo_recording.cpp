#include "dynobs/io/stereo_recording.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "dynobs/io/errors.hpp"

namespace dynobs {
namespace {

std::string Seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g s", s);
    return text;
}

std::string SizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

std::string Joined(const std::vector<std::string>& items, const char* separator) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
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

std::string Validate(const RecordingOptions& o) {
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

std::string StampText(std::int64_t sec, std::uint32_t nanosec) {
    char text[48];
    std::snprintf(text, sizeof text, "%lld.%09u", static_cast<long long>(sec), nanosec);
    return text;
}

double StampSeconds(std::int64_t sec, std::uint32_t nanosec) {
    const std::string text = StampText(sec, nanosec);
    double seconds = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), seconds);  // correctly rounded
    return seconds;
}

std::string RequireTopic(const TopicTypes& topics, const std::string& path,
                         const std::string& topic, const std::vector<std::string>& allowed,
                         const std::string& role, const std::string& container) {
    const auto it = topics.find(topic);
    if (it == topics.end()) {
        std::vector<std::string> alike;
        for (const auto& [name, types] : topics)
            for (const std::string& a : allowed)
                if (types.count(a)) alike.push_back("'" + name + "'");
        throw InputError(path + ": topic '" + topic + "' (" + role + ") is not in the " +
                         container + "; its " + Joined(allowed, " or ") +
                         " topics: " + (alike.empty() ? "none" : Joined(alike, ", ")));
    }
    const std::set<std::string>& types = it->second;
    if (types.size() != 1 ||
        std::find(allowed.begin(), allowed.end(), *types.begin()) == allowed.end())
        throw InputError(path + ": topic '" + topic + "' (" + role + ") has type '" +
                         Joined({types.begin(), types.end()}, "', '") + "', expected " +
                         Joined(allowed, " or "));
    return *types.begin();
}

std::string PairingNote(const std::string& path, const RecordingOptions& o) {
    return path + ": stereo pairs of " + o.left_topic + " and " + o.right_topic + " at " +
           (o.max_stereo_dt_s > 0.0
                ? "the nearest header stamps within " + Seconds(o.max_stereo_dt_s)
                : std::string("equal header stamps"));
}

Box2D CheckedPeopleBox(float x, float y, float width, float height, float score,
                       const std::string& where) {
    for (const float v : {x, y, width, height, score})
        if (!std::isfinite(v)) throw InputError(where + ": non-finite value");
    if (!(width > 0.f) || !(height > 0.f))
        throw InputError(where + ": width and height must be positive");
    if (score < 0.f || score > 1.f) throw InputError(where + ": score must be in [0, 1]");
    Box2D box;
    box.x = x;
    box.y = y;
    box.w = width;
    box.h = height;
    box.score = score;
    return box;
}

std::string PeopleNote(const std::string& path, const std::string& topic, size_t messages) {
    return path + ": people boxes of " + topic + " (" + std::to_string(messages) +
           " messages), matched to the left images by stamp";
}

std::string CameraNote(const std::string& path, const RecordingOptions& o,
                       const StereoCameraModel& model) {
    const PinholeCamera& c = model.camera;
    std::ostringstream note;
    note << path << ": camera from " << o.left_info() << " and " << o.right_info() << ": fx "
         << c.fx << ", fy " << c.fy << ", cx " << c.cx << ", cy " << c.cy << " px, baseline "
         << c.baseline_m << " m, " << c.width << "x" << c.height;
    if (model.maps) note << "; the raw images are rectified with their K, D, R and P";
    return note.str();
}

std::string TfPosesNote(const std::string& path, const std::string& world_frame,
                        const std::string& frame, size_t dynamic, size_t statics) {
    return path + ": poses from tf '" + world_frame + "' -> '" + frame +
           "' at each left image stamp (" + std::to_string(dynamic) + " transforms on /tf, " +
           std::to_string(statics) + " on /tf_static)";
}

std::string NoTfPosesNote(const std::string& path, const RecordingOptions& o,
                          const std::string& frame) {
    if (frame.empty())
        return path + ": " + o.left_topic +
               " has no header.frame_id: the poses come from the stereo odometry";
    return path + ": no transform '" + o.world_frame + "' -> '" + frame +
           "' in /tf, /tf_static: the poses come from the stereo odometry "
           "(--world-frame names another world frame)";
}

std::string RefusedTransformsNote(const std::string& path, const std::string& who, size_t n) {
    return path + ": " + who + " refused " + std::to_string(n) +
           " transforms of /tf, /tf_static (NaN, a frame its own parent, not a unit quaternion, "
           "a repeated stamp)";
}

void ThrowUnsynchronisable(const std::string& path, const RecordingOptions& o,
                           std::optional<std::int64_t> gap) {
    const std::string nearest =
        gap ? "the nearest left/right stamp difference is " + Seconds(*gap * 1e-9)
            : "no right image to compare with";
    const std::string hint =
        gap ? "; --max-stereo-dt S pairs the nearest stamps within S >= " + Seconds(*gap * 1e-9)
            : "";
    throw InputError(path + ": " + o.left_topic + " and " + o.right_topic +
                     ": unsynchronisable stamps: no left image has a right image " +
                     (o.max_stereo_dt_s > 0.0 ? "within " + Seconds(o.max_stereo_dt_s)
                                              : std::string("of the same header stamp")) +
                     " (" + nearest + ")" + (o.max_stereo_dt_s > 0.0 ? "" : hint));
}

void ThrowNoPose(const std::string& path, const RecordingOptions& o, double time_s,
                 const std::string& edge, const std::string& reason) {
    throw InputError(path + ": no pose for the frame at t = " + Seconds(time_s) + " (" +
                     o.left_topic + "): " + edge + ": " + reason +
                     "; run with --skip-missing-poses to skip such frames");
}

void CheckImageSize(const cv::Mat& image, int width, int height, const std::string& path,
                    const std::string& topic, const std::string& info_topic,
                    const std::string& stamp) {
    if (image.cols != width || image.rows != height)
        throw InputError(path + ": " + topic + ": image of " + SizeText(image.cols, image.rows) +
                         " at stamp " + stamp + ", but its camera_info (" + info_topic +
                         ") says " + SizeText(width, height));
}

void SetFrameImages(StereoFrame& frame, const cv::Mat& l, const cv::Mat& r,
                    const StereoCameraModel& model, const std::string& path,
                    const RecordingOptions& o) {
    if (l.channels() != r.channels())
        throw InputError(path + ": " + o.right_topic + ": " + std::to_string(r.channels()) +
                         " channels but " + o.left_topic + " has " + std::to_string(l.channels()));
    if (model.maps) {
        cv::remap(l, frame.left, model.maps->left1, model.maps->left2, cv::INTER_LINEAR);
        cv::remap(r, frame.right, model.maps->right1, model.maps->right2, cv::INTER_LINEAR);
    } else {
        frame.left = l;
        frame.right = r;
    }
}

std::string PassSummaryText(const std::string& path, size_t frames, size_t left_dropped,
                            size_t right_dropped, size_t no_pose) {
    std::string text = path + ": " + std::to_string(frames) + " frames; " +
                       std::to_string(left_dropped) + " left and " +
                       std::to_string(right_dropped) + " right images without a partner";
    if (no_pose > 0) text += "; " + std::to_string(no_pose) + " frames without a pose skipped";
    return text;
}

}  // namespace dynobs
