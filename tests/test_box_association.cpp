#include "dynobs/core/box_association.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include <limits>

#include "test_utils.hpp"

namespace dynobs {
namespace {

using Pixels = ImagePoints;

/// 640 x 480, f = 500 px, principal point at the image centre.
PinholeCamera Camera() { return PinholeCamera{500.0, 500.0, 320.0, 240.0, 640, 480, 0.0}; }

/// Camera 1 m above the world origin looking along world +x (OpenCV axes: x right = world -y,
/// y down = world -z, z forward = world +x).
Eigen::Isometry3f CameraPose() {
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.linear() << 0.f, 0.f, 1.f, -1.f, 0.f, 0.f, 0.f, -1.f, 0.f;
    T.translation() = Eigen::Vector3f(0.f, 0.f, 1.f);
    return T;
}

/// n points uniformly inside an upright cylinder (a standing person) of radius 0.2 m.
Cloud MakePerson(float x, float y, float z0, float z1, int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.f, 1.f), h(z0, z1);
    Cloud points;
    while (static_cast<int>(points.size()) < n) {
        const float dx = u(rng), dy = u(rng);
        if (dx * dx + dy * dy <= 1.f) points.emplace_back(x + 0.2f * dx, y + 0.2f * dy, h(rng));
    }
    return points;
}

/// Vertical wall x = x0 over y in [y0, y1], z in [0, 2] m, 5 cm grid.
Cloud MakeWall(float x0, float y0, float y1) {
    Cloud points;
    for (float y = y0; y <= y1 + 1e-6f; y += 0.05f)
        for (float z = 0.f; z <= 2.f + 1e-6f; z += 0.05f) points.emplace_back(x0, y, z);
    return points;
}

std::vector<int> Range(int begin, int end) {
    std::vector<int> v(static_cast<size_t>(end - begin));
    std::iota(v.begin(), v.end(), begin);
    return v;
}

/// Tight image box around the pixels of `indices`, grown by pad_px on every side.
Box2D BoxAround(const Pixels& pixels, const std::vector<int>& indices, float pad_px) {
    Eigen::Vector2f lo = Eigen::Vector2f::Constant(1e9f), hi = -lo;
    for (const int i : indices) {
        lo = lo.cwiseMin(pixels[static_cast<size_t>(i)]->uv);
        hi = hi.cwiseMax(pixels[static_cast<size_t>(i)]->uv);
    }
    Box2D b;
    b.x = lo.x() - pad_px;
    b.y = lo.y() - pad_px;
    b.w = hi.x() - lo.x() + 2.f * pad_px + 1e-3f;  // Contains is half-open
    b.h = hi.y() - lo.y() + 2.f * pad_px + 1e-3f;
    return b;
}

/// Number of indices of `c` in [begin, end).
int CountIn(const Cluster& c, int begin, int end) {
    return static_cast<int>(std::count_if(c.indices.begin(), c.indices.end(),
                                          [&](int i) { return i >= begin && i < end; }));
}

TEST(BoxAssociation, DefaultsAreTheAgreedValuesAndValid) {
    const BoxRefinementConfig c;
    EXPECT_DOUBLE_EQ(c.min_inside_fraction, 0.6);
    EXPECT_EQ(c.min_points_in_box, 10);
    EXPECT_EQ(c.min_part_points, 10);
    EXPECT_EQ(Validate(c), "");
}

TEST(BoxAssociation, ValidateRejectsEachBadField) {
    for (const double v : {-0.1, 1.1, std::nan("")}) {
        BoxRefinementConfig c;
        c.min_inside_fraction = v;
        EXPECT_NE(Validate(c).find("min_inside_fraction"), std::string::npos) << v;
    }
    BoxRefinementConfig points, part;
    points.min_points_in_box = part.min_part_points = 0;
    EXPECT_NE(Validate(points).find("min_points_in_box"), std::string::npos);
    EXPECT_NE(Validate(part).find("min_part_points"), std::string::npos);
    BoxRefinementConfig edges;
    edges.min_inside_fraction = 1.0;
    edges.min_points_in_box = edges.min_part_points = 1;
    EXPECT_EQ(Validate(edges), "");
}

TEST(BoxAssociation, ProjectToImageUsesInversePoseAndKeepsPixelsOutsideImage) {
    const PinholeCamera cam = Camera();
    const Cloud points{{4.f, 0.f, 1.f}, {4.f, 0.4f, 0.2f}, {-1.f, 0.f, 1.f}, {1.f, -5.f, 1.f}};
    const Pixels px = ProjectToImage(points, cam, CameraPose());
    ASSERT_EQ(px.size(), 4u);
    EXPECT_TRUE(px[0]->uv.isApprox(Eigen::Vector2f(320.f, 240.f)));
    // Left of and below the optical axis: u = 320 - 500 * 0.4 / 4, v = 240 + 500 * 0.8 / 4.
    EXPECT_TRUE(px[1]->uv.isApprox(Eigen::Vector2f(270.f, 340.f)));
    EXPECT_FALSE(px[2].has_value());  // behind the camera
    ASSERT_TRUE(px[3].has_value());
    EXPECT_NEAR(px[3]->uv.x(), 2820.f, 1e-2f);
    EXPECT_FALSE(cam.Contains(px[3]->uv));
}

TEST(BoxAssociation, BoxGoesToClusterWithMostPointsInside) {
    // Pixels are given directly: cluster 0 has 12 points in box 0, cluster 1 has 20.
    Pixels px;
    std::vector<Cluster> clusters(4);
    const auto add = [&](size_t c, int n, float u) {
        for (int k = 0; k < n; ++k) {
            clusters[c].indices.push_back(static_cast<int>(px.size()));
            px.emplace_back(ImagePoint{Eigen::Vector2f(u, 10.f + 0.1f * static_cast<float>(k)), 1.f});
        }
    };
    add(0, 12, 5.f);
    add(1, 20, 6.f);
    add(2, 15, 50.f);  // only in box 1, tied with cluster 3
    add(3, 15, 51.f);
    add(3, 9, 90.f);             // 9 < min_points_in_box: box 2 gets nothing
    px.push_back(std::nullopt);  // behind the camera: never inside
    clusters[0].indices.push_back(static_cast<int>(px.size()) - 1);
    const auto box = [](float x) {
        Box2D b;
        b.x = x;
        b.w = 10.f;
        b.h = 20.f;
        return b;
    };
    const Box2D b0 = box(0.f), b1 = box(45.f), b2 = box(85.f), b3 = b0;  // b3: same cluster
    const BoxRefinementConfig config;
    EXPECT_EQ(AssociateBoxes({b0, b1, b2, b3}, clusters, px, Camera(), config),
              (std::vector<int>{1, 2, -1, 1}));
    BoxRefinementConfig low;
    low.min_points_in_box = 9;
    EXPECT_EQ(AssociateBoxes({b2}, clusters, px, Camera(), low), (std::vector<int>{3}));
    EXPECT_EQ(AssociateBoxes({b0}, {}, px, Camera(), config), (std::vector<int>{-1}));
}

TEST(BoxAssociation, TwoPeopleInOneClusterWithTwoBoxesAreSplit) {
    // Two people 0.5 m apart (a 0.1 m gap): one DBSCAN cluster, two boxes that do not overlap.
    const Cloud a = MakePerson(4.f, 0.25f, 0.05f, 1.8f, 400, 1);
    const Cloud b = MakePerson(4.f, -0.25f, 0.05f, 1.8f, 400, 2);
    // A hat of person a above both boxes: in no box, nearest to a in x-y.
    const Cloud hat = test::MakeBlob({4.f, 0.25f, 2.0f}, 20, 0.03f, 3);
    const Cloud points = test::Concat(test::Concat(a, b), hat);
    const Pixels px = ProjectToImage(points, Camera(), CameraPose());
    const std::vector<Box2D> boxes{BoxAround(px, Range(0, 400), 1.f),
                                   BoxAround(px, Range(400, 800), 1.f)};
    const std::vector<Cluster> refined = RefineClustersWithBoxes(
        points, {MakeCluster(points, Range(0, 820))}, boxes, px, Camera(), BoxRefinementConfig{});
    ASSERT_EQ(refined.size(), 2u);
    EXPECT_EQ(CountIn(refined[0], 0, 400), 400);
    EXPECT_EQ(CountIn(refined[0], 800, 820), 20);
    EXPECT_EQ(refined[0].indices.size(), 420u);
    EXPECT_EQ(CountIn(refined[1], 400, 800), 400);
    EXPECT_EQ(refined[1].indices.size(), 400u);
    EXPECT_TRUE(refined[1].centroid.isApprox(MakeCluster(points, Range(400, 800)).centroid));
}

TEST(BoxAssociation, PointsInNoBoxGoToTheNearestPartInTheGroundPlane) {
    // An adult and a child; the child's raised hand is above its box and in no box. In 3-D
    // it is nearer the adult's centroid (which is higher), in x-y it is nearer the child's.
    const Cloud adult = MakePerson(4.f, 0.25f, 0.05f, 1.8f, 400, 12);
    const Cloud child = MakePerson(4.f, -0.25f, 0.05f, 1.0f, 300, 13);
    const Cloud hand = test::MakeBlob({4.f, -0.25f, 1.25f}, 15, 0.02f, 14);
    const Cloud points = test::Concat(test::Concat(adult, child), hand);
    const Pixels px = ProjectToImage(points, Camera(), CameraPose());
    const std::vector<Box2D> boxes{BoxAround(px, Range(0, 400), 1.f),
                                   BoxAround(px, Range(400, 700), 1.f)};
    for (size_t i = 700; i < 715; ++i)
        ASSERT_FALSE(boxes[0].Contains(px[i]->uv) || boxes[1].Contains(px[i]->uv)) << "in no box";
    const std::vector<Cluster> refined = RefineClustersWithBoxes(
        points, {MakeCluster(points, Range(0, 715))}, boxes, px, Camera(), BoxRefinementConfig{});
    ASSERT_EQ(refined.size(), 2u);
    EXPECT_EQ(refined[0].indices.size(), 400u);
    EXPECT_EQ(CountIn(refined[1], 400, 715), 315);
}

TEST(BoxAssociation, OverlappingBoxesShareTheMiddleByNearestPart) {
    // 0.3 m apart: the boxes overlap; points in both go to the nearest part in x-y.
    const Cloud a = MakePerson(4.f, 0.15f, 0.05f, 1.8f, 400, 4);
    const Cloud b = MakePerson(4.f, -0.15f, 0.05f, 1.8f, 400, 5);
    const Cloud points = test::Concat(a, b);
    const Pixels px = ProjectToImage(points, Camera(), CameraPose());
    const std::vector<Box2D> boxes{BoxAround(px, Range(0, 400), 0.f),
                                   BoxAround(px, Range(400, 800), 0.f)};
    ASSERT_GT(boxes[0].x + boxes[0].w, boxes[1].x);  // they overlap
    const std::vector<Cluster> refined = RefineClustersWithBoxes(
        points, {MakeCluster(points, Range(0, 800))}, boxes, px, Camera(), BoxRefinementConfig{});
    ASSERT_EQ(refined.size(), 2u);
    EXPECT_EQ(refined[0].indices.size() + refined[1].indices.size(), 800u);
    EXPECT_GE(CountIn(refined[0], 0, 400), 360);
    EXPECT_GE(CountIn(refined[1], 400, 800), 360);
    EXPECT_GT(refined[0].centroid.y(), 0.1f);
    EXPECT_LT(refined[1].centroid.y(), -0.1f);
}

TEST(BoxAssociation, PersonNextToWallIsSeparated) {
    const Cloud person = MakePerson(4.f, 0.f, 0.05f, 1.8f, 300, 6);
    const Cloud wall = MakeWall(4.f, 0.25f, 2.5f);  // touches the person, mostly outside the box
    const Cloud points = test::Concat(person, wall);
    const int n = static_cast<int>(points.size());
    const Pixels px = ProjectToImage(points, Camera(), CameraPose());
    const Box2D box = BoxAround(px, Range(0, 300), 3.f);
    const std::vector<Cluster> refined = RefineClustersWithBoxes(
        points, {MakeCluster(points, Range(0, n))}, {box}, px, Camera(), BoxRefinementConfig{});
    ASSERT_EQ(refined.size(), 2u);
    EXPECT_EQ(CountIn(refined[0], 0, 300), 300);
    EXPECT_LE(refined[0].indices.size(), 315u);  // at most a sliver of wall inside the box
    EXPECT_EQ(CountIn(refined[1], 0, 300), 0);
    EXPECT_EQ(refined[0].indices.size() + refined[1].indices.size(), static_cast<size_t>(n));
    EXPECT_NEAR(refined[0].centroid.y(), 0.f, 0.05f);
}

TEST(BoxAssociation, ClusterMostlyInsideItsBoxOrWithoutBoxIsUnchanged) {
    const Cloud person = MakePerson(4.f, 0.f, 0.05f, 1.8f, 300, 7);
    const Cloud other = test::MakeBlob({6.f, -2.f, 0.5f}, 100, 0.1f, 8);
    const Cloud points = test::Concat(person, other);
    const Pixels px = ProjectToImage(points, Camera(), CameraPose());
    const Box2D box = BoxAround(px, Range(0, 280), 0.f);  // a few person points stick out
    const std::vector<Cluster> clusters{MakeCluster(points, Range(300, 400)),
                                        MakeCluster(points, Range(0, 300))};
    const std::vector<Cluster> refined =
        RefineClustersWithBoxes(points, clusters, {box}, px, Camera(), BoxRefinementConfig{});
    ASSERT_EQ(refined.size(), 2u);
    for (size_t c = 0; c < 2; ++c) {
        EXPECT_EQ(refined[c].indices, clusters[c].indices);
        EXPECT_EQ(refined[c].centroid, clusters[c].centroid);
    }
    EXPECT_EQ(RefineClustersWithBoxes(points, clusters, {}, px, Camera(), BoxRefinementConfig{}).size(), 2u);
}

TEST(BoxAssociation, SeparatedPartsBelowMinPartPointsAreDropped) {
    const Cloud person = MakePerson(4.f, 0.f, 0.05f, 1.8f, 300, 15);
    const Cloud wall = MakeWall(4.f, 0.25f, 1.25f);  // 861 points
    const Cloud points = test::Concat(person, wall);
    const int n = static_cast<int>(points.size());
    const Pixels px = ProjectToImage(points, Camera(), CameraPose());
    BoxRefinementConfig config;
    config.min_part_points = 400;  // the 300 person points become noise, the wall stays
    const std::vector<Cluster> refined =
        RefineClustersWithBoxes(points, {MakeCluster(points, Range(0, n))},
                                {BoxAround(px, Range(0, 300), 0.f)}, px, Camera(), config);
    ASSERT_EQ(refined.size(), 1u);
    EXPECT_EQ(refined[0].indices, Range(300, n));
}

TEST(BoxAssociation, SmallPartsAfterASplitAreDropped) {
    // Box 1 sees only 12 exclusive points at the edge of a person: that part is noise.
    const Cloud person = MakePerson(4.f, 0.f, 0.05f, 1.8f, 300, 9);
    const Pixels px = ProjectToImage(person, Camera(), CameraPose());
    std::vector<int> order = Range(0, 300);
    std::sort(order.begin(), order.end(), [&](int i, int j) {
        return px[static_cast<size_t>(i)]->uv.x() < px[static_cast<size_t>(j)]->uv.x();
    });
    const std::vector<int> edge(order.begin(), order.begin() + 12);
    const std::vector<int> body(order.begin() + 12, order.end());
    BoxRefinementConfig config;
    config.min_part_points = 20;
    const std::vector<Cluster> refined =
        RefineClustersWithBoxes(person, {MakeCluster(person, Range(0, 300))},
                                {BoxAround(px, body, 0.f), BoxAround(px, edge, 0.f)}, px, Camera(), config);
    ASSERT_EQ(refined.size(), 1u);
    EXPECT_EQ(refined[0].indices.size(), 288u);
    const std::set<int> kept(refined[0].indices.begin(), refined[0].indices.end());
    for (const int i : edge) EXPECT_EQ(kept.count(i), 0u);
}

TEST(BoxAssociation, TwoPeopleAgainstAWallBecomeTwoPeopleAndWall) {
    const Cloud a = MakePerson(4.f, 0.25f, 0.05f, 1.8f, 300, 10);
    const Cloud b = MakePerson(4.f, -0.25f, 0.05f, 1.8f, 300, 11);
    const Cloud wall = MakeWall(4.3f, -2.f, 2.f);  // behind both, 0.1 m from their backs
    const Cloud points = test::Concat(test::Concat(a, b), wall);
    const int n = static_cast<int>(points.size());
    const Pixels px = ProjectToImage(points, Camera(), CameraPose());
    const std::vector<Box2D> boxes{BoxAround(px, Range(0, 300), 1.f),
                                   BoxAround(px, Range(300, 600), 1.f)};
    const std::vector<Cluster> refined = RefineClustersWithBoxes(
        points, {MakeCluster(points, Range(0, n))}, boxes, px, Camera(), BoxRefinementConfig{});
    // Wall points seen through a box join that person; the rest of the wall is split off.
    ASSERT_EQ(refined.size(), 4u);
    EXPECT_EQ(CountIn(refined[0], 0, 300), 300);
    EXPECT_EQ(CountIn(refined[2], 300, 600), 300);
    EXPECT_EQ(CountIn(refined[1], 0, 600) + CountIn(refined[3], 0, 600), 0);
    size_t total = 0;
    for (const Cluster& c : refined) total += c.indices.size();
    EXPECT_EQ(total, static_cast<size_t>(n));
}

TEST(BoxAssociation, AWallFarBehindAPersonsBoxIsNotHerCluster) {
    // A person at 4 m (box about 220 px high) and, seen through her box, a wall at 12 m with
    // more points in the box than she has: at 12 m the box would be a 5 m tall person.
    const Cloud person = MakePerson(4.f, 0.f, 0.05f, 1.8f, 150, 21);
    const Cloud wall = MakeWall(12.f, -2.f, 2.f);
    const Cloud points = test::Concat(person, wall);
    const int n = static_cast<int>(points.size());
    const Pixels px = ProjectToImage(points, Camera(), CameraPose());
    const Box2D box = BoxAround(px, Range(0, 150), 2.f);
    const std::vector<Cluster> clusters{MakeCluster(points, Range(0, 150)),
                                        MakeCluster(points, Range(150, n))};
    ASSERT_GT(CountIn(clusters[1], 150, n), 0);
    int wall_in_box = 0;
    for (int i = 150; i < n; ++i) wall_in_box += box.Contains(px[static_cast<size_t>(i)]->uv);
    ASSERT_GT(wall_in_box, 150) << "the wall must outnumber her inside the box";
    const BoxRefinementConfig config;
    EXPECT_EQ(AssociateBoxes({box}, clusters, px, Camera(), config), (std::vector<int>{0}));
    BoxRefinementConfig any_stature;
    any_stature.max_person_height_m = 1e6;
    EXPECT_EQ(AssociateBoxes({box}, clusters, px, Camera(), any_stature), (std::vector<int>{1}));
}

TEST(BoxAssociation, AnUncutBoxIsNoPersonMuchNearerThanHerStatureAllows) {
    // The same 220 px box, uncut, over a cluster at 1 m: 0.44 m tall there, below 0.8 m. Moved
    // to the image's top edge, the box may be cut, and sets no lower bound.
    const Cloud person = MakePerson(4.f, 0.f, 0.05f, 1.8f, 150, 22);
    const Pixels far = ProjectToImage(person, Camera(), CameraPose());
    const Box2D box = BoxAround(far, Range(0, 150), 2.f);
    ASSERT_GT(box.y, 1.f);
    Pixels near = far;
    for (auto& p : near) p->depth_m = 1.f;
    const std::vector<Cluster> clusters{MakeCluster(person, Range(0, 150))};
    const BoxRefinementConfig config;
    EXPECT_EQ(AssociateBoxes({box}, clusters, far, Camera(), config), (std::vector<int>{0}));
    EXPECT_EQ(AssociateBoxes({box}, clusters, near, Camera(), config), (std::vector<int>{-1}));
    Box2D cut = box;
    const float shift = cut.y;
    cut.y = 0.f;
    for (auto& p : near) p->uv.y() -= shift;
    EXPECT_EQ(AssociateBoxes({cut}, clusters, near, Camera(), config), (std::vector<int>{0}));
}

TEST(BoxAssociation, ValidateRejectsBadStatures) {
    BoxRefinementConfig c;
    EXPECT_EQ(Validate(c), "");
    c.min_person_height_m = -0.1;
    EXPECT_NE(Validate(c).find("min_person_height_m"), std::string::npos);
    c = {};
    c.max_person_height_m = c.min_person_height_m;
    EXPECT_NE(Validate(c).find("max_person_height_m"), std::string::npos);
    c.max_person_height_m = std::numeric_limits<double>::infinity();
    EXPECT_NE(Validate(c).find("max_person_height_m"), std::string::npos);
}

}  // namespace
}  // namespace dynobs
