#pragma once
/// The rendered frames of a simulation for the tests that feed them to the pipeline: read from
/// the shared copy that ctest renders once (test_data.hpp) or rendered here. A frame file holds
/// all of a RenderedFrame exactly: raw pixels of the four images, the time, pose and agent
/// states as their binary doubles.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "dynobs/sim/renderer.hpp"
#include "test_data.hpp"

namespace dynobs::test {

inline std::string FrameFileName(int frame_index) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.frame", frame_index);
    return name;
}

namespace frame_file {
inline constexpr char kMagic[8] = {'D', 'Y', 'N', 'F', 'R', 'M', '0', '1'};

template <typename T>
void Put(std::ostream& out, const T& value) {
    out.write(reinterpret_cast<const char*>(&value), sizeof value);
}
template <typename T>
T Get(std::istream& in) {
    T value{};
    in.read(reinterpret_cast<char*>(&value), sizeof value);
    return value;
}
inline void PutMat(std::ostream& out, const cv::Mat& m) {
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    Put(out, c.rows);
    Put(out, c.cols);
    Put(out, c.type());
    out.write(reinterpret_cast<const char*>(c.data),
              static_cast<std::streamsize>(c.total() * c.elemSize()));
}
inline cv::Mat GetMat(std::istream& in) {
    const int rows = Get<int>(in), cols = Get<int>(in), type = Get<int>(in);
    if (!in || rows < 0 || cols < 0 || rows > 100000 || cols > 100000) return {};
    cv::Mat m(rows, cols, type);
    in.read(reinterpret_cast<char*>(m.data),
            static_cast<std::streamsize>(m.total() * m.elemSize()));
    return m;
}
}  // namespace frame_file

inline void WriteFrameFile(const std::filesystem::path& path, const sim::RenderedFrame& f) {
    using namespace frame_file;
    std::ofstream out(path, std::ios::binary);
    out.write(kMagic, sizeof kMagic);
    Put(out, f.time_s);
    out.write(reinterpret_cast<const char*>(f.T_world_camera.matrix().data()), sizeof(double) * 16);
    for (const cv::Mat* m : {&f.left, &f.right, &f.depth, &f.instance}) PutMat(out, *m);
    Put(out, static_cast<std::uint32_t>(f.agents.size()));
    for (const sim::AgentState& a : f.agents) {
        Put(out, a.id);
        Put(out, static_cast<std::uint32_t>(a.kind.size()));
        out.write(a.kind.data(), static_cast<std::streamsize>(a.kind.size()));
        out.write(reinterpret_cast<const char*>(a.position.data()), sizeof(double) * 3);
        out.write(reinterpret_cast<const char*>(a.velocity.data()), sizeof(double) * 2);
        Put(out, a.visible_fraction);
        Put(out, static_cast<std::uint8_t>(a.in_fov));
    }
    if (!out.flush()) throw std::runtime_error(path.string() + ": cannot write");
}

/// The frame WriteFrameFile wrote; std::runtime_error naming the file if it is not one.
inline sim::RenderedFrame ReadFrameFile(const std::filesystem::path& path) {
    using namespace frame_file;
    std::ifstream in(path, std::ios::binary);
    char magic[sizeof kMagic] = {};
    in.read(magic, sizeof magic);
    if (!in || !std::equal(magic, magic + sizeof magic, kMagic))
        throw std::runtime_error(path.string() + ": not a frame file");
    sim::RenderedFrame f;
    f.time_s = Get<double>(in);
    in.read(reinterpret_cast<char*>(f.T_world_camera.matrix().data()), sizeof(double) * 16);
    for (cv::Mat* m : {&f.left, &f.right, &f.depth, &f.instance}) *m = GetMat(in);
    const auto agents = Get<std::uint32_t>(in);
    for (std::uint32_t k = 0; in && k < agents && k < 1000; ++k) {
        sim::AgentState& a = f.agents.emplace_back();
        a.id = Get<int>(in);
        a.kind.resize(std::min<std::uint32_t>(Get<std::uint32_t>(in), 100));
        in.read(a.kind.data(), static_cast<std::streamsize>(a.kind.size()));
        in.read(reinterpret_cast<char*>(a.position.data()), sizeof(double) * 3);
        in.read(reinterpret_cast<char*>(a.velocity.data()), sizeof(double) * 2);
        a.visible_fraction = Get<double>(in);
        a.in_fov = Get<std::uint8_t>(in) != 0;
    }
    if (!in || in.peek() != std::ifstream::traits_type::eof())
        throw std::runtime_error(path.string() + ": truncated or too long frame file");
    return f;
}

/// The frames of a simulation, as Simulator::Render gives them.
class SceneFrames {
public:
    /// Rendered here, frame by frame.
    explicit SceneFrames(sim::Simulator sim) : sim_(std::move(sim)) {}
    /// The shared rendering `name` (a kFrames entry of SharedDataNamed): read from its copy
    /// when that is current, else rendered here.
    explicit SceneFrames(const std::string& name)
        : sim_(SharedDataNamed(name).sim), copy_(CurrentSharedCopy(name)) {}
    const sim::Simulator& sim() const { return sim_; }
    /// Whether frames come from the shared copy.
    bool shared() const { return copy_.has_value(); }
    /// Thread-safe: it only reads.
    sim::RenderedFrame Render(int frame_index) const {
        return copy_ ? ReadFrameFile(*copy_ / FrameFileName(frame_index))
                     : sim_.Render(frame_index);
    }

private:
    sim::Simulator sim_;
    std::optional<std::filesystem::path> copy_;
};

}  // namespace dynobs::test
