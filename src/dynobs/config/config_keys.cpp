// The table of configuration keys: the one place that maps YAML keys to PipelineConfig fields.
// Defaults are not here; they are read from the structs.
#include <type_traits>
#include <utility>

#include "dynobs/config/config_yaml.hpp"

namespace dynobs {
namespace {

/// Stores a captureless accessor lambda as the function pointer of its reference type, so the
/// key's type is the field's type and cannot disagree with it.
template <typename Accessor>
ConfigKey MakeKey(const char* section, const char* name, Accessor accessor, const char* unit,
                  const char* description) {
    using Ref = decltype(accessor(std::declval<PipelineConfig&>()));
    static_assert(std::is_lvalue_reference_v<Ref>, "the accessor must return a reference");
    using T = std::remove_reference_t<Ref>;
    static_assert(std::is_same_v<T, int> || std::is_same_v<T, double> ||
                      std::is_same_v<T, bool> || std::is_same_v<T, std::string>,
                  "config fields must be int, double, bool or std::string");
    T& (*fn)(PipelineConfig&) = accessor;
    return ConfigKey{section, name, ConfigKey::Field(fn), unit, description};
}

// The section and the field are written once: the macro makes both the YAML key text and the
// member access from the same tokens.
// clang-format off
#define DYNOBS_KEY(sec, field, unit, desc) \
    MakeKey(#sec, #field, [](PipelineConfig& c) -> auto& { return c.sec.field; }, unit, desc)
#define DYNOBS_TOP_KEY(field, unit, desc) \
    MakeKey("", #field, [](PipelineConfig& c) -> auto& { return c.field; }, unit, desc)
// clang-format on

std::vector<ConfigKey> BuildKeys() {
    return {
        // Section III-A: disparity.
        DYNOBS_KEY(stereo, downsample_factor, "-",
                   "images are shrunk by this factor before matching"),
        DYNOBS_KEY(stereo, num_disparities, "px",
                   "SGBM disparity search range at the downsampled size, multiple of 16"),
        DYNOBS_KEY(stereo, block_size, "px", "SGBM block size, odd"),
        DYNOBS_KEY(stereo, uniqueness_ratio, "%",
                   "SGBM uniqueness margin (only with `wls_filter: false`: the WLS filter takes "
                   "raw matches and does its own left-right check)"),
        DYNOBS_KEY(stereo, speckle_window, "px",
                   "SGBM speckle filter window (0 = off; only with `wls_filter: false`)"),
        DYNOBS_KEY(stereo, speckle_range, "px",
                   "SGBM speckle filter disparity range (only with `wls_filter: false`)"),
        DYNOBS_KEY(stereo, three_way, "-",
                   "use cv::StereoSGBM::MODE_SGBM_3WAY (faster on two threads)"),
        DYNOBS_KEY(stereo, wls_filter, "-",
                   "apply the WLS disparity filter (runs the right matcher too)"),
        DYNOBS_KEY(stereo, wls_lambda, "-", "WLS smoothness weight"),
        DYNOBS_KEY(stereo, wls_sigma, "-", "WLS colour sensitivity"),
        DYNOBS_KEY(stereo, min_wls_confidence, "0..255",
                   "pixels with lower WLS confidence are invalidated (0 keeps all)"),
        DYNOBS_KEY(stereo, pad_left_border, "-",
                   "pad the left border so the whole width gets disparities"),
        // Section III-B: filtering.
        DYNOBS_KEY(filter, max_depth_m, "m",
                   "l_d: camera-frame depth limit of the cropped cloud h^d"),
        DYNOBS_KEY(filter, min_height_m, "m",
                   "l_g: points at or below this world height are ground"),
        DYNOBS_KEY(filter, max_height_m, "m", "l_h: points above this world height are ceiling"),
        DYNOBS_KEY(filter, voxel_size_m, "m", "l_l: voxel-filter leaf size"),
        DYNOBS_KEY(filter, min_neighbors, "points",
                   "l_n: points with fewer neighbours within l_r are removed"),
        DYNOBS_KEY(filter, radius_m, "m", "l_r: radius of the outlier test"),
        // Section III-C1: clustering.
        DYNOBS_KEY(clustering, eps_m, "m", "DBSCAN neighbourhood radius"),
        DYNOBS_KEY(clustering, min_points, "points",
                   "DBSCAN points within eps (itself included) of a core point"),
        DYNOBS_KEY(clustering, min_cluster_points, "points",
                   "smaller clusters are dropped to noise before tracking"),
        // Sections III-C1 and III-E: people boxes.
        DYNOBS_KEY(boxes, min_inside_fraction, "0..1",
                   "a cluster less inside its box than this is split into in-box part and rest"),
        DYNOBS_KEY(boxes, min_points_in_box, "points",
                   "fewest cluster points inside a box to associate the box"),
        DYNOBS_KEY(boxes, min_part_points, "points",
                   "parts smaller than this after a split become noise"),
        // Section III-C2: tracking.
        DYNOBS_KEY(tracking, max_association_distance_m, "m",
                   "largest centroid distance between frames of one track"),
        // Section III-D: classification.
        DYNOBS_KEY(classification, delta_s, "s", "delta: time between the compared clouds"),
        DYNOBS_KEY(classification, velocity_threshold_mps, "m/s",
                   "l_NN: a point votes dynamic when d / delta >= this"),
        DYNOBS_KEY(classification, min_dynamic_votes, "votes",
                   "l_dyn^abs: dynamic votes that make a cluster dynamic"),
        DYNOBS_KEY(classification, min_dynamic_fraction, "0..1",
                   "l_dyn^rel: fraction of dynamic votes that makes a cluster dynamic"),
        DYNOBS_KEY(classification, tau_s, "s",
                   "tau: a class inconsistent within this horizon is uncertain"),
        DYNOBS_KEY(classification, min_votes, "votes",
                   "with fewer voting points a frame makes no decision"),
        DYNOBS_KEY(classification, min_consistent_decisions, "decisions",
                   "agreeing decisions within tau a class needs"),
        DYNOBS_KEY(classification, occlusion_samples, "points",
                   "points of h^d_{t-delta} sampled to approximate the depth map g_{t-delta}"),
        DYNOBS_KEY(classification, occlusion_radius_px, "px",
                   "2-D nearest-neighbour radius on the previous image plane"),
        DYNOBS_KEY(classification, occlusion_depth_margin_m, "m",
                   "a previous point occludes when nearer than the query by more"),
        DYNOBS_KEY(classification, disparity_noise_px, "px",
                   "the voting radius is at least the depth noise z^2 / (f b) * this (0 = paper)"),
        // Section III-G: motion estimation.
        DYNOBS_KEY(motion, max_lost_time_s, "s",
                   "a lost track keeps predicting this long before it is dropped"),
        DYNOBS_KEY(motion, min_reassociation_likelihood, "1/m^2",
                   "a new track joins a lost one when N(c_j | c_i, C_i) exceeds this"),
        DYNOBS_KEY(motion.kalman, process_noise, "m^2/s^3",
                   "white-noise acceleration density q of the process noise Q"),
        DYNOBS_KEY(motion.kalman, measurement_noise_m, "m",
                   "standard deviation of a centroid measurement (R = sigma^2 I)"),
        DYNOBS_KEY(motion.kalman, initial_velocity_std_mps, "m/s",
                   "initial velocity standard deviation of a new track"),
        // Section III-H: cost grid.
        DYNOBS_KEY(cost_grid, resolution_m, "m", "cell size"),
        DYNOBS_KEY(cost_grid, width_cells, "cells", "cells along world x"),
        DYNOBS_KEY(cost_grid, height_cells, "cells", "cells along world y"),
        DYNOBS_KEY(cost_grid, origin_x_m, "m", "world x of the lower-left corner of cell (0, 0)"),
        DYNOBS_KEY(cost_grid, origin_y_m, "m", "world y of the lower-left corner of cell (0, 0)"),
        DYNOBS_KEY(cost_grid, dynamic_horizon_s, "s",
                   "dynamic costs are expanded over this prediction time"),
        DYNOBS_KEY(cost_grid, object_radius_m, "m",
                   "footprint radius added around each dynamic object"),
        DYNOBS_KEY(cost_grid, uncertain_lifetime_s, "s",
                   "uncertain costs decay to zero over this time"),
        DYNOBS_KEY(cost_grid, static_hit_increment, "cost",
                   "cost added to a static cell per hit (max 254)"),
        DYNOBS_KEY(cost_grid, static_clear_decrement, "cost",
                   "cost removed from a static cell a ray passes through"),
        DYNOBS_KEY(cost_grid, max_raytrace_range_m, "m",
                   "static cells are cleared along rays up to this range"),
        // Sections III-E/F: people detector, box tracking, fusion.
        DYNOBS_KEY(people_detector, backend, "-", "darknet, caffe, onnx, hog or file"),
        DYNOBS_KEY(people_detector, model, "path",
                   "Darknet .cfg, Caffe .prototxt, ONNX .onnx or the detections CSV"),
        DYNOBS_KEY(people_detector, weights, "path", "Darknet .weights or Caffe .caffemodel"),
        DYNOBS_KEY(people_detector, confidence_threshold, "0..1",
                   "boxes scoring below this are dropped"),
        DYNOBS_KEY(people_detector, nms_iou, "0..1",
                   "a box overlapping a better one by more IoU is suppressed"),
        DYNOBS_KEY(people_detector, input_width, "px", "network input width (0: the backend's)"),
        DYNOBS_KEY(people_detector, input_height, "px", "network input height (0: the backend's)"),
        DYNOBS_KEY(people_detector, image_scale, "-",
                   "the image is resized by this before detection"),
        DYNOBS_KEY(people_detector, person_class, "-",
                   "class index of person (-1: the backend's)"),
        DYNOBS_KEY(box_tracking, min_iou, "0..1", "a box continues a box track at this IoU"),
        DYNOBS_KEY(box_tracking, max_age_s, "s", "box tracks unseen for longer are dropped"),
        DYNOBS_KEY(fusion, min_association_frequency_hz, "1/s",
                   "gamma: above this association frequency a cluster track is a person"),
        DYNOBS_KEY(fusion, window_s, "s", "the association frequency is counted over this window"),
        // Pipeline.
        DYNOBS_TOP_KEY(detect_people, "-", "run the people detector on the left image"),
        DYNOBS_TOP_KEY(num_threads, "threads", "worker threads for OpenCV and the pipeline stages"),
        DYNOBS_TOP_KEY(clearing_stride, "-",
                       "stride over the depth-cropped points used as clearing rays"),
    };
}

#undef DYNOBS_KEY
#undef DYNOBS_TOP_KEY

}  // namespace

const std::vector<ConfigKey>& ConfigKeys() {
    static const std::vector<ConfigKey> keys = BuildKeys();
    return keys;
}

std::string ConfigKey::Path() const {
    return section[0] == '\0' ? std::string(name) : std::string(section) + "." + name;
}

const char* ConfigKey::TypeName() const {
    static constexpr const char* kNames[] = {"int", "double", "bool", "string"};
    return kNames[field.index()];
}

}  // namespace dynobs
