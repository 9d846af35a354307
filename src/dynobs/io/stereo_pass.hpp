#pragma once
/// One pass over a ROS recording's stereo images, ROS 1 bag (BagStream) or ROS 2 MCAP
/// (McapStream) alike: the images a source adds are paired by stamp (StereoPairer), each pair
/// made into a frame (PosedFrame: or skipped, having no pose), and what was left out counted. The first frame
/// is read when the stream opens, so that a recording without one fails there, and is kept for
/// the first Next.
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/stereo_pairing.hpp"
#include "dynobs/io/stereo_recording.hpp"

namespace dynobs {

/// The pairing of `options`: max_stereo_dt_s in ns, queue_size.
inline StereoPairingConfig PairingOf(const RecordingOptions& options) {
    StereoPairingConfig pairing;
    pairing.max_dt_ns = std::llround(options.max_stereo_dt_s * 1e9);
    pairing.queue_size = static_cast<size_t>(options.queue_size);
    return pairing;
}

/// Image: what travels with a stamp (the message).
template <typename Image>
class StereoPass {
public:
    explicit StereoPass(const RecordingOptions& options) : pairer_(PairingOf(options)) {}

    /// The next frame. `add(pairer)` adds the source's next image to `pairer` (AddLeft or
    /// AddRight with its stamp) and returns false when none is left; `make(left, right)` makes
    /// the frame of a pair, nullopt to skip it (PosedFrame).
    template <typename Add, typename Make>
    std::optional<StereoFrame> Next(Add&& add, Make&& make) {
        if (first_) return std::exchange(first_, std::nullopt);
        while (auto pair = NextPair(add)) {
            ++pairs_;
            if (auto frame = make(pair->left.value, pair->right.value)) {
                ++frames_;
                return frame;
            }
        }
        return std::nullopt;
    }

    /// Reads the first frame for the first Next. InputError when no image pairs (what the
    /// pairing saw, ThrowUnsynchronisable) or no pair has a pose: "PATH: no frame has a pose
    /// (POSES at the left image stamps)".
    template <typename Add, typename Make>
    void ReadFirst(Add&& add, Make&& make, const std::string& path, const RecordingOptions& options,
                   const std::string& poses) {
        first_ = Next(add, make);
        if (!first_ && pairs_ == 0)
            ThrowUnsynchronisable(path, options, pairer_.nearest_unpaired_gap_ns());
        if (!first_)
            throw InputError(path + ": no frame has a pose (" + poses +
                             " at the left image stamps)");
    }

    /// A frame at `time_s` named `name`, without its images yet: the model's camera and, where
    /// `has_pose`, the rectified T_world_camera that `look_up()` finds (a struct with
    /// optional T_target_source and error). nullopt when it finds none and the options skip such
    /// frames (counted); else ThrowNoPose naming `edge`.
    template <typename LookUp>
    std::optional<StereoFrame> PosedFrame(double time_s, std::string name,
                                          const StereoCameraModel& model, bool has_pose,
                                          LookUp&& look_up, const std::string& path,
                                          const RecordingOptions& options,
                                          const std::string& edge) {
        StereoFrame frame;
        frame.time_s = time_s;
        frame.camera = model.camera;
        frame.image_name = std::move(name);
        frame.has_pose = has_pose;
        if (!has_pose) return frame;
        const auto pose = look_up();
        if (!pose.T_target_source && options.skip_frames_without_pose) {
            ++no_pose_;
            return std::nullopt;
        }
        if (!pose.T_target_source) ThrowNoPose(path, options, time_s, edge, pose.error);
        frame.T_world_camera = RectifiedPose(*pose.T_target_source, model);
        return frame;
    }
    /// PassSummaryText of the pass so far.
    std::string Summary(const std::string& path) const {
        return PassSummaryText(path, frames_, pairer_.left_dropped(), pairer_.right_dropped(),
                               no_pose_);
    }

private:
    using Pair = typename StereoPairer<Image>::Pair;

    template <typename Add>
    std::optional<Pair> NextPair(Add& add) {
        while (true) {
            if (auto pair = pairer_.Next(read_all_)) return pair;
            if (read_all_) return std::nullopt;
            read_all_ = !add(pairer_);
        }
    }

    StereoPairer<Image> pairer_;
    bool read_all_{false};
    size_t pairs_{0}, frames_{0}, no_pose_{0};
    std::optional<StereoFrame> first_;
};

}  // namespace dynobs
