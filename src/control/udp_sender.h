// A non-blocking UDP sender to one host:port. Sending never blocks; resolving a host name
// may (getaddrinfo), so Open() belongs off the streaming thread unless the host is numeric.
#pragma once

#include <sys/socket.h>

#include <cstddef>
#include <string>

namespace divertrack {

class UdpSender {
 public:
  UdpSender() = default;
  ~UdpSender();
  UdpSender(const UdpSender &) = delete;
  UdpSender &operator=(const UdpSender &) = delete;
  UdpSender(UdpSender &&other) noexcept;
  UdpSender &operator=(UdpSender &&other) noexcept;

  // Resolves host:port and opens an unconnected non-blocking datagram socket (unconnected, so
  // ICMP "port unreachable" from an absent receiver does not turn later sends into errors).
  // numeric_only: accept numeric addresses only, never touching DNS (cannot block).
  // Returns false and sets error() on failure.
  bool Open(const std::string &host, int port, bool numeric_only = false);
  void Close();
  bool is_open() const { return fd_ >= 0; }

  // Sends one datagram without blocking. Returns 0, or the errno (EAGAIN when the socket
  // buffer is full: the datagram is dropped).
  int Send(const void *data, size_t length);

  const std::string &error() const { return error_; }

 private:
  int fd_ = -1;
  sockaddr_storage address_{};
  socklen_t address_length_ = 0;
  std::string error_;
};

}  // namespace divertrack
