#include "bag_context.h"

#include <QDateTime>
#include <atomic>
#include <exception>
#include <memory>
#include <vector>

#include "apfm/bag/ros_messages.h"
#include "apfm/bag/run_reader.h"
#include "apfm/bag/storage.h"
#include "apfm/bag/topic_choice.h"

namespace apfm::plotter {

std::optional<BagContext> readBagContext(const std::string& path) {
  try {
    const std::optional<apfm::bag::BagInfo> info = apfm::bag::inspectBag(path);
    if (!info) return std::nullopt;
    const apfm::bag::ChosenTopics chosen = apfm::bag::chooseTopics(*info, {}, path);
    BagContext out;
    out.scan_topic = info->topics[chosen.scan].name;
    out.scan_type = info->topics[chosen.scan].type;
    if (chosen.odom) {
      out.odom_topic = info->topics[*chosen.odom].name;
      out.odom_type = info->topics[*chosen.odom].type;
    }
    // The first scan's frame: reading stops there (cancelled), the rest is never decompressed.
    std::unique_ptr<apfm::bag::MessageSource> bag = apfm::bag::openBag(path);
    std::vector<bool> wanted(bag->info().topics.size(), false);
    for (std::size_t t = 0; t < wanted.size(); ++t) {
      wanted[t] = bag->info().topics[t].name == out.scan_topic;
    }
    std::atomic<bool> stop{false};
    try {
      bag->readMessages(
          wanted,
          [&](const apfm::bag::BagMessage& message) {
            if (stop) return;
            try {
              out.scan_frame_id = apfm::bag::decodeLaserScan(message.data).frame_id;
              stop = true;
            } catch (const apfm::bag::CdrError&) {
              // A damaged scan: the next one may tell.
            }
          },
          {}, &stop);
    } catch (const std::exception&) {
      // "cancelled" once the frame is known; damage leaves it unknown.
    }
    return out;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

QString isoUtc(std::int64_t ns_since_epoch) {
  const std::int64_t ms =
      ns_since_epoch >= 0 ? ns_since_epoch / 1'000'000 : -((-ns_since_epoch + 999'999) / 1'000'000);
  // Qt::UTC rather than a UTC QTimeZone: ISO 8601 then ends in "Z", not "+00:00".
  return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toString(Qt::ISODateWithMs);
}

}  // namespace apfm::plotter
