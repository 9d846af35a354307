#pragma once
/// What an input error says, for tests that check the message names the file and field.
#include <string>

#include "dynobs/io/errors.hpp"

namespace dynobs::test {

/// The what() of the InputError that f() throws; "(no InputError)" when it throws none.
template <typename F>
std::string InputErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

}  // namespace dynobs::test
