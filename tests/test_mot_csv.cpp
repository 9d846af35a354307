#include <gtest/gtest.h>

#include <sstream>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/mot_csv.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {

std::vector<MotPoint> Points(const std::string& text) {
    std::istringstream in(text);
    return ReadMotPoints(in, "gt.csv");
}

std::vector<MotBox> Boxes(const std::string& text) {
    std::istringstream in(text);
    return ReadMotBoxes(in, "gt.txt");
}

/// Expects `read(text)` to throw an InputError whose message contains every part.
template <typename Read>
void ExpectError(Read read, const std::string& text, const std::vector<std::string>& parts) {
    try {
        read(text);
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
        for (const std::string& part : parts)
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

TEST(MotCsv, ReadsGroundPlaneRowsAfterTheHeader) {
    const auto p = Points("frame,id,x,y\n1,3,0.5,-1.25\n\n 2 , 3 ,1e-1, 2\r\n");
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[0].frame, 1);
    EXPECT_EQ(p[0].id, 3);
    EXPECT_DOUBLE_EQ(p[0].x, 0.5);
    EXPECT_DOUBLE_EQ(p[0].y, -1.25);
    EXPECT_EQ(p[1].frame, 2);
    EXPECT_DOUBLE_EQ(p[1].x, 0.1);
    EXPECT_DOUBLE_EQ(p[1].y, 2.0);
}

TEST(MotCsv, EmptyOrHeaderOnlyFilesHoldNoPositions) {
    EXPECT_TRUE(Points("").empty());
    EXPECT_TRUE(Points("frame,id,x,y\n").empty());
    EXPECT_TRUE(Points("\xEF\xBB\xBF"
                       "frame,id,x,y\n\n")
                    .empty());  // with a UTF-8 BOM
    EXPECT_TRUE(Boxes("").empty());
}

TEST(MotCsv, MissingOrWrongHeaderNamesTheLine) {
    ExpectError(Points, "1,3,0.5,1\n", {"gt.csv:1:", "header 'frame,id,x,y'", "'1,3,0.5,1'"});
    ExpectError(Points, "\nframe,id,x,y,z\n", {"gt.csv:2:", "header"});
}

TEST(MotCsv, WrongFieldCountNamesTheLine) {
    ExpectError(Points, "frame,id,x,y\n\n1,2,3\n", {"gt.csv:3:", "expected 4 fields", "got 3"});
    ExpectError(Points, "frame,id,x,y\n1,2,3,4,5\n", {"gt.csv:2:", "got 5"});
    ExpectError(Boxes, "1,1,10,20,30\n", {"gt.txt:1:", "at least 6 fields", "got 5"});
}

TEST(MotCsv, NonNumericFieldsNameTheFieldAndLine) {
    ExpectError(Points, "frame,id,x,y\n1,2,abc,3\n", {"gt.csv:2:", "'x' is not a number: 'abc'"});
    ExpectError(Points, "frame,id,x,y\n1,2,3,\n", {"gt.csv:2:", "'y' is not a number: ''"});
    ExpectError(Points, "frame,id,x,y\n1.5,2,3,4\n", {"gt.csv:2:", "'frame' is not an integer"});
    ExpectError(Points, "frame,id,x,y\n1,two,3,4\n", {"'id' is not an integer: 'two'"});
    ExpectError(Points, "frame,id,x,y\n1,2,3 m,4\n", {"'x' is not a number: '3 m'"});
    ExpectError(Boxes, "1,1,10,20,w,40\n", {"gt.txt:1:", "'w' is not a number"});
}

TEST(MotCsv, NanAndInfinityAreRejected) {
    ExpectError(Points, "frame,id,x,y\n1,2,nan,4\n", {"gt.csv:2:", "'x' is not finite: 'nan'"});
    ExpectError(Points, "frame,id,x,y\n1,2,3,-inf\n", {"'y' is not finite"});
    ExpectError(Boxes, "1,1,NaN,20,30,40\n", {"gt.txt:1:", "'x' is not finite"});
}

TEST(MotCsv, RepeatedIdWithinAFrameNamesBothLines) {
    ExpectError(Points, "frame,id,x,y\n1,2,0,0\n2,2,0,0\n1,2,1,1\n",
                {"gt.csv:4:", "id 2 appears twice in frame 1", "first at gt.csv:2"});
    ExpectError(Boxes, "1,1,0,0,5,5\n1,1,9,9,5,5\n", {"gt.txt:2:", "first at gt.txt:1"});
}

TEST(MotCsv, ReadsMotChallengeBoxesIgnoringExtraColumns) {
    const auto b = Boxes(
        "frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z\n"
        "1,1,794.2,47.5,71.2,174.8,67.5,-1,-1,-1\n"
        "2,4,1,2,3,4\n"
        "2,5,1,2,3,4,anything\n");
    ASSERT_EQ(b.size(), 3u);
    EXPECT_EQ(b[0].frame, 1);
    EXPECT_EQ(b[0].id, 1);
    EXPECT_DOUBLE_EQ(b[0].x, 794.2);
    EXPECT_DOUBLE_EQ(b[0].y, 47.5);
    EXPECT_DOUBLE_EQ(b[0].w, 71.2);
    EXPECT_DOUBLE_EQ(b[0].h, 174.8);
    EXPECT_EQ(b[2].id, 5);
}

TEST(MotCsv, BoxesNeedPositiveSize) {
    ExpectError(Boxes, "1,1,0,0,0,5\n", {"gt.txt:1:", "width and height must be positive"});
    ExpectError(Boxes, "1,1,0,0,5,-2\n", {"gt.txt:1:", "positive"});
}

TEST(MotCsv, LoadsFilesAndNamesAMissingOne) {
    const test::TempDir dir("mot_csv");
    const std::string points = dir.Write("gt.csv", "frame,id,x,y\n1,2,3,4\n1,3,x,4\n");
    ExpectError(LoadMotPoints, points, {points + ":3:", "'x'"});
    EXPECT_EQ(LoadMotBoxes(dir.Write("gt.txt", "1,2,3,4,5,6\n")).size(), 1u);
    const std::string missing = dir.dir() + "/missing.csv";
    ExpectError(LoadMotPoints, missing, {missing, "cannot open"});
    ExpectError(LoadMotBoxes, missing, {missing, "cannot open"});
}

TEST(MotCsv, EmptyOrHeaderOnlyGroundTruthIsAnErrorNamingTheFile) {
    const test::TempDir dir("mot_csv_gt");
    for (const char* text : {"", "frame,id,x,y\n"}) {
        const std::string gt = dir.Write("gt.csv", text);
        ExpectError(LoadMotGroundTruthPoints, gt, {gt + ": no ground-truth rows"});
    }
    const std::string boxes = dir.Write("gt.txt", "frame,id,x,y,w,h\n");
    ExpectError(LoadMotGroundTruthBoxes, boxes, {boxes + ": no ground-truth rows"});
    EXPECT_EQ(LoadMotGroundTruthPoints(dir.Write("gt.csv", "frame,id,x,y\n1,2,3,4\n")).size(), 1u);
}

TEST(MotCsv, JsonHasExactlyTheDocumentedKeysInOrder) {
    ClearMotResult r;
    r.num_gt = 4;
    r.num_matches = 3;
    r.mota = -0.25;
    r.motp = 0.1;
    r.fn_rate = 0.25;
    const std::string json = MotResultJson(r);
    const std::vector<std::string> keys = {"mota",           "motp",
                                           "num_frames",     "num_objects",
                                           "num_gt",         "num_matches",
                                           "num_misses",     "num_false_positives",
                                           "num_switches",   "fn_rate",
                                           "fp_rate",        "mismatch_rate",
                                           "mostly_tracked", "partially_tracked",
                                           "mostly_lost",    "num_fragmentations"};
    std::vector<std::string> found;
    for (size_t q = json.find('"'); q != std::string::npos; q = json.find('"', q + 1)) {
        const size_t end = json.find('"', q + 1);
        found.push_back(json.substr(q + 1, end - q - 1));
        q = end;
    }
    EXPECT_EQ(found, keys);
    EXPECT_EQ(json.front(), '{');
    EXPECT_EQ(json.substr(json.size() - 2), "}\n");
    EXPECT_NE(json.find("\"mota\": -0.25,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"motp\": 0.1,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"num_gt\": 4,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"fp_rate\": null,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"num_fragmentations\": 0\n"), std::string::npos) << json;
}

TEST(MotCsv, TableShowsUndefinedValuesAsNotAvailable) {
    ClearMotResult r;
    r.num_false_positives = 2;
    const std::string table = MotResultTable(r, "m");
    EXPECT_NE(table.find("MOTA                    n/a\n"), std::string::npos) << table;
    EXPECT_NE(table.find("false positives         2\n"), std::string::npos) << table;
    r.motp = 0.125;
    EXPECT_NE(MotResultTable(r, "m").find("MOTP                    0.1250 m\n"), std::string::npos);
}

}  // namespace
}  // namespace dynobs
