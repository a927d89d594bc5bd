#pragma once

// The dashboard's listening socket, opened by us rather than by cpp-httplib: Debian's
// cpp-httplib 0.11 sets SO_REUSEPORT (two dashboards would then share a port, requests
// alternating between them) and listens with a backlog of 5 (issue 17 item 6).

#include <sys/socket.h>

#include <stdexcept>
#include <string>

namespace sampleline::messaging::dashboard {

/// The address or port cannot be used (in use, not an address of this machine, not
/// permitted): a user mistake, exit 2.
class ListenError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// "127.0.0.1" or "::1" and the port of an IPv4 or IPv6 socket address ("" and 0 else).
std::string AddressText(const sockaddr_storage& address, int* port);

/// A bound, listening TCP socket. Closes it on destruction.
class ListenSocket {
 public:
  /// Binds `address:port` (port 0: any free port) with SO_REUSEADDR only (a restarted
  /// dashboard may bind while old connections linger in TIME_WAIT; a second listener on
  /// the same port is refused) and listens with `backlog` (the kernel caps it at
  /// net.core.somaxconn). The socket is non-blocking.
  /// @throws ListenError with what to do ("port 8080 is in use on 127.0.0.1 ...").
  ListenSocket(const std::string& address, int port, int backlog);
  ~ListenSocket();
  ListenSocket(const ListenSocket&) = delete;
  ListenSocket& operator=(const ListenSocket&) = delete;

  int fd() const { return fd_; }
  int port() const { return port_; }
  /// The address is a loopback one (127.0.0.0/8, ::1): only this machine can connect.
  bool loopback() const { return loopback_; }

 private:
  int fd_ = -1;
  int port_ = 0;
  bool loopback_ = false;
};

}  // namespace sampleline::messaging::dashboard
