#include "dynobs/sim_io/scenario_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"
#include "dynobs/io/yaml_file.hpp"
#include "dynobs/sim/world.hpp"

namespace dynobs {
namespace {

/// A message about one value, before the file, line and key are known.
struct Bad {
    std::string message;
};

std::string Line(const std::string& file, const YAML::Node& at) {
    return file + ":" + std::to_string(at.Mark().line + 1);
}

template <typename T>
T Scalar(const YAML::Node& n, const char* what) {
    if (!n.IsScalar()) throw Bad{std::string("must be ") + what};
    try {
        return n.as<T>();
    } catch (const YAML::Exception&) {
        throw Bad{std::string("must be ") + what + ", got '" + Excerpt(n.Scalar()) + "'"};
    }
}
void Read(const YAML::Node& n, double* v) { *v = Scalar<double>(n, "a number"); }
void Read(const YAML::Node& n, int* v) { *v = Scalar<int>(n, "an integer"); }
void Read(const YAML::Node& n, bool* v) { *v = Scalar<bool>(n, "true or false"); }
void Read(const YAML::Node& n, std::string* v) { *v = Scalar<std::string>(n, "a string"); }
void Read(const YAML::Node& n, std::uint32_t* v) {
    *v = Scalar<std::uint32_t>(n, "an integer >= 0");
}
void Read(const YAML::Node& n, std::uint64_t* v) {
    *v = Scalar<std::uint64_t>(n, "an integer >= 0");
}
template <int N>
void Read(const YAML::Node& n, Eigen::Matrix<double, N, 1>* v) {
    const std::string what = "a list of " + std::to_string(N) + " numbers";
    if (!n.IsSequence() || n.size() != size_t(N)) throw Bad{"must be " + what};
    for (int k = 0; k < N; ++k) (*v)[k] = Scalar<double>(n[size_t(k)], what.c_str());
}
void Read(const YAML::Node& n, std::vector<Eigen::Vector2d>* v) {
    if (!n.IsSequence()) throw Bad{"must be a list of [x, y] points"};
    v->assign(n.size(), Eigen::Vector2d::Zero());
    for (size_t i = 0; i < n.size(); ++i) Read(n[i], &(*v)[i]);
}
void Read(const YAML::Node& n, std::vector<double>* v) {
    if (!n.IsSequence()) throw Bad{"must be a list of numbers"};
    v->assign(n.size(), 0.0);
    for (size_t i = 0; i < n.size(); ++i) (*v)[i] = Scalar<double>(n[i], "a list of numbers");
}
void Read(const YAML::Node& n, std::vector<Eigen::Vector3d>* v) {
    if (!n.IsSequence()) throw Bad{"must be a list of [x, y, z] points"};
    v->assign(n.size(), Eigen::Vector3d::Zero());
    for (size_t i = 0; i < n.size(); ++i) Read(n[i], &(*v)[i]);
}

/// One YAML mapping being read: typed optional keys, each at most once, then Finish() rejects
/// the keys nobody asked for.
class MapReader {
public:
    MapReader(const YAML::Node& node, std::string path, const std::string& file)
        : node_(node), path_(std::move(path)), file_(file) {
        if (!node.IsMap()) Fail(node, path_, "must be a mapping of keys");
    }
    template <typename T>
    bool Get(const std::string& key, T* value) {
        const YAML::Node n = Take(key);
        if (!n) return false;
        try {
            Read(n, value);
        } catch (const Bad& bad) {
            Fail(n, Key(key), bad.message);
        }
        return true;
    }
    /// The child node of `key` (null when absent), to be read by its own reader.
    YAML::Node Take(const std::string& key) {
        used_.insert(key);
        return node_[key];
    }
    std::string Key(const std::string& key) const {
        return path_.empty() ? key : path_ + "." + key;
    }
    const std::string& file() const { return file_; }
    /// Throws for an invalid value: `message` from Validate, empty = valid.
    void Check(const std::string& message) const {
        if (!message.empty()) Fail(node_, path_, message);
    }
    void Finish() const {
        for (const auto& kv : node_) {
            const std::string key = kv.first.Scalar();
            if (!used_.count(key)) {
                std::string known;
                for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
                Fail(kv.first, Key(key), "unknown key (known here: " + known + ")");
            }
        }
    }
    [[noreturn]] void Fail(const YAML::Node& at, const std::string& key,
                           const std::string& message) const {
        throw InputError(Line(file_, at) + ": key '" + (key.empty() ? "<top>" : Excerpt(key)) +
                         "': " + message);
    }

private:
    YAML::Node node_;
    std::string path_;
    const std::string& file_;
    std::set<std::string> used_;
};

/// Reads each element of the list under `key` with read(node, element path).
void ForEach(MapReader& r, const std::string& key,
             const std::function<void(const YAML::Node&, const std::string&)>& read) {
    const YAML::Node list = r.Take(key);
    if (!list) return;
    if (!list.IsSequence()) r.Fail(list, r.Key(key), "must be a list");
    for (size_t i = 0; i < list.size(); ++i)
        read(list[i], r.Key(key) + "[" + std::to_string(i) + "]");
}

/// `texture` keeps its defaults for absent keys; seed_salt is added when `seed` is absent, so
/// that elements of one kind get distinct patterns.
void ReadTexture(MapReader& parent, const std::string& key, std::uint32_t seed_salt,
                 sim::Texture* t) {
    const YAML::Node n = parent.Take(key);
    if (!n) {
        t->seed += seed_salt;
        return;
    }
    MapReader r(n, parent.Key(key), parent.file());
    r.Get("albedo", &t->albedo), r.Get("contrast", &t->contrast), r.Get("cell_m", &t->cell_m);
    r.Get("octaves", &t->octaves), r.Get("specular", &t->specular);
    r.Get("specular_exponent", &t->specular_exponent), r.Get("emission", &t->emission);
    if (!r.Get("seed", &t->seed)) t->seed += seed_salt;
    r.Finish();
    r.Check(sim::Validate(*t));
}

void ReadPath(MapReader& parent, const std::string& key, sim::Path* p) {
    const YAML::Node n = parent.Take(key);
    if (!n) return;
    MapReader r(n, parent.Key(key), parent.file());
    r.Get("waypoints", &p->waypoints), r.Get("speed_mps", &p->speed_mps);
    r.Get("start_delay_s", &p->start_delay_s), r.Get("segment_speeds_mps", &p->segment_speeds_mps);
    r.Get("waits_s", &p->waits_s);
    r.Finish();
    r.Check(sim::Validate(*p));
}

void ReadRig(MapReader& parent, sim::StereoRig* rig) {
    const YAML::Node n = parent.Take("rig");
    if (!n) return;
    MapReader r(n, "rig", parent.file());
    r.Get("width", &rig->width), r.Get("height", &rig->height), r.Get("hfov_deg", &rig->hfov_deg);
    r.Get("baseline_m", &rig->baseline_m), r.Get("frame_rate_hz", &rig->frame_rate_hz);
    r.Finish();
    r.Check(sim::Validate(*rig));
}

void ReadCamera(MapReader& parent, sim::CameraTrajectory* c) {
    const YAML::Node n = parent.Take("camera");
    if (!n) return;
    MapReader r(n, "camera", parent.file());
    ReadPath(r, "path", &c->path);
    r.Get("height_m", &c->height_m), r.Get("tilt_deg", &c->tilt_deg);
    r.Get("yaw_follows_path", &c->yaw_follows_path), r.Get("yaw_deg", &c->yaw_deg);
    r.Get("yaw_rate_dps", &c->yaw_rate_dps);
    r.Finish();
    r.Check(sim::Validate(*c));
}

void ReadRender(MapReader& parent, sim::RenderConfig* c) {
    const YAML::Node n = parent.Take("render");
    if (!n) return;
    MapReader r(n, "render", parent.file());
    r.Get("num_threads", &c->num_threads), r.Get("noise_sigma", &c->noise_sigma);
    r.Get("ambient", &c->ambient), r.Get("gain", &c->gain), r.Get("sky_grey", &c->sky_grey);
    r.Get("light_dir_world", &c->light_dir_world);
    r.Get("motion_blur_samples", &c->motion_blur_samples), r.Get("shutter_s", &c->shutter_s);
    r.Finish();
    r.Check(sim::Validate(*c));
}

/// `detector`: the simulated people detector of detections.csv (in the writer options).
void ReadDetector(MapReader& parent, sim::SimulatedDetectorConfig* c) {
    const YAML::Node n = parent.Take("detector");
    if (!n) return;
    MapReader r(n, "detector", parent.file());
    r.Get("miss_rate", &c->miss_rate), r.Get("false_positive_rate", &c->false_positive_rate);
    r.Get("box_noise_px", &c->box_noise_px), r.Get("min_height_px", &c->min_height_px);
    r.Get("min_visible_fraction", &c->min_visible_fraction);
    r.Finish();
    r.Check(sim::Validate(*c));
}

void ReadWriter(MapReader& parent, SimWriterOptions* o) {
    const YAML::Node n = parent.Take("writer");
    if (!n) return;
    MapReader r(n, "writer", parent.file());
    r.Get("pose_noise_m", &o->pose_noise_m), r.Get("pose_noise_deg", &o->pose_noise_deg);
    r.Get("pose_drift_m_per_sqrt_s", &o->pose_drift_m_per_sqrt_s);
    r.Get("pose_drift_deg_per_sqrt_s", &o->pose_drift_deg_per_sqrt_s);
    r.Get("noise_seed", &o->noise_seed), r.Get("static_map_spacing_m", &o->static_map_spacing_m);
    r.Get("write_gt_images", &o->write_gt_images), r.Get("write_detections", &o->write_detections);
    r.Finish();
    r.Check(Validate(*o));
}

/// One `world` element: its `type` picks the spec; all become StaticBoxes.
void ReadWorldItem(const YAML::Node& n, const std::string& path, const std::string& file,
                   std::uint32_t salt, std::vector<sim::StaticBox>* boxes) {
    MapReader r(n, path, file);
    std::string type;
    if (!r.Get("type", &type))
        r.Fail(n, r.Key("type"), "missing: room, wall, pillar, table or box");
    const auto append = [&](const std::vector<sim::StaticBox>& b) {
        boxes->insert(boxes->end(), b.begin(), b.end());
    };
    if (type == "room") {
        sim::RoomSpec s;
        r.Get("min", &s.min), r.Get("max", &s.max), r.Get("height_m", &s.height_m);
        r.Get("thickness_m", &s.thickness_m), r.Get("ceiling", &s.ceiling);
        ReadTexture(r, "texture", salt, &s.texture);
        r.Finish(), r.Check(sim::Validate(s)), append(sim::RoomBoxes(s));
    } else if (type == "wall") {
        sim::WallSpec s;
        r.Get("from", &s.from), r.Get("to", &s.to), r.Get("height_m", &s.height_m);
        r.Get("thickness_m", &s.thickness_m);
        ForEach(r, "doorways", [&](const YAML::Node& d, const std::string& p) {
            MapReader dr(d, p, file);
            sim::Doorway g;
            dr.Get("at_m", &g.at_m), dr.Get("width_m", &g.width_m), dr.Get("height_m", &g.height_m);
            dr.Finish();
            s.doorways.push_back(g);
        });
        ReadTexture(r, "texture", salt, &s.texture);
        r.Finish(), r.Check(sim::Validate(s)), append(sim::WallBoxes(s));
    } else if (type == "pillar") {
        sim::PillarSpec s;
        r.Get("centre", &s.centre), r.Get("size_m", &s.size_m), r.Get("height_m", &s.height_m);
        ReadTexture(r, "texture", salt, &s.texture);
        r.Finish(), r.Check(sim::Validate(s)), boxes->push_back(sim::PillarBox(s));
    } else if (type == "table") {
        sim::TableSpec s;
        r.Get("centre", &s.centre), r.Get("size_m", &s.size_m), r.Get("height_m", &s.height_m);
        r.Get("top_thickness_m", &s.top_thickness_m), r.Get("leg_m", &s.leg_m);
        ReadTexture(r, "texture", salt, &s.texture);
        r.Finish(), r.Check(sim::Validate(s)), append(sim::TableBoxes(s));
    } else if (type == "box") {
        sim::StaticBox s;
        r.Get("min", &s.min), r.Get("max", &s.max);
        ReadTexture(r, "texture", salt, &s.texture);
        r.Finish(), r.Check(sim::Validate(s)), boxes->push_back(s);
    } else {
        r.Fail(n, r.Key("type"), "'" + type + "' is not one of room, wall, pillar, table, box");
    }
}

/// `pushed_by` of an agent: the person (required) and the push's fields.
void ReadPush(MapReader& parent, sim::PushSpec* push) {
    const YAML::Node n = parent.Take("pushed_by");
    if (!n) return;
    MapReader r(n, parent.Key("pushed_by"), parent.file());
    if (!r.Get("agent", &push->agent))
        r.Fail(n, r.Key("agent"), "missing: the index of the pushing person in agents");
    if (push->agent < 0) r.Fail(n, r.Key("agent"), "must be an agent index >= 0");
    r.Get("offset_m", &push->offset_m), r.Get("release_s", &push->release_s);
    r.Get("coast_tau_s", &push->coast_tau_s);
    r.Finish();
}

/// One `agents` element; a `group` expands into several agents.
void ReadAgent(const YAML::Node& n, const std::string& path, const std::string& file,
               std::uint32_t salt, std::vector<sim::Agent>* agents) {
    MapReader r(n, path, file);
    sim::Agent a;
    std::string type = "person", shape = "box";
    r.Get("type", &type);
    if (type == "object")
        a.kind = sim::AgentKind::kObject;
    else if (type != "person")
        r.Fail(n, r.Key("type"), "'" + type + "' is not person or object");
    ReadPath(r, "path", &a.path);
    double heading_deg = 0.0;
    if (r.Get("heading_deg", &heading_deg)) a.heading_deg = heading_deg;
    ReadPush(r, &a.pushed_by);
    r.Get("height_m", &a.height_m), r.Get("stride_m", &a.stride_m);
    r.Get("footprint_m", &a.footprint_m);
    if (r.Get("shape", &shape) && shape != "box" && shape != "sphere")
        r.Fail(n, r.Key("shape"), "'" + shape + "' is not box or sphere");
    if (shape == "sphere") a.object_shape = sim::ObjectShape::kSphere;
    ReadTexture(r, "texture", salt, &a.texture);
    ReadTexture(r, "legs_texture", salt, &a.legs_texture);
    ReadTexture(r, "skin_texture", salt, &a.skin_texture);
    sim::GroupSpec group;
    if (const YAML::Node g = r.Take("group")) {
        MapReader gr(g, r.Key("group"), file);
        gr.Get("count", &group.count), gr.Get("spacing_m", &group.spacing_m);
        gr.Finish(), gr.Check(sim::Validate(group));
        if (group.count != 1 && a.pushed_by.agent >= 0)
            gr.Fail(g, r.Key("group"), "a pushed object cannot be a group");
    }
    r.Finish();
    r.Check(sim::Validate(a));
    for (const sim::Agent& m : sim::GroupMembers(a, group)) agents->push_back(m);
}

/// `agents`; then each pushed object's person, an index after groups are expanded, is checked.
void ReadAgents(MapReader& r, std::vector<sim::Agent>* agents) {
    std::vector<std::pair<YAML::Node, std::string>> sources;  // per agent: its element, key
    std::uint32_t salt = 0;
    ForEach(r, "agents", [&](const YAML::Node& n, const std::string& path) {
        ReadAgent(n, path, r.file(), salt += 10, agents);
        sources.resize(agents->size(), {n, path});
    });
    for (size_t i = 0; i < agents->size(); ++i) {
        const auto& [node, key] = sources[i];
        const std::string message = sim::ValidatePusher(*agents, i);
        if (!message.empty()) r.Fail(node["pushed_by"], key, message);
    }
}

void ReadTop(MapReader& r, Scenario* s) {
    r.Get("name", &s->name), r.Get("description", &s->description), r.Get("seed", &s->seed);
    r.Get("duration_s", &s->scene.duration_s);
    ReadRig(r, &s->scene.rig);
    ReadCamera(r, &s->scene.camera);
    ReadRender(r, &s->render);
    ReadWriter(r, &s->writer);
    ReadDetector(r, &s->writer.detector);
    ReadTexture(r, "floor_texture", 0, &s->scene.floor_texture);
    r.Get("lights", &s->scene.lights);
    ForEach(r, "exposure", [&](const YAML::Node& n, const std::string& path) {
        MapReader er(n, path, r.file());
        sim::ExposureStep e;
        er.Get("time_s", &e.time_s), er.Get("factor", &e.factor);
        er.Finish();
        er.Check(std::isfinite(e.factor) && e.factor > 0.0 ? "" : "factor must be positive");
        s->scene.exposure.push_back(e);
    });
    std::uint32_t salt = 1000;
    ForEach(r, "world", [&](const YAML::Node& n, const std::string& path) {
        ReadWorldItem(n, path, r.file(), salt += 16, &s->scene.boxes);
    });
    ReadAgents(r, &s->scene.agents);
}

/// The scenario of a parsed YAML file, checked.
Scenario ScenarioFromYaml(const YAML::Node& root, const std::string& source) {
    Scenario s;
    s.name = std::filesystem::path(source).stem().string();
    if (!root || root.IsNull()) throw InputError(source + ": empty scenario file");
    MapReader r(root, "", source);
    ReadTop(r, &s);
    r.Finish();
    r.Check(sim::Validate(s.scene));
    r.Check(sim::Validate(s.render));
    r.Check(Validate(s.writer));
    return s;
}

}  // namespace

Scenario ParseScenario(const std::string& text, const std::string& source) {
    return ScenarioFromYaml(ParseYaml(text, source), source);
}

Scenario LoadScenario(const std::string& path) {
    return ScenarioFromYaml(LoadYamlFile(path), path);
}

}  // namespace dynobs
