/// `dynobs fault`'s dataset transforms (issue 12): what each does to the frames, and the
/// faulted folder read back with its ground truth consistent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "dynobs/faults/dataset_faults.hpp"
#include "dynobs/io/dataset.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/poses.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;

std::vector<double> Times(int n) {
    std::vector<double> t;
    for (int i = 0; i < n; ++i) t.push_back(0.05 * i);
    return t;
}

FaultConfig Fault(FaultKind kind) {
    FaultConfig c;
    c.kind = kind;
    return c;
}

TEST(DatasetFaults, EveryKindHasItsName) {
    for (const std::string& name : FaultKindNames())
        EXPECT_EQ(FaultKindNames()[static_cast<size_t>(ParseFaultKind(name))], name);
    EXPECT_THROW(ParseFaultKind("gremlins"), InputError);
    EXPECT_EQ(Validate(FaultConfig{}), "");
    FaultConfig c;
    c.sides = "top";
    EXPECT_EQ(Validate(c).rfind("sides", 0), 0u);
}

TEST(DatasetFaults, DropRemovesTenPercentSeeded) {
    const FaultPlan a = PlanFault(Fault(FaultKind::kDrop), Times(200));
    EXPECT_EQ(a.frames.size(), 180u);
    EXPECT_EQ(PlanFault(Fault(FaultKind::kDrop), Times(200)).frames.back().truth_source,
              a.frames.back().truth_source);
    FaultConfig other = Fault(FaultKind::kDrop);
    other.seed = 2;
    std::set<size_t> kept_a, kept_b;
    for (const FaultFrame& f : a.frames) kept_a.insert(f.truth_source);
    for (const FaultFrame& f : PlanFault(other, Times(200)).frames) kept_b.insert(f.truth_source);
    EXPECT_NE(kept_a, kept_b);
    for (const FaultFrame& f : a.frames) {
        EXPECT_EQ(f.left_source, f.truth_source);
        EXPECT_EQ(f.time_s, 0.05 * f.truth_source);
    }
}

TEST(DatasetFaults, DropBurstsRemoveRunsOfFive) {
    const FaultPlan plan = PlanFault(Fault(FaultKind::kDropBursts), Times(200));
    ASSERT_EQ(plan.frames.size(), 180u);
    int bursts = 0;
    for (size_t j = 1; j < plan.frames.size(); ++j) {
        const size_t lost = plan.frames[j].truth_source - plan.frames[j - 1].truth_source - 1;
        EXPECT_TRUE(lost == 0 || lost == 5) << lost;
        bursts += lost == 5;
    }
    EXPECT_EQ(bursts + (plan.frames.front().truth_source == 5 ? 1 : 0), 4);
}

TEST(DatasetFaults, DuplicateRepeatsTheImagesAtTheNextTime) {
    const FaultPlan plan = PlanFault(Fault(FaultKind::kDuplicate), Times(200));
    ASSERT_EQ(plan.frames.size(), 200u);
    int repeats = 0;
    for (size_t j = 0; j < plan.frames.size(); ++j) {
        const FaultFrame& f = plan.frames[j];
        EXPECT_EQ(f.truth_source, j);
        EXPECT_EQ(f.left_source, f.right_source);
        if (f.left_source != j) {
            ++repeats;
            EXPECT_EQ(f.left_source, plan.frames[j - 1].left_source);
        }
    }
    EXPECT_EQ(repeats, 10);
}

TEST(DatasetFaults, JitterStaysWithinFiveMillisecondsAndInOrder) {
    const FaultPlan plan = PlanFault(Fault(FaultKind::kJitter), Times(200));
    double largest = 0.0;
    for (size_t j = 0; j < plan.frames.size(); ++j) {
        largest = std::max(largest, std::abs(plan.frames[j].time_s - 0.05 * j));
        if (j > 0) {
            EXPECT_GT(plan.frames[j].time_s, plan.frames[j - 1].time_s);
        }
    }
    EXPECT_LE(largest, 0.005);
    EXPECT_GT(largest, 0.004);
    FaultConfig wide = Fault(FaultKind::kJitter);
    wide.jitter_s = 0.04;
    EXPECT_THROW(PlanFault(wide, Times(200)), InputError);
}

TEST(DatasetFaults, TimedFaultsStartMidSequenceOrAtAt) {
    const FaultPlan jump = PlanFault(Fault(FaultKind::kPoseJump), Times(201));
    EXPECT_DOUBLE_EQ(jump.pose_jump_from_s, 5.0);
    EXPECT_DOUBLE_EQ(jump.pose_jump.y(), 0.5);
    FaultConfig desync = Fault(FaultKind::kDesync);
    desync.at_s = 1.0;
    const FaultPlan late = PlanFault(desync, Times(40));
    EXPECT_EQ(late.frames[19].right_source, 19u);
    EXPECT_EQ(late.frames[20].right_source, 19u);  // the slip: the right image repeats
    EXPECT_EQ(late.frames[30].right_source, 29u);
    const FaultPlan black = PlanFault(Fault(FaultKind::kBlackRight), Times(201));
    int black_frames = 0;
    for (const FaultFrame& f : black.frames) {
        black_frames += f.right_gain == 0.0;
        EXPECT_EQ(f.left_gain, 1.0);
    }
    EXPECT_EQ(black_frames, 20);
    FaultConfig exposure = Fault(FaultKind::kExposure);
    exposure.sides = "left";
    const FaultPlan step = PlanFault(exposure, Times(201));
    EXPECT_EQ(step.frames[99].left_gain, 1.0);
    EXPECT_EQ(step.frames[100].left_gain, 1.6);
    EXPECT_EQ(step.frames[100].right_gain, 1.0);
    EXPECT_DOUBLE_EQ(PlanFault(Fault(FaultKind::kBaseline), Times(10)).baseline_scale, 1.02);
}

/// A 40-frame 32x24 dataset with ground truth and detections: one object row and one box per
/// frame, each naming its frame.
class FaultedFolder : public ::testing::Test {
protected:
    void SetUp() override {
        PinholeCamera camera{30.0, 30.0, 16.0, 12.0, 32, 24, 0.1};
        DatasetWriter writer(clean(), camera);
        fs::create_directories(fs::path(clean()) / "gt");
        std::ofstream objects(fs::path(clean()) / "gt" / "objects.csv");
        std::ofstream boxes(fs::path(clean()) / "detections.csv");
        objects << "frame,time,id,class,x,y,z,vx,vy,visible_fraction,in_fov\n";
        boxes << "image,x,y,w,h,score\n";
        PoseTrack truth;
        for (int i = 0; i < 40; ++i) {
            cv::Mat left(24, 32, CV_8UC1), right(24, 32, CV_8UC1);
            cv::RNG(static_cast<std::uint64_t>(i + 1)).fill(left, cv::RNG::UNIFORM, 0, 200);
            cv::RNG(static_cast<std::uint64_t>(i + 100)).fill(right, cv::RNG::UNIFORM, 0, 200);
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            T.translation().x() = 0.05 * i;
            writer.Add(0.05 * i, left, right, T);
            truth.poses.push_back({0.05 * i, T});
            objects << i << "," << 0.05 * i << ",0,person," << i << ",0,1,0,0,1,1\n";
            char name[16];
            std::snprintf(name, sizeof name, "%06d.png", i);
            boxes << name << "," << i << ",1,2,3,0.9\n";
        }
        writer.Finish();
        WritePoses((fs::path(clean()) / "gt" / "poses_gt.txt").string(), truth);
    }
    std::string clean() const { return (dir_.path / "clean").string(); }
    std::string out() const { return (dir_.path / "faulted").string(); }
    test::TempDir dir_{"dataset_faults"};
};

TEST_F(FaultedFolder, DroppedFramesAreRenumberedWithTheirTruthAndBoxes) {
    const FaultReport report = WriteFaultedDataset(clean(), out(), Fault(FaultKind::kDrop));
    EXPECT_EQ(report.clean_frames, 40);
    EXPECT_EQ(report.faulted_frames, 36);
    const StereoDataset faulted = StereoDataset::Open(out());
    ASSERT_EQ(faulted.size(), 36u);
    std::ifstream objects(fs::path(out()) / "gt" / "objects.csv");
    std::ifstream boxes(fs::path(out()) / "detections.csv");
    std::string object_line, box_line;
    std::getline(objects, object_line);
    std::getline(boxes, box_line);
    for (size_t j = 0; j < faulted.size(); ++j) {
        // The object's x is its clean frame's index: the time must agree with it.
        ASSERT_TRUE(std::getline(objects, object_line));
        ASSERT_TRUE(std::getline(boxes, box_line));
        const int frame = std::stoi(object_line);
        const double x = std::stod(object_line.substr(object_line.find("person,") + 7));
        EXPECT_EQ(frame, static_cast<int>(j));
        EXPECT_NEAR(faulted.Frame(j).time_s, 0.05 * x, 1e-9);
        char name[32];
        std::snprintf(name, sizeof name, "%06zu.png,", j);
        EXPECT_EQ(box_line.rfind(name, 0), 0u) << box_line;
        EXPECT_EQ(std::stod(box_line.substr(11)), x);
    }
    EXPECT_TRUE(fs::is_regular_file(fs::path(out()) / "gt" / "poses_gt.txt"));
}

TEST_F(FaultedFolder, PoseJumpShiftsPosesAndBaselineScalesTheCalibration) {
    WriteFaultedDataset(clean(), out(), Fault(FaultKind::kPoseJump));
    const StereoDataset jumped = StereoDataset::Open(out());
    EXPECT_NEAR(jumped.Frame(19).T_world_camera.translation().y(), 0.0, 1e-12);
    EXPECT_NEAR(jumped.Frame(20).T_world_camera.translation().y(), 0.5, 1e-12);
    const std::string scaled = (dir_.path / "scaled").string();
    WriteFaultedDataset(clean(), scaled, Fault(FaultKind::kBaseline));
    EXPECT_NEAR(StereoDataset::Open(scaled).camera().baseline_m, 0.102, 1e-12);
}

TEST_F(FaultedFolder, BlackRightAndExposureChangeOnlyTheirImages) {
    FaultConfig black = Fault(FaultKind::kBlackRight);
    black.at_s = 0.5;
    black.duration_s = 0.2;
    WriteFaultedDataset(clean(), out(), black);
    const StereoDataset d = StereoDataset::Open(out());
    const StereoDataset c = StereoDataset::Open(clean());
    EXPECT_EQ(cv::countNonZero(d.Frame(10).right), 0);
    EXPECT_EQ(cv::countNonZero(d.Frame(13).right), 0);
    EXPECT_GT(cv::countNonZero(d.Frame(14).right), 0);
    EXPECT_EQ(cv::norm(d.Frame(10).left, c.Frame(10).left, cv::NORM_INF), 0.0);
    FaultConfig exposure = Fault(FaultKind::kExposure);
    exposure.gain = 2.0;
    const std::string bright = (dir_.path / "bright").string();
    WriteFaultedDataset(clean(), bright, exposure);
    const StereoDataset e = StereoDataset::Open(bright);
    EXPECT_EQ(cv::norm(e.Frame(19).left, c.Frame(19).left, cv::NORM_INF), 0.0);
    cv::Mat doubled;
    c.Frame(25).right.convertTo(doubled, -1, 2.0);
    EXPECT_EQ(cv::norm(e.Frame(25).right, doubled, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace dynobs
