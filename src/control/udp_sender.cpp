#include "control/udp_sender.h"

#include <fcntl.h>
#include <netdb.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace divertrack {

UdpSender::~UdpSender() {
  Close();
}

UdpSender::UdpSender(UdpSender &&other) noexcept {
  *this = std::move(other);
}

UdpSender &UdpSender::operator=(UdpSender &&other) noexcept {
  if (this != &other) {
    Close();
    fd_ = other.fd_;
    address_ = other.address_;
    address_length_ = other.address_length_;
    error_ = std::move(other.error_);
    other.fd_ = -1;
    other.address_length_ = 0;
  }
  return *this;
}

void UdpSender::Close() {
  if (fd_ >= 0)
    ::close(fd_);
  fd_ = -1;
  address_length_ = 0;
}

bool UdpSender::Open(const std::string &host, int port, bool numeric_only) {
  Close();
  error_.clear();
  if (host.empty() || port <= 0 || port > 65535) {
    error_ = "no host or port";
    return false;
  }
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_NUMERICSERV | (numeric_only ? AI_NUMERICHOST : 0);
  addrinfo *result = nullptr;
  const std::string service = std::to_string(port);
  const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &result);
  if (rc != 0) {
    error_ = std::string("cannot resolve ") + host + ": " + ::gai_strerror(rc);
    return false;
  }
  for (addrinfo *ai = result; ai; ai = ai->ai_next) {
    const int fd =
        ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) {
      error_ = std::string("socket: ") + std::strerror(errno);
      continue;
    }
    fd_ = fd;
    std::memcpy(&address_, ai->ai_addr, ai->ai_addrlen);
    address_length_ = socklen_t(ai->ai_addrlen);
    break;
  }
  ::freeaddrinfo(result);
  return fd_ >= 0;
}

int UdpSender::Send(const void *data, size_t length) {
  if (fd_ < 0)
    return ENOTCONN;
  const ssize_t n = ::sendto(fd_, data, length, MSG_DONTWAIT | MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr *>(&address_), address_length_);
  if (n < 0)
    return errno;
  return 0;
}

}  // namespace divertrack
