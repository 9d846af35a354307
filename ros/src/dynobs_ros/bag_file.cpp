#include "dynobs_ros/bag_file.hpp"

#include <rosbag/view.h>

#include <boost/make_shared.hpp>
#include <filesystem>

#include "dynobs/io/errors.hpp"
#include "dynobs/io/writers.hpp"
#include "dynobs_ros/bag_check.hpp"

namespace dynobs::ros1 {

namespace fs = std::filesystem;

bool IsDynobsBag(const std::string& path) {
    try {
        CheckBagStructure(path);  // what librosbag does not check
        rosbag::Bag bag(path, rosbag::bagmode::Read);
        rosbag::View view(bag);
        const std::vector<const rosbag::ConnectionInfo*> connections = view.getConnections();
        return !connections.empty() &&
               std::all_of(connections.begin(), connections.end(), [](const auto* c) {
                   if (!c->header) return false;
                   const auto caller = c->header->find("callerid");
                   return caller != c->header->end() && caller->second == kBagWriterCallerId;
               });
    } catch (const std::exception&) {
        return false;  // not a bag, or not a readable one: not ours
    }
}

BagFile::BagFile(const std::string& path, bool replace, bool compress) : path_(path) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (fs::exists(status)) {
        if (fs::is_directory(status))
            throw InputError(path + ": is a folder; the output is a bag file: choose another name");
        if (!IsDynobsBag(path))
            throw InputError(path +
                             ": exists and is not a bag that dynobs wrote; dynobs never "
                             "overwrites or moves a file it did not write: choose another "
                             "name");
        if (!replace)
            throw InputError(path +
                             ": exists (a bag that dynobs wrote); pass --force to replace it");
    }
    partial_ = PartialPath(path);  // as every file dynobs writes; a killed run's is replaced
    WritingBag(partial_, [&] {
        bag_.open(partial_, rosbag::bagmode::Write);
        bag_.setCompression(compress ? rosbag::compression::LZ4
                                     : rosbag::compression::Uncompressed);
    });
}

BagFile::~BagFile() {
    if (closed_) return;
    try {
        bag_.close();
    } catch (const std::exception&) {  // the file goes anyway
    }
    std::error_code ec;
    fs::remove(partial_, ec);
}

void BagFile::Close() {
    WritingBag(partial_, [&] { bag_.close(); });
    closed_ = true;  // complete: kept from here on, whatever happens to the rename
    std::error_code ec;
    // What appeared under the final name while the bag was written is checked again.
    if (fs::exists(fs::symlink_status(path_, ec)) && !IsDynobsBag(path_))
        throw InputError(path_ +
                         ": appeared while the bag was written and is not a bag that "
                         "dynobs wrote; the bag is complete as " +
                         partial_);
    fs::rename(partial_, path_, ec);
    if (ec)
        throw InputError(partial_ + ": cannot rename to " + path_ + " (" + ec.message() +
                         "); the bag is complete under this name");
}

boost::shared_ptr<ros::M_string> BagFile::MakeHeader(const std::string& topic, const char* type,
                                                     const char* md5, const char* definition) {
    auto header = boost::make_shared<ros::M_string>();
    (*header)["callerid"] = kBagWriterCallerId;
    (*header)["topic"] = topic;
    (*header)["type"] = type;
    (*header)["md5sum"] = md5;
    (*header)["message_definition"] = definition;
    (*header)["latching"] = topic == "/tf_static" ? "1" : "0";
    return header;
}

}  // namespace dynobs::ros1
