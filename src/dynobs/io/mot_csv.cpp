#include "dynobs/io/mot_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <utility>

#include "dynobs/io/csv.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/number_text.hpp"

namespace dynobs {
namespace {

using Fields = std::vector<std::string>;


std::string Join(const Fields& fields) {
    std::string line;
    for (size_t i = 0; i < fields.size(); ++i) line += (i > 0 ? "," : "") + fields[i];
    return line;
}



/// Calls row(fields, "name:line") for each non-blank line, with a UTF-8 BOM removed.
template <typename Row>
void ForEachRow(std::istream& in, const std::string& name, Row row) {
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        row(SplitFields(line), name + ":" + std::to_string(number));
    }
    if (in.bad()) throw InputError(name + ": read error");
}

/// Throws InputError when (frame, id) was already seen, naming both lines.
class UniqueIds {
public:
    void Check(int frame, int id, const std::string& where) {
        const auto [it, added] = lines_.emplace(std::make_pair(frame, id), where);
        if (!added)
            throw InputError(where + ": id " + std::to_string(id) + " appears twice in frame " +
                             std::to_string(frame) + " (first at " + it->second + ")");
    }

private:
    std::map<std::pair<int, int>, std::string> lines_;
};

/// `rows` unless empty; InputError "path: no ground-truth rows ..." when it is.
template <typename Row>
std::vector<Row> RequireRows(std::vector<Row> rows, const std::string& path) {
    if (rows.empty())
        throw InputError(path + ": no ground-truth rows (the file is empty or holds only the " +
                         "header): there is nothing to score against");
    return rows;
}

/// One output value: its JSON key, its table label, and its value (nullopt = undefined).
struct Output {
    const char* key;
    const char* label;
    std::optional<double> value;
    bool is_count;
};

/// The outputs in the documented order (docs/evaluation.md), shared by the JSON and the table.
std::vector<Output> Outputs(const ClearMotResult& r) {
    return {{"mota", "MOTA", r.mota, false},
            {"motp", "MOTP", r.motp, false},
            {"num_frames", "frames", r.num_frames, true},
            {"num_objects", "objects", r.num_objects, true},
            {"num_gt", "ground-truth positions", r.num_gt, true},
            {"num_matches", "matches", r.num_matches, true},
            {"num_misses", "misses", r.num_misses, true},
            {"num_false_positives", "false positives", r.num_false_positives, true},
            {"num_switches", "identity switches", r.num_switches, true},
            {"fn_rate", "miss rate", r.fn_rate, false},
            {"fp_rate", "false-positive rate", r.fp_rate, false},
            {"mismatch_rate", "mismatch rate", r.mismatch_rate, false},
            {"mostly_tracked", "mostly tracked", r.mostly_tracked, true},
            {"partially_tracked", "partially tracked", r.partially_tracked, true},
            {"mostly_lost", "mostly lost", r.mostly_lost, true},
            {"num_fragmentations", "fragmentations", r.num_fragmentations, true}};
}

}  // namespace

std::vector<MotPoint> ReadMotPoints(std::istream& in, const std::string& name) {
    std::vector<MotPoint> points;
    bool header_seen = false;
    UniqueIds ids;
    ForEachRow(in, name, [&](const Fields& f, const std::string& where) {
        if (!header_seen) {
            if (f != Fields{"frame", "id", "x", "y"})
                throw InputError(where + ": expected the header 'frame,id,x,y', got '" +
                                 Excerpt(Join(f)) + "'");
            header_seen = true;
            return;
        }
        if (f.size() != 4)
            throw InputError(where + ": expected 4 fields (frame,id,x,y), got " +
                             std::to_string(f.size()));
        const MotPoint p{ParseIntField(f[0], where, "frame"), ParseIntField(f[1], where, "id"),
                         ParseNumberField(f[2], where, "x"), ParseNumberField(f[3], where, "y")};
        ids.Check(p.frame, p.id, where);
        points.push_back(p);
    });
    return points;
}

std::vector<MotPoint> LoadMotPoints(const std::string& path) {
    return ReadCappedFile(path, kMaxTableBytes, ReadMotPoints);
}

std::vector<MotBox> ReadMotBoxes(std::istream& in, const std::string& name) {
    std::vector<MotBox> boxes;
    UniqueIds ids;
    ForEachRow(in, name, [&](const Fields& f, const std::string& where) {
        if (boxes.empty() && !f.empty() && f[0] == "frame") return;  // a header line
        if (f.size() < 6)
            throw InputError(where + ": expected at least 6 fields (frame,id,x,y,w,h,...), got " +
                             std::to_string(f.size()));
        const MotBox b{ParseIntField(f[0], where, "frame"), ParseIntField(f[1], where, "id"),
                       ParseNumberField(f[2], where, "x"),  ParseNumberField(f[3], where, "y"),
                       ParseNumberField(f[4], where, "w"),  ParseNumberField(f[5], where, "h")};
        if (!(b.w > 0.0 && b.h > 0.0))
            throw InputError(where + ": box width and height must be positive, got " +
                             Excerpt(f[4]) + " x " + Excerpt(f[5]));
        ids.Check(b.frame, b.id, where);
        boxes.push_back(b);
    });
    return boxes;
}

std::vector<MotBox> LoadMotBoxes(const std::string& path) {
    return ReadCappedFile(path, kMaxTableBytes, ReadMotBoxes);
}

std::vector<MotPoint> LoadMotGroundTruthPoints(const std::string& path) {
    return RequireRows(LoadMotPoints(path), path);
}

std::vector<MotBox> LoadMotGroundTruthBoxes(const std::string& path) {
    return RequireRows(LoadMotBoxes(path), path);
}

std::string MotResultJson(const ClearMotResult& result) {
    std::string json = "{";
    for (const Output& o : Outputs(result))
        json += std::string(json.size() > 1 ? ",\n  \"" : "\n  \"") + o.key +
                "\": " + (o.value ? ShortestText(*o.value) : "null");
    return json + "\n}\n";
}

std::string MotResultTable(const ClearMotResult& result, const std::string& motp_unit) {
    std::string table;
    for (const Output& o : Outputs(result)) {
        char line[64];
        std::snprintf(line, sizeof(line), o.is_count ? "%-23s %.0f" : "%-23s %.4f", o.label,
                      o.value.value_or(0.0));
        table += o.value ? std::string(line) : std::string(line, 24) + "n/a";
        table += (o.value && std::string(o.key) == "motp" ? " " + motp_unit : "") + "\n";
    }
    return table;
}

}  // namespace dynobs
