#pragma once
/// A bag that dynobs writes (`dynobs sim --bag`, `dynobs run --out-bag`). The output policy of
/// io/output_folder.hpp for one file: dynobs replaces only a bag it wrote itself, and only when
/// told to (--force); any other file is refused, never overwritten or moved. The bag is written
/// under a temporary name beside it and renamed when complete, so that the final name never
/// holds half a bag.
#include <ros/message_traits.h>
#include <rosbag/bag.h>

#include <algorithm>
#include <map>
#include <string>

#include "dynobs_ros/bag_errors.hpp"

namespace dynobs::ros1 {

/// The callerid in the connection header of every topic dynobs writes: how a later run tells a
/// bag of its own from any other file.
inline constexpr const char* kBagWriterCallerId = "/dynobs_bag_writer";

/// True when `path` is a readable bag and dynobs wrote every connection in it.
bool IsDynobsBag(const std::string& path);

class BagFile {
public:
    /// Claims `path`: a new name, or a bag dynobs wrote (IsDynobsBag) when `replace`; else
    /// InputError naming it. Writes the hidden .NAME.partial beside it, as every file dynobs
    /// writes (io/writers.hpp PartialPath), chunks LZ4-compressed when `compress`.
    BagFile(const std::string& path, bool replace, bool compress);
    /// Without Close (an error stopped the writer): closes and removes the partial file. After
    /// a kill it stays: an unindexed bag that `rosbag reindex` makes readable.
    ~BagFile();
    BagFile(const BagFile&) = delete;
    BagFile& operator=(const BagFile&) = delete;

    /// `msg` on `topic` at record time `stamp` (ros::TIME_MIN for a stamp of 0: a bag holds no
    /// record time 0; the message's header keeps its stamp).
    template <class M>
    void Write(const std::string& topic, const ros::Time& stamp, const M& msg) {
        WritingBag(partial_, [&] {
            bag_.write(topic, std::max(stamp, ros::TIME_MIN), msg, Header<M>(topic));
        });
    }
    /// Closes the bag and renames it to its final name; InputError if either fails.
    void Close();
    const std::string& path() const { return path_; }

private:
    template <class M>
    boost::shared_ptr<ros::M_string> Header(const std::string& topic) {
        boost::shared_ptr<ros::M_string>& header = headers_[topic];
        if (!header)
            header =
                MakeHeader(topic, ros::message_traits::datatype<M>(),
                           ros::message_traits::md5sum<M>(), ros::message_traits::definition<M>());
        return header;
    }
    static boost::shared_ptr<ros::M_string> MakeHeader(const std::string& topic, const char* type,
                                                       const char* md5, const char* definition);

    std::string path_, partial_;
    rosbag::Bag bag_;
    bool closed_{false};
    std::map<std::string, boost::shared_ptr<ros::M_string>> headers_;
};

}  // namespace dynobs::ros1
