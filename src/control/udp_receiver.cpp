#include "control/udp_receiver.h"

#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace divertrack {

UdpReceiver::~UdpReceiver() {
  Close();
}

void UdpReceiver::Close() {
  if (fd_ >= 0)
    ::close(fd_);
  fd_ = -1;
  port_ = 0;
}

bool UdpReceiver::Open(const std::string &address, int port) {
  Close();
  error_.clear();
  if (address.empty() || port < 0 || port > 65535) {
    error_ = "no address, or a port outside 0..65535";
    return false;
  }
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_NUMERICHOST | AI_NUMERICSERV | AI_PASSIVE;
  addrinfo *result = nullptr;
  const std::string service = std::to_string(port);
  const int rc = ::getaddrinfo(address.c_str(), service.c_str(), &hints, &result);
  if (rc != 0) {
    error_ = "not a numeric address: " + address + " (" + ::gai_strerror(rc) + ")";
    return false;
  }
  for (addrinfo *ai = result; ai && fd_ < 0; ai = ai->ai_next) {
    const int fd =
        ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) {
      error_ = std::string("socket: ") + std::strerror(errno);
      continue;
    }
    if (::bind(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
      error_ = "cannot bind " + address + ":" + service + ": " + std::strerror(errno);
      ::close(fd);
      continue;
    }
    sockaddr_storage bound{};
    socklen_t length = sizeof(bound);
    ::getsockname(fd, reinterpret_cast<sockaddr *>(&bound), &length);
    port_ = bound.ss_family == AF_INET6
                ? ntohs(reinterpret_cast<const sockaddr_in6 *>(&bound)->sin6_port)
                : ntohs(reinterpret_cast<const sockaddr_in *>(&bound)->sin_port);
    fd_ = fd;
    error_.clear();
  }
  ::freeaddrinfo(result);
  return fd_ >= 0;
}

long UdpReceiver::Receive(void *buffer, size_t size) {
  if (fd_ < 0)
    return -ENOTCONN;
  const ssize_t n = ::recv(fd_, buffer, size, MSG_DONTWAIT);
  if (n >= 0)
    return long(n);
  return errno == EAGAIN || errno == EWOULDBLOCK ? 0 : -long(errno);
}

}  // namespace divertrack
