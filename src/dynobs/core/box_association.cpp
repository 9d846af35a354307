#include "dynobs/core/box_association.hpp"

#include <algorithm>
#include <cmath>

namespace dynobs {
namespace {

using Pixels = ImagePoints;

/// A people box with the depths at which its height is a person's stature.
struct PersonBox {
    Box2D box;
    float min_depth_m{0.f}, max_depth_m{0.f};
};

PersonBox MakePersonBox(const Box2D& box, const PinholeCamera& camera,
                        const BoxRefinementConfig& config) {
    PersonBox b{box, 0.f, 0.f};
    const double h = std::max(1e-3, static_cast<double>(box.h));
    b.max_depth_m = static_cast<float>(config.max_person_height_m * camera.fy / h);
    // A box cut by the top or bottom edge is shorter than its person: no lower bound.
    const bool cut = box.y <= 1.f || box.y + box.h >= static_cast<float>(camera.height) - 1.f;
    if (!cut) b.min_depth_m = static_cast<float>(config.min_person_height_m * camera.fy / h);
    return b;
}

bool InBox(const Pixels& pixels, int i, const PersonBox& box) {
    const auto& p = pixels[static_cast<size_t>(i)];
    return p.has_value() && box.box.Contains(p->uv) && p->depth_m >= box.min_depth_m &&
           p->depth_m <= box.max_depth_m;
}

int CountInBox(const Pixels& pixels, const std::vector<int>& indices, const PersonBox& box) {
    int n = 0;
    for (const int i : indices) n += InBox(pixels, i, box);
    return n;
}

/// Appends the cluster of `indices` when it has at least min_points; smaller parts are noise.
void AppendPart(const Cloud& points, std::vector<int> indices, int min_points,
                std::vector<Cluster>& out) {
    if (static_cast<int>(indices.size()) >= min_points)
        out.push_back(MakeCluster(points, std::move(indices)));
}

/// Section III-C1: a cluster mostly outside its single box is a person touching something
/// static (a wall, a table); it is separated into its in-box part and the rest.
void SeparateFromBox(const Cloud& points, Cluster cluster, const PersonBox& box,
                     const Pixels& pixels, const BoxRefinementConfig& config,
                     std::vector<Cluster>& out) {
    const int inside = CountInBox(pixels, cluster.indices, box);
    const double fraction =
        cluster.indices.empty()
            ? 1.0
            : static_cast<double>(inside) / static_cast<double>(cluster.indices.size());
    if (fraction >= config.min_inside_fraction) {
        out.push_back(std::move(cluster));
        return;
    }
    std::vector<int> in, rest;
    for (const int i : cluster.indices) (InBox(pixels, i, box) ? in : rest).push_back(i);
    AppendPart(points, std::move(in), config.min_part_points, out);
    AppendPart(points, std::move(rest), config.min_part_points, out);
}

/// Splits a cluster among its boxes (at least two). Points inside exactly one box seed that
/// box's part. The others (inside several boxes or none) go to the part whose seed centroid is
/// nearest in the x-y plane of the world (z up): people stand upright, so a head or a foot
/// point is closer to its own body in x-y than in 3-D. Returns one index list per box (some
/// may be empty); all empty when no point lies inside exactly one box.
std::vector<std::vector<int>> SplitAmongBoxes(const Cloud& points, const Cluster& cluster,
                                              const std::vector<const PersonBox*>& boxes,
                                              const Pixels& pixels) {
    std::vector<std::vector<int>> parts(boxes.size());
    std::vector<int> unassigned;
    for (const int i : cluster.indices) {
        size_t owner = 0;
        int hits = 0;
        for (size_t b = 0; b < boxes.size(); ++b) {
            if (!InBox(pixels, i, *boxes[b])) continue;
            owner = b;
            ++hits;
        }
        if (hits == 1)
            parts[owner].push_back(i);
        else
            unassigned.push_back(i);
    }
    std::vector<Eigen::Vector2f> seeds;
    std::vector<size_t> seeded;
    for (size_t b = 0; b < parts.size(); ++b) {
        if (parts[b].empty()) continue;
        seeds.push_back(MakeCluster(points, parts[b]).centroid.head<2>());
        seeded.push_back(b);
    }
    if (seeds.empty()) return parts;
    for (const int i : unassigned) {
        const Eigen::Vector2f xy = points[static_cast<size_t>(i)].head<2>();
        size_t best = 0;
        for (size_t s = 1; s < seeds.size(); ++s)
            if ((xy - seeds[s]).squaredNorm() < (xy - seeds[best]).squaredNorm()) best = s;
        parts[seeded[best]].push_back(i);
    }
    return parts;
}

bool IsFraction(double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; }

}  // namespace

std::string Validate(const BoxRefinementConfig& config) {
    if (!IsFraction(config.min_inside_fraction))
        return "min_inside_fraction must be a fraction in [0, 1]";
    if (config.min_points_in_box < 1) return "min_points_in_box must be at least 1";
    if (config.min_part_points < 1) return "min_part_points must be at least 1";
    if (!(std::isfinite(config.min_person_height_m) && config.min_person_height_m >= 0.0))
        return "min_person_height_m must be a non-negative height [m]";
    if (!(std::isfinite(config.max_person_height_m) &&
          config.max_person_height_m > config.min_person_height_m))
        return "max_person_height_m must be a finite height above min_person_height_m [m]";
    return {};
}

ImagePoints ProjectToImage(const Cloud& points_world, const PinholeCamera& camera,
                           const Eigen::Isometry3f& T_world_camera) {
    const Eigen::Isometry3f T_camera_world = T_world_camera.inverse();
    ImagePoints pixels;
    pixels.reserve(points_world.size());
    // Pixels outside the image are kept: the boxes decide what is inside.
    for (const Eigen::Vector3f& p : points_world) {
        const Eigen::Vector3f p_camera = T_camera_world * p;
        const auto uv = camera.Project(p_camera);
        pixels.push_back(uv ? std::optional(ImagePoint{*uv, p_camera.z()}) : std::nullopt);
    }
    return pixels;
}

namespace {

std::vector<PersonBox> PersonBoxes(const std::vector<Box2D>& boxes, const PinholeCamera& camera,
                                   const BoxRefinementConfig& config) {
    std::vector<PersonBox> out;
    out.reserve(boxes.size());
    for (const Box2D& b : boxes) out.push_back(MakePersonBox(b, camera, config));
    return out;
}

std::vector<int> Associate(const std::vector<PersonBox>& boxes,
                           const std::vector<Cluster>& clusters, const Pixels& pixels,
                           const BoxRefinementConfig& config) {
    // Section III-E: a box belongs to the cluster with the most points inside it.
    std::vector<int> association(boxes.size(), -1);
    for (size_t b = 0; b < boxes.size(); ++b) {
        int best_count = config.min_points_in_box - 1;
        for (size_t c = 0; c < clusters.size(); ++c) {
            const int n = CountInBox(pixels, clusters[c].indices, boxes[b]);
            if (n > best_count) {  // strict: ties keep the lower cluster index
                best_count = n;
                association[b] = static_cast<int>(c);
            }
        }
    }
    return association;
}

}  // namespace

std::vector<int> AssociateBoxes(const std::vector<Box2D>& boxes,
                                const std::vector<Cluster>& clusters, const ImagePoints& pixels,
                                const PinholeCamera& camera, const BoxRefinementConfig& config) {
    return Associate(PersonBoxes(boxes, camera, config), clusters, pixels, config);
}

std::vector<Cluster> RefineClustersWithBoxes(const Cloud& points,
                                             const std::vector<Cluster>& clusters,
                                             const std::vector<Box2D>& raw_boxes,
                                             const ImagePoints& pixels, const PinholeCamera& camera,
                                             const BoxRefinementConfig& config) {
    const std::vector<PersonBox> boxes = PersonBoxes(raw_boxes, camera, config);
    const std::vector<int> association = Associate(boxes, clusters, pixels, config);
    std::vector<std::vector<const PersonBox*>> boxes_of(clusters.size());
    for (size_t b = 0; b < boxes.size(); ++b)
        if (association[b] >= 0) boxes_of[static_cast<size_t>(association[b])].push_back(&boxes[b]);

    std::vector<Cluster> out;
    out.reserve(clusters.size() + boxes.size());
    for (size_t c = 0; c < clusters.size(); ++c) {
        const std::vector<const PersonBox*>& own = boxes_of[c];
        if (own.empty()) {
            out.push_back(clusters[c]);
        } else if (own.size() == 1) {
            SeparateFromBox(points, clusters[c], *own[0], pixels, config, out);
        } else {
            std::vector<std::vector<int>> parts = SplitAmongBoxes(points, clusters[c], own, pixels);
            if (std::all_of(parts.begin(), parts.end(), [](const auto& p) { return p.empty(); })) {
                out.push_back(clusters[c]);  // no point is in exactly one box: nothing to split by
                continue;
            }
            // Each part now has one box: separate it from static surroundings like above.
            for (size_t p = 0; p < parts.size(); ++p) {
                if (static_cast<int>(parts[p].size()) < config.min_part_points) continue;
                SeparateFromBox(points, MakeCluster(points, std::move(parts[p])), *own[p], pixels,
                                config, out);
            }
        }
    }
    return out;
}

}  // namespace dynobs
