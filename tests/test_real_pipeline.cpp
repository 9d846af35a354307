/// The whole pipeline on real frames: the 11 ETH BAHNHOF stereo pairs of ../shared/data, made a
/// dataset by scripts/eth-dataset.sh (fixed pose 0.97 m above the ground), config/eth-bahnhof.yaml
/// with the Darknet Yolo-Fastest body model (docs/people-detector.md, "The whole pipeline on real
/// frames"). Skips, loudly, when the shared data is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "dynobs/config/config_yaml.hpp"
#include "dynobs/core/point_cloud.hpp"
#include "dynobs/io/calibration.hpp"
#include "dynobs/io/dataset.hpp"
#include "dynobs/io/detector_factory.hpp"
#include "eth_annotations.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

/// One frame of a track classified as person.
struct PersonSample {
    int frame{0};
    Eigen::Vector2d xy;        ///< Kalman x-y [m]
    Eigen::Vector2d velocity;  ///< [m/s]
    Eigen::Vector3f min, max;  ///< cluster bounding box [m]
};

/// The median of f over the samples of a track.
template <typename F>
float Median(const std::vector<PersonSample>& track, F f) {
    std::vector<float> v;
    for (const PersonSample& s : track) v.push_back(f(s));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

/// The person samples by track id of the pipeline over the dataset.
std::map<int, std::vector<PersonSample>> PersonTracks(const StereoDataset& data,
                                                      const PipelineConfig& config) {
    Pipeline pipeline(config, nullptr, MakePeopleDetector(config.people_detector));
    std::map<int, std::vector<PersonSample>> people;
    for (size_t i = 0; i < data.size(); ++i) {
        const FrameResult r = pipeline.Process(data.Frame(i));
        for (const TrackedObject& o : r.objects) {
            if (o.object_class != ObjectClass::kPerson) continue;
            people[o.track_id].push_back({static_cast<int>(i), o.filtered_position, o.velocity,
                                          o.cluster.min, o.cluster.max});
            std::printf(
                "frame %2zu track %3d: x %6.2f y %6.2f m, vx %5.2f vy %5.2f m/s, "
                "z %.2f..%.2f m\n",
                i, o.track_id, o.filtered_position.x(), o.filtered_position.y(), o.velocity.x(),
                o.velocity.y(), o.cluster.min.z(), o.cluster.max.z());
        }
    }
    return people;
}

const fs::path kDataDir = fs::path(DYNOBS_SHARED_DIR) / "data";
const fs::path kEth = kDataDir / "eth-bahnhof-stereo", kModels = kDataDir / "yolo-fastest";
const fs::path kRoot = DYNOBS_SOURCE_DIR;

bool SharedDataPresent() {
    if (fs::is_directory(kEth / "left") && fs::exists(kModels / "yolo-fastest-1.1_body.weights"))
        return true;
    std::fprintf(stderr, "\n*** SKIPPING the real-frame pipeline test: %s is absent ***\n\n",
                 kDataDir.string().c_str());
    return false;
}

/// The BAHNHOF frames made a dataset in `dir` by scripts/eth-dataset.sh with `options`.
void MakeDataset(const test::TempDir& dir, const std::string& options) {
    const std::string command = "bash '" + (kRoot / "scripts" / "eth-dataset.sh").string() +
                                "' '" + kEth.string() + "' '" + dir.dir() + "' " + options +
                                " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

/// config/eth-bahnhof.yaml with the model paths made absolute (they are relative to the
/// repository root; the test runs elsewhere).
PipelineConfig BahnhofConfig() {
    PipelineConfig config = LoadConfig((kRoot / "config" / "eth-bahnhof.yaml").string());
    EXPECT_TRUE(config.detect_people);
    EXPECT_EQ(config.people_detector.model,
              "../shared/data/yolo-fastest/yolo-fastest-1.1_body.cfg");
    config.people_detector.model = (kModels / "yolo-fastest-1.1_body.cfg").string();
    config.people_detector.weights = (kModels / "yolo-fastest-1.1_body.weights").string();
    return config;
}

TEST(RealPipeline, BahnhofGivesPersonTracksAtPlausiblePositions) {
    if (!SharedDataPresent()) GTEST_SKIP() << "shared data absent: " << kDataDir;
    const test::TempDir dir("real_pipeline");
    MakeDataset(dir, "");
    const PipelineConfig config = BahnhofConfig();
    const StereoDataset data = StereoDataset::Open(dir.dir());
    ASSERT_EQ(data.size(), 11u);
    ASSERT_TRUE(data.rectifies());
    const std::map<int, std::vector<PersonSample>> people = PersonTracks(data, config);

    // Measured (2026-12-13): 6 person track ids, 4 of them persons in >= 6 frames: the man in
    // the red jacket walking towards the camera (x 5.8 -> 4.4 m, 10 frames), the man in the
    // black coat (9.7 -> 8.2 m, left, split into two ids at frame 3), someone at 12.5 m on the
    // left and a woman at 14.7 m on the right (7 frames each).
    int long_tracks = 0, samples = 0;
    for (const auto& [id, track] : people) {
        long_tracks += track.size() >= 5;
        for (const PersonSample& s : track) {
            ++samples;
            // Everyone walks on the pavement ahead, within l_d, 3 to 16 m away.
            EXPECT_GT(s.xy.x(), 3.0) << "track " << id << " frame " << s.frame;
            EXPECT_LT(s.xy.x(), 16.0) << "track " << id << " frame " << s.frame;
            EXPECT_LT(std::abs(s.xy.y()), 5.5) << "track " << id << " frame " << s.frame;
        }
        if (track.size() < 5) continue;
        // Feet to head: the clusters reach down to the ground crop l_g = 0.15 m and up to the
        // trunk or head (measured medians 0.15-0.17 m and 1.39-1.79 m). A wrong camera height
        // or pitch moves them: with the pose fitted to the WLS-bent ground (1.26 m, pitch 6.3
        // deg) one track's median top fell to 0.53 m and this failed.
        EXPECT_LT(Median(track, [](const PersonSample& s) { return s.min.z(); }), 0.3f) << id;
        EXPECT_GT(Median(track, [](const PersonSample& s) { return s.max.z(); }), 1.25f) << id;
    }
    EXPECT_GE(long_tracks, 3);
    EXPECT_LE(people.size(), 8u);
    EXPECT_GE(samples, 28);  // measured 33 of the 44 possible (4 people x 11 frames)

    // The nearest person: the man in the red jacket, in front of the camera and approaching it
    // at about 2 m/s (his walk plus the platform's push: the pose is fixed).
    const std::vector<PersonSample>* nearest = nullptr;
    for (const auto& [id, track] : people)
        if (!track.empty() && track.back().xy.x() < 6.0) nearest = &track;
    ASSERT_NE(nearest, nullptr) << "no person track nearer than 6 m";
    ASSERT_GE(nearest->size(), 9u);  // measured 10: a person from frame 1 on
    const PersonSample &first = nearest->front(), &last = nearest->back();
    EXPECT_NEAR(first.xy.x(), 5.75, 0.4);
    EXPECT_NEAR(last.xy.x(), 4.4, 0.4);
    EXPECT_LT(std::abs(last.xy.y()), 0.8);
    EXPECT_LT(last.velocity.x(), -1.2);
    EXPECT_GT(last.velocity.x(), -3.0);
    // Feet to head: from the ground crop to above 1.6 m (measured 0.15..1.79 m).
    EXPECT_LT(last.min.z(), 0.3f);
    EXPECT_GT(last.max.z(), 1.6f);

    // People at the other depths: 8-10 m, about 12.5 m and about 15 m.
    const auto seen_at = [&](double x_min, double x_max) {
        for (const auto& [id, track] : people)
            for (const PersonSample& s : track)
                if (s.xy.x() >= x_min && s.xy.x() <= x_max) return true;
        return false;
    };
    EXPECT_TRUE(seen_at(8.0, 10.0));
    EXPECT_TRUE(seen_at(11.5, 13.5));
    EXPECT_TRUE(seen_at(14.0, 15.5));
}

/// The annotated people boxes of a raw left image in the rectified image: each box's outline
/// mapped through the rectification, and its bounding box taken.
std::vector<cv::Rect2f> RectifiedBoxes(const std::vector<cv::Rect2f>& raw, const Calibration& calib) {
    cv::Mat K, D, R, P;
    cv::eigen2cv(calib.rig->K1, K);
    D = cv::Mat(calib.rig->D1, true);
    cv::eigen2cv(calib.R_rect_raw, R);
    P = (cv::Mat_<double>(3, 3) << calib.camera.fx, 0, calib.camera.cx, 0, calib.camera.fy,
         calib.camera.cy, 0, 0, 1);
    std::vector<cv::Rect2f> out;
    for (const cv::Rect2f& b : raw) {
        std::vector<cv::Point2f> outline, mapped;
        for (int k = 0; k <= 10; ++k) {
            const float a = k / 10.f;
            outline.emplace_back(b.x + a * b.width, b.y);
            outline.emplace_back(b.x + a * b.width, b.y + b.height);
            outline.emplace_back(b.x, b.y + a * b.height);
            outline.emplace_back(b.x + b.width, b.y + a * b.height);
        }
        cv::undistortPoints(outline, mapped, K, D, R, P);
        out.push_back(cv::boundingRect(mapped));
    }
    return out;
}

/// Points of the filtered clouds outside the annotated people boxes (frames 1-10), and of
/// them those classified dynamic (voted moving) and person (the detector's fusion).
struct StreetPoints {
    int outside{0}, dynamic{0}, person{0};
    double NotDynamic() const { return 1.0 - static_cast<double>(dynamic) / outside; }
    double NotMoving() const { return 1.0 - static_cast<double>(dynamic + person) / outside; }
};

/// Runs the BAHNHOF dataset in `dir` and counts its street points; with `own_poses`, checks
/// each frame's ground against z = 0 on the way.
StreetPoints RunBahnhof(const test::TempDir& dir, bool own_poses) {
    const PipelineConfig config = BahnhofConfig();
    const StereoDataset data = StereoDataset::Open(dir.dir());
    EXPECT_EQ(data.has_poses(), !own_poses);
    const Calibration calib = LoadCalibration((fs::path(dir.dir()) / "calib.yaml").string());
    const auto annotations = test::ReadIdl((kEth / "annotations" / "bahnhof-annot.idl").string());
    Pipeline pipeline(config, nullptr, MakePeopleDetector(config.people_detector));
    SgbmDisparity sgbm(config.stereo);
    StreetPoints street;
    int annotated_frames = 0;
    for (size_t i = 0; i < data.size(); ++i) {
        const StereoFrame frame = data.Frame(i);
        const FrameResult r = pipeline.Process(frame);
        EXPECT_EQ(r.odometry.estimated, own_poses);
        EXPECT_FALSE(r.odometry.flagged) << "frame " << i;
        if (own_poses) {
            // The ground of this frame, fitted on its own cloud and put into the world by the
            // estimated pose: it stays at z = 0 (the world frame is the first frame's ground).
            const GroundFit ground = FitGround(
                DisparityToCloud(sgbm.Compute(frame.left, frame.right), sgbm.CameraAt(frame.camera)),
                config.odometry);
            EXPECT_TRUE(ground.ok) << "frame " << i;
            const Eigen::Vector3d foot =
                r.T_world_camera * (ground.T_world_camera.inverse() * Eigen::Vector3d::Zero());
            const Eigen::Vector3d& c = r.T_world_camera.translation();
            std::printf("frame %2zu: camera at x %.3f y %.3f z %.3f m, the ground below it at z "
                        "%+.3f m, %d inliers\n", i, c.x(), c.y(), c.z(), foot.z(), r.odometry.inliers);
            EXPECT_NEAR(foot.z(), 0.0, 0.05) << "frame " << i;
        }
        const auto it = annotations.find("left/" + frame.image_name);
        if (it == annotations.end()) continue;
        ++annotated_frames;
        const std::vector<cv::Rect2f> boxes = RectifiedBoxes(it->second, calib);
        const Eigen::Isometry3f T_cw = r.T_world_camera.inverse().cast<float>();
        for (size_t p = 0; p < r.filtered.size(); ++p) {
            const auto uv = frame.camera.Project(T_cw * r.filtered[p]);
            if (!uv) continue;
            bool in_box = false;
            for (const cv::Rect2f& b : boxes)
                in_box = in_box || (uv->x() >= b.x - 5 && uv->x() <= b.x + b.width + 5 &&
                                    uv->y() >= b.y - 5 && uv->y() <= b.y + b.height + 5);
            if (in_box) continue;
            ++street.outside;
            const int label = r.point_labels[p];
            if (label < 0) continue;
            const ObjectClass c = r.objects[static_cast<size_t>(label)].object_class;
            street.dynamic += c == ObjectClass::kDynamic;
            street.person += c == ObjectClass::kPerson;
        }
    }
    EXPECT_EQ(annotated_frames, 10);
    return street;
}

TEST(RealPipeline, BahnhofOnItsOwnStereoOdometryKeepsTheGroundAtZeroAndTheStreetStatic) {
    if (!SharedDataPresent()) GTEST_SKIP() << "shared data absent: " << kDataDir;
    const test::TempDir own("real_pipeline_odometry"), fixed("real_pipeline_fixed");
    MakeDataset(own, "--no-poses");
    MakeDataset(fixed, "");
    const StreetPoints on_odometry = RunBahnhof(own, true);
    const StreetPoints on_fixed_pose = RunBahnhof(fixed, false);
    for (const auto& [name, s] : {std::pair{"stereo odometry", on_odometry},
                                  std::pair{"fixed pose", on_fixed_pose}})
        std::printf("%s: %d points outside the annotated people, %d dynamic (%.1f %% not), %d "
                    "person (%.1f %% neither)\n", name, s.outside, s.dynamic, 100.0 * s.NotDynamic(),
                    s.person, 100.0 * s.NotMoving());
    ASSERT_GT(on_odometry.outside, 1000);
    // The street is not voted moving any more (the invented fixed pose made it move towards the
    // camera at the platform's speed). Person points outside the boxes are the detector's (a
    // false person on a shop sign at 13 m; docs/odometry.md), not the vote's.
    EXPECT_GE(on_odometry.NotDynamic(), 0.95);
    EXPECT_LT(on_odometry.dynamic, on_fixed_pose.dynamic);
}

}  // namespace
}  // namespace dynobs
