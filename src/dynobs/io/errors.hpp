#pragma once
/// The one exception type of the io library. Everything that reads files (calibration, poses,
/// datasets, config) throws it for bad *input*; the CLI catches it, prints what() and exits
/// non-zero. The message always starts with the file (and line or field) it is about, e.g.
/// "data/calib.yaml: field 'fx': must be a positive, finite number of pixels, got -3".
#include <stdexcept>
#include <string>

namespace dynobs {

/// Bad or missing input data; what() names the file and the field or line.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace dynobs
