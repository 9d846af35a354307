// The table of configuration keys: the one place that maps YAML keys to PipelineConfig fields.
// Defaults are not here, and neither are descriptions and units: they are the structs' own
// (the defaults read from PipelineConfig{}, the text from the field comments by
// cmake/ConfigDocs.cmake).
#include <cstring>
#include <type_traits>
#include <utility>

#include "dynobs/config/config_yaml.hpp"

namespace dynobs {
namespace {

/// A field's documentation as its struct comment says it.
struct FieldDoc {
    const char* section;
    const char* name;
    const char* unit;  ///< the comment's last [...], "-" without one
    const char* text;
};

constexpr FieldDoc kFieldDocs[] = {
#include "config_docs.inc"
};

/// The documentation of section.name; a field without one gets empty text (a test fails).
const FieldDoc& DocOf(const char* section, const char* name) {
    static constexpr FieldDoc kNone{"", "", "-", ""};
    for (const FieldDoc& d : kFieldDocs)
        if (std::strcmp(d.section, section) == 0 && std::strcmp(d.name, name) == 0) return d;
    return kNone;
}

/// Stores a captureless accessor lambda as the function pointer of its reference type, so the
/// key's type is the field's type and cannot disagree with it.
template <typename Accessor>
ConfigKey MakeKey(const char* section, const char* name, Accessor accessor) {
    using Ref = decltype(accessor(std::declval<PipelineConfig&>()));
    static_assert(std::is_lvalue_reference_v<Ref>, "the accessor must return a reference");
    using T = std::remove_reference_t<Ref>;
    static_assert(std::is_same_v<T, int> || std::is_same_v<T, double> ||
                      std::is_same_v<T, bool> || std::is_same_v<T, std::string>,
                  "config fields must be int, double, bool or std::string");
    T& (*fn)(PipelineConfig&) = accessor;
    const FieldDoc& doc = DocOf(section, name);
    return ConfigKey{section, name, ConfigKey::Field(fn), doc.unit, doc.text};
}

// The section and the field are written once: the macro makes both the YAML key text and the
// member access from the same tokens.
// clang-format off
#define DYNOBS_KEY(sec, field) \
    MakeKey(#sec, #field, [](PipelineConfig& c) -> auto& { return c.sec.field; })
#define DYNOBS_TOP_KEY(field) \
    MakeKey("", #field, [](PipelineConfig& c) -> auto& { return c.field; })
// clang-format on

std::vector<ConfigKey> BuildKeys() {
    return {
        // Section III-A: disparity.
        DYNOBS_KEY(stereo, downsample_factor),
        DYNOBS_KEY(stereo, num_disparities),
        DYNOBS_KEY(stereo, block_size),
        DYNOBS_KEY(stereo, uniqueness_ratio),
        DYNOBS_KEY(stereo, speckle_window),
        DYNOBS_KEY(stereo, speckle_range),
        DYNOBS_KEY(stereo, three_way),
        DYNOBS_KEY(stereo, wls_filter),
        DYNOBS_KEY(stereo, wls_lambda),
        DYNOBS_KEY(stereo, wls_sigma),
        DYNOBS_KEY(stereo, min_wls_confidence),
        DYNOBS_KEY(stereo, pad_left_border),
        DYNOBS_KEY(stereo, matcher),
        DYNOBS_KEY(stereo.sgm, cost),
        DYNOBS_KEY(stereo.sgm, paths),
        DYNOBS_KEY(stereo.sgm, block_size),
        DYNOBS_KEY(stereo.sgm, p1),
        DYNOBS_KEY(stereo.sgm, p2),
        // Section III-B: filtering.
        DYNOBS_KEY(filter, max_depth_m),
        DYNOBS_KEY(filter, min_height_m),
        DYNOBS_KEY(filter, max_height_m),
        DYNOBS_KEY(filter, voxel_size_m),
        DYNOBS_KEY(filter, min_neighbors),
        DYNOBS_KEY(filter, radius_m),
        // Section III-C1: clustering.
        DYNOBS_KEY(clustering, eps_m),
        DYNOBS_KEY(clustering, min_points),
        DYNOBS_KEY(clustering, min_cluster_points),
        // Sections III-C1 and III-E: people boxes.
        DYNOBS_KEY(boxes, min_inside_fraction),
        DYNOBS_KEY(boxes, min_points_in_box),
        DYNOBS_KEY(boxes, min_part_points),
        DYNOBS_KEY(boxes, max_person_height_m),
        DYNOBS_KEY(boxes, min_person_height_m),
        // Section III-C2: tracking.
        DYNOBS_KEY(tracking, max_association_distance_m),
        // Section III-D: classification.
        DYNOBS_KEY(classification, delta_s),
        DYNOBS_KEY(classification, velocity_threshold_mps),
        DYNOBS_KEY(classification, min_dynamic_votes),
        DYNOBS_KEY(classification, min_dynamic_fraction),
        DYNOBS_KEY(classification, tau_s),
        DYNOBS_KEY(classification, min_votes),
        DYNOBS_KEY(classification, min_consistent_decisions),
        DYNOBS_KEY(classification, occlusion_samples),
        DYNOBS_KEY(classification, occlusion_radius_px),
        DYNOBS_KEY(classification, occlusion_depth_margin_m),
        DYNOBS_KEY(classification, disparity_noise_px),
        DYNOBS_KEY(classification, depth_limit_margin_px),
        DYNOBS_KEY(classification, max_unseen_fraction),
        DYNOBS_KEY(classification, max_displaced_extent_m),
        DYNOBS_KEY(classification, stopped_mover_travel_m),
        DYNOBS_KEY(classification, max_dynamic_spread_m),
        // Beyond the paper: where a cluster stands (issue 16).
        DYNOBS_KEY(ground_position, method),
        DYNOBS_KEY(ground_position, silhouette_fraction),
        DYNOBS_KEY(ground_position, border_margin_px),
        // Section III-G: motion estimation.
        DYNOBS_KEY(motion, max_lost_time_s),
        DYNOBS_KEY(motion, min_reassociation_likelihood),
        DYNOBS_KEY(motion, inherit_velocity),
        DYNOBS_KEY(motion.kalman, process_noise),
        DYNOBS_KEY(motion.kalman, measurement_noise_m),
        DYNOBS_KEY(motion.kalman, initial_velocity_std_mps),
        // Section III-H: cost grid.
        DYNOBS_KEY(cost_grid, resolution_m),
        DYNOBS_KEY(cost_grid, width_cells),
        DYNOBS_KEY(cost_grid, height_cells),
        DYNOBS_KEY(cost_grid, origin_x_m),
        DYNOBS_KEY(cost_grid, origin_y_m),
        DYNOBS_KEY(cost_grid, dynamic_horizon_s),
        DYNOBS_KEY(cost_grid, object_radius_m),
        DYNOBS_KEY(cost_grid, uncertain_lifetime_s),
        DYNOBS_KEY(cost_grid, static_hit_increment),
        DYNOBS_KEY(cost_grid, static_clear_decrement),
        DYNOBS_KEY(cost_grid, max_raytrace_range_m),
        DYNOBS_KEY(cost_grid, rolling),
        // Sections III-E/F: people detector, box tracking, fusion.
        DYNOBS_KEY(people_detector, backend),
        DYNOBS_KEY(people_detector, model),
        DYNOBS_KEY(people_detector, weights),
        DYNOBS_KEY(people_detector, confidence_threshold),
        DYNOBS_KEY(people_detector, nms_iou),
        DYNOBS_KEY(people_detector, input_width),
        DYNOBS_KEY(people_detector, input_height),
        DYNOBS_KEY(people_detector, image_scale),
        DYNOBS_KEY(people_detector, person_class),
        DYNOBS_KEY(people_detector, every_n_frames),
        DYNOBS_KEY(box_tracking, min_iou),
        DYNOBS_KEY(box_tracking, max_age_s),
        DYNOBS_KEY(fusion, min_association_frequency_hz),
        DYNOBS_KEY(fusion, window_s),
        // Issue 12: input checks.
        DYNOBS_KEY(input_health, gap_factor),
        DYNOBS_KEY(input_health, max_speed_mps),
        DYNOBS_KEY(input_health, max_turn_rate_dps),
        DYNOBS_KEY(input_health, pose_tolerance_m),
        DYNOBS_KEY(input_health, pose_tolerance_deg),
        DYNOBS_KEY(input_health, min_image_stddev),
        // Issue 13: stereo odometry.
        DYNOBS_KEY(odometry, source),
        DYNOBS_KEY(odometry.features, downsample_factor),
        DYNOBS_KEY(odometry.features, max_features),
        DYNOBS_KEY(odometry.features, grid_cols),
        DYNOBS_KEY(odometry.features, grid_rows),
        DYNOBS_KEY(odometry.features, fast_threshold),
        DYNOBS_KEY(odometry.features, min_fast_threshold),
        DYNOBS_KEY(odometry.features, min_distance_px),
        DYNOBS_KEY(odometry.features, window_px),
        DYNOBS_KEY(odometry.features, pyramid_levels),
        DYNOBS_KEY(odometry.features, max_forward_backward_px),
        DYNOBS_KEY(odometry, min_depth_m),
        DYNOBS_KEY(odometry, max_depth_m),
        DYNOBS_KEY(odometry, ransac_threshold_px),
        DYNOBS_KEY(odometry, ransac_iterations),
        DYNOBS_KEY(odometry, min_inliers),
        DYNOBS_KEY(odometry, keyframe_min_inliers),
        DYNOBS_KEY(odometry, keyframe_distance_m),
        DYNOBS_KEY(odometry, keyframe_angle_deg),
        DYNOBS_KEY(odometry, leave_out_moving),
        DYNOBS_KEY(odometry, exclusion_margin_px),
        DYNOBS_KEY(odometry, refine_iterations),
        DYNOBS_KEY(odometry, huber_px),
        DYNOBS_KEY(odometry, velocity_window_s),
        DYNOBS_KEY(odometry, disparity_weight),
        DYNOBS_KEY(odometry, ground_inlier_m),
        DYNOBS_KEY(odometry, ground_iterations),
        DYNOBS_KEY(odometry, ground_min_points),
        DYNOBS_KEY(odometry, ground_max_tilt_deg),
        // Pipeline.
        DYNOBS_TOP_KEY(detect_people),
        DYNOBS_TOP_KEY(num_threads),
        DYNOBS_TOP_KEY(clearing_stride),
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
