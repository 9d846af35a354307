#include "dynobs/core/kalman.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <gtest/gtest.h>

namespace dynobs {
namespace {

KalmanConfig ExactConfig() {
    KalmanConfig c;
    c.process_noise = 0.0;
    c.measurement_noise_m = 1e-9;
    return c;
}

TEST(Kalman, DefaultsAreTheAgreedValuesAndValid) {
    const KalmanConfig c;
    EXPECT_DOUBLE_EQ(c.process_noise, 0.05);
    EXPECT_DOUBLE_EQ(c.measurement_noise_m, 0.1);
    EXPECT_DOUBLE_EQ(c.initial_velocity_std_mps, 1.0);
    EXPECT_EQ(Validate(c), "");
}

TEST(Kalman, ValidateRejectsEachBadField) {
    const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
    for (const double v : {-0.1, nan, inf}) {
        KalmanConfig c;
        c.process_noise = v;
        EXPECT_NE(Validate(c).find("process_noise"), std::string::npos);
    }
    for (const double v : {0.0, -0.1, nan}) {
        KalmanConfig c;
        c.measurement_noise_m = v;
        EXPECT_NE(Validate(c).find("measurement_noise_m"), std::string::npos);
    }
    for (const double v : {0.0, -1.0, nan}) {
        KalmanConfig c;
        c.initial_velocity_std_mps = v;
        EXPECT_NE(Validate(c).find("initial_velocity_std_mps"), std::string::npos);
    }
    KalmanConfig zero_q;
    zero_q.process_noise = 0.0;
    EXPECT_EQ(Validate(zero_q), "");
}

TEST(Kalman, StartsAtMeasurementWithZeroVelocityAndPaperCovariance) {
    KalmanConfig c;
    c.measurement_noise_m = 0.2;
    c.initial_velocity_std_mps = 1.5;
    const ConstantVelocityKalman kf(c, {1.0, -2.0});
    EXPECT_EQ(kf.state(), Eigen::Vector4d(1.0, -2.0, 0.0, 0.0));
    const Eigen::Matrix4d expected = Eigen::Vector4d(0.04, 0.04, 2.25, 2.25).asDiagonal();
    EXPECT_TRUE(kf.covariance().isApprox(expected, 1e-15));
}

TEST(Kalman, PredictAppliesPaperModelAndWhiteNoiseAccelerationQ) {
    KalmanConfig c;
    c.process_noise = 0.7;
    ConstantVelocityKalman kf(c, {0.0, 0.0});
    const Eigen::Matrix4d P0 = kf.covariance();
    kf.Update({0.0, 0.0});  // no-op on the mean; shrinks P
    const Eigen::Matrix4d P1 = kf.covariance();
    const double T = 0.3;
    kf.Predict(T);
    Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
    A(0, 2) = A(1, 3) = T;
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    for (int a = 0; a < 2; ++a) {
        Q(a, a) = 0.7 * T * T * T / 3.0;
        Q(a, a + 2) = Q(a + 2, a) = 0.7 * T * T / 2.0;
        Q(a + 2, a + 2) = 0.7 * T;
    }
    EXPECT_TRUE(kf.covariance().isApprox(A * P1 * A.transpose() + Q, 1e-12));
    EXPECT_FALSE(P0.isApprox(P1));
}

TEST(Kalman, ZeroNoiseConstantVelocityIsPredictedExactly) {
    const Eigen::Vector2d p0(1.0, -3.0), v(1.2, -0.4);
    const double dt = 0.05;
    ConstantVelocityKalman kf(ExactConfig(), p0);
    for (int k = 1; k <= 2; ++k) {
        kf.Predict(dt);
        kf.Update(p0 + v * (k * dt));
    }
    EXPECT_LT((kf.velocity() - v).norm(), 1e-9);
    double t = 2 * dt;
    for (const double step : {0.1, 0.5, 1.0}) {
        kf.Predict(step);
        t += step;
        EXPECT_LT((kf.position() - (p0 + v * t)).norm(), 1e-9) << "t = " << t;
    }
}

TEST(Kalman, CovarianceStaysSymmetricPsdOverRandomSteps) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> dt(0.0, 0.5), u(-5.0, 5.0), coin(0.0, 1.0);
    KalmanConfig c;
    c.process_noise = 2.0;
    c.measurement_noise_m = 0.01;
    ConstantVelocityKalman kf(c, {0.0, 0.0});
    for (int step = 0; step < 1000; ++step) {
        if (coin(rng) < 0.5)
            kf.Predict(dt(rng));
        else
            kf.Update({u(rng), u(rng)});
        const Eigen::Matrix4d& P = kf.covariance();
        ASSERT_TRUE(P.allFinite());
        ASSERT_EQ(P, P.transpose()) << "step " << step;
        // PSD up to rounding: P + eps I has a Cholesky factor.
        const Eigen::Matrix4d shifted = P + 1e-12 * P.trace() * Eigen::Matrix4d::Identity();
        ASSERT_EQ(Eigen::LLT<Eigen::Matrix4d>(shifted).info(), Eigen::Success) << "step " << step;
        ASSERT_GT(P.diagonal().minCoeff(), 0.0);
    }
}

/// Velocity error after `updates` 20 Hz updates of a 1.2 m/s track measured with sigma 0.05 m.
double VelocityError(const KalmanConfig& c, unsigned seed, int updates) {
    const double dt = 0.05;
    const Eigen::Vector2d v = 1.2 * Eigen::Vector2d(0.6, 0.8);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.05);
    const auto measure = [&](int k) {
        return Eigen::Vector2d(v * (k * dt) + Eigen::Vector2d(noise(rng), noise(rng)));
    };
    ConstantVelocityKalman kf(c, measure(0));
    for (int k = 1; k <= updates; ++k) {
        kf.Predict(dt);
        kf.Update(measure(k));
    }
    return (kf.velocity() - v).norm();
}

TEST(Kalman, VelocityOfNoisyConstantVelocityTrackConverges) {
    // A filter tuned for a near-constant velocity (q = 0.01 m^2/s^3); with the default
    // q = 0.5 the filter follows accelerations and its velocity RMS error here is ~0.2 m/s.
    KalmanConfig c;
    c.process_noise = 0.01;
    c.measurement_noise_m = 0.05;
    const int num_seeds = 100;
    int within = 0;
    double early_sq = 0.0, late_sq = 0.0;
    for (unsigned seed = 1; seed <= num_seeds; ++seed) {
        const double late = VelocityError(c, seed, 40);
        const double early = VelocityError(c, seed, 3);
        within += late < 0.1;
        late_sq += late * late;
        early_sq += early * early;
    }
    EXPECT_GE(within, 95);
    EXPECT_LT(std::sqrt(late_sq / num_seeds), 0.06);
    EXPECT_LT(late_sq * 4.0, early_sq);
}

TEST(Kalman, LikelihoodIntegratesToOne) {
    KalmanConfig c;
    ConstantVelocityKalman kf(c, {2.0, 1.0});
    kf.Predict(0.1);
    kf.Update({2.1, 1.05});
    kf.Predict(0.4);  // correlated, anisotropic S
    const Eigen::Vector2d mean = kf.position();
    const double h = 0.01;
    double sum = 0.0;
    for (double x = -2.0; x <= 2.0; x += h)
        for (double y = -2.0; y <= 2.0; y += h) sum += kf.Likelihood(mean + Eigen::Vector2d(x, y));
    EXPECT_NEAR(sum * h * h, 1.0, 1e-3);
}

TEST(Kalman, LikelihoodMatchesMahalanobisDistance) {
    KalmanConfig c;
    ConstantVelocityKalman kf(c, {0.0, 0.0});
    kf.Predict(0.2);
    const Eigen::Matrix2d S =
        kf.covariance().topLeftCorner<2, 2>() + 0.01 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d z(0.3, -0.1);
    EXPECT_NEAR(kf.MahalanobisSquared(z), z.dot(S.inverse() * z), 1e-12);
    const double peak = 1.0 / (2.0 * M_PI * std::sqrt(S.determinant()));
    EXPECT_NEAR(kf.Likelihood(kf.position()), peak, 1e-12 * peak);
    EXPECT_NEAR(kf.Likelihood(z), peak * std::exp(-0.5 * z.dot(S.inverse() * z)), 1e-12 * peak);
    EXPECT_LT(kf.Likelihood({3.0, 0.0}), kf.Likelihood({0.3, 0.0}));
}

}  // namespace
}  // namespace dynobs
