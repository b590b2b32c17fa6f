// UDP on 127.0.0.1 for tests that talk to an element or a socket of ours: the address of a
// port there, and a socket bound to a free port (the kernel picks it).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace divertrack_test {

inline sockaddr_in LoopbackAddress(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  return a;
}

// A datagram socket bound to 127.0.0.1 on a free port, which goes to *port; -1 on failure.
inline int BindLoopbackUdp(int *port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a = LoopbackAddress(0);
  socklen_t len = sizeof(a);
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr *>(&a), sizeof(a)) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr *>(&a), &len) != 0) {
    if (fd >= 0)
      close(fd);
    return -1;
  }
  *port = ntohs(a.sin_port);
  return fd;
}

}  // namespace divertrack_test
