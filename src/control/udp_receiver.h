// A non-blocking UDP socket bound to a local address and port, for commands from a controller
// in another process (issue 17: divertestsrc as a vehicle). Numeric addresses only: binding
// never touches DNS, so it may run on any thread.
#pragma once

#include <cstddef>
#include <string>

namespace divertrack {

class UdpReceiver {
 public:
  UdpReceiver() = default;
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver &) = delete;
  UdpReceiver &operator=(const UdpReceiver &) = delete;

  // Binds `address` (numeric IPv4 or IPv6, e.g. "127.0.0.1", "0.0.0.0", "::1") and `port`
  // (0: any free port, see port()). False with error() set on failure.
  bool Open(const std::string &address, int port);
  void Close();
  bool is_open() const { return fd_ >= 0; }
  int port() const { return port_; }
  int fd() const { return fd_; }

  // One datagram into `buffer` (truncated to `size`, as recv does): its length, 0 when none is
  // waiting (an empty datagram reads the same), or -errno on an error.
  long Receive(void *buffer, size_t size);

  const std::string &error() const { return error_; }

 private:
  int fd_ = -1;
  int port_ = 0;
  std::string error_;
};

}  // namespace divertrack
