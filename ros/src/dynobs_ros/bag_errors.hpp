#pragma once
/// What librosbag and the message deserialisation throw, as the InputError of the project's
/// error policy (io/errors.hpp): the CLI prints it and exits 1, a corrupt bag never crashes it.
#include <rosbag/exceptions.h>

#include <exception>
#include <string>

#include "dynobs/io/errors.hpp"

namespace dynobs::ros1 {

/// f(), with every exception but InputError turned into InputError "where: ...".
template <typename F>
auto ReadingBag(const std::string& where, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const InputError&) {
        throw;
    } catch (const rosbag::BagUnindexedException&) {
        throw InputError(where +
                         ": the bag has no index (a recording that did not end cleanly?); "
                         "`rosbag reindex` repairs it");
    } catch (const std::exception& e) {
        throw InputError(where + ": cannot be read (a truncated or corrupt bag?): " + e.what());
    }
}

/// f(), with what librosbag throws while writing turned into InputError "where: cannot be
/// written: ..." (a full disk, a folder that is not writable).
template <typename F>
auto WritingBag(const std::string& where, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(where + ": cannot be written: " + e.what());
    }
}

}  // namespace dynobs::ros1
