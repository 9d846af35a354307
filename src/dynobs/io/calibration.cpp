#include "dynobs/io/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <set>
#include <tuple>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"
#include "dynobs/io/number_text.hpp"
#include "dynobs/io/yaml_file.hpp"

namespace dynobs {
namespace {

/// Physically possible ranges (docs/dataset-format.md): anything outside is a typo or a unit
/// mistake, not a camera. Focal lengths [px], baseline [m], image side [px], |distortion|.
constexpr double kMinFocal_px = 1.0, kMaxFocal_px = 100000.0;
constexpr double kMinBaseline_m = 0.001, kMaxBaseline_m = 10.0;
constexpr int kMaxImageSide_px = 16384;
constexpr double kMaxRadialDistortion = 1000.0, kMaxTangentialDistortion = 1.0;

const std::set<std::string> kPinholeKeys = {"fx",         "fy",    "cx",     "cy",
                                            "baseline_m", "width", "height", "T_body_camera"};
const std::set<std::string> kRigKeys = {"K1", "D1",    "K2",     "D2",           "R",
                                        "T",  "width", "height", "T_body_camera"};

/// Reads the keys of one calib.yaml and names the file and field in every error.
class Reader {
public:
    Reader(std::string path, YAML::Node root) : path_(std::move(path)), root_(std::move(root)) {}

    [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
        throw InputError(path_ + ": field '" + key + "': " + what);
    }
    bool Has(const std::string& key) const { return static_cast<bool>(root_[key]); }

    YAML::Node Get(const std::string& key) const {
        const YAML::Node node = root_[key];
        if (!node) throw InputError(path_ + ": missing key '" + key + "'");
        return node;
    }
    /// A scalar number (int or float); NaN/inf are caught by the callers' range checks.
    double Number(const std::string& key, const YAML::Node& node) const {
        try {
            if (node.IsScalar()) return node.as<double>();
        } catch (const YAML::BadConversion&) {
        }
        Fail(key, "must be a number, got " + Describe(node));
    }
    double Number(const std::string& key) const { return Number(key, Get(key)); }

    int PositiveInt(const std::string& key) const {
        const YAML::Node node = Get(key);
        int value = 0;
        try {
            if (node.IsScalar()) value = node.as<int>();
        } catch (const YAML::BadConversion&) {
        }
        if (value <= 0)
            Fail(key, "must be a positive integer number of pixels, got " + Describe(node));
        return value;
    }
    /// A list of finite numbers whose length is one of `sizes`.
    std::vector<double> Numbers(const std::string& key, std::vector<size_t> sizes,
                                const std::string& sizes_text) const {
        const YAML::Node node = Get(key);
        if (!node.IsSequence() || std::find(sizes.begin(), sizes.end(), node.size()) == sizes.end())
            Fail(key, "must be a list of " + sizes_text + " numbers, got " + Describe(node));
        std::vector<double> values;
        for (size_t i = 0; i < node.size(); ++i) {
            values.push_back(Number(key + "[" + std::to_string(i) + "]", node[i]));
            if (!std::isfinite(values.back()))
                Fail(key, "element " + std::to_string(i) + " is not finite");
        }
        return values;
    }
    void CheckKeys(const std::set<std::string>& allowed, const char* form) const {
        for (const auto& item : root_) {
            const std::string key = item.first.IsScalar() ? item.first.Scalar() : "(not text)";
            if (!allowed.count(key))
                throw InputError(path_ + ": unknown key '" + Excerpt(key) + "' for the " + form +
                                 " form (see docs/dataset-format.md)");
        }
    }
    const std::string& path() const { return path_; }

private:
    static std::string Describe(const YAML::Node& node) {
        if (node.IsScalar()) return "'" + Excerpt(node.Scalar()) + "'";
        if (node.IsSequence()) return "a list of " + std::to_string(node.size());
        return node.IsMap() ? "a mapping" : "nothing";
    }
    std::string path_;
    YAML::Node root_;
};

/// max |M^T M - I| < 1e-4 and det > 0 (9-digit printed calibrations are far better than that).
bool IsRotation(const Eigen::Matrix3d& m) {
    return (m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-4 &&
           m.determinant() > 0.0;
}

Eigen::Matrix3d RowMajor3(const std::vector<double>& v) {
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m(r, c) = v[static_cast<size_t>(3 * r + c)];
    return m;
}

double FocalLength(const Reader& in, const std::string& key, double value) {
    if (!(value >= kMinFocal_px && value <= kMaxFocal_px))
        in.Fail(key, "focal length must be in [1, 100000] pixels, got " + ShortestText(value));
    return value;
}

double Baseline(const Reader& in, const std::string& key, double value) {
    if (!(value >= kMinBaseline_m && value <= kMaxBaseline_m))
        in.Fail(key, "baseline must be in [0.001, 10] metres, got " + ShortestText(value));
    return value;
}

int ImageSide(const Reader& in, const std::string& key) {
    const int value = in.PositiveInt(key);
    if (value > kMaxImageSide_px)
        in.Fail(key, "must be in [1, 16384] pixels, got " + std::to_string(value));
    return value;
}

/// k1 k2 p1 p2 [k3 [k4 k5 k6]]: radial |k| <= 1000, tangential |p| <= 1.
std::vector<double> Distortion(const Reader& in, const std::string& key) {
    const std::vector<double> d = in.Numbers(key, {4, 5, 8}, "4, 5 or 8");
    for (size_t i = 0; i < d.size(); ++i) {
        const bool tangential = i == 2 || i == 3;
        const double bound = tangential ? kMaxTangentialDistortion : kMaxRadialDistortion;
        if (!(std::abs(d[i]) <= bound))
            in.Fail(key, "element " + std::to_string(i) + " (" +
                             (tangential ? "tangential" : "radial") + ") must be in [-" +
                             ShortestText(bound) + ", " + ShortestText(bound) + "], got " +
                             ShortestText(d[i]));
    }
    return d;
}

Eigen::Matrix3d Intrinsics(const Reader& in, const std::string& key) {
    const Eigen::Matrix3d k = RowMajor3(in.Numbers(key, {9}, "9 (row-major 3x3)"));
    FocalLength(in, key + " fx (element 0)", k(0, 0));
    FocalLength(in, key + " fy (element 4)", k(1, 1));
    if (k(1, 0) != 0.0 || k(2, 0) != 0.0 || k(2, 1) != 0.0 || k(2, 2) != 1.0)
        in.Fail(key, "must be [fx s cx, 0 fy cy, 0 0 1]");
    return k;
}

Eigen::Isometry3d BodyCamera(const Reader& in) {
    const std::vector<double> v = in.Numbers("T_body_camera", {16}, "16 (row-major 4x4)");
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = v[static_cast<size_t>(4 * r + c)];
    if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
        in.Fail("T_body_camera", "last row must be 0 0 0 1");
    if (!IsRotation(m.topLeftCorner<3, 3>()))
        in.Fail("T_body_camera", "upper-left 3x3 block is not a rotation matrix");
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = m.topLeftCorner<3, 3>();
    T.translation() = m.topRightCorner<3, 1>();
    return T;
}

/// InputError "path: field 'cx': must be in [0, W] pixels (inside the WxH image), got ..."
void PrincipalPointInImage(const std::string& path, const std::string& cx_key,
                           const std::string& cy_key, double cx, double cy, int width, int height) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    for (const auto& [key, value, side] :
         {std::tuple{cx_key, cx, width}, std::tuple{cy_key, cy, height}})
        if (!(value >= 0.0 && value <= side))
            throw InputError(path + ": field '" + key + "': principal point must be in [0, " +
                             std::to_string(side) + "] pixels (inside the " + size +
                             " image), got " + ShortestText(value));
}

Calibration ParsePinhole(const Reader& in) {
    in.CheckKeys(kPinholeKeys, "pinhole");
    Calibration calib;
    PinholeCamera& c = calib.camera;
    c.fx = FocalLength(in, "fx", in.Number("fx"));
    c.fy = FocalLength(in, "fy", in.Number("fy"));
    c.cx = in.Number("cx");
    c.cy = in.Number("cy");
    if (!std::isfinite(c.cx)) in.Fail("cx", "must be finite");
    if (!std::isfinite(c.cy)) in.Fail("cy", "must be finite");
    c.baseline_m = Baseline(in, "baseline_m", in.Number("baseline_m"));
    if (in.Has("width") != in.Has("height"))
        throw InputError(in.path() + ": give both 'width' and 'height' or neither");
    if (in.Has("width")) {
        c.width = ImageSide(in, "width");
        c.height = ImageSide(in, "height");
        CheckPrincipalPoint(in.path(), c);
    }
    return calib;
}

StereoRig ParseRig(const Reader& in) {
    in.CheckKeys(kRigKeys, "rig");
    StereoRig rig;
    rig.K1 = Intrinsics(in, "K1");
    rig.K2 = Intrinsics(in, "K2");
    rig.D1 = Distortion(in, "D1");
    rig.D2 = Distortion(in, "D2");
    rig.R = RowMajor3(in.Numbers("R", {9}, "9 (row-major 3x3)"));
    if (!IsRotation(rig.R)) in.Fail("R", "is not a rotation matrix (needs R^T R = I, det R = +1)");
    const std::vector<double> t = in.Numbers("T", {3}, "3");
    rig.T = Eigen::Vector3d(t[0], t[1], t[2]);
    if (!(rig.T.x() < 0.0 && std::abs(rig.T.x()) > std::abs(rig.T.y())))
        in.Fail("T",
                "must be about (-baseline, 0, 0) in metres: the right camera at +x of the "
                "left one, horizontal stereo (are left/ and right/ swapped?)");
    Baseline(in, "T", rig.T.norm());
    rig.width = ImageSide(in, "width");
    rig.height = ImageSide(in, "height");
    for (const auto& [key, K] : {std::pair{"K1", &rig.K1}, std::pair{"K2", &rig.K2}})
        PrincipalPointInImage(in.path(), std::string(key) + " cx (element 2)",
                              std::string(key) + " cy (element 5)", (*K)(0, 2), (*K)(1, 2),
                              rig.width, rig.height);
    return rig;
}

cv::Mat ToCv(const Eigen::MatrixXd& m) {
    cv::Mat out;
    cv::eigen2cv(m, out);
    return out;
}

/// The calibration of a parsed calib.yaml; `path` names it in errors.
Calibration CalibrationFromYaml(const YAML::Node& root, const std::string& path) {
    if (!root.IsMap())
        throw InputError(path + ": expected a mapping of calibration keys (fx: ..., or K1: ...)");
    const Reader in(path, root);
    const bool rig_form = in.Has("K1") || in.Has("K2") || in.Has("R") || in.Has("T");
    if (rig_form && in.Has("fx"))
        throw InputError(path + ": give either the pinhole keys (fx ...) or the rig keys (K1 ...)");
    Calibration calib;
    if (rig_form) {
        calib.rig = ParseRig(in);
        const Rectification rect = RectifyRig(*calib.rig);
        if (!Validate(rect.camera).empty())
            throw InputError(path + ": cv::stereoRectify gave an invalid camera (" +
                             Validate(rect.camera) + "); check K1, D1, K2, D2, R, T");
        calib.camera = rect.camera;
        calib.R_rect_raw = rect.R1;
    } else {
        calib = ParsePinhole(in);
    }
    if (in.Has("T_body_camera")) calib.T_body_camera = BodyCamera(in);
    return calib;
}

}  // namespace

void CheckPrincipalPoint(const std::string& path, const PinholeCamera& camera) {
    PrincipalPointInImage(path, "cx", "cy", camera.cx, camera.cy, camera.width, camera.height);
}

Calibration LoadCalibration(const std::string& path) {
    return CalibrationFromYaml(LoadYamlFile(path), path);
}

Calibration ParseCalibration(const std::string& yaml_text, const std::string& name) {
    return CalibrationFromYaml(ParseYaml(yaml_text, name), name);
}

Rectification RectifyRig(const StereoRig& rig) {
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(ToCv(rig.K1), cv::Mat(rig.D1, true), ToCv(rig.K2), cv::Mat(rig.D2, true),
                      cv::Size(rig.width, rig.height), ToCv(rig.R), ToCv(rig.T), R1, R2, P1, P2, Q,
                      cv::CALIB_ZERO_DISPARITY, 0.0);
    Rectification out;
    cv::cv2eigen(R1, out.R1);
    cv::cv2eigen(R2, out.R2);
    cv::cv2eigen(P1, out.P1);
    cv::cv2eigen(P2, out.P2);
    PinholeCamera& c = out.camera;
    c.fx = out.P1(0, 0);
    c.fy = out.P1(1, 1);
    c.cx = out.P1(0, 2);
    c.cy = out.P1(1, 2);
    c.width = rig.width;
    c.height = rig.height;
    c.baseline_m = rig.T.norm();
    return out;
}

RectifyMaps MakeRectifyMaps(const StereoRig& rig) {
    const Rectification rect = RectifyRig(rig);
    const cv::Size size(rig.width, rig.height);
    RectifyMaps maps;
    cv::initUndistortRectifyMap(ToCv(rig.K1), cv::Mat(rig.D1, true), ToCv(rect.R1), ToCv(rect.P1),
                                size, CV_16SC2, maps.left1, maps.left2);
    cv::initUndistortRectifyMap(ToCv(rig.K2), cv::Mat(rig.D2, true), ToCv(rect.R2), ToCv(rect.P2),
                                size, CV_16SC2, maps.right1, maps.right2);
    return maps;
}

void WriteCalibration(const std::string& path, const PinholeCamera& camera) {
    std::ofstream out(path);
    if (!out) throw InputError(path + ": cannot open file for writing");
    out << "# Rectified pinhole stereo pair (dynobs dataset, see docs/dataset-format.md)\n"
        << "fx: " << ShortestText(camera.fx) << "  # [px]\nfy: " << ShortestText(camera.fy)
        << "  # [px]\ncx: " << ShortestText(camera.cx) << "  # [px]\ncy: " << ShortestText(camera.cy)
        << "  # [px]\nbaseline_m: " << ShortestText(camera.baseline_m)
        << "  # [m]\nwidth: " << camera.width << "  # [px]\nheight: " << camera.height
        << "  # [px]\n";
    out.flush();
    if (!out) throw InputError(path + ": write error");
}

}  // namespace dynobs
