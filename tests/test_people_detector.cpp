#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/dnn.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <regex>

#include "dynobs/core/people_detector.hpp"
#include "dynobs/detectors/dnn_detectors.hpp"
#include "dynobs/detectors/hog_detector.hpp"
#include "dynobs/io/detector_factory.hpp"
#include "dynobs/io/errors.hpp"
#include "eth_annotations.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

Box2D MakeBox(float x, float y, float w, float h, float score) {
    Box2D b;
    b.x = x, b.y = y, b.w = w, b.h = h, b.score = score;
    return b;
}

TEST(PeopleDetector, DefaultConfigIsValidDarknetAtItsNativeSize) {
    const DetectorConfig c;
    EXPECT_EQ(Validate(c), "");
    EXPECT_EQ(c.backend, "darknet");
    EXPECT_DOUBLE_EQ(c.confidence_threshold, 0.4);
    EXPECT_DOUBLE_EQ(c.nms_iou, 0.45);
    EXPECT_DOUBLE_EQ(c.image_scale, 1.0);
    EXPECT_EQ(c.InputSize(), cv::Size(320, 320));
    EXPECT_EQ(c.PersonClass(), 0);
}

TEST(PeopleDetector, NativeInputSizeAndPersonClassFollowTheBackend) {
    DetectorConfig c;
    c.backend = "caffe";
    EXPECT_EQ(c.InputSize(), cv::Size(300, 300));
    EXPECT_EQ(c.PersonClass(), 15);
    c.backend = "onnx";
    EXPECT_EQ(c.InputSize(), cv::Size(416, 416));
    EXPECT_EQ(c.PersonClass(), 0);
    c.input_width = 640, c.input_height = 480, c.person_class = 3;
    EXPECT_EQ(c.InputSize(), cv::Size(640, 480));
    EXPECT_EQ(c.PersonClass(), 3);
}

TEST(PeopleDetector, ValidateNamesTheBadField) {
    const auto message = [](auto change) {
        DetectorConfig c;
        change(c);
        return Validate(c);
    };
    EXPECT_NE(message([](DetectorConfig& c) { c.backend = "yolo"; }).find("backend"),
              std::string::npos);
    EXPECT_NE(message([](DetectorConfig& c) { c.confidence_threshold = 1.5; }).find("confidence"),
              std::string::npos);
    EXPECT_NE(message([](DetectorConfig& c) { c.nms_iou = 0.0; }).find("nms_iou"),
              std::string::npos);
    EXPECT_NE(message([](DetectorConfig& c) { c.input_width = 320; }).find("input_"),
              std::string::npos);
    EXPECT_NE(message([](DetectorConfig& c) { c.input_width = c.input_height = 300; }).find("32"),
              std::string::npos);
    EXPECT_NE(message([](DetectorConfig& c) { c.image_scale = 0.0; }).find("image_scale"),
              std::string::npos);
    EXPECT_NE(message([](DetectorConfig& c) { c.image_scale = 5.0; }).find("image_scale"),
              std::string::npos);
    EXPECT_NE(message([](DetectorConfig& c) { c.person_class = -2; }).find("person_class"),
              std::string::npos);
    EXPECT_NE(message([](DetectorConfig& c) { c.every_n_frames = 0; }).find("every_n_frames"),
              std::string::npos);
    EXPECT_NE(message([](DetectorConfig& c) { c.every_n_frames = 31; }).find("every_n_frames"),
              std::string::npos);
    EXPECT_EQ(message([](DetectorConfig& c) {
                  c.backend = "caffe", c.input_width = c.input_height = 300;
              }),
              "");
}

TEST(PeopleDetector, NmsKeepsTheBestOfOverlappingBoxesAndAllSeparateOnes) {
    const std::vector<Box2D> boxes{MakeBox(0, 0, 10, 20, 0.6f), MakeBox(1, 1, 10, 20, 0.9f),
                                   MakeBox(50, 0, 10, 20, 0.5f), MakeBox(80, 0, 10, 20, 0.2f)};
    const std::vector<Box2D> kept = SuppressNonMaxima(boxes, 0.4, 0.45);
    ASSERT_EQ(kept.size(), 2u);
    EXPECT_FLOAT_EQ(kept[0].score, 0.9f);  // best first
    EXPECT_FLOAT_EQ(kept[1].x, 50.f);
    EXPECT_EQ(SuppressNonMaxima(boxes, 0.4, 1.0).size(), 3u);  // IoU limit 1: nothing suppressed
    EXPECT_TRUE(SuppressNonMaxima({}, 0.4, 0.45).empty());
}

TEST(PeopleDetector, NmsKeepsWhatOpenCvNmsBoxesKeeps) {
    // The oracle is cv::dnn::NMSBoxes, which SuppressNonMaxima replaces so that the core needs no
    // dnn module. Scores in tenths give ties and scores at the threshold; sizes include 0.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> position(0.f, 60.f), size(-10.f, 40.f);
    std::uniform_int_distribution<int> tenths(0, 10);
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<Box2D> boxes;
        std::vector<cv::Rect2d> rects;
        std::vector<float> scores;
        for (int i = 0; i < 12; ++i) {
            boxes.push_back(MakeBox(position(rng), position(rng), std::max(0.f, size(rng)),
                                    std::max(0.f, size(rng)), 0.1f * tenths(rng)));
            rects.emplace_back(boxes.back().x, boxes.back().y, boxes.back().w, boxes.back().h);
            scores.push_back(boxes.back().score);
        }
        boxes.push_back(boxes.front());  // an identical box (IoU exactly 1)
        rects.push_back(rects.front());
        scores.push_back(scores.front());
        for (const double iou : {0.0, 0.3, 0.45, 1.0}) {
            std::vector<int> keep;
            cv::dnn::NMSBoxes(rects, scores, 0.4f, static_cast<float>(iou), keep);
            const std::vector<Box2D> kept = SuppressNonMaxima(boxes, 0.4, iou);
            ASSERT_EQ(kept.size(), keep.size()) << "trial " << trial << ", IoU " << iou;
            for (size_t k = 0; k < keep.size(); ++k) {
                const Box2D& b = boxes[static_cast<size_t>(keep[k])];
                EXPECT_TRUE(kept[k].x == b.x && kept[k].y == b.y && kept[k].w == b.w &&
                            kept[k].h == b.h && kept[k].score == b.score)
                    << "trial " << trial << ", IoU " << iou << ", box " << k;
            }
        }
    }
}

TEST(PeopleDetector, MapToImageUndoesTheScaleAndClipsToTheImage) {
    const std::vector<Box2D> mapped =
        MapToImage({MakeBox(10, 20, 30, 40, 0.7f), MakeBox(-5, 100, 20, 100, 0.5f),
                    MakeBox(400, 0, 5, 5, 1.f)},
                   0.5, cv::Size(320, 240));
    ASSERT_EQ(mapped.size(), 2u);  // the third lies outside the image
    EXPECT_FLOAT_EQ(mapped[0].x, 20.f);
    EXPECT_FLOAT_EQ(mapped[0].y, 40.f);
    EXPECT_FLOAT_EQ(mapped[0].w, 60.f);
    EXPECT_FLOAT_EQ(mapped[0].h, 80.f);
    EXPECT_FLOAT_EQ(mapped[0].score, 0.7f);
    EXPECT_FLOAT_EQ(mapped[1].x, 0.f);
    EXPECT_FLOAT_EQ(mapped[1].w, 30.f);  // x from -10 clipped to 0
    EXPECT_FLOAT_EQ(mapped[1].y, 200.f);
    EXPECT_FLOAT_EQ(mapped[1].h, 40.f);  // y to 400 clipped to 240
}

/// A backend that returns fixed candidates and records the image it was given.
class FixedDetector final : public ImagePeopleDetector {
public:
    using ImagePeopleDetector::ImagePeopleDetector;
    cv::Mat seen;
    std::vector<Box2D> candidates;

protected:
    std::vector<Box2D> Candidates(const cv::Mat& bgr) override {
        seen = bgr.clone();
        return candidates;
    }
};

TEST(PeopleDetector, DetectConvertsGreyScalesTheImageAndMapsBoxesBack) {
    DetectorConfig config;
    config.image_scale = 0.5;
    FixedDetector detector(config);
    detector.candidates = {MakeBox(10, 10, 20, 40, 0.9f), MakeBox(11, 10, 20, 40, 0.8f),
                           MakeBox(100, 10, 20, 40, 0.1f)};
    const std::vector<Box2D> boxes = detector.Detect(cv::Mat(240, 320, CV_8UC1, cv::Scalar(7)));
    EXPECT_EQ(detector.seen.size(), cv::Size(160, 120));
    EXPECT_EQ(detector.seen.type(), CV_8UC3);
    ASSERT_EQ(boxes.size(), 1u);  // one suppressed, one below the threshold
    EXPECT_FLOAT_EQ(boxes[0].x, 20.f);
    EXPECT_FLOAT_EQ(boxes[0].h, 80.f);
    EXPECT_TRUE(detector.Detect(cv::Mat()).empty());
}

TEST(PeopleDetector, DecodeYoloReadsNormalisedCentresOfThePersonClass) {
    // Rows [cx, cy, w, h, objectness, person, car]: a person, a car, a weak person.
    const cv::Mat out = (cv::Mat_<float>(3, 7) << 0.5f, 0.5f, 0.25f, 0.5f, 0.9f, 0.8f, 0.1f,  //
                         0.2f, 0.2f, 0.1f, 0.1f, 0.9f, 0.0f, 0.9f,                            //
                         0.7f, 0.7f, 0.1f, 0.1f, 0.3f, 0.3f, 0.0f);
    const std::vector<Box2D> boxes = DecodeYolo({out}, cv::Size(640, 480), 0, 0.4);
    ASSERT_EQ(boxes.size(), 1u);
    EXPECT_FLOAT_EQ(boxes[0].x, 240.f);
    EXPECT_FLOAT_EQ(boxes[0].y, 120.f);
    EXPECT_FLOAT_EQ(boxes[0].w, 160.f);
    EXPECT_FLOAT_EQ(boxes[0].h, 240.f);
    EXPECT_FLOAT_EQ(boxes[0].score, 0.8f);
    EXPECT_EQ(DecodeYolo({out}, cv::Size(640, 480), 1, 0.4).size(), 1u);  // the car
}

TEST(PeopleDetector, DecodeSsdReadsNormalisedCornersOfClass15) {
    const int size[] = {1, 1, 3, 7};
    cv::Mat out(4, size, CV_32F);
    const float rows[3][7] = {{0, 15, 0.9f, 0.1f, 0.2f, 0.3f, 0.6f},
                              {0, 7, 0.9f, 0.1f, 0.2f, 0.3f, 0.6f},
                              {0, 15, 0.2f, 0.5f, 0.5f, 0.6f, 0.6f}};
    std::memcpy(out.ptr<float>(), rows, sizeof rows);
    const std::vector<Box2D> boxes = DecodeSsd(out, cv::Size(300, 200), 15, 0.4);
    ASSERT_EQ(boxes.size(), 1u);
    EXPECT_NEAR(boxes[0].x, 30.f, 1e-4);
    EXPECT_NEAR(boxes[0].y, 40.f, 1e-4);
    EXPECT_NEAR(boxes[0].w, 60.f, 1e-4);
    EXPECT_NEAR(boxes[0].h, 80.f, 1e-4);
}

TEST(PeopleDetector, DecodeGflTurnsDistanceDistributionsIntoBoxes) {
    // Input 64x32, stride 32: 2x1 cells; 2 classes; reg_max 1 (2 bins per side).
    cv::Mat cls = (cv::Mat_<float>(2, 2) << 0.1f, 0.0f, 0.8f, 0.0f);
    cv::Mat reg(2, 8, CV_32F, cv::Scalar(0));  // equal logits: expected bin 0.5 on every side
    reg.at<float>(1, 1) = 50.f;                // cell 1, left side: bin 1 certain
    const std::vector<Box2D> boxes = DecodeGfl({cls, reg}, cv::Size(64, 32), 0, 0.4, 1);
    ASSERT_EQ(boxes.size(), 1u);
    // Cell 1 centre (48, 16); left 1 * 32, top/right/bottom 0.5 * 32.
    EXPECT_NEAR(boxes[0].x, 16.f, 1e-3);
    EXPECT_NEAR(boxes[0].y, 0.f, 1e-3);
    EXPECT_NEAR(boxes[0].w, 48.f, 1e-3);
    EXPECT_NEAR(boxes[0].h, 32.f, 1e-3);
    EXPECT_FLOAT_EQ(boxes[0].score, 0.8f);
}

TEST(PeopleDetector, HogOnASyntheticImageReturnsBoxesInsideIt) {
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar(120, 120, 120));
    cv::ellipse(image, cv::Point(160, 70), cv::Size(12, 16), 0, 0, 360, cv::Scalar(30, 30, 30), -1);
    cv::rectangle(image, cv::Rect(140, 88, 40, 70), cv::Scalar(40, 40, 40), -1);
    cv::rectangle(image, cv::Rect(143, 158, 14, 60), cv::Scalar(40, 40, 40), -1);
    cv::rectangle(image, cv::Rect(163, 158, 14, 60), cv::Scalar(40, 40, 40), -1);
    DetectorConfig config;
    config.backend = "hog";
    for (const double scale : {1.0, 0.6}) {
        config.image_scale = scale;
        HogPeopleDetector detector(config);
        for (const Box2D& b : detector.Detect(image)) {
            EXPECT_GE(b.x, 0.f);
            EXPECT_GE(b.y, 0.f);
            EXPECT_LE(b.x + b.w, 320.f);
            EXPECT_LE(b.y + b.h, 240.f);
            EXPECT_GE(b.score, 0.f);
            EXPECT_LE(b.score, 1.f);
        }
    }
    cv::Mat grey;
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    EXPECT_NO_THROW(HogPeopleDetector(config).Detect(grey));
    EXPECT_TRUE(HogPeopleDetector(config).Detect(cv::Mat(50, 40, CV_8UC1)).empty());  // < window
}

TEST(DetectorFactory, MissingOrUnreadableModelFilesAreNamed) {
    const test::TempDir dir("detector_factory");
    const auto error = [](const DetectorConfig& c) {
        try {
            MakePeopleDetector(c);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    DetectorConfig c;
    // The config key a user writes, not the C++ struct's name.
    EXPECT_EQ(error(c).rfind("people_detector.model: ", 0), 0u) << error(c);
    c.model = dir.dir() + "/missing.cfg";
    c.weights = dir.Write("w.weights", "junk");
    EXPECT_NE(error(c).find("missing.cfg"), std::string::npos) << error(c);
    c.model = dir.Write("m.cfg", "not a darknet cfg");
    EXPECT_NE(error(c).find("m.cfg"), std::string::npos) << error(c);
    c.backend = "onnx";
    c.model = dir.Write("m.onnx", "not onnx");
    EXPECT_NE(error(c).find("m.onnx"), std::string::npos) << error(c);
    c.backend = "caffe";
    c.weights.clear();
    EXPECT_EQ(error(c).rfind("people_detector.weights: ", 0), 0u) << error(c);
    c.backend = "hog";
    c.nms_iou = 2.0;
    EXPECT_EQ(error(c).rfind("people_detector.nms_iou", 0), 0u) << error(c);
    c.nms_iou = 0.45;
    EXPECT_NE(MakePeopleDetector(c), nullptr);
}

using test::ReadIdl;

float IoU(const cv::Rect2f& a, const Box2D& b) {
    const cv::Rect2f r(b.x, b.y, b.w, b.h);
    const float inter = (a & r).area();
    return inter / (a.area() + r.area() - inter);
}

TEST(PeopleDetector, DarknetBodyModelFindsTheTallPedestriansOfBahnhof) {
    const std::filesystem::path data = std::filesystem::path(DYNOBS_SHARED_DIR) / "data";
    const std::filesystem::path models = data / "yolo-fastest", eth = data / "eth-bahnhof-stereo";
    if (!std::filesystem::exists(models / "yolo-fastest-1.1_body.weights") ||
        !std::filesystem::exists(eth / "annotations" / "bahnhof-annot.idl")) {
        std::fprintf(stderr, "\n*** SKIPPING the real-image detector test: %s is absent ***\n\n",
                     data.string().c_str());
        GTEST_SKIP() << "shared data absent: " << data;
    }
    DetectorConfig config;
    config.model = (models / "yolo-fastest-1.1_body.cfg").string();
    config.weights = (models / "yolo-fastest-1.1_body.weights").string();
    const auto detector = MakePeopleDetector(config);
    const auto annotations = ReadIdl((eth / "annotations" / "bahnhof-annot.idl").string());
    int tall = 0, found = 0;
    for (int i = 1; i <= 10; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "image_%08d_0.png", i);
        const std::vector<Box2D> boxes =
            detector->Detect(cv::imread((eth / "left" / name).string()));
        for (const cv::Rect2f& person : annotations.at(std::string("left/") + name)) {
            if (person.height <= 100.f) continue;
            ++tall;
            found += std::any_of(boxes.begin(), boxes.end(),
                                 [&](const Box2D& b) { return IoU(person, b) >= 0.5f; });
        }
    }
    ASSERT_EQ(tall, 20);
    // Measured: 20 of 20 (docs/people-detector.md); allow one or two misses.
    EXPECT_GE(found, 18) << found << " of " << tall << " pedestrians taller than 100 px found";
}

}  // namespace
}  // namespace dynobs
