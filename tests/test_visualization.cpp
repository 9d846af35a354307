#include "dynobs/viz/birds_eye.hpp"
#include "dynobs/viz/visualization.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <set>

#include "dynobs/viz/palette.hpp"
#include "test_utils.hpp"

namespace dynobs {
namespace {

/// 640x480 camera, fx = fy = 400 px.
PinholeCamera Camera() {
    PinholeCamera c;
    c.fx = c.fy = 400.0;
    c.cx = 319.5;
    c.cy = 239.5;
    c.width = 640;
    c.height = 480;
    c.baseline_m = 0.12;
    return c;
}

/// Camera 1 m above the ground at world (0, 0), looking along world +x (OpenCV axes).
Eigen::Isometry3d CameraPose() {
    Eigen::Matrix3d R;
    R.col(0) = Eigen::Vector3d(0, -1, 0);  // camera x (right) = world -y
    R.col(1) = Eigen::Vector3d(0, 0, -1);  // camera y (down) = world -z
    R.col(2) = Eigen::Vector3d(1, 0, 0);   // camera z (forward) = world +x
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = Eigen::Vector3d(0, 0, 1);
    return T;
}

/// Adds a blob object of the given class to `r` (points appended to r.filtered).
void AddObject(FrameResult& r, int id, ObjectClass c, const Eigen::Vector3f& centre, int n,
               float sigma, const Eigen::Vector2d& velocity = Eigen::Vector2d::Zero()) {
    const Cloud blob = test::MakeBlob(centre, n, sigma, static_cast<unsigned>(id + 1));
    std::vector<int> indices;
    for (const auto& p : blob) {
        indices.push_back(static_cast<int>(r.filtered.size()));
        r.filtered.push_back(p);
        r.point_labels.push_back(static_cast<int>(r.objects.size()));
    }
    TrackedObject o;
    o.track_id = id;
    o.object_class = c;
    o.cluster = MakeCluster(r.filtered, indices);
    o.velocity = velocity;
    o.filtered_position = o.cluster.centroid.head<2>().cast<double>();
    r.objects.push_back(o);
}

bool Near(const cv::Vec3b& px, const cv::Scalar& bgr, int tol = 12) {
    for (int k = 0; k < 3; ++k)
        if (std::abs(px[k] - static_cast<int>(bgr[k])) > tol) return false;
    return true;
}

/// Pixels of colour `bgr` within radius px of (u, v).
int CountNear(const cv::Mat& img, cv::Point2d uv, const cv::Scalar& bgr, int radius, int tol = 12) {
    int n = 0;
    for (int v = int(uv.y) - radius; v <= int(uv.y) + radius; ++v)
        for (int u = int(uv.x) - radius; u <= int(uv.x) + radius; ++u)
            if (u >= 0 && v >= 0 && u < img.cols && v < img.rows)
                n += Near(img.at<cv::Vec3b>(v, u), bgr, tol);
    return n;
}

cv::Point2d Pt(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

GridLayer EmptyGrid() {
    CostGridConfig c;
    c.resolution_m = 0.1;
    c.width_cells = c.height_cells = 200;
    return CostGrid(c).static_layer();  // 20 m x 20 m centred on (0, 0)
}

TEST(Visualization, BirdsEyeDefaultsAndValidate) {
    const BirdsEyeConfig c;
    EXPECT_EQ(c.size_px, 600);
    EXPECT_DOUBLE_EQ(c.extent_m, 12.0);
    EXPECT_TRUE(c.follow_camera);
    EXPECT_DOUBLE_EQ(c.fov_range_m, 5.0);
    EXPECT_DOUBLE_EQ(c.arrow_time_s, 1.0);
    EXPECT_EQ(Validate(c), "");
    auto expect_bad = [](auto mutate, const std::string& field) {
        BirdsEyeConfig b;
        mutate(b);
        EXPECT_NE(Validate(b).find(field), std::string::npos) << field;
    };
    expect_bad([](BirdsEyeConfig& b) { b.size_px = 63; }, "size_px");
    expect_bad([](BirdsEyeConfig& b) { b.size_px = 9000; }, "size_px");
    expect_bad([](BirdsEyeConfig& b) { b.extent_m = 0.0; }, "extent_m");
    expect_bad([](BirdsEyeConfig& b) { b.fov_range_m = -1.0; }, "fov_range_m");
    expect_bad([](BirdsEyeConfig& b) { b.arrow_time_s = NAN; }, "arrow_time_s");
}

TEST(ClassColour, EachClassHasItsOwnColourAsInThePaperFigures) {
    std::set<std::array<std::uint8_t, 3>> colours{kNoObjectColour};
    for (const ObjectClass c : {ObjectClass::kStatic, ObjectClass::kDynamic,
                                ObjectClass::kUncertain, ObjectClass::kPerson})
        EXPECT_TRUE(colours.insert(ClassColour(c)).second) << ToString(c);
    const auto red = ClassColour(ObjectClass::kStatic), yellow = ClassColour(ObjectClass::kDynamic);
    const auto blue = ClassColour(ObjectClass::kPerson);
    EXPECT_GT(red[0], 2 * red[1]);
    EXPECT_GT(yellow[1], 2 * yellow[2]);
    EXPECT_GT(blue[2], 2 * blue[0]);
}

TEST(Visualization, PaletteIsTheWritersPaletteInBgr) {
    for (const auto c : {ObjectClass::kStatic, ObjectClass::kDynamic, ObjectClass::kUncertain,
                         ObjectClass::kPerson}) {
        const auto rgb = ClassColour(c);
        EXPECT_EQ(ClassColourBgr(c), cv::Scalar(rgb[2], rgb[1], rgb[0]));
    }
}

TEST(Visualization, OverlayPaintsObjectsInClassColourWhereTheyProject) {
    FrameResult r;
    r.time_s = 3.0;
    AddObject(r, 7, ObjectClass::kDynamic, {3.f, 0.8f, 1.f}, 200, 0.08f, {1.0, 0.0});
    AddObject(r, 2, ObjectClass::kStatic, {4.f, -1.2f, 1.2f}, 200, 0.08f);
    AddObject(r, 5, ObjectClass::kUncertain, {-2.f, 0.f, 1.f}, 50, 0.1f);  // behind the camera
    const cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(150));
    const cv::Mat img = DrawImageOverlay(grey, r, Camera(), CameraPose());
    ASSERT_EQ(img.type(), CV_8UC3);
    ASSERT_EQ(img.size(), cv::Size(640, 480));
    const Eigen::Isometry3f T_cw = CameraPose().inverse().cast<float>();
    for (int k = 0; k < 2; ++k) {
        const TrackedObject& o = r.objects[static_cast<size_t>(k)];
        const auto uv = Camera().Project(T_cw * o.cluster.centroid);
        ASSERT_TRUE(uv.has_value());
        const cv::Scalar colour = ClassColourBgr(o.object_class);
        EXPECT_GT(CountNear(img, {uv->x(), uv->y()}, colour, 3), 10) << o.track_id;
        // The bounding rectangle: left edge of the projected points, at the centroid's row.
        float u_min = 1e9f;
        for (const int i : o.cluster.indices)
            u_min = std::min(u_min, Camera().Project(T_cw * r.filtered[size_t(i)])->x());
        EXPECT_GT(CountNear(img, {std::round(u_min), uv->y()}, colour, 1), 0) << o.track_id;
        EXPECT_EQ(CountNear(img, {u_min - 12.0, uv->y()}, colour, 2), 0) << o.track_id;
    }
    // The dynamic object projects left of centre (world +y is image left).
    const auto dyn = Camera().Project(T_cw * r.objects[0].cluster.centroid);
    EXPECT_LT(dyn->x(), 320.f);
    // Far from every object the image is the dimmed grey, and the uncertain colour appears
    // nowhere (its object is behind the camera).
    EXPECT_EQ(img.at<cv::Vec3b>(400, 600), cv::Vec3b(90, 90, 90));
    cv::Mat mask;  // below the time label, whose anti-aliased text has every grey
    const cv::Scalar unc = ClassColourBgr(ObjectClass::kUncertain);
    cv::inRange(img.rowRange(40, 480), unc - cv::Scalar::all(2), unc + cv::Scalar::all(2), mask);
    EXPECT_EQ(cv::countNonZero(mask), 0);
}

TEST(Visualization, OverlayDrawsPeopleBoxesAndKeepsColourInput) {
    const cv::Mat bgr(240, 320, CV_8UC3, cv::Scalar(200, 100, 50));
    Box2D box;
    box.x = 100 * 2;  // camera pixels; the image is half the camera's size
    box.y = 60 * 2;
    box.w = 50 * 2;
    box.h = 80 * 2;
    box.score = 0.9f;
    const cv::Mat img = DrawImageOverlay(bgr, FrameResult{}, Camera(), CameraPose(), {box});
    ASSERT_EQ(img.size(), cv::Size(320, 240));
    const cv::Scalar person = ClassColourBgr(ObjectClass::kPerson);
    EXPECT_TRUE(Near(img.at<cv::Vec3b>(100, 100), person, 2));       // left edge, row 100
    EXPECT_TRUE(Near(img.at<cv::Vec3b>(60, 125), person, 2));        // top edge
    EXPECT_EQ(img.at<cv::Vec3b>(100, 125), cv::Vec3b(120, 60, 30));  // inside: dimmed input
}

TEST(Visualization, BirdsEyeViewMapsWorldToPixels) {
    const BirdsEyeConfig config;
    const BirdsEyeView view = MakeBirdsEyeView(config, EmptyGrid(), CameraPose());
    EXPECT_DOUBLE_EQ(view.px_per_m, 50.0);
    EXPECT_TRUE(view.ToPixel({0.0, 0.0}).isApprox(Eigen::Vector2d(300, 300)));
    EXPECT_TRUE(view.ToPixel({1.0, 2.0}).isApprox(Eigen::Vector2d(350, 200)));  // x right, y up
    EXPECT_TRUE(view.ToWorld(view.ToPixel({-3.2, 1.7})).isApprox(Eigen::Vector2d(-3.2, 1.7)));
    BirdsEyeConfig fixed;
    fixed.follow_camera = false;
    Eigen::Isometry3d moved = CameraPose();
    moved.translation() << 4.0, 3.0, 1.0;
    EXPECT_TRUE(
        MakeBirdsEyeView(config, EmptyGrid(), moved).center_m.isApprox(Eigen::Vector2d(4, 3)));
    EXPECT_TRUE(MakeBirdsEyeView(fixed, EmptyGrid(), moved).center_m.isZero(1e-12));
}

TEST(Visualization, BirdsEyeShadesCostsAndHasTheConfiguredSize) {
    GridLayer grid = EmptyGrid();
    for (int iy = 120; iy < 130; ++iy)  // lethal block at world x in [-6, -5], y in [2, 3]
        for (int ix = 40; ix < 50; ++ix) grid.cost[size_t(iy * grid.width + ix)] = kLethalCost;
    BirdsEyeConfig config;
    config.size_px = 400;
    config.extent_m = 16.0;
    const cv::Mat img =
        DrawBirdsEye(FrameResult{}, grid, CameraPose(), BirdsEyeTrails(), Camera(), config);
    ASSERT_EQ(img.type(), CV_8UC3);
    ASSERT_EQ(img.size(), cv::Size(400, 400));
    const BirdsEyeView view = MakeBirdsEyeView(config, grid, CameraPose());
    const cv::Point2d lethal = Pt(view.ToPixel({-5.5, 2.5}));
    const cv::Point2d free = Pt(view.ToPixel({-5.5, -2.5}));
    const cv::Vec3b a = img.at<cv::Vec3b>(int(lethal.y), int(lethal.x));
    const cv::Vec3b b = img.at<cv::Vec3b>(int(free.y), int(free.x));
    EXPECT_EQ(a[0], a[1]);  // grey
    EXPECT_EQ(a[1], a[2]);
    EXPECT_GT(a[0], b[0] + 40);  // costlier is brighter
}

TEST(Visualization, BirdsEyeFieldOfViewWedgeIsInFrontOfTheCamera) {
    const BirdsEyeView view = MakeBirdsEyeView(BirdsEyeConfig{}, EmptyGrid(), CameraPose());
    auto tinted = [&](const cv::Mat& img, const Eigen::Vector2d& xy) {
        const cv::Point2d uv = Pt(view.ToPixel(xy));
        const cv::Vec3b px = img.at<cv::Vec3b>(int(uv.y), int(uv.x));
        return px[1] > px[2] + 8;  // the teal wedge over grey: more green than red
    };
    const cv::Mat ahead =
        DrawBirdsEye(FrameResult{}, EmptyGrid(), CameraPose(), BirdsEyeTrails(), Camera());
    EXPECT_TRUE(tinted(ahead, {3.0, 0.0}));
    EXPECT_TRUE(tinted(ahead, {3.0, 2.0}));    // inside the 77 degree field of view
    EXPECT_FALSE(tinted(ahead, {3.0, 3.0}));   // outside it
    EXPECT_FALSE(tinted(ahead, {-3.0, 0.0}));  // behind
    EXPECT_FALSE(tinted(ahead, {5.5, 0.0}));   // beyond fov_range_m
    Eigen::Isometry3d left = CameraPose();     // turned 90 degrees: looking along world +y
    left.linear() = Eigen::AngleAxisd(1.5707963267948966, Eigen::Vector3d::UnitZ()) * left.linear();
    const cv::Mat turned =
        DrawBirdsEye(FrameResult{}, EmptyGrid(), left, BirdsEyeTrails(), Camera());
    EXPECT_TRUE(tinted(turned, {0.0, 3.0}));
    EXPECT_FALSE(tinted(turned, {3.0, 0.0}));
}

TEST(Visualization, BirdsEyeArrowPointsAlongTheVelocity) {
    FrameResult r;
    const Eigen::Vector2d v(1.2, 0.6);  // 1.34 m/s, away from the camera's field of view
    AddObject(r, 4, ObjectClass::kDynamic, {1.f, -4.f, 1.f}, 60, 0.05f, v);
    const BirdsEyeConfig config;
    const cv::Mat img = DrawBirdsEye(r, EmptyGrid(), CameraPose(), BirdsEyeTrails(), Camera());
    const BirdsEyeView view = MakeBirdsEyeView(config, EmptyGrid(), CameraPose());
    const Eigen::Vector2d p = r.objects[0].filtered_position;
    const cv::Scalar white(255, 255, 255);
    int ahead = 0, behind = 0;
    for (const double s : {0.3, 0.5, 0.7, 0.9}) {  // fractions of the 1 s arrow
        ahead += CountNear(img, Pt(view.ToPixel(p + v * s)), white, 1, 40);
        behind += CountNear(img, Pt(view.ToPixel(p - v * s)), white, 1, 40);
    }
    EXPECT_GE(ahead, 8);
    EXPECT_EQ(behind, 0);
    // The object's points are in the dynamic colour at its position.
    EXPECT_GT(CountNear(img, Pt(view.ToPixel(p)), ClassColourBgr(ObjectClass::kDynamic), 4), 5);
}

TEST(Visualization, TrailsKeepRecentMovingTracksOnly) {
    BirdsEyeTrails trails(1.0);
    for (int k = 0; k <= 10; ++k) {
        FrameResult r;
        r.time_s = 0.2 * k;
        AddObject(r, 2, ObjectClass::kStatic, {2.f, 2.f, 0.5f}, 5, 0.01f);
        if (k < 10) {
            AddObject(r, 1, ObjectClass::kPerson, {-5.f + 0.2f * k, -1.f, 1.f}, 5, 0.01f);
        } else {  // track 1 is lost: its predicted position continues the trail
            MovingObject lost;
            lost.track_id = 1;
            lost.position = Eigen::Vector2d(9.0, 9.0);
            lost.lost = true;
            r.lost.push_back(lost);
        }
        trails.Add(r);
    }
    ASSERT_EQ(trails.trails().size(), 1u);  // the static track has no trail
    const auto& samples = trails.trails().at(1);
    EXPECT_EQ(samples.size(), 6u);  // t in [1.0, 2.0]: 5 measured, plus the lost sample
    EXPECT_NEAR(samples.front().time_s, 1.0, 1e-9);
    EXPECT_EQ(samples.back().object_class, ObjectClass::kPerson);  // keeps the track's class
    EXPECT_TRUE(samples.back().position.isApprox(Eigen::Vector2d(9.0, 9.0)));
    FrameResult restart;  // time going back (a new sequence) clears the trails
    restart.time_s = 0.0;
    trails.Add(restart);
    EXPECT_TRUE(trails.trails().empty());
}

TEST(Visualization, BirdsEyeDrawsTrailsWhereTheTrackWas) {
    BirdsEyeTrails trails(5.0);
    FrameResult r;
    for (int k = 0; k <= 10; ++k) {
        r = FrameResult{};
        r.time_s = 0.2 * k;
        AddObject(r, 1, ObjectClass::kDynamic, {-5.f + 0.3f * k, -1.f, 1.f}, 5, 0.01f);
        trails.Add(r);
    }
    const BirdsEyeView view = MakeBirdsEyeView(BirdsEyeConfig{}, EmptyGrid(), CameraPose());
    const cv::Point2d mid = Pt(view.ToPixel({-3.5, -1.0}));  // passed 1 s ago
    const cv::Scalar dyn = ClassColourBgr(ObjectClass::kDynamic);
    const cv::Mat with = DrawBirdsEye(r, EmptyGrid(), CameraPose(), trails, Camera());
    const cv::Mat without = DrawBirdsEye(r, EmptyGrid(), CameraPose(), BirdsEyeTrails(), Camera());
    int trail_pixels = 0;
    for (int dv = -2; dv <= 2; ++dv) {  // the trail fades, so compare hue, not exact colour
        const cv::Vec3b px = with.at<cv::Vec3b>(int(mid.y) + dv, int(mid.x));
        trail_pixels += px[2] > px[0] + 60 && px[1] > px[0] + 40;  // yellowish: R, G >> B
    }
    EXPECT_GT(trail_pixels, 0);
    EXPECT_EQ(CountNear(without, mid, dyn, 3, 60), 0);
}

TEST(Visualization, VideoSinkWritesANonEmptyMp4) {
    char dir_template[] = "/tmp/dynobs_video_XXXXXX";
    ASSERT_NE(mkdtemp(dir_template), nullptr);
    const std::filesystem::path dir(dir_template);
    const std::string path = (dir / "out.mp4").string();
    {
        cv::VideoWriter probe((dir / "probe.mp4").string(),
                              cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 10, {64, 48});
        if (!probe.isOpened()) {
            std::filesystem::remove_all(dir);
            GTEST_SKIP() << "this OpenCV build has no mp4v writer";
        }
    }
    {
        VideoSink sink(path, 10.0, cv::Size(160, 120));
        for (int k = 0; k < 8; ++k) {
            cv::Mat frame(120, 160, CV_8UC3, cv::Scalar(30 * k, 100, 200));
            cv::circle(frame, {20 + 15 * k, 60}, 10, cv::Scalar(255, 255, 255), cv::FILLED);
            sink.Write(frame);
        }
        sink.Write(cv::Mat(120, 160, CV_8UC1, cv::Scalar(128)));  // grey is expanded
        EXPECT_EQ(sink.frames_written(), 9);
        EXPECT_THROW(sink.Write(cv::Mat(100, 100, CV_8UC3)), std::runtime_error);
    }
    EXPECT_GT(std::filesystem::file_size(path), 1000u);
    cv::VideoCapture capture(path);
    if (capture.isOpened()) {
        cv::Mat frame;
        ASSERT_TRUE(capture.read(frame));
        EXPECT_EQ(frame.size(), cv::Size(160, 120));
    }
    std::filesystem::remove_all(dir);
}

TEST(Visualization, VideoSinkErrorsNameTheFile) {
    const std::string missing = "/tmp/dynobs_no_such_dir_4821/out.mp4";
    try {
        VideoSink sink(missing, 10.0, cv::Size(64, 48));
        FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
    try {
        VideoSink sink("/tmp/out.avi", 10.0, cv::Size(64, 48));
        FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/tmp/out.avi"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(".mp4"), std::string::npos) << e.what();
    }
    EXPECT_THROW(VideoSink("/tmp/x.mp4", 0.0, cv::Size(64, 48)), std::runtime_error);
}

}  // namespace
}  // namespace dynobs
