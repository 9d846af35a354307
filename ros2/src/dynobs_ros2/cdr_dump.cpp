#include "dynobs_ros2/cdr_dump.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "dynobs/io/number_text.hpp"
#include "dynobs_ros2/cdr.hpp"
#include "dynobs_ros2/ros2_schemas.hpp"

namespace dynobs::ros2 {
namespace {

constexpr int kMaxDepth = 32;

/// One field line of a .msg definition: `type name`, `type[N] name` or `type[] name`.
struct FieldSpec {
    std::string type;  ///< a primitive, "string", or a message as "pkg/Name"
    std::string name;
    enum class Kind { kSingle, kFixedArray, kSequence } kind{Kind::kSingle};
    std::size_t length{0};  ///< of a fixed array
};

bool IsPrimitive(const std::string& type) {
    static const char* const kNames[] = {"bool",   "byte",    "char",    "int8",   "uint8",
                                         "int16",  "uint16",  "int32",   "uint32", "int64",
                                         "uint64", "float32", "float64", "string"};
    for (const char* name : kNames) {
        if (type == name) return true;
    }
    return type.rfind("string<=", 0) == 0;
}

std::vector<FieldSpec> ParseFields(const std::string& definition, const std::string& package) {
    std::vector<FieldSpec> fields;
    std::istringstream lines(definition);
    for (std::string line; std::getline(lines, line);) {
        line = line.substr(0, line.find('#'));
        std::istringstream tokens(line);
        FieldSpec field;
        if (!(tokens >> field.type >> field.name) || line.find('=') != std::string::npos) continue;
        const std::size_t bracket = field.type.find('[');
        if (bracket != std::string::npos) {
            const std::string bound =
                field.type.substr(bracket + 1, field.type.size() - bracket - 2);
            field.kind = bound.empty() || bound[0] == '<' ? FieldSpec::Kind::kSequence
                                                          : FieldSpec::Kind::kFixedArray;
            if (field.kind == FieldSpec::Kind::kFixedArray) field.length = std::stoul(bound);
            field.type = field.type.substr(0, bracket);
        }
        if (!IsPrimitive(field.type) && field.type.find('/') == std::string::npos) {
            field.type = package + "/" + field.type;
        }
        fields.push_back(field);
    }
    return fields;
}

template <typename T>
void AppendNumber(CdrReader& reader, const char* field, std::string& out) {
    T value{};
    reader.Get(field, value);
    if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(value)) {
            out += "null";
            return;
        }
        char text[32];
        std::snprintf(text, sizeof(text), "%.*g", sizeof(T) == 4 ? 9 : 17,
                      static_cast<double>(value));
        out += text;
    } else {
        out += std::to_string(value);
    }
}

/// Bytes of one element for the count check of a sequence (0: a message or a string).
std::size_t ElementBytes(const std::string& type) {
    if (type == "float64" || type == "int64" || type == "uint64") return 8;
    if (type == "float32" || type == "int32" || type == "uint32") return 4;
    if (type == "int16" || type == "uint16") return 2;
    if (type == "string" || type.rfind("string<=", 0) == 0 || !IsPrimitive(type)) return 0;
    return 1;
}

void AppendMessage(CdrReader& reader, const std::string& type, int depth, std::string& out);

void AppendValue(CdrReader& reader, const FieldSpec& field, int depth, std::string& out) {
    const std::string& t = field.type;
    const char* name = field.name.c_str();
    if (t == "bool") {
        bool value = false;
        reader.Get(name, value);
        out += value ? "true" : "false";
    } else if (t == "string" || t.rfind("string<=", 0) == 0) {
        std::string value;
        reader.Get(name, value);
        out += JsonString(value);
    } else if (t == "int8") {
        AppendNumber<std::int8_t>(reader, name, out);
    } else if (t == "uint8" || t == "byte" || t == "char") {
        AppendNumber<std::uint8_t>(reader, name, out);
    } else if (t == "int16") {
        AppendNumber<std::int16_t>(reader, name, out);
    } else if (t == "uint16") {
        AppendNumber<std::uint16_t>(reader, name, out);
    } else if (t == "int32") {
        AppendNumber<std::int32_t>(reader, name, out);
    } else if (t == "uint32") {
        AppendNumber<std::uint32_t>(reader, name, out);
    } else if (t == "int64") {
        AppendNumber<std::int64_t>(reader, name, out);
    } else if (t == "uint64") {
        AppendNumber<std::uint64_t>(reader, name, out);
    } else if (t == "float32") {
        AppendNumber<float>(reader, name, out);
    } else if (t == "float64") {
        AppendNumber<double>(reader, name, out);
    } else {
        AppendMessage(reader, t, depth + 1, out);
    }
}

void AppendField(CdrReader& reader, const FieldSpec& field, int depth, std::string& out) {
    out += JsonString(field.name);
    out += ':';
    if (field.kind == FieldSpec::Kind::kSingle) {
        if (!IsPrimitive(field.type)) reader.Enter(field.name.c_str());
        AppendValue(reader, field, depth, out);
        if (!IsPrimitive(field.type)) reader.Leave();
        return;
    }
    const std::size_t count = field.kind == FieldSpec::Kind::kFixedArray
                                  ? field.length
                                  : reader.GetLength(field.name.c_str(), ElementBytes(field.type));
    out += '[';
    const bool nested = !IsPrimitive(field.type);
    for (std::size_t i = 0; i < count; ++i) {
        if (i > 0) out += ',';
        if (nested) reader.Enter(field.name.c_str(), static_cast<std::int64_t>(i));
        AppendValue(reader, field, depth, out);
        if (nested) reader.Leave();
    }
    out += ']';
}

void AppendMessage(CdrReader& reader, const std::string& type, int depth, std::string& out) {
    const std::string* definition = FindMessageDefinition(type);
    if (definition == nullptr) reader.Fail(nullptr, "no definition of type '" + type + "'");
    if (depth > kMaxDepth) reader.Fail(nullptr, "types nested deeper than 32");
    out += '{';
    bool first = true;
    for (const FieldSpec& field : ParseFields(*definition, type.substr(0, type.find('/')))) {
        if (!first) out += ',';
        first = false;
        AppendField(reader, field, depth, out);
    }
    out += '}';
}

}  // namespace

CdrDump DumpCdr(std::string_view type_name, const std::uint8_t* data, std::size_t size) {
    CdrReader reader(data, size, std::string(type_name));
    CdrDump dump;
    AppendMessage(reader, ShortTypeName(type_name), 0, dump.json);
    dump.bytes_read = reader.offset();
    return dump;
}

}  // namespace dynobs::ros2
