#include "dynobs/io/ply_reader.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/input_limits.hpp"

namespace dynobs {
namespace {

/// Byte sizes of the PLY scalar types (both the old and the sized names).
const std::map<std::string, int>& ScalarSizes() {
    static const std::map<std::string, int> sizes{
        {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
        {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
        {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
    return sizes;
}

struct Property {
    std::string name, type;
    int offset{0};  ///< byte offset in a binary vertex
};

struct PlyHeader {
    bool binary{false};
    size_t num_vertices{0};
    std::vector<Property> properties;  ///< of the vertex element
    int vertex_bytes{0};
    int header_lines{0};
};

/// Parses the header up to and including `end_header`.
PlyHeader ReadHeader(std::istream& in, const std::string& path) {
    PlyHeader h;
    std::string line, element;
    bool format_seen = false;
    for (int number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string where = path + ":" + std::to_string(number);
        std::istringstream words(line);
        std::string key;
        words >> key;
        if (number == 1 && key != "ply") throw InputError(where + ": not a PLY file (no 'ply')");
        if (key == "format") {
            std::string format;
            words >> format;
            if (format != "binary_little_endian" && format != "ascii")
                throw InputError(where + ": unsupported PLY format '" + format +
                                 "' (binary_little_endian or ascii)");
            h.binary = format == "binary_little_endian";
            format_seen = true;
        } else if (key == "element") {
            size_t count = 0;
            words >> element >> count;
            if (element == "vertex") h.num_vertices = count;
            if (element != "vertex" && h.properties.empty() && h.num_vertices == 0)
                throw InputError(where + ": element '" + element + "' before 'vertex'");
        } else if (key == "property" && element == "vertex") {
            Property p;
            words >> p.type >> p.name;
            if (!ScalarSizes().count(p.type))
                throw InputError(where + ": unsupported vertex property type '" + p.type + "'");
            p.offset = h.vertex_bytes;
            h.vertex_bytes += ScalarSizes().at(p.type);
            h.properties.push_back(p);
        } else if (key == "end_header") {
            if (!format_seen) throw InputError(where + ": no 'format' line in the header");
            h.header_lines = number;
            return h;
        }
    }
    throw InputError(path + ": no 'end_header' line");
}

/// A binary little-endian scalar of `type` at `bytes` as a double (host assumed little-endian,
/// as WritePly's readers on x86/ARM).
double ScalarAt(const char* bytes, const std::string& type) {
    const int size = ScalarSizes().at(type);
    const bool is_float = type.find("float") == 0 || type == "double";
    const bool is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" ||
                           type == "int" || type == "int32";
    if (is_float && size == 4)
        return [&] {
            float v;
            std::memcpy(&v, bytes, 4);
            return v;
        }();
    if (is_float)
        return [&] {
            double v;
            std::memcpy(&v, bytes, 8);
            return v;
        }();
    std::uint64_t u = 0;
    for (int i = 0; i < size; ++i)
        u |= std::uint64_t{static_cast<unsigned char>(bytes[i])} << (8 * i);
    if (is_signed && (u >> (8 * size - 1)) & 1u)
        return static_cast<double>(u) - std::ldexp(1.0, 8 * size);
    return static_cast<double>(u);
}

int IndexOf(const PlyHeader& h, const std::string& name) {
    for (size_t i = 0; i < h.properties.size(); ++i)
        if (h.properties[i].name == name) return static_cast<int>(i);
    return -1;
}

/// Where the properties that ReadPly keeps are among the vertex properties (-1: absent).
struct VertexLayout {
    int xyz[3]{-1, -1, -1};
    int rgb[3]{-1, -1, -1};
    int object_class{-1};
    bool colours() const { return rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0; }
};

/// A property value as a uchar; InputError naming `what` when it is outside 0..255.
std::uint8_t Uchar(double value, const std::string& where, const char* what) {
    if (!(value >= 0.0 && value <= 255.0))
        throw InputError(where + ": " + what + " out of 0..255");
    return static_cast<std::uint8_t>(value);
}

/// One vertex from its property values into the cloud.
void AddVertex(const std::vector<double>& v, const VertexLayout& layout, const std::string& where,
               PlyCloud& cloud) {
    Eigen::Vector3f p;
    for (int k = 0; k < 3; ++k) p[k] = static_cast<float>(v[static_cast<size_t>(layout.xyz[k])]);
    if (!p.allFinite()) throw InputError(where + ": vertex with a non-finite coordinate");
    cloud.points.push_back(p);
    if (layout.object_class >= 0)
        cloud.classes.push_back(Uchar(v[static_cast<size_t>(layout.object_class)], where, "class"));
    if (!layout.colours()) return;
    std::array<std::uint8_t, 3> c{};
    for (int k = 0; k < 3; ++k)
        c[static_cast<size_t>(k)] = Uchar(v[static_cast<size_t>(layout.rgb[k])], where, "colour");
    cloud.colours.push_back(c);
}

}  // namespace

PlyCloud ReadPly(std::istream& in, const std::string& path) {
    const PlyHeader h = ReadHeader(in, path);
    VertexLayout layout;
    for (int k = 0; k < 3; ++k) {
        layout.xyz[k] = IndexOf(h, std::string(1, "xyz"[k]));
        layout.rgb[k] = IndexOf(h, k == 0 ? "red" : k == 1 ? "green" : "blue");
        if (layout.xyz[k] < 0)
            throw InputError(path + ": the vertex element has no property '" +
                             std::string(1, "xyz"[k]) + "'");
    }
    layout.object_class = IndexOf(h, "class");
    PlyCloud cloud;
    std::vector<double> values(h.properties.size());
    std::vector<char> bytes(static_cast<size_t>(h.vertex_bytes));
    std::string line;
    for (size_t n = 0; n < h.num_vertices; ++n) {
        std::string where = path + ": vertex " + std::to_string(n);
        if (h.binary) {
            if (!in.read(bytes.data(), h.vertex_bytes))
                throw InputError(where + ": truncated (header says " +
                                 std::to_string(h.num_vertices) + " vertices)");
            for (size_t i = 0; i < values.size(); ++i)
                values[i] = ScalarAt(bytes.data() + h.properties[i].offset, h.properties[i].type);
        } else {
            where = path + ":" + std::to_string(h.header_lines + 1 + static_cast<int>(n));
            if (!std::getline(in, line))
                throw InputError(where + ": truncated (header says " +
                                 std::to_string(h.num_vertices) + " vertices)");
            std::istringstream words(line);
            for (double& v : values)
                if (!(words >> v))
                    throw InputError(where + ": expected " + std::to_string(values.size()) +
                                     " numbers");
        }
        AddVertex(values, layout, where, cloud);
    }
    return cloud;
}

PlyCloud ReadPly(const std::string& path) {
    return ReadCappedFile(
        path, kMaxTableBytes,
        [](std::istream& in, const std::string& name) { return ReadPly(in, name); },
        std::ios::binary);
}

}  // namespace dynobs
