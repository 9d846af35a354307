#include "dynobs/pipeline/pipeline.hpp"

#include <future>
#include <mutex>

#include "dynobs/core/config_error.hpp"
#include "dynobs/core/ground_position.hpp"
#include "dynobs/core/point_cloud.hpp"
#include "dynobs/core/voting_history.hpp"
#include "dynobs/pipeline/cost_grid_input.hpp"
#include "dynobs/pipeline/track_states.hpp"
#include "dynobs/pipeline/worker_thread.hpp"

namespace dynobs {

namespace {

/// "section.message" when `message` is not empty.
std::string Prefixed(const char* section, const std::string& message) {
    return message.empty() ? message : std::string(section) + "." + message;
}

/// The clusters of one frame (Section III-C) with their tracks.
struct FrameClusters {
    std::vector<Cluster> clusters;  ///< indices into FrameResult::filtered
    /// Pixel of each point of h^s in the left image; computed only when there are boxes.
    ImagePoints pixels;
    TrackAssignment tracks;  ///< one track id per cluster
};

/// Runs f() with its time added to module m of `times`; returns what f returns.
template <typename F>
auto Timed(ModuleTimes& times, Module m, F&& f) {
    ScopedTimer t(times, m);
    return f();
}

/// Section III-C1: DBSCAN clusters of at least min_cluster_points, split or merged by the
/// frame's people boxes.
FrameClusters ClusterFrame(const Cloud& filtered, const std::vector<Box2D>& people,
                           const PinholeCamera& camera, const Eigen::Isometry3f& T_world_camera,
                           const PipelineConfig& config) {
    FrameClusters c;
    c.clusters = LargeClusters(filtered, Dbscan(filtered, config.clustering), config.clustering);
    if (!people.empty()) {
        c.pixels = ProjectToImage(filtered, camera, T_world_camera);
        c.clusters =
            RefineClustersWithBoxes(filtered, c.clusters, people, c.pixels, camera, config.boxes);
    }
    for (Cluster& cluster : c.clusters)
        cluster.ground_position =
            GroundPosition(filtered, cluster, camera, T_world_camera, config.ground_position);
    return c;
}

/// Section III-E/F: each box with a box track to the cluster with most points inside it, as
/// (box track id, cluster track id).
std::vector<std::pair<int, int>> BoxAssociations(const std::vector<Box2D>& people,
                                                 const FrameClusters& c,
                                                 const PinholeCamera& camera,
                                                 const BoxRefinementConfig& config) {
    std::vector<std::pair<int, int>> associations;
    if (people.empty()) return associations;
    const std::vector<int> cluster_of_box =
        AssociateBoxes(people, c.clusters, c.pixels, camera, config);
    for (size_t b = 0; b < people.size(); ++b)
        if (cluster_of_box[b] >= 0 && people[b].track_id >= 0)
            associations.emplace_back(people[b].track_id,
                                      c.tracks.track_ids[static_cast<size_t>(cluster_of_box[b])]);
    return associations;
}

std::vector<ObjectClass> FrameClasses(const std::vector<ClusterVotes>& votes) {
    std::vector<ObjectClass> classes;
    classes.reserve(votes.size());
    for (const ClusterVotes& v : votes) classes.push_back(v.frame_class);
    return classes;
}

}  // namespace

std::string Validate(const PipelineConfig& c) {
    for (const std::string& e : {Prefixed("stereo", Validate(c.stereo)),
                                 Prefixed("filter", Validate(c.filter)),
                                 Prefixed("clustering", Validate(c.clustering)),
                                 Prefixed("boxes", Validate(c.boxes)),
                                 Prefixed("tracking", Validate(c.tracking)),
                                 Prefixed("ground_position", Validate(c.ground_position)),
                                 Prefixed("classification", Validate(c.classification)),
                                 Prefixed("motion", Validate(c.motion)),
                                 Prefixed("cost_grid", Validate(c.cost_grid)),
                                 Prefixed("people_detector", Validate(c.people_detector)),
                                 Prefixed("box_tracking", Validate(c.box_tracking)),
                                 Prefixed("fusion", Validate(c.fusion)),
                                 Prefixed("input_health", Validate(c.input_health)),
                                 Prefixed("odometry", Validate(c.odometry))}) {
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
    /// The detector's thread for the pipeline's life (with a detector only).
    std::unique_ptr<WorkerThread> detector_thread;
    InputHealth input_health;
    BoxTracker box_tracker;
    TrackStates tracks;
    VotingHistory voting;  ///< h^d, h^s and track ids of the last 2 delta, for the vote
    CostGrid cost_grid;
    /// Issue 13. The corner tracker works on the stereo worker (GenerateCloud), the pose on
    /// the core (ProcessCloud): they share nothing.
    FeatureTracker features;
    StereoOdometry odometry;
    /// Decided at the first frame the core sees: the poses are the stereo odometry's.
    std::optional<bool> estimate_poses;
    /// The corners the next frame's pose must not use, from this frame's classes.
    FeatureExclusion left_out;
    /// Frames GenerateCloud has given the detector or skipped, for every_n_frames (its
    /// thread only).
    long long detector_frames{0};
    /// GenerateCloud's disparity buffer, reused from frame to frame (its thread only).
    DisparityImage disparity_buffer;
    /// A camera cloud that ProcessCloud is done with, for GenerateCloud to fill again: a cloud
    /// of ~1 MB allocated afresh would be faulted in again at every frame.
    std::mutex spare_mutex;
    Cloud spare_points;

    Cloud TakeSparePoints() {
        const std::lock_guard<std::mutex> lock(spare_mutex);
        return std::move(spare_points);
    }
    void GiveBackPoints(Cloud points) {
        const std::lock_guard<std::mutex> lock(spare_mutex);
        spare_points = std::move(points);
    }

    State(const PipelineConfig& c, std::unique_ptr<DisparitySource> source,
          std::unique_ptr<PeopleDetector> people_detector)
        : config((ThrowIfInvalid("", Validate(c)), c)),
          disparity(source ? std::move(source) : std::make_unique<SgbmDisparity>(c.stereo)),
          detector(std::move(people_detector)),
          detector_thread(detector ? std::make_unique<WorkerThread>() : nullptr),
          input_health(c.input_health),
          box_tracker(c.box_tracking),
          tracks(c.tracking, c.classification, c.motion, c.fusion),
          voting(c.classification.delta_s),
          cost_grid(c.cost_grid),
          features(c.odometry.features),
          odometry(c.odometry, c.input_health) {}

    /// The frame's people boxes: its own or the detector's, or on a frame the detector
    /// skipped the last detection's carried on (with their box tracks).
    std::vector<Box2D> Boxes(const StereoFrame& frame, const CameraCloud& cloud) const {
        if (cloud.boxes_carried) return box_tracker.Carry(frame.time_s);
        return frame.people.empty() ? cloud.people : frame.people;
    }

    /// Section III-E: the frame's boxes with their box tracks.
    std::vector<Box2D> People(const StereoFrame& frame, const CameraCloud& cloud) {
        return cloud.boxes_carried ? Boxes(frame, cloud)
                                   : box_tracker.Update(frame.time_s, Boxes(frame, cloud));
    }

    /// odometry.source resolved for a frame: stereo, or auto for a frame without a pose.
    bool WantsStereoOdometry(const StereoFrame& frame) const {
        return config.odometry.source == "stereo" ||
               (config.odometry.source == "auto" && !frame.has_pose);
    }

    /// Section III-A's frame pose (issue 13): the external one or the stereo odometry's.
    /// False when there is none yet (the odometry is still fitting the ground).
    bool EstimatePose(const StereoFrame& frame, const CameraCloud& cloud, FrameResult& r);

    /// The corners of this frame on its moving and uncertain objects (their image boxes), left
    /// out of the next frame's pose.
    void RememberLeftOut(const CameraCloud& cloud, const PinholeCamera& camera,
                         const FrameResult& r);

    /// Section III-C: clusters (III-C1) and their tracks (III-C2).
    FrameClusters ClusterAndTrack(double time_s, const Cloud& filtered,
                                  const std::vector<Box2D>& people, const PinholeCamera& camera,
                                  const Eigen::Isometry3f& T_world_camera) {
        FrameClusters c = ClusterFrame(filtered, people, camera, T_world_camera, config);
        c.tracks = tracks.Associate(time_s, c.clusters);
        return c;
    }

    /// Section III-D: the votes of each cluster against the frame of about delta earlier (none
    /// before there is one).
    std::vector<ClusterVotes> Vote(double time_s, const Cloud& filtered,
                                   const FrameClusters& c) const {
        const ClassifierFrame* previous = voting.Select(time_s);
        if (previous == nullptr) return std::vector<ClusterVotes>(c.clusters.size());
        return VoteClusters(filtered, time_s, c.clusters, c.tracks.track_ids, *previous,
                            config.classification);
    }

    /// The frame's objects, labels and lost moving tracks; remembers the frame for the vote.
    void Output(FrameClusters& c, const std::vector<ClusterVotes>& votes,
                const std::vector<ObjectClass>& classes, Cloud dense, double dense_depth_m,
                const PinholeCamera& camera_d, const Eigen::Isometry3f& T_world_camera,
                FrameResult& r);

    void UpdateCostGrid(const FrameResult& r, const Eigen::Vector3f& sensor,
                        const Cloud& clearing) {
        const CostGridInput in = MakeCostGridInput(r);
        cost_grid.Follow(sensor.head<2>().cast<double>());  // the rolling window, if it rolls
        cost_grid.UpdateStatic(sensor, in.static_points, clearing);
        cost_grid.SetDynamic(in.dynamic);
        cost_grid.UpdateUncertain(r.time_s, in.uncertain_points);
    }
};

void Pipeline::State::Output(FrameClusters& c, const std::vector<ClusterVotes>& votes,
                             const std::vector<ObjectClass>& classes, Cloud dense,
                             double dense_depth_m, const PinholeCamera& camera_d,
                             const Eigen::Isometry3f& T_world_camera, FrameResult& r) {
    ClassifierFrame frame{r.time_s,
                          std::move(dense),
                          r.filtered,
                          std::vector<int>(r.filtered.size(), -1),
                          camera_d,
                          T_world_camera,
                          dense_depth_m};
    r.point_labels.assign(r.filtered.size(), -1);
    for (size_t k = 0; k < c.clusters.size(); ++k) {
        TrackedObject o;
        o.track_id = c.tracks.track_ids[k];
        o.object_class = classes[k];
        o.votes = votes[k];
        for (const int i : c.clusters[k].indices) {
            r.point_labels[static_cast<size_t>(i)] = static_cast<int>(k);
            frame.point_track_ids[static_cast<size_t>(i)] = o.track_id;
        }
        o.cluster = std::move(c.clusters[k]);
        o.filtered_position = o.cluster.centroid.head<2>().cast<double>();
        if (const auto m = tracks.MovingState(o.track_id)) {
            o.filtered_position = m->position;
            o.velocity = m->velocity;
            o.covariance = m->covariance;
        }
        r.objects.push_back(std::move(o));
    }
    r.lost = tracks.LostMoving();
    tracks.EndFrame(r.time_s, c.tracks.track_ids);
    // A frame at an uncertain pose would make every later frame's static points vote dynamic.
    if (!r.odometry.uncertain()) voting.Remember(std::move(frame));
}

bool Pipeline::State::EstimatePose(const StereoFrame& frame, const CameraCloud& cloud,
                                   FrameResult& r) {
    if (!*estimate_poses) {
        if (!frame.has_pose)
            throw ConfigError("odometry.source: the frame at t = " + std::to_string(frame.time_s) +
                              " s has no pose; use odometry.source stereo or auto");
        r.T_world_camera = frame.T_world_camera;
        return true;
    }
    FeatureExclusion left = std::move(left_out);
    left_out = {};
    // This frame's own people boxes, and the previous frame's moving and uncertain objects.
    if (config.odometry.leave_out_moving)
        for (const int id :
             FeaturesInBoxes(cloud.features, Boxes(frame, cloud),
                             config.odometry.exclusion_margin_px))
            left.moving.insert(id);
    r.T_world_camera = odometry.Estimate(frame.time_s, cloud.features, left, cloud.points,
                                         frame.camera, &r.odometry);
    // Landmarks started afresh at a predicted pose: the world frame moved under the
    // remembered clouds.
    if (r.odometry.reset) voting.Clear();
    return !r.odometry.initialising;
}

void Pipeline::State::RememberLeftOut(const CameraCloud& cloud, const PinholeCamera& camera,
                                      const FrameResult& r) {
    if (!*estimate_poses || !config.odometry.leave_out_moving || cloud.features.features.empty())
        return;
    const Eigen::Isometry3f T_camera_world = r.T_world_camera.inverse().cast<float>();
    std::vector<Box2D> moving, uncertain;
    for (const TrackedObject& o : r.objects) {
        if (o.object_class == ObjectClass::kStatic) continue;
        Eigen::Vector2f lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
        for (const int i : o.cluster.indices) {
            const auto uv = camera.Project(T_camera_world * r.filtered[static_cast<size_t>(i)]);
            if (!uv) continue;
            lo = lo.cwiseMin(*uv);
            hi = hi.cwiseMax(*uv);
        }
        if (lo.x() > hi.x()) continue;
        const Box2D box{lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y()};
        (o.object_class == ObjectClass::kUncertain ? uncertain : moving).push_back(box);
    }
    const double margin = config.odometry.exclusion_margin_px;
    for (const int id : FeaturesInBoxes(cloud.features, moving, margin)) left_out.moving.insert(id);
    for (const int id : FeaturesInBoxes(cloud.features, r.people, margin)) left_out.moving.insert(id);
    for (const int id : FeaturesInBoxes(cloud.features, uncertain, margin))
        left_out.uncertain.insert(id);
}

Pipeline::Pipeline(const PipelineConfig& config, std::unique_ptr<DisparitySource> disparity,
                   std::unique_ptr<PeopleDetector> detector)
    : state_(std::make_unique<State>(config, std::move(disparity), std::move(detector))) {}

Pipeline::~Pipeline() = default;

const CostGrid& Pipeline::cost_grid() const { return state_->cost_grid; }

bool Pipeline::estimates_poses() const { return state_->estimate_poses.value_or(false); }

const GroundFit& Pipeline::ground_fit() const { return state_->odometry.ground(); }

FrameResult Pipeline::Process(const StereoFrame& frame) {
    return ProcessCloud(frame, GenerateCloud(frame));
}

CameraCloud Pipeline::GenerateCloud(const StereoFrame& frame) {
    DisparitySource& source = *state_->disparity;
    PeopleDetector* detector = state_->detector.get();
    CameraCloud out;
    // The detector on its own thread, beside the matching; its boxes belong to this frame.
    std::future<std::vector<Box2D>> people;
    // The detector on every n-th frame without boxes of its own; the box tracker carries its
    // boxes through the frames between.
    if (detector != nullptr && frame.people.empty()) {
        out.boxes_carried =
            state_->detector_frames++ % state_->config.people_detector.every_n_frames != 0;
        if (!out.boxes_carried)
            people = state_->detector_thread->Run([&] {
                ScopedTimer t(out.times, Module::kPeopleDetector);
                return detector->DetectNamed(frame.left, frame.image_name);
            });
    }
    try {
        DisparityImage& disparity = state_->disparity_buffer;
        {
            ScopedTimer t(out.times, Module::kPointCloudGeneration);
            out.camera = source.CameraAt(frame.camera);
            source.ComputeInto(frame.left, frame.right, disparity);
            out.points = state_->TakeSparePoints();
            DisparityToCloud(disparity, out.camera, out.points);
        }
        if (state_->WantsStereoOdometry(frame)) {
            ScopedTimer t(out.times, Module::kOdometry);
            const int downsample =
                std::max(1, static_cast<int>(std::lround(frame.camera.fx / out.camera.fx)));
            out.features = state_->features.Track(frame.left, disparity, downsample);
        }
    } catch (...) {
        if (people.valid()) people.wait();  // the detector reads `frame` and writes `out`
        throw;
    }
    if (people.valid()) out.people = people.get();
    return out;
}

FrameResult Pipeline::ProcessCloud(const StereoFrame& frame, CameraCloud cloud) {
    State& s = *state_;
    // The camera cloud goes back to GenerateCloud however this frame ends.
    struct GiveBack {
        State& s;
        Cloud& points;
        ~GiveBack() { s.GiveBackPoints(std::move(points)); }
    } give_back{s, cloud.points};
    const PipelineConfig& cfg = s.config;
    const double time_s = frame.time_s;
    if (!s.estimate_poses) s.estimate_poses = s.WantsStereoOdometry(frame);
    FrameResult r;
    r.time_s = time_s;
    r.times = cloud.times;
    // The stereo odometry's poses are checked by its own inliers, not as an external pose.
    r.input = s.input_health.Check(
        time_s, *s.estimate_poses ? std::nullopt : std::optional(frame.T_world_camera), frame.left,
        frame.right);
    // After a time gap the tracks were associated over a long interval, so the remembered
    // frames' track ids may name other objects; after a pose jump their points lie in another
    // world frame and every static point would vote dynamic. Section III-D starts afresh.
    if (r.input.discontinuity()) s.voting.Clear();
    if (r.input.time_gap) s.odometry.ForgetVelocity();
    // A repeated, stale, blank or out-of-order frame shows no scene at its time: processing it
    // would place an old or empty view at the new pose (false votes, tracks missing a frame,
    // the cost grid cleared). Skipped, it leaves the state as the last good frame left it, and
    // the next frame votes and associates against that one.
    if (r.input.skip()) return r;
    const bool has_pose =
        Timed(r.times, Module::kOdometry, [&] { return s.EstimatePose(frame, cloud, r); });
    if (!has_pose) return r;
    const Eigen::Isometry3f T_wc = r.T_world_camera.cast<float>();
    // Section III-B: h^d (kept for the vote) and h^s; the static layer's clearing rays.
    FilteredClouds clouds = Timed(r.times, Module::kFiltering,
                                  [&] { return FilterCloud(cloud.points, T_wc, cfg.filter); });
    // How far a later frame's vote may trust this frame's h^d: l_d less the stereo noise.
    const double voting_depth =
        VotingDepth(cfg.filter.max_depth_m, cloud.camera, cfg.classification);
    const Cloud clearing = Timed(r.times, Module::kFiltering, [&] {
        return ClearingPoints(cloud.points, T_wc, cfg.filter.max_depth_m, cfg.clearing_stride);
    });
    r.filtered = std::move(clouds.filtered);
    // Section III-C: clusters refined by the people boxes, and their 3-D tracks.
    FrameClusters c = Timed(r.times, Module::kClustering, [&] {
        r.people = s.People(frame, cloud);
        return s.ClusterAndTrack(time_s, r.filtered, r.people, frame.camera, T_wc);
    });
    // Section III-D: per-point votes against the frame of about delta earlier.
    // Not at a pose the odometry does not trust: the static world would vote dynamic.
    const std::vector<ClusterVotes> votes = Timed(r.times, Module::kClassification, [&] {
        return r.odometry.uncertain() ? std::vector<ClusterVotes>(c.clusters.size())
                                      : s.Vote(time_s, r.filtered, c);
    });
    // Section III-G: Kalman filters; a new track may continue a lost moving one.
    Timed(r.times, Module::kMotion,
          [&] { s.tracks.UpdateMotion(time_s, c.clusters, c.tracks.is_new, c.tracks.track_ids); });
    // Section III-F: people boxes to cluster tracks, and their association frequency. Carried
    // boxes are no detections: counted, a false box seen once would pass gamma at n = 2.
    Timed(r.times, Module::kFusion, [&] {
        s.tracks.UpdateFusion(time_s, cloud.boxes_carried
                                          ? std::vector<std::pair<int, int>>()
                                          : BoxAssociations(r.people, c, frame.camera, cfg.boxes));
    });
    // Section III-D over tau, and III-F's rule that a person is dynamic.
    const std::vector<ObjectClass> classes = Timed(r.times, Module::kClassification, [&] {
        return s.tracks.Classify(time_s, c.tracks.track_ids, FrameClasses(votes), c.clusters);
    });
    Timed(r.times, Module::kOutput, [&] {
        s.Output(c, votes, classes, std::move(clouds.dense), voting_depth, cloud.camera, T_wc, r);
    });
    // Section III-H: the three cost layers.
    Timed(r.times, Module::kCostGrid, [&] { s.UpdateCostGrid(r, T_wc.translation(), clearing); });
    Timed(r.times, Module::kOdometry, [&] { s.RememberLeftOut(cloud, frame.camera, r); });
    return r;
}

}  // namespace dynobs
