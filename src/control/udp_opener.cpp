#include "control/udp_opener.h"

#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

namespace divertrack {

struct UdpOpener::Pending {
  std::mutex mutex;
  bool done = false;
  UdpSender sender;
};

UdpOpener::UdpOpener()
    : UdpOpener([](const std::string &host, int port) {
        UdpSender sender;
        sender.Open(host, port);
        return sender;
      }) {}

UdpOpener::UdpOpener(OpenFunction open) : open_(std::move(open)) {}

UdpOpener::~UdpOpener() {
  Abandon();
}

bool UdpOpener::Start(const std::string &host, int port) {
  if (pending_)
    return true;
  auto pending = std::make_shared<Pending>();
  try {
    // The thread owns copies of everything it uses: the function, the host, its result.
    std::thread([pending, open = open_, host, port] {
      UdpSender sender = open(host, port);
      std::lock_guard<std::mutex> lock(pending->mutex);
      pending->sender = std::move(sender);
      pending->done = true;
    }).detach();
  } catch (const std::system_error &) {
    return false;
  }
  pending_ = std::move(pending);
  return true;
}

bool UdpOpener::Take(UdpSender *sender) {
  if (!pending_)
    return false;
  {
    std::lock_guard<std::mutex> lock(pending_->mutex);
    if (!pending_->done)
      return false;
    *sender = std::move(pending_->sender);
  }
  pending_.reset();
  return true;
}

void UdpOpener::Abandon() {
  pending_.reset();
}

}  // namespace divertrack
