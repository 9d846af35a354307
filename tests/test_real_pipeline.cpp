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

#include "dynobs/config/config_yaml.hpp"
#include "dynobs/io/dataset.hpp"
#include "dynobs/io/detector_factory.hpp"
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

TEST(RealPipeline, BahnhofGivesPersonTracksAtPlausiblePositions) {
    const fs::path data_dir = fs::path(DYNOBS_SHARED_DIR) / "data";
    const fs::path eth = data_dir / "eth-bahnhof-stereo", models = data_dir / "yolo-fastest";
    if (!fs::is_directory(eth / "left") || !fs::exists(models / "yolo-fastest-1.1_body.weights")) {
        std::fprintf(stderr, "\n*** SKIPPING the real-frame pipeline test: %s is absent ***\n\n",
                     data_dir.string().c_str());
        GTEST_SKIP() << "shared data absent: " << data_dir;
    }
    const fs::path root = fs::path(__FILE__).parent_path().parent_path();
    const test::TempDir dir("real_pipeline");
    const std::string command = "bash '" + (root / "scripts" / "eth-dataset.sh").string() + "' '" +
                                eth.string() + "' '" + dir.dir() + "' > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;

    PipelineConfig config = LoadConfig((root / "config" / "eth-bahnhof.yaml").string());
    ASSERT_TRUE(config.detect_people);
    // The config's model paths are relative to the repository root; the test runs elsewhere.
    EXPECT_EQ(config.people_detector.model,
              "../shared/data/yolo-fastest/yolo-fastest-1.1_body.cfg");
    config.people_detector.model = (models / "yolo-fastest-1.1_body.cfg").string();
    config.people_detector.weights = (models / "yolo-fastest-1.1_body.weights").string();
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

}  // namespace
}  // namespace dynobs
