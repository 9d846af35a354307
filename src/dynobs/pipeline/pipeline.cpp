#include "dynobs/pipeline/pipeline.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <future>
#include <map>

#include <opencv2/core/utility.hpp>

#include "dynobs/core/point_cloud.hpp"
#include "dynobs/pipeline/cost_grid_input.hpp"

namespace dynobs {

namespace {

/// "section.message" when `message` is not empty.
std::string Prefixed(const char* section, const std::string& message) {
    return message.empty() ? message : std::string(section) + "." + message;
}

/// The earliest and latest separation accepted for the voting frame, as fractions of delta: a
/// shorter separation makes l_NN * dt drown in the stereo noise.
constexpr double kMinDeltaFraction = 0.5;
constexpr double kMaxDeltaFraction = 2.0;

std::vector<Eigen::Vector3f> Centroids(const std::vector<Cluster>& clusters) {
    std::vector<Eigen::Vector3f> c;
    c.reserve(clusters.size());
    for (const Cluster& cluster : clusters) c.push_back(cluster.centroid);
    return c;
}

/// The x-y measurement of a cluster for the motion model: its centroid (Section III-G).
Eigen::Vector2d GroundPosition(const Cluster& c) { return c.centroid.head<2>().cast<double>(); }


}  // namespace

std::string Validate(const PipelineConfig& c) {
    for (const std::string& e : {Prefixed("stereo", Validate(c.stereo)),
                                 Prefixed("filter", Validate(c.filter)),
                                 Prefixed("clustering", Validate(c.clustering)),
                                 Prefixed("boxes", Validate(c.boxes)),
                                 Prefixed("tracking", Validate(c.tracking)),
                                 Prefixed("classification", Validate(c.classification)),
                                 Prefixed("motion", Validate(c.motion)),
                                 Prefixed("cost_grid", Validate(c.cost_grid)),
                                 Prefixed("people_detector", Validate(c.people_detector)),
                                 Prefixed("box_tracking", Validate(c.box_tracking)),
                                 Prefixed("fusion", Validate(c.fusion))}) {
        if (!e.empty()) return e;
    }
    if (c.num_threads < 1 || c.num_threads > 64) return "num_threads must be in [1, 64]";
    if (c.clearing_stride < 1) return "clearing_stride must be >= 1";
    return {};
}

struct Pipeline::State {
    PipelineConfig config;
    std::unique_ptr<DisparitySource> disparity;
    std::unique_ptr<PeopleDetector> detector;  ///< may be null
    ClusterTracker tracker;
    ClassHistory class_history;
    MotionEstimator motion;
    BoxTracker box_tracker;
    PeopleFusion fusion;
    CostGrid cost_grid;
    std::deque<ClassifierFrame> history;  ///< frames kept for voting, oldest first
    std::map<int, ObjectClass> last_class;  ///< last class output per track id

    State(const PipelineConfig& c, std::unique_ptr<DisparitySource> source,
          std::unique_ptr<PeopleDetector> people_detector)
        : config(c),
          disparity(source ? std::move(source) : std::make_unique<SgbmDisparity>(c.stereo)),
          detector(std::move(people_detector)),
          tracker(c.tracking),
          class_history(c.classification.tau_s, c.classification.min_consistent_decisions),
          motion(c.motion),
          box_tracker(c.box_tracking),
          fusion(c.fusion),
          cost_grid(c.cost_grid) {}

    const ClassifierFrame* VotingFrame(double time_s) const;
    void Remember(ClassifierFrame frame);
    /// Section III-E/F: each box to the cluster with most points inside it, fed to the fusion.
    void UpdateFusion(double time_s, const std::vector<Box2D>& people,
                      const std::vector<Cluster>& clusters,
                      const std::vector<std::optional<Eigen::Vector2f>>& pixels,
                      const std::vector<int>& track_ids);
    /// Moves the previous centroids of moving tracks to their constant-velocity prediction.
    void PredictMovingTracks(double time_s);
    /// Keeps last_class bounded: only tracks of this frame and live motion filters.
    void ForgetStaleClasses(const FrameResult& r);
    void UpdateCostGrid(const FrameResult& r, const Eigen::Vector3f& sensor, const Cloud& clearing);
};

const ClassifierFrame* Pipeline::State::VotingFrame(double time_s) const {
    const double delta = config.classification.delta_s;
    const ClassifierFrame* best = nullptr;
    double best_error = 0.0;
    for (const ClassifierFrame& f : history) {
        const double dt = time_s - f.time_s;
        if (dt < kMinDeltaFraction * delta || dt > kMaxDeltaFraction * delta) continue;
        const double error = std::abs(dt - delta);
        if (best == nullptr || error < best_error) {
            best = &f;
            best_error = error;
        }
    }
    return best;
}

void Pipeline::State::UpdateFusion(double time_s, const std::vector<Box2D>& people,
                                   const std::vector<Cluster>& clusters,
                                   const std::vector<std::optional<Eigen::Vector2f>>& pixels,
                                   const std::vector<int>& track_ids) {
    std::vector<std::pair<int, int>> associations;
    if (!people.empty()) {
        const std::vector<int> cluster_of_box = AssociateBoxes(people, clusters, pixels, config.boxes);
        for (size_t b = 0; b < people.size(); ++b)
            if (cluster_of_box[b] >= 0 && people[b].track_id >= 0)
                associations.emplace_back(people[b].track_id,
                                          track_ids[static_cast<size_t>(cluster_of_box[b])]);
    }
    fusion.Update(time_s, associations);
}

void Pipeline::State::PredictMovingTracks(double time_s) {
    if (history.empty()) return;
    const double dt = time_s - history.back().time_s;
    for (const auto& [id, object_class] : last_class) {
        if (!IsMoving(object_class)) continue;
        if (const auto m = motion.Find(id); m && !m->lost) {
            tracker.SetPrediction(id, (m->position + dt * m->velocity).cast<float>());
        }
    }
}

void Pipeline::State::Remember(ClassifierFrame frame) {
    const double horizon = kMaxDeltaFraction * config.classification.delta_s;
    history.push_back(std::move(frame));
    while (!history.empty() && history.back().time_s - history.front().time_s > horizon)
        history.pop_front();
}

void Pipeline::State::ForgetStaleClasses(const FrameResult& r) {
    std::map<int, ObjectClass> kept;
    for (const TrackedObject& o : r.objects) kept[o.track_id] = o.object_class;
    for (const MovingObject& m : motion.Objects()) {
        const auto it = last_class.find(m.track_id);
        if (it != last_class.end()) kept.emplace(m.track_id, it->second);
    }
    last_class = std::move(kept);
}

void Pipeline::State::UpdateCostGrid(const FrameResult& r, const Eigen::Vector3f& sensor,
                                     const Cloud& clearing) {
    const CostGridInput in = MakeCostGridInput(r);
    cost_grid.UpdateStatic(sensor, in.static_points, clearing);
    cost_grid.SetDynamic(in.dynamic);
    cost_grid.UpdateUncertain(r.time_s, in.uncertain_points);
}

Pipeline::Pipeline(const PipelineConfig& config, std::unique_ptr<DisparitySource> disparity,
                   std::unique_ptr<PeopleDetector> detector)
    : state_(std::make_unique<State>(config, std::move(disparity), std::move(detector))) {
    assert(Validate(config).empty());
    // OpenCV's thread pool is process-wide; the pipeline sets it from its explicit config.
    cv::setNumThreads(config.num_threads);
}

Pipeline::~Pipeline() = default;

const CostGrid& Pipeline::cost_grid() const { return state_->cost_grid; }

FrameResult Pipeline::Process(const StereoFrame& frame) {
    return ProcessCloud(frame, GenerateCloud(frame));
}

CameraCloud Pipeline::GenerateCloud(const StereoFrame& frame) {
    DisparitySource& source = *state_->disparity;
    PeopleDetector* detector = state_->detector.get();
    CameraCloud out;
    // The detector on its own thread, beside the matching; its boxes belong to this frame.
    std::future<std::vector<Box2D>> people;
    if (detector != nullptr && frame.people.empty())
        people = std::async(std::launch::async, [&] {
            ScopedTimer t(out.times, Module::kPeopleDetector);
            return detector->DetectNamed(frame.left, frame.image_name);
        });
    {
        ScopedTimer t(out.times, Module::kPointCloudGeneration);
        out.camera = source.CameraAt(frame.camera);
        out.points = DisparityToCloud(source.Compute(frame.left, frame.right), out.camera);
    }
    if (people.valid()) out.people = people.get();
    return out;
}

FrameResult Pipeline::ProcessCloud(const StereoFrame& frame, CameraCloud cloud) {
    State& s = *state_;
    const PipelineConfig& cfg = s.config;
    FrameResult r;
    r.time_s = frame.time_s;
    r.times = cloud.times;
    const Eigen::Isometry3f T_wc = frame.T_world_camera.cast<float>();
    const PinholeCamera& camera_d = cloud.camera;
    const Cloud& points_camera = cloud.points;
    // Section III-B: h^d and h^s. h^d goes straight into the voting history of this frame.
    ClassifierFrame current;
    Cloud clearing;
    {
        ScopedTimer t(r.times, Module::kFiltering);
        FilteredClouds clouds = FilterCloud(points_camera, T_wc, cfg.filter);
        current.dense = std::move(clouds.dense);
        r.filtered = std::move(clouds.filtered);
        clearing = ClearingPoints(points_camera, T_wc, cfg.filter.max_depth_m, cfg.clearing_stride);
    }
    // Section III-C: DBSCAN, refinement by people boxes, closest-centroid tracking.
    std::vector<Cluster> clusters;
    std::vector<std::optional<Eigen::Vector2f>> pixels;  ///< of h^s, when there are boxes
    TrackAssignment tracks;
    {
        ScopedTimer t(r.times, Module::kClustering);
        clusters = ClustersFromLabels(r.filtered, Dbscan(r.filtered, cfg.clustering));
        const auto min_size = static_cast<size_t>(cfg.clustering.min_cluster_points);
        clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                      [&](const Cluster& c) { return c.indices.size() < min_size; }),
                       clusters.end());
        r.people = s.box_tracker.Update(frame.time_s,
                                        frame.people.empty() ? cloud.people : frame.people);
        if (!r.people.empty()) {
            pixels = ProjectToImage(r.filtered, frame.camera, T_wc);
            clusters = RefineClustersWithBoxes(r.filtered, clusters, r.people, pixels, cfg.boxes);
        }
        s.PredictMovingTracks(frame.time_s);
        tracks = s.tracker.Update(Centroids(clusters));
    }
    // Section III-D: voting against the dense cloud of about delta earlier.
    current.time_s = frame.time_s;
    current.filtered = r.filtered;
    current.point_track_ids.assign(r.filtered.size(), -1);
    current.camera = camera_d;
    current.T_world_camera = T_wc;
    current.max_depth_m = cfg.filter.max_depth_m;
    std::vector<ClusterVotes> votes(clusters.size());
    {
        ScopedTimer t(r.times, Module::kClassification);
        if (const ClassifierFrame* previous = s.VotingFrame(frame.time_s))
            votes = VoteClusters(current, clusters, tracks.track_ids, *previous,
                                 cfg.classification);
    }
    // Section III-G: Kalman filters; a new track may continue a lost moving one.
    {
        ScopedTimer t(r.times, Module::kMotion);
        std::vector<Measurement> measurements;
        for (size_t k = 0; k < clusters.size(); ++k) {
            const int id = tracks.track_ids[k];
            const auto last = s.last_class.find(id);
            const bool moving = last != s.last_class.end() && IsMoving(last->second);
            measurements.push_back(
                {id, GroundPosition(clusters[k]), tracks.is_new[k], moving});
        }
        for (const auto& [new_id, old_id] : s.motion.Update(frame.time_s, measurements)) {
            s.tracker.Relabel(new_id, old_id);
            s.class_history.Relabel(new_id, old_id);
            s.fusion.Relabel(new_id, old_id);
            std::replace(tracks.track_ids.begin(), tracks.track_ids.end(), new_id, old_id);
        }
    }
    {
        ScopedTimer t(r.times, Module::kClassification);
        s.UpdateFusion(frame.time_s, r.people, clusters, pixels, tracks.track_ids);
        r.point_labels.assign(r.filtered.size(), -1);
        for (size_t k = 0; k < clusters.size(); ++k) {
            TrackedObject o;
            o.track_id = tracks.track_ids[k];
            o.votes = votes[k];
            o.object_class = s.class_history.Update(o.track_id, frame.time_s, votes[k].frame_class);
            // Section III-F: a track associated with people boxes often enough is a person,
            // hence dynamic, whatever its motion votes say.
            if (s.fusion.IsPerson(o.track_id)) o.object_class = ObjectClass::kPerson;
            for (const int i : clusters[k].indices) {
                r.point_labels[static_cast<size_t>(i)] = static_cast<int>(k);
                current.point_track_ids[static_cast<size_t>(i)] = o.track_id;
            }
            o.cluster = std::move(clusters[k]);
            o.filtered_position = GroundPosition(o.cluster);
            if (IsMoving(o.object_class)) {
                if (const auto m = s.motion.Find(o.track_id)) {
                    o.filtered_position = m->position;
                    o.velocity = m->velocity;
                }
            }
            s.last_class[o.track_id] = o.object_class;
            r.objects.push_back(std::move(o));
        }
        for (const MovingObject& m : s.motion.Objects()) {
            const auto last = s.last_class.find(m.track_id);
            if (m.lost && last != s.last_class.end() && IsMoving(last->second)) r.lost.push_back(m);
        }
        s.class_history.Prune(frame.time_s);
        s.ForgetStaleClasses(r);
        s.Remember(std::move(current));
    }
    // Section III-H: the three cost layers.
    {
        ScopedTimer t(r.times, Module::kCostGrid);
        s.UpdateCostGrid(r, T_wc.translation(), clearing);
    }
    return r;
}

}  // namespace dynobs
