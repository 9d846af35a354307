#include "dynobs/messages/result_markers.hpp"

#include "dynobs/viz/palette.hpp"

namespace dynobs {
namespace {

SceneMarker NewMarker(const char* ns, int id, std::int32_t type) {
    SceneMarker m;
    m.ns = ns;
    m.id = id;
    m.type = type;
    return m;
}

/// The box, the label and, for a moving object, the velocity arrow of `o`.
void AddObject(const TrackedObject& o, std::vector<SceneMarker>& out) {
    const Eigen::Vector3f centre = 0.5f * (o.cluster.min + o.cluster.max);
    const Eigen::Vector3f size = (o.cluster.max - o.cluster.min).cwiseMax(0.05f);
    SceneMarker box = NewMarker("boxes", o.track_id, SceneMarker::kCube);
    box.position = centre.cast<double>();
    box.scale = size.cast<double>();
    box.colour = ClassMarkerColour(o.object_class, 0.35f);
    out.push_back(box);

    SceneMarker label = NewMarker("labels", o.track_id, SceneMarker::kTextViewFacing);
    label.position = Eigen::Vector3d(centre.x(), centre.y(), o.cluster.max.z() + 0.25);
    label.scale.z() = 0.25;
    label.colour = ClassMarkerColour(o.object_class, 1.f);
    label.text = std::to_string(o.track_id) + " " + ToString(o.object_class);
    out.push_back(label);

    if (!IsMoving(o.object_class)) return;
    SceneMarker arrow = NewMarker("velocities", o.track_id, SceneMarker::kArrow);
    const double z = static_cast<double>(o.cluster.centroid.z());
    arrow.points.emplace_back(o.filtered_position.x(), o.filtered_position.y(), z);
    arrow.points.emplace_back(o.filtered_position.x() + o.velocity.x(),
                              o.filtered_position.y() + o.velocity.y(), z);
    arrow.scale.x() = 0.05;  // shaft diameter
    arrow.scale.y() = 0.1;   // head diameter
    arrow.colour = ClassMarkerColour(o.object_class, 1.f);
    out.push_back(arrow);
}

}  // namespace

MarkerColour ClassMarkerColour(ObjectClass c, float alpha) {
    const auto rgb = ClassColour(c);
    return {rgb[0] / 255.f, rgb[1] / 255.f, rgb[2] / 255.f, alpha};
}

std::vector<SceneMarker> ResultMarkers::Build(const FrameResult& result) {
    trails_.Add(result);
    std::vector<SceneMarker> out;
    SceneMarker clear = NewMarker("dynobs", 0, SceneMarker::kArrow);
    clear.action = SceneMarker::kDeleteAll;
    out.push_back(clear);
    for (const TrackedObject& o : result.objects) AddObject(o, out);
    for (const MovingObject& o : result.lost) {  // predicted through an occlusion
        SceneMarker disc = NewMarker("lost", o.track_id, SceneMarker::kCylinder);
        disc.position = Eigen::Vector3d(o.position.x(), o.position.y(), 0.05);
        disc.scale = Eigen::Vector3d(0.6, 0.6, 0.1);
        disc.colour = ClassMarkerColour(ObjectClass::kDynamic, 0.3f);
        out.push_back(disc);
    }
    for (const auto& [id, samples] : trails_.trails()) {
        if (samples.size() < 2) continue;
        SceneMarker trail = NewMarker("trails", id, SceneMarker::kLineStrip);
        trail.scale.x() = 0.04;
        trail.colour = ClassMarkerColour(samples.back().object_class, 0.8f);
        for (const auto& s : samples)
            trail.points.emplace_back(s.position.x(), s.position.y(), 0.05);
        out.push_back(trail);
    }
    return out;
}

}  // namespace dynobs
