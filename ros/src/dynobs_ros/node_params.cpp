#include "dynobs_ros/node_params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <algorithm>
#include <cctype>
#include <variant>

#include "dynobs/config/config_yaml.hpp"
#include "dynobs/io/errors.hpp"

namespace dynobs::ros1 {
namespace {

using OptionField = std::variant<std::string NodeOptions::*, double NodeOptions::*,
                                 bool NodeOptions::*, int NodeOptions::*>;
struct Option {
    const char* name;
    OptionField field;
};

const std::vector<Option>& Options() {
    static const std::vector<Option> options{
        {"world_frame", &NodeOptions::world_frame},
        {"odometry_frame", &NodeOptions::odometry_frame},
        {"tf_timeout_s", &NodeOptions::tf_timeout_s},
        {"rectify", &NodeOptions::rectify},
        {"compressed", &NodeOptions::compressed},
        {"approximate_sync", &NodeOptions::approximate_sync},
        {"max_stereo_dt_s", &NodeOptions::max_stereo_dt_s},
        {"queue_size", &NodeOptions::queue_size},
        {"use_people_topic", &NodeOptions::use_people_topic},
        {"trail_s", &NodeOptions::trail_s},
    };
    return options;
}

const char* TypeOf(const XmlRpc::XmlRpcValue& v) {
    switch (v.getType()) {
        case XmlRpc::XmlRpcValue::TypeBoolean: return "a bool";
        case XmlRpc::XmlRpcValue::TypeInt: return "an int";
        case XmlRpc::XmlRpcValue::TypeDouble: return "a double";
        case XmlRpc::XmlRpcValue::TypeString: return "a string";
        case XmlRpc::XmlRpcValue::TypeArray: return "a list";
        case XmlRpc::XmlRpcValue::TypeStruct: return "a namespace of parameters";
        default: return "a value of another type";
    }
}

void SetOption(NodeOptions& options, const Option& option, XmlRpc::XmlRpcValue& v,
               const std::string& where) {
    const auto fail = [&](const char* expected) {
        throw InputError(where + ": ~" + option.name + ": expects " + expected + ", got " +
                         TypeOf(v));
    };
    std::visit(
        [&](auto member) {
            using T = std::remove_reference_t<decltype(options.*member)>;
            if constexpr (std::is_same_v<T, std::string>) {
                if (v.getType() != XmlRpc::XmlRpcValue::TypeString) fail("a string");
                options.*member = static_cast<std::string&>(v);
            } else if constexpr (std::is_same_v<T, bool>) {
                if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) fail("a bool");
                options.*member = static_cast<bool>(v);
            } else if constexpr (std::is_same_v<T, int>) {
                if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) fail("an int");
                options.*member = static_cast<int>(v);
            } else {
                if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
                    options.*member = static_cast<int>(v);
                else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
                    options.*member = static_cast<double>(v);
                else
                    fail("a number");
            }
        },
        option.field);
}

/// The parameters of a config namespace as YAML, for the config loader to check.
void Emit(YAML::Emitter& out, XmlRpc::XmlRpcValue& v, const std::string& path,
          const std::string& where) {
    switch (v.getType()) {
        case XmlRpc::XmlRpcValue::TypeBoolean: out << static_cast<bool>(v); break;
        case XmlRpc::XmlRpcValue::TypeInt: out << static_cast<int>(v); break;
        case XmlRpc::XmlRpcValue::TypeDouble: {
            const double d = static_cast<double>(v);
            if (!std::isfinite(d))
                throw InputError(where + ": ~" + path + ": must be finite, got " +
                                 std::to_string(d));
            out << d;
            break;
        }
        case XmlRpc::XmlRpcValue::TypeString:
            out << YAML::DoubleQuoted << static_cast<std::string&>(v);
            break;
        case XmlRpc::XmlRpcValue::TypeStruct:
            out << YAML::BeginMap;
            for (auto& [name, child] : v) {
                out << YAML::Key << name << YAML::Value;
                Emit(out, child, path.empty() ? name : path + "/" + name, where);
            }
            out << YAML::EndMap;
            break;
        default:
            throw InputError(where + ": ~" + path + ": " + TypeOf(v) +
                             " is not a config value");
    }
}

}  // namespace

std::string Validate(const NodeOptions& o) {
    if (!(o.tf_timeout_s >= 0.0 && o.tf_timeout_s <= 10.0))
        return "~tf_timeout_s: must be in [0, 10] s";
    if (!(o.max_stereo_dt_s >= 0.0 && o.max_stereo_dt_s <= 1.0))
        return "~max_stereo_dt_s: must be in [0, 1] s";
    if (o.queue_size < 1 || o.queue_size > 100) return "~queue_size: must be in [1, 100]";
    if (!(o.trail_s > 0.0 && o.trail_s <= 600.0)) return "~trail_s: must be in (0, 600] s";
    if (o.world_frame.empty() && o.odometry_frame.empty())
        return "~odometry_frame: must name a frame when ~world_frame is empty";
    return {};
}

NodeParams ParamsFromTree(const XmlRpc::XmlRpcValue& tree_in, const std::string& node_name) {
    const std::string where = "ROS parameters of " + node_name;
    NodeParams params;
    XmlRpc::XmlRpcValue tree = tree_in;  // XmlRpcValue's accessors are not const
    YAML::Emitter yaml;
    yaml.SetDoublePrecision(17);
    yaml << YAML::BeginMap;
    bool rolling_given = false;
    if (tree.valid() && tree.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
        for (auto& [key, value] : tree) {
            const std::string& name = key;  // a lambda may not capture a structured binding (C++17)
            const auto option = std::find_if(Options().begin(), Options().end(),
                                             [&](const Option& o) { return name == o.name; });
            if (option != Options().end()) {
                SetOption(params.options, *option, value, where);
                continue;
            }
            if (name == "cost_grid" && value.getType() == XmlRpc::XmlRpcValue::TypeStruct &&
                value.hasMember("rolling"))
                rolling_given = true;
            yaml << YAML::Key << name << YAML::Value;
            Emit(yaml, value, name, where);
        }
    }
    yaml << YAML::EndMap;
    if (const std::string error = Validate(params.options); !error.empty())
        throw InputError(where + ": " + error);
    try {
        // An empty map emits "{}", which the loader reads as no keys.
        params.config = LoadConfigFromString(yaml.c_str(), where);
    } catch (const InputError& e) {
        // The loader names the line of the YAML made here, which the user never saw.
        std::string message = e.what();
        const size_t digits = where.size() + 1;
        size_t end = digits;
        while (message.rfind(where + ":", 0) == 0 && end < message.size() &&
               std::isdigit(static_cast<unsigned char>(message[end])))
            ++end;
        if (end > digits && end < message.size() && message[end] == ':')
            message.erase(where.size(), end - where.size());
        throw InputError(message);
    }
    if (!rolling_given) params.config.cost_grid.rolling = "on";  // a robot leaves any fixed grid
    return params;
}

}  // namespace dynobs::ros1
