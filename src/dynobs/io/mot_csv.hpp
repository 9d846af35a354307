#pragma once
/// The files of `dynobs eval-mot` (docs/evaluation.md): the CSV inputs of the CLEAR MOT
/// evaluator and its two result formats. Readers throw InputError "name:line: ..." for bad rows.
#include <istream>
#include <string>
#include <vector>

#include "dynobs/eval/clear_mot.hpp"

namespace dynobs {

/// Ground-plane positions: the header `frame,id,x,y`, then one row of exactly these four fields
/// per object and frame (integer frame and id, finite x and y in metres). Blank lines are
/// skipped; a stream with no line at all, or only the header, holds no positions. A wrong field
/// count, a non-integer frame or id, a non-numeric or non-finite coordinate, or an id repeated
/// within a frame throws InputError naming `name` and the line.
std::vector<MotPoint> ReadMotPoints(std::istream& in, const std::string& name);

/// ReadMotPoints of a file; InputError when it cannot be opened.
std::vector<MotPoint> LoadMotPoints(const std::string& path);

/// MOTChallenge boxes: rows `frame,id,x,y,w,h,...` (x, y = top-left corner, w, h > 0, pixels);
/// the columns after h (conf, world x/y/z, class, ...) are ignored. An optional first line whose
/// first field is `frame` is a header. Errors as for ReadMotPoints.
std::vector<MotBox> ReadMotBoxes(std::istream& in, const std::string& name);

/// ReadMotBoxes of a file; InputError when it cannot be opened.
std::vector<MotBox> LoadMotBoxes(const std::string& path);

/// Ground truth of `dynobs eval-mot`: LoadMotPoints / LoadMotBoxes, but a file without a single
/// row (empty, or the header only) is an InputError naming it: nothing to score against is a
/// mistake, not "MOTA n/a".
std::vector<MotPoint> LoadMotGroundTruthPoints(const std::string& path);
std::vector<MotBox> LoadMotGroundTruthBoxes(const std::string& path);

/// The result as one JSON object with exactly the documented keys, in the documented order;
/// undefined ratios are null, numbers have round-trip precision.
std::string MotResultJson(const ClearMotResult& result);

/// The result as a readable two-column table ("n/a" for undefined ratios); `motp_unit` follows
/// the MOTP value ("m" on the ground plane, "(1 - IoU)" for boxes).
std::string MotResultTable(const ClearMotResult& result, const std::string& motp_unit);

}  // namespace dynobs
