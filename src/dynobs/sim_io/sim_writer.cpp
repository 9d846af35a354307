#include "dynobs/sim_io/sim_writer.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dynobs/io/dataset.hpp"
#include "dynobs/io/detections_csv.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/ground_truth.hpp"
#include "dynobs/io/poses.hpp"
#include "dynobs/sim/world.hpp"
#include "dynobs/sim_io/pose_noise.hpp"

namespace dynobs {
namespace {

namespace fs = std::filesystem;
void WriteAgentRows(int frame, const sim::RenderedFrame& f, std::ofstream* out) {
    for (const sim::AgentState& a : f.agents) {
        char row[256];
        std::snprintf(row, sizeof row, "%d,%.6f,%d,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%d\n", frame,
                      f.time_s, a.id, a.kind.c_str(), a.position.x(), a.position.y(),
                      a.position.z(), a.velocity.x(), a.velocity.y(), a.visible_fraction,
                      a.in_fov ? 1 : 0);
        *out << row;
    }
}

/// The boxes of frame `frame` as detections.csv rows, named as DatasetWriter names its left image.
void AddDetectionRows(int frame, const std::vector<Box2D>& boxes, std::vector<ImageBox>* rows) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", frame);
    for (const Box2D& b : boxes) rows->push_back({name, b});
}

void WriteGtImages(int frame, const sim::RenderedFrame& f, const fs::path& gt_dir) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", frame);
    cv::Mat depth_mm;
    f.depth.convertTo(depth_mm, CV_16U, kDepthPngScale);  // saturates beyond 65.535 m
    const std::string depth_path = (gt_dir / "depth" / name).string();
    const std::string instance_path = (gt_dir / "instance" / name).string();
    if (!cv::imwrite(depth_path, depth_mm) || !cv::imwrite(instance_path, f.instance))
        throw InputError(depth_path + ": cannot write the ground-truth images");
}

const cv::Scalar kPersonBgr(60, 60, 230), kObjectBgr(230, 120, 40), kCameraBgr(40, 180, 40);

/// World x-y -> bird's-eye pixel: world +x up, +y left, `scale` px per metre.
struct TopView {
    Eigen::Vector2d lo, hi;
    double scale;
    cv::Point operator()(const Eigen::Vector2d& p) const {
        return {int(std::lround((hi.y() - p.y()) * scale)),
                int(std::lround((hi.x() - p.x()) * scale))};
    }
};

cv::Mat DrawTopView(const sim::Scene& scene, const sim::RenderedFrame& f, int height_px) {
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    const auto grow = [&](const Eigen::Vector2d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
    for (const sim::StaticBox& b : scene.boxes) grow(b.min.head<2>()), grow(b.max.head<2>());
    for (const auto& w : scene.camera.path.waypoints)
        grow(w), grow(w + Eigen::Vector2d(4, 3)), grow(w - Eigen::Vector2d(1, 3));
    for (const sim::Agent& a : scene.agents)
        for (const auto& w : a.path.waypoints) grow(w);
    const TopView view{lo, hi, height_px / std::max(hi.x() - lo.x(), 1.0)};
    cv::Mat img(height_px + 1, int((hi.y() - lo.y()) * view.scale) + 1, CV_8UC3,
                cv::Scalar(250, 250, 250));
    for (const sim::StaticBox& b : scene.boxes) {  // ceilings and lintels left out
        const cv::Scalar grey =
            b.max.z() < 1.2 ? cv::Scalar(170, 170, 170) : cv::Scalar(90, 90, 90);
        if (b.min.z() < 1.5)
            cv::rectangle(img, view(b.min.head<2>()), view(b.max.head<2>()), grey, cv::FILLED);
    }
    for (size_t i = 0; i < scene.agents.size(); ++i) {
        const sim::Agent& a = scene.agents[i];
        const cv::Scalar colour = a.kind == sim::AgentKind::kPerson ? kPersonBgr : kObjectBgr;
        for (size_t k = 0; k + 1 < a.path.waypoints.size(); ++k)
            cv::line(img, view(a.path.waypoints[k]), view(a.path.waypoints[k + 1]), colour, 1,
                     cv::LINE_AA);
        cv::circle(img, view(f.agents[i].position.head<2>()), std::max(3, int(0.25 * view.scale)),
                   colour, cv::FILLED, cv::LINE_AA);
    }
    const Eigen::Vector3d c = f.T_world_camera.translation(), z = f.T_world_camera.linear().col(2),
                          x = f.T_world_camera.linear().col(0);
    for (const double side : {-1.0, 1.0})
        cv::line(img, view(c.head<2>()), view(c.head<2>() + 3.0 * (z + side * x).head<2>()),
                 kCameraBgr, 1, cv::LINE_AA);
    cv::circle(img, view(c.head<2>()), 4, kCameraBgr, cv::FILLED, cv::LINE_AA);
    return img;
}

}  // namespace

cv::Mat ScenarioPreview(const sim::Simulator& sim, int frame_index) {
    const sim::RenderedFrame f = sim.Render(frame_index);
    cv::Mat left;
    cv::cvtColor(f.left, left, cv::COLOR_GRAY2BGR);
    for (size_t i = 0; i < f.agents.size(); ++i) {
        const cv::Mat mask = f.instance == static_cast<int>(i + 1);
        const cv::Scalar colour = f.agents[i].kind == "person" ? kPersonBgr : kObjectBgr;
        cv::Mat tinted;
        cv::addWeighted(left, 0.6, cv::Mat(left.size(), left.type(), colour), 0.4, 0.0, tinted);
        tinted.copyTo(left, mask);
    }
    cv::resize(left, left, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    const cv::Mat top = DrawTopView(sim.scene(), f, left.rows);
    cv::Mat out(left.rows, left.cols + 4 + top.cols, CV_8UC3, cv::Scalar(255, 255, 255));
    left.copyTo(out(cv::Rect(0, 0, left.cols, left.rows)));
    top(cv::Rect(0, 0, top.cols, left.rows))
        .copyTo(out(cv::Rect(left.cols + 4, 0, top.cols, left.rows)));
    return out;
}

std::string Validate(const SimWriterOptions& o) {
    if (!(o.pose_noise_m >= 0.0 && o.pose_noise_m < 10.0)) return "pose_noise_m must be in [0, 10)";
    if (!(o.pose_noise_deg >= 0.0 && o.pose_noise_deg < 90.0))
        return "pose_noise_deg must be in [0, 90)";
    if (!(o.pose_drift_m_per_sqrt_s >= 0.0 && o.pose_drift_m_per_sqrt_s < 10.0))
        return "pose_drift_m_per_sqrt_s must be in [0, 10)";
    if (!(o.pose_drift_deg_per_sqrt_s >= 0.0 && o.pose_drift_deg_per_sqrt_s < 90.0))
        return "pose_drift_deg_per_sqrt_s must be in [0, 90)";
    if (!(o.static_map_spacing_m == 0.0 || o.static_map_spacing_m >= 0.005))
        return "static_map_spacing_m must be 0 (no map) or >= 0.005 m";
    const std::string detector = sim::Validate(o.detector);
    if (!detector.empty()) return "detector." + detector;
    return {};
}

void WritePointsPly(const std::string& path, const std::vector<Eigen::Vector3f>& points) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << points.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (const Eigen::Vector3f& p : points)
        out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(float));
    if (!out) throw InputError(path + ": cannot write the point cloud");
}

const std::vector<std::string>& SimulationEntries() {
    static const std::vector<std::string> entries{
        "left", "right", "times.txt", "poses.txt", "calib.yaml", "gt", "detections.csv"};
    return entries;
}

double WriteSimulation(const sim::Simulator& sim, const std::string& dir,
                       const ProgressCallback& progress) {
    return WriteSimulation(sim, dir, SimWriterOptions{}, progress);
}

double WriteSimulation(const sim::Simulator& sim, const std::string& dir,
                       const SimWriterOptions& options, const ProgressCallback& progress,
                       const FrameObserver& observer) {
    DatasetWriter writer(dir, sim.camera());
    const fs::path gt_dir = fs::path(dir) / "gt";
    fs::create_directories(gt_dir);
    if (options.write_gt_images) {
        fs::create_directories(gt_dir / "depth");
        fs::create_directories(gt_dir / "instance");
    }
    const std::string objects_path = (gt_dir / "objects.csv").string();
    std::ofstream objects(objects_path);
    if (!objects) throw InputError(objects_path + ": cannot create the ground-truth file");
    objects << kObjectsCsvHeader << '\n';
    PoseTrack gt_poses;
    PoseNoise pose_noise(options);
    double render_s = 0.0;
    std::vector<ImageBox> detections;
    for (int i = 0; i < sim.num_frames(); ++i) {
        const auto start = std::chrono::steady_clock::now();
        const sim::RenderedFrame f = sim.Render(i);
        render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        WrittenFrame written{i, &f, pose_noise.Apply(f.T_world_camera, f.time_s), {}};
        writer.Add(f.time_s, f.left, f.right, written.T_world_camera);
        gt_poses.poses.push_back({f.time_s, f.T_world_camera});
        WriteAgentRows(i, f, &objects);
        if (options.write_gt_images) WriteGtImages(i, f, gt_dir);
        if (options.write_detections) {
            written.detections =
                sim::SimulateDetections(f, options.detector, options.noise_seed, i);
            AddDetectionRows(i, written.detections, &detections);
        }
        if (observer) observer(written);
        if (progress) progress(i + 1, sim.num_frames());
    }
    writer.Finish();
    WritePoses((gt_dir / "poses_gt.txt").string(), gt_poses);
    if (options.write_detections) {
        const std::string path = (fs::path(dir) / "detections.csv").string();
        std::ofstream out(path);
        WriteDetections(out, detections);
        if (!out.flush()) throw InputError(path + ": cannot write the simulated detections");
    }
    if (options.static_map_spacing_m > 0.0)
        WritePointsPly((gt_dir / "static_map.ply").string(),
                       sim::SampleStaticMap(sim.scene(), options.static_map_spacing_m));
    return render_s > 0.0 ? sim.num_frames() / render_s : 0.0;
}

}  // namespace dynobs
