#include "dynobs/core/stereo_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "dynobs/core/config_error.hpp"

namespace dynobs {

namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

/// Points of the ground fit's sample: below the camera and within this depth [m] (the ground
/// far away is sparse and noisy).
constexpr float kGroundMaxDepth_m = 10.0f;
/// Points the ground RANSAC scores each hypothesis on.
constexpr size_t kGroundSample = 4000;

/// The rotation vector of R [rad].
Eigen::Vector3d Log(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
    const double angle = w.norm();
    if (angle < 1e-12) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

double Huber(double r, double k) { return r <= k ? 1.0 : k / r; }

/// Least-squares plane n.p + d = 0 of `points` (n unit, oriented like `up`).
std::pair<Eigen::Vector3d, double> FitPlane(const std::vector<Eigen::Vector3d>& points,
                                            const Eigen::Vector3d& up) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3d n = eig.eigenvectors().col(0);
    if (n.dot(up) < 0) n = -n;
    return {n, -n.dot(mean)};
}

}  // namespace

bool IsOdometrySource(const std::string& s) {
    return s == "external" || s == "stereo" || s == "auto";
}

std::string Validate(const OdometryConfig& c) {
    if (!IsOdometrySource(c.source))
        return "source must be one of external, stereo, auto (got '" + c.source + "')";
    if (std::string e = Validate(c.features); !e.empty()) return "features." + e;
    if (!(c.min_depth_m > 0.0 && c.min_depth_m < c.max_depth_m && c.max_depth_m <= 1000.0))
        return "min_depth_m and max_depth_m must satisfy 0 < min_depth_m < max_depth_m <= 1000";
    if (!(c.ransac_threshold_px > 0.0 && c.ransac_threshold_px <= 50.0))
        return "ransac_threshold_px must be in (0, 50]";
    if (c.ransac_iterations < 1 || c.ransac_iterations > 100000)
        return "ransac_iterations must be in [1, 100000]";
    if (c.min_inliers < 6 || c.min_inliers > c.features.max_features)
        return "min_inliers must be in [6, features.max_features]";
    if (c.keyframe_min_inliers < c.min_inliers || c.keyframe_min_inliers > c.features.max_features)
        return "keyframe_min_inliers must be in [min_inliers, features.max_features]";
    if (!(c.keyframe_distance_m > 0.0 && c.keyframe_distance_m <= 100.0))
        return "keyframe_distance_m must be in (0, 100]";
    if (!(c.keyframe_angle_deg > 0.0 && c.keyframe_angle_deg <= 180.0))
        return "keyframe_angle_deg must be in (0, 180]";
    if (!(c.exclusion_margin_px >= 0.0 && c.exclusion_margin_px <= 1000.0))
        return "exclusion_margin_px must be in [0, 1000]";
    if (c.refine_iterations < 0 || c.refine_iterations > 100)
        return "refine_iterations must be in [0, 100]";
    if (!(c.huber_px > 0.0 && c.huber_px <= 100.0)) return "huber_px must be in (0, 100]";
    if (!(c.velocity_window_s > 0.0 && c.velocity_window_s <= 10.0))
        return "velocity_window_s must be in (0, 10]";
    if (!(c.disparity_weight >= 0.0 && c.disparity_weight <= 100.0))
        return "disparity_weight must be in [0, 100]";
    if (!(c.ground_inlier_m > 0.0 && c.ground_inlier_m <= 1.0))
        return "ground_inlier_m must be in (0, 1]";
    if (c.ground_iterations < 1 || c.ground_iterations > 100000)
        return "ground_iterations must be in [1, 100000]";
    if (c.ground_min_points < 3 || c.ground_min_points > 10000000)
        return "ground_min_points must be in [3, 10000000]";
    if (!(c.ground_max_tilt_deg > 0.0 && c.ground_max_tilt_deg < 90.0))
        return "ground_max_tilt_deg must be in (0, 90)";
    return {};
}

GroundFit FitGround(const Cloud& points_camera, const OdometryConfig& config) {
    GroundFit fit;
    std::vector<Eigen::Vector3d> below;
    for (const Eigen::Vector3f& p : points_camera)
        if (p.y() > 0.05f && p.z() > 0.f && p.z() < kGroundMaxDepth_m && p.allFinite())
            below.push_back(p.cast<double>());
    if (below.size() < static_cast<size_t>(std::max(3, config.ground_min_points))) return fit;
    std::mt19937 rng(1);
    // Score on an even subsample; the best hypothesis is refined on all its inliers.
    std::vector<Eigen::Vector3d> sample;
    const size_t step = std::max<size_t>(1, below.size() / kGroundSample);
    for (size_t i = 0; i < below.size(); i += step) sample.push_back(below[i]);
    const Eigen::Vector3d up(0.0, -1.0, 0.0);
    const double min_cos = std::cos(config.ground_max_tilt_deg / kDegPerRad);
    std::uniform_int_distribution<size_t> pick(0, sample.size() - 1);
    Eigen::Vector3d best_n = up;
    double best_d = 0.0;
    size_t best_count = 0;
    for (int it = 0; it < config.ground_iterations; ++it) {
        const Eigen::Vector3d& a = sample[pick(rng)];
        const Eigen::Vector3d& b = sample[pick(rng)];
        const Eigen::Vector3d& c = sample[pick(rng)];
        Eigen::Vector3d n = (b - a).cross(c - a);
        if (n.norm() < 1e-9) continue;
        n.normalize();
        if (n.dot(up) < 0) n = -n;
        const double d = -n.dot(a);
        if (n.dot(up) < min_cos || d <= 0.0) continue;  // tilted, or the camera not above it
        size_t count = 0;
        for (const auto& p : sample) count += std::abs(n.dot(p) + d) < config.ground_inlier_m;
        if (count > best_count) best_count = count, best_n = n, best_d = d;
    }
    if (best_count < 3) return fit;
    std::vector<Eigen::Vector3d> inliers;
    for (const auto& p : below)
        if (std::abs(best_n.dot(p) + best_d) < config.ground_inlier_m) inliers.push_back(p);
    if (inliers.size() < static_cast<size_t>(config.ground_min_points)) return fit;
    const auto [n, d] = FitPlane(inliers, up);
    if (n.dot(up) < min_cos || d <= 0.0) return fit;
    const Eigen::Vector3d forward(0.0, 0.0, 1.0);
    Eigen::Vector3d x_w = forward - forward.dot(n) * n;
    x_w.normalize();
    const Eigen::Vector3d y_w = n.cross(x_w);
    Eigen::Matrix3d R_world_camera;
    R_world_camera.row(0) = x_w.transpose();
    R_world_camera.row(1) = y_w.transpose();
    R_world_camera.row(2) = n.transpose();
    fit.ok = true;
    fit.camera_height_m = d;
    fit.pitch_deg = std::asin(std::clamp(forward.dot(n), -1.0, 1.0)) * kDegPerRad;
    fit.roll_deg = -std::asin(std::clamp(Eigen::Vector3d::UnitX().dot(n), -1.0, 1.0)) * kDegPerRad;
    fit.inliers = static_cast<int>(inliers.size());
    fit.T_world_camera.linear() = R_world_camera;
    fit.T_world_camera.translation() = Eigen::Vector3d(0.0, 0.0, d);
    return fit;
}

Eigen::Isometry3d RefinePose(const Eigen::Isometry3d& T_world_camera,
                             const std::vector<Eigen::Vector3d>& world_points,
                             const std::vector<Feature>& observations, const PinholeCamera& camera,
                             const OdometryConfig& config, double* rms_px) {
    Eigen::Isometry3d T_cw = T_world_camera.inverse();
    const double fb = camera.fx * camera.baseline_m;
    for (int it = 0; it < config.refine_iterations; ++it) {
        Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
        Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
        for (size_t i = 0; i < world_points.size(); ++i) {
            const Eigen::Vector3d p = T_cw * world_points[i];
            if (p.z() < 1e-3) continue;
            const double iz = 1.0 / p.z();
            const Feature& f = observations[i];
            Eigen::Matrix<double, 3, 6> dp;
            dp.leftCols<3>().setIdentity();
            dp.rightCols<3>() = -Skew(p);
            Eigen::Matrix<double, 2, 3> J;
            J << camera.fx * iz, 0, -camera.fx * p.x() * iz * iz, 0, camera.fy * iz,
                -camera.fy * p.y() * iz * iz;
            const Eigen::Vector2d r(camera.fx * p.x() * iz + camera.cx - f.u,
                                    camera.fy * p.y() * iz + camera.cy - f.v);
            const Eigen::Matrix<double, 2, 6> Jx = J * dp;
            const double w = Huber(r.norm(), config.huber_px);
            H += w * Jx.transpose() * Jx;
            g += w * Jx.transpose() * r;
            if (f.disparity > 0.f && config.disparity_weight > 0.0 && fb > 0.0) {
                const double rd = fb * iz - f.disparity;
                Eigen::Matrix<double, 1, 3> Jd(0, 0, -fb * iz * iz);
                const Eigen::Matrix<double, 1, 6> Jdx = Jd * dp;
                const double wd =
                    config.disparity_weight * config.disparity_weight *
                    Huber(std::abs(rd) * config.disparity_weight, config.huber_px);
                H += wd * Jdx.transpose() * Jdx;
                g += wd * Jdx.transpose() * rd;
            }
        }
        const Eigen::Matrix<double, 6, 1> step = H.ldlt().solve(-g);
        if (!step.allFinite()) break;
        Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
        delta.linear() = Exp(step.tail<3>());
        delta.translation() = step.head<3>();
        T_cw = delta * T_cw;
        if (step.norm() < 1e-8) break;
    }
    if (rms_px != nullptr) {
        double sum = 0.0;
        int n = 0;
        for (size_t i = 0; i < world_points.size(); ++i) {
            const Eigen::Vector3d p = T_cw * world_points[i];
            if (p.z() < 1e-3) continue;
            const double du = camera.fx * p.x() / p.z() + camera.cx - observations[i].u;
            const double dv = camera.fy * p.y() / p.z() + camera.cy - observations[i].v;
            sum += du * du + dv * dv;
            ++n;
        }
        *rms_px = n > 0 ? std::sqrt(sum / n) : 0.0;
    }
    return T_cw.inverse();
}

std::vector<int> FeaturesInBoxes(const FeatureFrame& frame, const std::vector<Box2D>& boxes,
                                 double margin_px) {
    std::vector<int> ids;
    const auto m = static_cast<float>(margin_px);
    for (const Feature& f : frame.features)
        for (const Box2D& b : boxes)
            if (f.u >= b.x - m && f.u < b.x + b.w + m && f.v >= b.y - m && f.v < b.y + b.h + m) {
                ids.push_back(f.id);
                break;
            }
    return ids;
}

StereoOdometry::StereoOdometry(const OdometryConfig& config, const InputHealthConfig& limits)
    : config_(config), limits_(limits) {
    ThrowIfInvalid("odometry", Validate(config));
    ThrowIfInvalid("input_health", Validate(limits));
}

Eigen::Isometry3d StereoOdometry::Predict(double time_s) const {
    if (!has_velocity_) return last_pose_;
    const double dt = time_s - last_time_s_;
    Eigen::Isometry3d T = last_pose_;
    T.translation() += velocity_ * dt;
    T.linear() = Exp(angular_velocity_ * dt) * last_pose_.linear();
    return T;
}

void StereoOdometry::MakeKeyframe(const FeatureFrame& frame, const Eigen::Isometry3d& T_wc,
                                  const PinholeCamera& camera) {
    landmarks_.clear();
    const double fb = camera.fx * camera.baseline_m;
    for (const Feature& f : frame.features) {
        if (!(f.disparity > 0.f)) continue;
        const double z = fb / f.disparity;
        if (z < config_.min_depth_m || z > config_.max_depth_m) continue;
        const Eigen::Vector3d p((f.u - camera.cx) * z / camera.fx, (f.v - camera.cy) * z / camera.fy,
                                z);
        landmarks_[f.id] = T_wc * p;
    }
    keyframe_pose_ = T_wc;
}

Eigen::Isometry3d StereoOdometry::Estimate(double time_s, const FeatureFrame& frame,
                                           const FeatureExclusion& left_out,
                                           const Cloud& points_camera, const PinholeCamera& camera,
                                           OdometryStatus* status) {
    OdometryStatus s;
    s.estimated = true;
    s.features = static_cast<int>(frame.features.size());
    for (const Feature& f : frame.features) s.with_depth += f.disparity > 0.f;
    if (!ground_.ok) {
        ground_ = FitGround(points_camera, config_);
        if (!ground_.ok) {
            s.initialising = true;
            if (status) *status = s;
            return Eigen::Isometry3d::Identity();
        }
        MakeKeyframe(frame, ground_.T_world_camera, camera);
        last_pose_ = ground_.T_world_camera;
        last_time_s_ = time_s;
        trusted_.assign(1, {time_s, last_pose_});
        s.keyframe = true;
        s.inliers = static_cast<int>(landmarks_.size());
        if (status) *status = s;
        return last_pose_;
    }
    const Eigen::Isometry3d predicted = Predict(time_s);
    std::vector<Eigen::Vector3d> world;
    std::vector<Feature> seen;
    int with_landmark = 0;
    const auto gather = [&](bool use_uncertain) {
        world.clear();
        seen.clear();
        with_landmark = 0;
        s.excluded = 0;
        for (const Feature& f : frame.features) {
            const auto it = landmarks_.find(f.id);
            if (it == landmarks_.end()) continue;
            ++with_landmark;
            if (left_out.moving.count(f.id) != 0 ||
                (!use_uncertain && left_out.uncertain.count(f.id) != 0)) {
                ++s.excluded;
                continue;
            }
            world.push_back(it->second);
            seen.push_back(f);
        }
    };
    gather(false);
    if (static_cast<int>(world.size()) < 2 * config_.min_inliers && !left_out.uncertain.empty()) {
        gather(true);
        s.kept_uncertain = true;
    }
    s.correspondences = static_cast<int>(world.size());
    Eigen::Isometry3d pose = predicted;
    bool ok = false;
    if (s.correspondences >= config_.min_inliers) {
        std::vector<cv::Point3f> object;
        std::vector<cv::Point2f> image;
        for (size_t i = 0; i < world.size(); ++i) {
            object.emplace_back(static_cast<float>(world[i].x()), static_cast<float>(world[i].y()),
                                static_cast<float>(world[i].z()));
            image.emplace_back(seen[i].u, seen[i].v);
        }
        const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
        const Eigen::Isometry3d guess = predicted.inverse();
        cv::Mat R_cv, rvec, tvec;
        cv::eigen2cv(Eigen::Matrix3d(guess.linear()), R_cv);
        cv::Rodrigues(R_cv, rvec);
        cv::eigen2cv(Eigen::Vector3d(guess.translation()), tvec);
        std::vector<int> inliers;
        const bool solved = cv::solvePnPRansac(object, image, K, cv::noArray(), rvec, tvec, true,
                                               config_.ransac_iterations,
                                               static_cast<float>(config_.ransac_threshold_px),
                                               0.99, inliers, cv::SOLVEPNP_AP3P);
        if (solved && static_cast<int>(inliers.size()) >= config_.min_inliers) {
            cv::Rodrigues(rvec, R_cv);
            Eigen::Matrix3d R;
            Eigen::Vector3d t;
            cv::cv2eigen(R_cv, R);
            cv::cv2eigen(tvec, t);
            Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
            T_cw.linear() = R;
            T_cw.translation() = t;
            std::vector<Eigen::Vector3d> in_world;
            std::vector<Feature> in_seen;
            for (const int i : inliers) {
                in_world.push_back(world[static_cast<size_t>(i)]);
                in_seen.push_back(seen[static_cast<size_t>(i)]);
            }
            pose = RefinePose(T_cw.inverse(), in_world, in_seen, camera, config_,
                              &s.reprojection_rms_px);
            s.inliers = static_cast<int>(inliers.size());
            // A wrong minimal sample can win on a repetitive or nearly planar scene; no robot
            // moves like that in one frame.
            ok = pose.matrix().allFinite() &&
                 !IsPoseJump(last_pose_, pose, time_s - last_time_s_, limits_);
        }
    }
    if (!ok) {
        pose = predicted;
        s.flagged = true;
        s.inliers = 0;
        // Too few of the keyframe's corners are left at all: start a new keyframe here.
        if (with_landmark < config_.min_inliers) {
            MakeKeyframe(frame, pose, camera);
            s.reset = true;
            s.keyframe = true;
        }
    } else {
        const Eigen::Isometry3d from_keyframe = keyframe_pose_.inverse() * pose;
        if (s.inliers < config_.keyframe_min_inliers ||
            from_keyframe.translation().norm() > config_.keyframe_distance_m ||
            Eigen::AngleAxisd(from_keyframe.linear()).angle() * kDegPerRad >
                config_.keyframe_angle_deg) {
            MakeKeyframe(frame, pose, camera);
            s.keyframe = true;
        }
        // The velocity over the last velocity_window_s of trusted poses.
        trusted_.push_back({time_s, pose});
        while (trusted_.size() > 2 && time_s - trusted_[1].time_s >= config_.velocity_window_s)
            trusted_.pop_front();
        const StampedPose& oldest = trusted_.front();
        const double dt = time_s - oldest.time_s;
        if (dt > 0.0) {
            velocity_ = (pose.translation() - oldest.pose.translation()) / dt;
            angular_velocity_ = Log(pose.linear() * oldest.pose.linear().transpose()) / dt;
            has_velocity_ = true;
        }
    }
    last_pose_ = pose;
    last_time_s_ = time_s;
    if (status) *status = s;
    return pose;
}

}  // namespace dynobs
