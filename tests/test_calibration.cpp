#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "dynobs/io/calibration.hpp"
#include "dynobs/io/errors.hpp"
#include "temp_dir.hpp"

namespace dynobs {
namespace {
namespace fs = std::filesystem;

using test::TempDir;

/// Writes calib.yaml with `text` into `dir`; returns its path.
std::string WriteCalib(const TempDir& dir, const std::string& text) {
    return dir.Write("calib.yaml", text);
}

const char* const kPinhole =
    "fx: 500.5\nfy: 501\ncx: 320.25\ncy: 240\nbaseline_m: 0.12\nwidth: 640\nheight: 480\n";

/// A horizontal rig with a small rotation; `r` and `t` replace R and T when given.
std::string Rig(
    const std::string& r = "[0.9998477, 0, 0.0174524, 0, 1, 0, -0.0174524, 0, 0.9998477]",
    const std::string& t = "[-0.1, 0.002, 0.001]") {
    return "K1: [400, 0, 320, 0, 400, 240, 0, 0, 1]\nD1: [-0.1, 0.01, 0, 0]\n"
           "K2: [410, 0, 315, 0, 410, 235, 0, 0, 1]\nD2: [-0.1, 0.02, 0, 0, 0]\n"
           "R: " +
           r + "\nT: " + t + "\nwidth: 640\nheight: 480\n";
}

/// Expects LoadCalibration(file with `text`) to throw an InputError naming the file and `part`.
void ExpectCalibError(const std::string& text, const std::string& part) {
    const TempDir dir("calibration");
    const std::string path = WriteCalib(dir, text);
    try {
        LoadCalibration(path);
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(part), std::string::npos) << message;
    }
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
}

TEST(Calibration, ReadsThePinholeForm) {
    const TempDir dir("calibration");
    const Calibration calib = LoadCalibration(WriteCalib(dir, kPinhole));
    EXPECT_EQ(calib.camera.fx, 500.5);
    EXPECT_EQ(calib.camera.fy, 501.0);
    EXPECT_EQ(calib.camera.cx, 320.25);
    EXPECT_EQ(calib.camera.cy, 240.0);
    EXPECT_EQ(calib.camera.baseline_m, 0.12);
    EXPECT_EQ(calib.camera.width, 640);
    EXPECT_EQ(calib.camera.height, 480);
    EXPECT_FALSE(calib.rig);
    EXPECT_FALSE(calib.T_body_camera);
    EXPECT_TRUE(calib.R_rect_raw.isIdentity());
}

TEST(Calibration, ParsesTextAndNamesTheGivenNameInErrors) {
    EXPECT_EQ(ParseCalibration(kPinhole, "mem.yaml").camera.fx, 500.5);
    try {
        ParseCalibration(Replace(kPinhole, "fx: 500.5", "fx: -1"), "mem.yaml");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("mem.yaml: field 'fx'", 0), 0u) << e.what();
    }
}

TEST(Calibration, PinholeSizeIsOptional) {
    const TempDir dir("calibration");
    const Calibration calib =
        LoadCalibration(WriteCalib(dir, "fx: 500\nfy: 500\ncx: 320\ncy: 240\nbaseline_m: 0.1\n"));
    EXPECT_EQ(calib.camera.width, 0);
    EXPECT_EQ(calib.camera.height, 0);
    ExpectCalibError("fx: 500\nfy: 500\ncx: 320\ncy: 240\nbaseline_m: 0.1\nwidth: 640\n",
                     "'width' and 'height'");
}

TEST(Calibration, ReadsBodyToCameraTransform) {
    const TempDir dir("calibration");
    const Calibration calib = LoadCalibration(
        WriteCalib(dir, std::string(kPinhole) +
                  "T_body_camera: [0, 0, 1, 0.2,  -1, 0, 0, 0.05,  0, -1, 0, 1.1,  0, 0, 0, 1]\n"));
    ASSERT_TRUE(calib.T_body_camera);
    // Camera z (forward) is body x, camera x (right) is body -y: a forward-looking camera.
    EXPECT_TRUE((calib.T_body_camera->linear() * Eigen::Vector3d::UnitZ())
                    .isApprox(Eigen::Vector3d::UnitX()));
    EXPECT_TRUE(calib.T_body_camera->translation().isApprox(Eigen::Vector3d(0.2, 0.05, 1.1)));
}

TEST(Calibration, IdentityRigGivesTheSameCameraAndBaseline) {
    const TempDir dir("calibration");
    const Calibration calib = LoadCalibration(
        WriteCalib(dir, "K1: [400, 0, 320, 0, 400, 240, 0, 0, 1]\nD1: [0, 0, 0, 0]\n"
                  "K2: [400, 0, 320, 0, 400, 240, 0, 0, 1]\nD2: [0, 0, 0, 0, 0]\n"
                  "R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nT: [-0.1, 0, 0]\nwidth: 640\nheight: 480\n"));
    ASSERT_TRUE(calib.rig);
    EXPECT_NEAR(calib.camera.fx, 400.0, 1e-9);
    EXPECT_NEAR(calib.camera.fy, 400.0, 1e-9);
    EXPECT_NEAR(calib.camera.cx, 320.0, 1e-9);
    EXPECT_NEAR(calib.camera.cy, 240.0, 1e-9);
    EXPECT_NEAR(calib.camera.baseline_m, 0.1, 1e-12);
    EXPECT_EQ(calib.camera.width, 640);
    EXPECT_EQ(calib.camera.height, 480);
    EXPECT_TRUE(calib.R_rect_raw.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(Calibration, RectifiedRigProjectsPointsOntoTheSameRow) {
    const TempDir dir("calibration");
    const Calibration calib = LoadCalibration(WriteCalib(dir, Rig()));
    ASSERT_TRUE(calib.rig);
    const Rectification rect = RectifyRig(*calib.rig);
    EXPECT_TRUE(calib.R_rect_raw.isApprox(rect.R1));
    EXPECT_NEAR(calib.camera.baseline_m, calib.rig->T.norm(), 1e-12);
    for (const Eigen::Vector3d& X_left :
         {Eigen::Vector3d(0.3, -0.2, 2.0), Eigen::Vector3d(-1.0, 0.5, 5.0),
          Eigen::Vector3d(0, 0, 9)}) {
        // Equation of the rig: X_right = R X_left + T; rectified views rotate by R1, R2.
        const Eigen::Vector3d X_right = calib.rig->R * X_left + calib.rig->T;
        const Eigen::Vector3d x1 = rect.P1.leftCols<3>() * (rect.R1 * X_left);
        const Eigen::Vector3d r2 = rect.R2 * X_right;
        const Eigen::Vector3d x2 = rect.P1.leftCols<3>() * r2;  // P2 = P1 with the x shift
        EXPECT_NEAR(x1.y() / x1.z(), x2.y() / x2.z(), 1e-6);
        // Disparity = f * b / Z in the rectified frame.
        const double z = (rect.R1 * X_left).z();
        EXPECT_NEAR(x1.x() / x1.z() - x2.x() / x2.z(),
                    calib.camera.fx * calib.camera.baseline_m / z, 1e-6);
    }
}

TEST(Calibration, RealBahnhofRigGivesTheKnownRectifiedCamera) {
    // Ess et al. BAHNHOF calibration (see ../shared/data/eth-bahnhof-stereo/SOURCE.txt).
    const TempDir dir("calibration");
    const Calibration calib = LoadCalibration(WriteCalib(dir, 
        "K1: [500.68330, 0, 318.57250, 0, 500.25257, 247.11452, 0, 0, 1]\n"
        "D1: [-0.22225, 0.10381, 0, 0]\n"
        "K2: [500.80696, 0, 307.20573, 0, 500.39406, 233.52064, 0, 0, 1]\n"
        "D2: [-0.22738, 0.11823, 0, 0]\n"
        "R: [0.994584465, 0.008137584, 0.103612359, -0.008733820, 0.999947803, 0.005302095,\n"
        "    -0.103563804, -0.006178313, 0.994603623]\n"
        "T: [-0.39996195, 0.00066913, 0.02245476]\nwidth: 640\nheight: 480\n"));
    EXPECT_NEAR(calib.camera.fx, 503.72, 0.01);
    EXPECT_NEAR(calib.camera.fy, 503.72, 0.01);
    EXPECT_NEAR(calib.camera.cx, 314.84, 0.01);
    EXPECT_NEAR(calib.camera.cy, 240.61, 0.01);
    EXPECT_NEAR(calib.camera.baseline_m, 0.4006, 1e-4);
}

TEST(Calibration, WriteThenLoadGivesTheSameCamera) {
    PinholeCamera camera;
    camera.fx = 512.123456789012;
    camera.fy = 511.0 / 3.0;
    camera.cx = 319.5;
    camera.cy = 0.1 + 0.2;
    camera.width = 641;
    camera.height = 479;
    camera.baseline_m = 0.3 / 7.0;
    const TempDir dir("calibration");
    const std::string path = (dir.path / "calib.yaml").string();
    WriteCalibration(path, camera);
    const PinholeCamera read = LoadCalibration(path).camera;
    EXPECT_EQ(read.fx, camera.fx);
    EXPECT_EQ(read.fy, camera.fy);
    EXPECT_EQ(read.cx, camera.cx);
    EXPECT_EQ(read.cy, camera.cy);
    EXPECT_EQ(read.width, camera.width);
    EXPECT_EQ(read.height, camera.height);
    EXPECT_EQ(read.baseline_m, camera.baseline_m);
}

TEST(Calibration, MissingFileIsNamed) {
    try {
        LoadCalibration("/tmp/dynobs_no_such_dir/calib.yaml");
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/tmp/dynobs_no_such_dir/calib.yaml: file not found"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Calibration, YamlSyntaxErrorNamesTheLine) {
    ExpectCalibError("fx: 500\nfy: [500\ncx: 320\n", "calib.yaml:3:3: YAML syntax error: ");
    ExpectCalibError("fx: 500\n  fy: 1\n : :\n", "YAML syntax error");
    ExpectCalibError("- 1\n- 2\n", "expected a mapping");
    ExpectCalibError("", "expected a mapping");
}

TEST(Calibration, MissingKeyIsNamed) {
    for (const char* key : {"fx", "fy", "cx", "cy", "baseline_m"}) {
        std::string text = kPinhole;
        const size_t begin = text.find(std::string(key) + ":");
        text.erase(begin, text.find('\n', begin) + 1 - begin);
        ExpectCalibError(text, std::string("missing key '") + key + "'");
    }
    for (const char* key : {"K1", "D1", "K2", "D2", "R", "T", "width", "height"}) {
        std::string text = Rig();
        const size_t begin = text.find(std::string(key) + ":");
        text.erase(begin, text.find('\n', begin) + 1 - begin);
        ExpectCalibError(text, std::string("missing key '") + key + "'");
    }
}

TEST(Calibration, WrongTypeIsNamed) {
    ExpectCalibError(Replace(kPinhole, "fx: 500.5", "fx: \"abc\""),
                     "field 'fx': must be a number, got 'abc'");
    ExpectCalibError(Replace(kPinhole, "cy: 240", "cy: [1, 2]"), "field 'cy': must be a number");
    ExpectCalibError(Replace(kPinhole, "width: 640", "width: 640.5"),
                     "field 'width': must be a positive integer");
    ExpectCalibError(Replace(Rig(), "D1: [-0.1, 0.01, 0, 0]", "D1: [-0.1, x, 0, 0]"),
                     "field 'D1[1]': must be a number, got 'x'");
    ExpectCalibError(Replace(Rig(), "D1: [-0.1, 0.01, 0, 0]", "D1: 0.1"),
                     "field 'D1': must be a list");
}

TEST(Calibration, BadFocalLengthIsRejected) {
    for (const char* bad : {"0", "-500", ".nan", ".inf"}) {
        ExpectCalibError(Replace(kPinhole, "fx: 500.5", std::string("fx: ") + bad),
                         "field 'fx': focal length");
        ExpectCalibError(Replace(kPinhole, "fy: 501", std::string("fy: ") + bad),
                         "field 'fy': focal length");
    }
    ExpectCalibError(Replace(Rig(), "K1: [400,", "K1: [-400,"),
                     "field 'K1 fx (element 0)': focal length");
    ExpectCalibError(Replace(Rig(), "410, 235", "0, 235"),
                     "field 'K2 fy (element 4)': focal length");
    ExpectCalibError(Replace(Rig(), "240, 0, 0, 1]", "240, 0, 0, 2]"),
                     "field 'K1': must be [fx s cx");
    ExpectCalibError(Replace(kPinhole, "cx: 320.25", "cx: .nan"), "field 'cx': must be finite");
}

TEST(Calibration, BadBaselineIsRejected) {
    for (const char* bad : {"0", "-0.1", ".inf", ".nan"})
        ExpectCalibError(Replace(kPinhole, "baseline_m: 0.12", std::string("baseline_m: ") + bad),
                         "field 'baseline_m': baseline must be in [0.001, 10] metres");
    ExpectCalibError(Rig("[1, 0, 0, 0, 1, 0, 0, 0, 1]", "[0.1, 0, 0]"),
                     "field 'T': must be about (-baseline");
    ExpectCalibError(Rig("[1, 0, 0, 0, 1, 0, 0, 0, 1]", "[0, 0, 0]"), "field 'T'");
    ExpectCalibError(Rig("[1, 0, 0, 0, 1, 0, 0, 0, 1]", "[-0.01, 0.1, 0]"), "horizontal stereo");
    ExpectCalibError(Rig("[1, 0, 0, 0, 1, 0, 0, 0, 1]", "[-0.1, .nan, 0]"),
                     "field 'T': element 1 is not finite");
}

TEST(Calibration, PhysicallyImpossibleValuesNameTheFieldAndTheRange) {
    ExpectCalibError(Replace(kPinhole, "fx: 500.5", "fx: 1e300"),
                     "field 'fx': focal length must be in [1, 100000] pixels, got 1e+300");
    ExpectCalibError(Replace(kPinhole, "baseline_m: 0.12", "baseline_m: 1e-9"),
                     "field 'baseline_m': baseline must be in [0.001, 10] metres, got 1e-09");
    ExpectCalibError(Replace(kPinhole, "baseline_m: 0.12", "baseline_m: 1e12"),
                     "field 'baseline_m': baseline must be in [0.001, 10] metres");
    ExpectCalibError(Replace(kPinhole, "cx: 320.25", "cx: 5000"),
                     "field 'cx': principal point must be in [0, 640] pixels (inside the 640x480 "
                     "image), got 5000");
    ExpectCalibError(Replace(kPinhole, "cy: 240", "cy: -3000"),
                     "field 'cy': principal point must be in [0, 480] pixels");
    ExpectCalibError(Replace(kPinhole, "width: 640", "width: 2000000000"),
                     "field 'width': must be in [1, 16384] pixels");
    ExpectCalibError(Replace(Rig(), "D1: [-0.1,", "D1: [1e6,"),
                     "field 'D1': element 0 (radial) must be in [-1000, 1000], got 1e+06");
    ExpectCalibError(Replace(Rig(), "D2: [-0.1, 0.02, 0,", "D2: [-0.1, 0.02, 3,"),
                     "field 'D2': element 2 (tangential) must be in [-1, 1]");
    ExpectCalibError(Replace(Rig(), "K1: [400, 0, 320,", "K1: [400, 0, 5000,"),
                     "field 'K1 cx (element 2)': principal point must be in [0, 640]");
    ExpectCalibError(Rig("[1, 0, 0, 0, 1, 0, 0, 0, 1]", "[-1e12, 0, 0]"),
                     "field 'T': baseline must be in [0.001, 10] metres");
    // A pinhole file without a size is checked against the images (test_dataset.cpp).
    PinholeCamera camera;
    camera.cx = 5000;
    camera.cy = 240;
    camera.width = 640;
    camera.height = 480;
    EXPECT_THROW(CheckPrincipalPoint("calib.yaml", camera), InputError);
}

TEST(Calibration, DuplicateKeyIsAnErrorNamingFileKeyAndLine) {
    ExpectCalibError(std::string(kPinhole) + "fx: 400\n", ": duplicate key 'fx' (first at line 1)");
    ExpectCalibError(std::string(kPinhole) + "fx: 400\n", "calib.yaml:8:");
}

TEST(Calibration, FileOverTheYamlCapIsRefusedBeforeParsing) {
    ExpectCalibError(std::string(kPinhole) + "# " + std::string(2 << 20, 'x') + "\n",
                     "this file may have");
}

TEST(Calibration, RotationMustBeARotation) {
    ExpectCalibError(Rig("[1.01, 0, 0, 0, 1, 0, 0, 0, 1]"), "field 'R': is not a rotation");
    ExpectCalibError(Rig("[-1, 0, 0, 0, 1, 0, 0, 0, 1]"),
                     "field 'R': is not a rotation");  // det -1
    ExpectCalibError(Rig("[0, 0, 0, 0, 0, 0, 0, 0, 0]"), "field 'R': is not a rotation");
    ExpectCalibError(
        std::string(kPinhole) + "T_body_camera: [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n",
        "field 'T_body_camera': upper-left 3x3 block is not a rotation");
    ExpectCalibError(
        std::string(kPinhole) + "T_body_camera: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1]\n",
        "field 'T_body_camera': last row");
}

TEST(Calibration, WrongMatrixSizesAreRejected) {
    ExpectCalibError(Replace(Rig(), "K1: [400, 0, 320,", "K1: [0, 320,"),
                     "field 'K1': must be a list of 9");
    ExpectCalibError(Replace(Rig(), "D1: [-0.1, 0.01, 0, 0]", "D1: [-0.1, 0.01, 0]"),
                     "field 'D1': must be a list of 4, 5 or 8");
    ExpectCalibError(Replace(Rig(), "D2: [-0.1, 0.02, 0, 0, 0]", "D2: [-0.1, 0.02, 0, 0, 0, 0]"),
                     "field 'D2': must be a list of 4, 5 or 8");
    ExpectCalibError(Rig("[1, 0, 0, 0, 1, 0, 0, 0]"), "field 'R': must be a list of 9");
    ExpectCalibError(Rig("[1, 0, 0, 0, 1, 0, 0, 0, 1]", "[-0.1, 0]"),
                     "field 'T': must be a list of 3");
    ExpectCalibError(
        std::string(kPinhole) + "T_body_camera: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]\n",
        "field 'T_body_camera': must be a list of 16");
}

TEST(Calibration, EightDistortionCoefficientsAreAccepted) {
    const TempDir dir("calibration");
    const Calibration calib = LoadCalibration(
        WriteCalib(dir, Replace(Rig(), "D1: [-0.1, 0.01, 0, 0]", "D1: [-0.1, 0.01, 0, 0, 0, 0, 0, 0]")));
    ASSERT_TRUE(calib.rig);
    EXPECT_EQ(calib.rig->D1.size(), 8u);
    EXPECT_EQ(calib.rig->D2.size(), 5u);
}

TEST(Calibration, UnknownOrMixedKeysAreRejected) {
    ExpectCalibError(std::string(kPinhole) + "baseline: 0.1\n", "unknown key 'baseline'");
    ExpectCalibError(Rig() + "fx: 400\n", "either the pinhole keys");
    ExpectCalibError(Rig() + "K3: [1]\n", "unknown key 'K3'");
}

TEST(Calibration, AHugeUnknownKeyIsQuotedCut) {
    const TempDir dir("calibration");
    const std::string key = "? fx_" + std::string(100000, 'x') + "\n: 1\n";
    try {
        LoadCalibration(WriteCalib(dir, std::string(kPinhole) + key));
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown key 'fx_xxx"), std::string::npos);
        EXPECT_LT(std::string(e.what()).size(), 1000u);
    }
}

TEST(Calibration, RigNeedsAnIntegerImageSize) {
    ExpectCalibError(Replace(Rig(), "width: 640", "width: 0"),
                     "field 'width': must be a positive integer");
    ExpectCalibError(Replace(Rig(), "height: 480", "height: abc"),
                     "field 'height': must be a positive integer");
}

}  // namespace
}  // namespace dynobs
