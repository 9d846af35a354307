#include "dynobs/pipeline/cost_grid_input.hpp"

#include <algorithm>

namespace dynobs {

Cloud ClearingPoints(const Cloud& points_camera, const Eigen::Isometry3f& T_world_camera,
                     double max_depth_m, int stride) {
    Cloud out;
    out.reserve(points_camera.size() / static_cast<size_t>(stride) + 1);
    for (size_t i = 0; i < points_camera.size(); i += static_cast<size_t>(stride)) {
        const Eigen::Vector3f& p = points_camera[i];
        if (p.z() > 0.f && p.z() <= max_depth_m) out.push_back(T_world_camera * p);
    }
    return out;
}

CostGridInput MakeCostGridInput(const FrameResult& r) {
    CostGridInput in;
    for (size_t i = 0; i < r.filtered.size(); ++i) {
        const int label = r.point_labels[i];
        const ObjectClass c = label < 0 ? ObjectClass::kUncertain
                                        : r.objects[static_cast<size_t>(label)].object_class;
        if (c == ObjectClass::kStatic) in.static_points.push_back(r.filtered[i]);
        if (c == ObjectClass::kUncertain) in.uncertain_points.push_back(r.filtered[i]);
    }
    for (const TrackedObject& o : r.objects) {
        if (!IsMoving(o.object_class)) continue;
        const Eigen::Vector3f extent = o.cluster.max - o.cluster.min;
        in.dynamic.push_back({o.filtered_position, o.velocity,
                              0.5 * static_cast<double>(std::max(extent.x(), extent.y()))});
    }
    for (const MovingObject& o : r.lost) in.dynamic.push_back({o.position, o.velocity, 0.0});
    return in;
}

}  // namespace dynobs
