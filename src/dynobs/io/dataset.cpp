#include "dynobs/io/dataset.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cstring>
#include <map>
#include <sstream>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/image_file.hpp"
#include "dynobs/io/number_text.hpp"

namespace dynobs {
namespace fs = std::filesystem;
namespace {

bool IsPng(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".png";
}

/// The PNG files of a folder, sorted by file name.
std::vector<std::string> ListPngs(const fs::path& folder) {
    if (!fs::is_directory(folder)) throw InputError(folder.string() + ": folder not found");
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
        if (e.is_regular_file() && IsPng(e.path())) files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(folder.string() + ": no PNG images");
    for (std::string& f : files) f = (folder / f).string();
    return files;
}

std::string SizeText(const cv::Size& s) {
    return std::to_string(s.width) + "x" + std::to_string(s.height);
}

/// "0.2 s": the shortest text that reads back as t.
std::string Seconds(double t) { return ShortestText(t) + " s"; }

/// 8-bit grey or BGR; InputError when missing, unreadable or truncated.
cv::Mat ReadImage(const std::string& path) { return ReadImageFile(path, cv::IMREAD_ANYCOLOR); }

struct ImagePairs {
    std::vector<std::string> left, right;
};

/// The other name a left image may pair with: a trailing camera tag of its stem swapped for the
/// right camera's (image_7_0.png -> image_7_1.png, a_left.png -> a_right.png, a_l.png -> a_r.png).
std::string RightTagged(const std::string& left_name) {
    const fs::path name(left_name);
    const std::string stem = name.stem().string();
    for (const auto& [left_tag, right_tag] :
         {std::pair{"_0", "_1"}, std::pair{"_left", "_right"}, std::pair{"_l", "_r"}}) {
        const size_t n = std::strlen(left_tag);
        if (stem.size() > n && stem.compare(stem.size() - n, n, left_tag) == 0)
            return stem.substr(0, stem.size() - n) + right_tag + name.extension().string();
    }
    return left_name;
}

/// The left/ and right/ PNG paths paired by file name (the same name, or the right camera's tag
/// in place of the left one's), in left file-name order; InputError naming the first image
/// without its partner.
ImagePairs ListImagePairs(const fs::path& root) {
    if (!fs::is_directory(root)) throw InputError(root.string() + ": dataset folder not found");
    const std::vector<std::string> lefts = ListPngs(root / "left");
    std::map<std::string, std::string> right;  // file name -> path, the unpaired ones
    for (const std::string& path : ListPngs(root / "right"))
        right.emplace(fs::path(path).filename().string(), path);
    ImagePairs pairs;
    for (const std::string& left : lefts) {
        const std::string name = fs::path(left).filename().string();
        auto partner = right.find(name);
        if (partner == right.end()) partner = right.find(RightTagged(name));
        if (partner == right.end())
            throw InputError(left + ": has no right image of the same name (" +
                             (root / "right" / name).string() +
                             "); left and right images are paired by file name");
        pairs.left.push_back(left);
        pairs.right.push_back(partner->second);
        right.erase(partner);
    }
    if (!right.empty())
        throw InputError(right.begin()->second +
                         ": has no left image of the same name; left and right images are paired "
                         "by file name");
    return pairs;
}

/// times.txt with one strictly increasing time per image pair.
std::vector<double> LoadFrameTimes(const fs::path& root, size_t num_pairs) {
    const std::string path = (root / "times.txt").string();
    std::vector<double> times = LoadTimes(path);
    if (times.size() != num_pairs)
        throw InputError(path + ": " + std::to_string(times.size()) + " timestamps but " +
                         std::to_string(num_pairs) + " image pairs");
    return times;
}

/// Gives a size-less camera the first image's size, else checks that they agree. Returns where
/// the camera's size comes from, for later error messages.
std::string CheckImageSize(const std::string& calib_path, const std::string& first_image,
                           PinholeCamera& camera) {
    const cv::Size size = ReadImage(first_image).size();
    if (camera.width == 0) {  // pinhole form without a size: the images define it
        camera.width = size.width;
        camera.height = size.height;
        return first_image;
    }
    if (size != cv::Size(camera.width, camera.height))
        throw InputError(calib_path + ": fields 'width', 'height' (" +
                         SizeText({camera.width, camera.height}) + ") do not match the images (" +
                         first_image + " is " + SizeText(size) + ")");
    return calib_path;
}

std::string RectificationNote(const std::string& calib_path, const PinholeCamera& c) {
    std::ostringstream note;
    note << "rectifying the stereo rig of " << calib_path
         << " with cv::stereoRectify (CALIB_ZERO_DISPARITY, alpha 0) + initUndistortRectifyMap: fx "
         << c.fx << ", fy " << c.fy << ", cx " << c.cx << ", cy " << c.cy << " px, baseline "
         << c.baseline_m << " m";
    return note.str();
}

/// T_world_camera of the rectified left camera at each frame time, or nullopt where none.
std::vector<std::optional<Eigen::Isometry3d>> FramePoses(const std::string& path,
                                                         const Calibration& calib,
                                                         const std::vector<double>& times,
                                                         const DatasetOptions& options) {
    const PoseTrack track = LoadPoses(path);
    Eigen::Isometry3d T_raw_rect = Eigen::Isometry3d::Identity();
    T_raw_rect.linear() = calib.R_rect_raw.transpose();  // X_raw = R1^T X_rect
    const Eigen::Isometry3d T_x_camera =
        calib.T_body_camera.value_or(Eigen::Isometry3d::Identity());
    std::vector<std::optional<Eigen::Isometry3d>> poses;
    for (const double t : times) {
        // Interpolate the tracked frame (body or camera) first, then compose.
        const auto T_world_x = PoseAt(track, t, options.pose_tolerance_s, options.max_pose_gap_s);
        poses.push_back(T_world_x ? std::optional(*T_world_x * T_x_camera * T_raw_rect)
                                  : std::nullopt);
    }
    return poses;
}

std::string NoPoseMessage(const std::string& poses_path, const std::string& image, double t,
                          const DatasetOptions& options) {
    return poses_path + ": no pose for frame " + image + " at t = " + Seconds(t) + " (tolerance " +
           Seconds(options.pose_tolerance_s) + ", max gap " + Seconds(options.max_pose_gap_s) +
           "; run with --skip-missing-poses to skip such frames)";
}

}  // namespace

std::string Validate(const DatasetOptions& o) {
    if (!(std::isfinite(o.pose_tolerance_s) && o.pose_tolerance_s >= 0.0))
        return "pose_tolerance_s must be a non-negative number of seconds";
    if (!(std::isfinite(o.max_pose_gap_s) && o.max_pose_gap_s > 0.0))
        return "max_pose_gap_s must be a positive number of seconds";
    return {};
}

void RequireStereoFitsImages(const StereoConfig& stereo, int width, int height,
                             const std::string& where) {
    if (const std::string error = ValidateForImage(stereo, width, height); !error.empty())
        throw InputError(where + ": stereo." + error);
}

StereoDataset StereoDataset::Open(const std::string& dir, const DatasetOptions& options) {
    if (const std::string error = Validate(options); !error.empty())
        throw InputError(dir + ": dataset options: " + error);
    const fs::path root(dir);
    const ImagePairs images = ListImagePairs(root);
    const std::vector<double> times = LoadFrameTimes(root, images.left.size());
    const std::string calib_path = (root / "calib.yaml").string();
    const Calibration calib = LoadCalibration(calib_path);

    StereoDataset data;
    data.camera_ = calib.camera;
    data.size_source_ = CheckImageSize(calib_path, images.left.front(), data.camera_);
    if (!calib.rig) CheckPrincipalPoint(calib_path, data.camera_);  // a rig's K is checked
    if (calib.rig) {
        data.maps_ = MakeRectifyMaps(*calib.rig);
        data.messages_.push_back(RectificationNote(calib_path, data.camera_));
    }
    const std::string poses_path = (root / "poses.txt").string();
    std::error_code ec;
    if (!fs::exists(poses_path, ec) && !ec) {
        // No external poses: the pipeline estimates them (odometry.source auto or stereo).
        for (size_t i = 0; i < times.size(); ++i)
            data.frames_.push_back(Entry{images.left[i], images.right[i], times[i],
                                         Eigen::Isometry3d::Identity(), false});
        data.messages_.push_back("no " + poses_path + ": the poses come from the stereo odometry");
        return data;
    }
    const auto poses = FramePoses(poses_path, calib, times, options);
    for (size_t i = 0; i < times.size(); ++i) {
        if (poses[i]) {
            data.frames_.push_back(Entry{images.left[i], images.right[i], times[i], *poses[i], true});
        } else if (options.skip_frames_without_pose) {
            ++data.skipped_;
        } else {
            throw InputError(NoPoseMessage(poses_path, images.left[i], times[i], options));
        }
    }
    if (data.skipped_ > 0)
        data.messages_.push_back("skipped " + std::to_string(data.skipped_) + " of " +
                                 std::to_string(times.size()) + " frames without a pose in " +
                                 poses_path);
    if (data.frames_.empty()) throw InputError(poses_path + ": no frame has a pose");
    return data;
}

StereoFrame StereoDataset::Frame(size_t i) const {
    if (i >= frames_.size())
        throw std::out_of_range("StereoDataset::Frame: index " + std::to_string(i) +
                                " >= " + std::to_string(frames_.size()));
    const Entry& e = frames_[i];
    cv::Mat left = ReadImage(e.left), right = ReadImage(e.right);
    if (left.size() != right.size())
        throw InputError(e.right + ": size " + SizeText(right.size()) + " differs from " + e.left +
                         " (" + SizeText(left.size()) + ")");
    if (left.channels() != right.channels())
        throw InputError(e.right + ": " + std::to_string(right.channels()) + " channels but " +
                         e.left + " has " + std::to_string(left.channels()));
    const cv::Size expected(camera_.width, camera_.height);
    if (left.size() != expected)
        throw InputError(e.left + ": size " + SizeText(left.size()) +
                         " does not match the camera size " + SizeText(expected) + " (from " +
                         size_source_ + ")");
    StereoFrame frame;
    frame.time_s = e.time_s;
    frame.camera = camera_;
    frame.T_world_camera = e.T_world_camera;
    frame.has_pose = e.has_pose;
    frame.image_name = fs::path(e.left).filename().string();
    if (maps_) {
        cv::remap(left, frame.left, maps_->left1, maps_->left2, cv::INTER_LINEAR);
        cv::remap(right, frame.right, maps_->right1, maps_->right2, cv::INTER_LINEAR);
    } else {
        frame.left = left;
        frame.right = right;
    }
    return frame;
}

DatasetWriter::DatasetWriter(const std::string& dir, const PinholeCamera& camera)
    : dir_(dir), camera_(camera) {
    if (const std::string error = Validate(camera); !error.empty())
        throw InputError(dir + ": camera: " + error);
    if (!(camera.baseline_m > 0.0)) throw InputError(dir + ": camera: baseline_m must be positive");
    for (const char* side : {"left", "right"}) {
        const fs::path folder = fs::path(dir) / side;
        std::error_code ec;
        fs::create_directories(folder, ec);
        if (ec) throw InputError(folder.string() + ": cannot create folder: " + ec.message());
        for (const fs::directory_entry& e : fs::directory_iterator(folder))
            if (IsPng(e.path()))
                throw InputError(folder.string() +
                                 ": already holds PNG images; write a dataset "
                                 "into an empty folder");
    }
}

void DatasetWriter::Add(double time_s, const cv::Mat& left, const cv::Mat& right,
                        const Eigen::Isometry3d& T_world_camera) {
    if (!std::isfinite(time_s) || (!times_.empty() && !(time_s > times_.back())))
        throw InputError(dir_ + ": frame time " + Seconds(time_s) + " does not strictly increase");
    const cv::Size expected(camera_.width, camera_.height);
    for (const cv::Mat* image : {&left, &right})
        if ((image->type() != CV_8UC1 && image->type() != CV_8UC3) || image->size() != expected)
            throw InputError(dir_ + ": frame images must be CV_8UC1 or CV_8UC3 of size " +
                             SizeText(expected) + ", got type " + std::to_string(image->type()) +
                             " of size " + SizeText(image->size()));
    if (times_.size() >= 1000000) throw InputError(dir_ + ": more than 999999 frames");
    char name[16];
    std::snprintf(name, sizeof(name), "%06zu.png", times_.size());
    for (const auto& [side, image] : {std::pair{"left", &left}, std::pair{"right", &right}}) {
        const std::string path = (fs::path(dir_) / side / name).string();
        if (!cv::imwrite(path, *image)) throw InputError(path + ": cannot write image");
    }
    times_.push_back(time_s);
    poses_.poses.push_back(StampedPose{time_s, T_world_camera});
}

void DatasetWriter::Finish() {
    WriteTimes((fs::path(dir_) / "times.txt").string(), times_);
    WritePoses((fs::path(dir_) / "poses.txt").string(), poses_);
    WriteCalibration((fs::path(dir_) / "calib.yaml").string(), camera_);
}

}  // namespace dynobs
