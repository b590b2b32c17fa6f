// Opens a UdpSender to a host name without ever making its caller wait on DNS. getaddrinfo
// can be neither cancelled nor bounded in time, so the lookup runs on a detached thread that
// shares only its result with the opener: Abandon() drops that share without waiting, and a
// lookup that finishes late writes into a result nobody reads. The thread touches nothing
// else, so whoever owned the opener may be gone by then.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "control/udp_sender.h"

namespace divertrack {

class UdpOpener {
 public:
  // Resolves and opens; may block for as long as the resolver likes. The default is
  // UdpSender::Open; tests inject one that blocks until released.
  using OpenFunction = std::function<UdpSender(const std::string &host, int port)>;

  UdpOpener();
  explicit UdpOpener(OpenFunction open);
  ~UdpOpener();
  UdpOpener(const UdpOpener &) = delete;
  UdpOpener &operator=(const UdpOpener &) = delete;

  // Starts opening host:port, unless an open is already in flight. Returns false when no
  // thread could be started (counts as a failed attempt).
  bool Start(const std::string &host, int port);
  bool busy() const { return pending_ != nullptr; }
  // True once the open started last has finished: *sender is then the result, open or with
  // its error().
  bool Take(UdpSender *sender);
  // Forgets the open in flight, never waiting for it.
  void Abandon();

 private:
  struct Pending;
  OpenFunction open_;
  std::shared_ptr<Pending> pending_;
};

}  // namespace divertrack
