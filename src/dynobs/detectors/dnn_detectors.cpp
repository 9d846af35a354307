#include "dynobs/detectors/dnn_detectors.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

namespace dynobs {
namespace {

Box2D Corners(float x0, float y0, float x1, float y1, float score) {
    Box2D b;
    b.x = x0, b.y = y0, b.w = x1 - x0, b.h = y1 - y0;
    b.score = score;
    return b;
}

/// Rows x columns view of a [1 x rows x columns] or [rows x columns] float tensor.
cv::Mat AsMatrix(const cv::Mat& tensor) {
    const int cols = tensor.size[tensor.dims - 1];
    return tensor.reshape(1, static_cast<int>(tensor.total() / static_cast<size_t>(cols)));
}

/// Expected value of the softmax distribution over bins 0..n-1 (GFL's integral, Li et al. 2020).
float ExpectedBin(const float* logits, int n) {
    const float top = *std::max_element(logits, logits + n);
    float sum = 0.f, weighted = 0.f;
    for (int i = 0; i < n; ++i) {
        const float e = std::exp(logits[i] - top);
        sum += e;
        weighted += e * static_cast<float>(i);
    }
    return weighted / sum;
}

/// The person candidates of one GFL stride (class and box matrices of the same cell count).
void DecodeGflStride(const cv::Mat& cls, const cv::Mat& reg, cv::Size input, int person_class,
                     double threshold, int bins, std::vector<Box2D>& boxes) {
    const double stride = std::sqrt(static_cast<double>(input.area()) / cls.rows);
    const int grid_w = static_cast<int>(std::lround(input.width / stride));
    const auto s = static_cast<float>(stride);
    for (int cell = 0; cell < cls.rows; ++cell) {
        const float score = cls.at<float>(cell, person_class);
        if (score < threshold) continue;
        const float cx = (static_cast<float>(cell % grid_w) + 0.5f) * s;
        const float cy = (static_cast<float>(cell / grid_w) + 0.5f) * s;
        const float* d = reg.ptr<float>(cell);
        boxes.push_back(Corners(cx - s * ExpectedBin(d, bins), cy - s * ExpectedBin(d + bins, bins),
                                cx + s * ExpectedBin(d + 2 * bins, bins),
                                cy + s * ExpectedBin(d + 3 * bins, bins), score));
    }
}

}  // namespace

std::vector<Box2D> DecodeYolo(const std::vector<cv::Mat>& outputs, cv::Size image, int person_class,
                              double threshold) {
    std::vector<Box2D> boxes;
    const auto w = static_cast<float>(image.width), h = static_cast<float>(image.height);
    for (const cv::Mat& out : outputs) {
        const cv::Mat rows = AsMatrix(out);
        if (rows.cols <= 5 + person_class) continue;
        for (int r = 0; r < rows.rows; ++r) {
            const float* p = rows.ptr<float>(r);
            // OpenCV's region layer already multiplies the class scores by the objectness.
            const float score = p[5 + person_class];
            if (score < threshold) continue;
            boxes.push_back(Corners((p[0] - p[2] / 2) * w, (p[1] - p[3] / 2) * h,
                                    (p[0] + p[2] / 2) * w, (p[1] + p[3] / 2) * h, score));
        }
    }
    return boxes;
}

std::vector<Box2D> DecodeSsd(const cv::Mat& output, cv::Size image, int person_class,
                             double threshold) {
    std::vector<Box2D> boxes;
    const cv::Mat rows = AsMatrix(output);
    const auto w = static_cast<float>(image.width), h = static_cast<float>(image.height);
    for (int r = 0; rows.cols == 7 && r < rows.rows; ++r) {
        const float* p = rows.ptr<float>(r);
        if (static_cast<int>(p[1]) != person_class || p[2] < threshold) continue;
        boxes.push_back(Corners(p[3] * w, p[4] * h, p[5] * w, p[6] * h, p[2]));
    }
    return boxes;
}

std::vector<Box2D> DecodeGfl(const std::vector<cv::Mat>& outputs, cv::Size input, int person_class,
                             double threshold, int reg_max) {
    const int bins = reg_max + 1;
    std::map<int, cv::Mat> cls, reg;  // by cell count: one pair per stride
    for (const cv::Mat& out : outputs) {
        const cv::Mat m = AsMatrix(out);
        (m.cols == 4 * bins ? reg : cls)[m.rows] = m;
    }
    std::vector<Box2D> boxes;
    for (const auto& [cells, scores] : cls) {
        if (!reg.count(cells) || scores.cols <= person_class) continue;
        DecodeGflStride(scores, reg.at(cells), input, person_class, threshold, bins, boxes);
    }
    return boxes;
}

DarknetPeopleDetector::DarknetPeopleDetector(cv::dnn::Net net, DetectorConfig config)
    : ImagePeopleDetector(std::move(config)),
      net_(std::move(net)),
      outputs_(net_.getUnconnectedOutLayersNames()) {}

std::vector<Box2D> DarknetPeopleDetector::Candidates(const cv::Mat& bgr) {
    net_.setInput(cv::dnn::blobFromImage(bgr, 1.0 / 255.0, config_.InputSize(), cv::Scalar(),
                                         /*swapRB=*/true, /*crop=*/false));
    std::vector<cv::Mat> outs;
    net_.forward(outs, outputs_);
    return DecodeYolo(outs, bgr.size(), config_.PersonClass(), config_.confidence_threshold);
}

CaffeSsdPeopleDetector::CaffeSsdPeopleDetector(cv::dnn::Net net, DetectorConfig config)
    : ImagePeopleDetector(std::move(config)), net_(std::move(net)) {}

std::vector<Box2D> CaffeSsdPeopleDetector::Candidates(const cv::Mat& bgr) {
    net_.setInput(cv::dnn::blobFromImage(bgr, 1.0 / 127.5, config_.InputSize(),
                                         cv::Scalar(127.5, 127.5, 127.5), /*swapRB=*/false,
                                         /*crop=*/false));
    return DecodeSsd(net_.forward(), bgr.size(), config_.PersonClass(),
                     config_.confidence_threshold);
}

NanoDetPeopleDetector::NanoDetPeopleDetector(cv::dnn::Net net, DetectorConfig config)
    : ImagePeopleDetector(std::move(config)),
      net_(std::move(net)),
      outputs_(net_.getUnconnectedOutLayersNames()) {}

std::vector<Box2D> NanoDetPeopleDetector::Candidates(const cv::Mat& bgr) {
    // Letterbox: keep the aspect ratio, pad the rest with black (as NanoDet's own demo).
    const cv::Size input = config_.InputSize();
    const double r = std::min(static_cast<double>(input.width) / bgr.cols,
                              static_cast<double>(input.height) / bgr.rows);
    const cv::Size inner(static_cast<int>(std::lround(bgr.cols * r)),
                         static_cast<int>(std::lround(bgr.rows * r)));
    const int left = (input.width - inner.width) / 2, top = (input.height - inner.height) / 2;
    cv::Mat boxed(input, CV_8UC3, cv::Scalar::all(0));
    cv::resize(bgr, boxed(cv::Rect(cv::Point(left, top), inner)), inner, 0, 0, cv::INTER_AREA);
    cv::Mat normalised;
    boxed.convertTo(normalised, CV_32FC3);
    normalised -= cv::Scalar(103.53, 116.28, 123.675);
    cv::divide(normalised, cv::Scalar(57.375, 57.12, 58.395), normalised);
    net_.setInput(cv::dnn::blobFromImage(normalised));
    std::vector<cv::Mat> outs;
    net_.forward(outs, outputs_);
    std::vector<Box2D> boxes =
        DecodeGfl(outs, input, config_.PersonClass(), config_.confidence_threshold);
    for (Box2D& b : boxes) {
        b.x = static_cast<float>((b.x - left) / r), b.y = static_cast<float>((b.y - top) / r);
        b.w = static_cast<float>(b.w / r), b.h = static_cast<float>(b.h / r);
    }
    return boxes;
}

}  // namespace dynobs
