#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "dynobs/io/detections_csv.hpp"
#include "dynobs/io/detector_factory.hpp"
#include "dynobs/io/errors.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

std::vector<ImageBox> Read(const std::string& text) {
    std::istringstream in(text);
    return ReadDetections(in, "dets.csv");
}

ImageBox Row(const std::string& image, float x, float y, float w, float h, float score) {
    ImageBox r{image, {}};
    r.box.x = x, r.box.y = y, r.box.w = w, r.box.h = h, r.box.score = score;
    return r;
}

/// Expects Read(text) to throw an InputError whose message contains every part.
void ExpectError(const std::string& text, const std::vector<std::string>& parts) {
    try {
        Read(text);
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
        for (const std::string& part : parts)
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

TEST(DetectionsCsv, WrittenRowsReadBackExactly) {
    const std::vector<ImageBox> rows{Row("a.png", 1.5f, 2.25f, 30.f, 60.125f, 0.75f),
                                     Row("b.png", 0.1f, 1e-3f, 3.3333333f, 7.f, 1.f),
                                     Row("a.png", 100.f, 0.f, 1.f, 1.f, 0.f)};
    std::ostringstream out;
    WriteDetections(out, rows);
    EXPECT_EQ(out.str().substr(0, 20), "image,x,y,w,h,score\n");
    const std::vector<ImageBox> back = Read(out.str());
    ASSERT_EQ(back.size(), rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(back[i].image, rows[i].image);
        EXPECT_EQ(back[i].box.x, rows[i].box.x);  // exact: round-trip precision
        EXPECT_EQ(back[i].box.y, rows[i].box.y);
        EXPECT_EQ(back[i].box.w, rows[i].box.w);
        EXPECT_EQ(back[i].box.h, rows[i].box.h);
        EXPECT_EQ(back[i].box.score, rows[i].box.score);
    }
}

TEST(DetectionsCsv, HeaderOnlyBlankLinesAndSpacesAreFine) {
    EXPECT_TRUE(Read("image,x,y,w,h,score\n").empty());
    EXPECT_TRUE(Read("").empty());
    const auto rows =
        Read("\xEF\xBB\xBFimage, x, y, w, h, score\r\n\n f.png , 1, 2, 3, 4, 0.5\r\n");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].image, "f.png");
    EXPECT_FLOAT_EQ(rows[0].box.h, 4.f);
}

TEST(DetectionsCsv, BadRowsNameTheFileAndLine) {
    const std::string h = "image,x,y,w,h,score\n";
    ExpectError("a.png,1,2,3,4,0.5\n", {"dets.csv:1:", "header"});
    ExpectError(h + "a.png,1,2,3,4\n", {"dets.csv:2:", "6 fields"});
    ExpectError(h + "\na.png,1,2,3,4,0.5,9\n", {"dets.csv:3:", "6 fields"});
    ExpectError(h + ",1,2,3,4,0.5\n", {"dets.csv:2:", "'image'"});
    ExpectError(h + "a.png,one,2,3,4,0.5\n", {"dets.csv:2:", "'x'", "'one'"});
    ExpectError(h + "a.png,1,nan,3,4,0.5\n", {"dets.csv:2:", "'y'", "finite"});
    ExpectError(h + "a.png,1,2,0,4,0.5\n", {"dets.csv:2:", "w and h"});
    ExpectError(h + "a.png,1,2,3,-4,0.5\n", {"dets.csv:2:", "w and h"});
    ExpectError(h + "a.png,1,2,3,4,1.5\n", {"dets.csv:2:", "'score'"});
}

TEST(DetectionsCsv, ImageNamesTheFormatCannotHoldAreRefused) {
    std::ostringstream out;
    EXPECT_THROW(WriteDetections(out, {Row("a,b.png", 0, 0, 1, 1, 1)}), InputError);
    EXPECT_THROW(WriteDetections(out, {Row("", 0, 0, 1, 1, 1)}), InputError);
}

TEST(DetectionsCsv, MissingFileIsNamed) {
    try {
        LoadDetections("/nonexistent/dets.csv");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dets.csv"), std::string::npos);
    }
}

TEST(FileDetector, ReturnsTheBoxesOfTheImageByFileNameAboveTheThreshold) {
    FileDetector detector({Row("a.png", 1, 2, 3, 4, 0.9f), Row("b.png", 5, 6, 7, 8, 0.8f),
                           Row("a.png", 9, 9, 9, 9, 0.1f)},
                          0.4);
    const cv::Mat image;
    const std::vector<Box2D> a = detector.DetectNamed(image, "some/folder/a.png");
    ASSERT_EQ(a.size(), 1u);
    EXPECT_FLOAT_EQ(a[0].x, 1.f);
    EXPECT_EQ(detector.DetectNamed(image, "b.png").size(), 1u);
    EXPECT_TRUE(detector.DetectNamed(image, "c.png").empty());
    EXPECT_THROW(detector.Detect(image), std::logic_error);
}

TEST(FileDetector, TheFactoryLoadsItFromTheModelPath) {
    const test::TempDir dir("file_detector");
    DetectorConfig config;
    config.backend = "file";
    config.model = dir.Write("dets.csv", "image,x,y,w,h,score\nx.png,1,2,3,4,0.5\n");
    const auto detector = MakePeopleDetector(config);
    EXPECT_EQ(detector->DetectNamed(cv::Mat(), "x.png").size(), 1u);
    config.model = dir.Write("bad.csv", "image,x,y,w,h,score\nx.png,1,2,3\n");
    try {
        MakePeopleDetector(config);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.csv:2:"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace dynobs
