#include "messaging/dashboard/listen_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

namespace sampleline::messaging::dashboard {
namespace {

bool IsLoopback(const sockaddr* address) {
  if (address->sa_family == AF_INET) {
    const auto* in = reinterpret_cast<const sockaddr_in*>(address);
    return (ntohl(in->sin_addr.s_addr) >> 24) == 127;
  }
  if (address->sa_family == AF_INET6) {
    const auto* in6 = reinterpret_cast<const sockaddr_in6*>(address);
    return IN6_IS_ADDR_LOOPBACK(&in6->sin6_addr);
  }
  return false;
}

struct AddrInfoFree {
  void operator()(addrinfo* info) const { freeaddrinfo(info); }
};

}  // namespace

std::string AddressText(const sockaddr_storage& address, int* port) {
  char text[INET6_ADDRSTRLEN] = {};
  *port = 0;
  if (address.ss_family == AF_INET) {
    const auto* in = reinterpret_cast<const sockaddr_in*>(&address);
    ::inet_ntop(AF_INET, &in->sin_addr, text, sizeof(text));
    *port = ntohs(in->sin_port);
  } else if (address.ss_family == AF_INET6) {
    const auto* in6 = reinterpret_cast<const sockaddr_in6*>(&address);
    ::inet_ntop(AF_INET6, &in6->sin6_addr, text, sizeof(text));
    *port = ntohs(in6->sin6_port);
  }
  return text;
}

ListenSocket::ListenSocket(const std::string& address, int port, int backlog) {
  const std::string where = address + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const int gai = getaddrinfo(address.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (gai != 0) {
    throw ListenError("cannot listen on " + where + ": \"" + address +
                      "\" is not an address of this machine (" + gai_strerror(gai) +
                      "); use --bind 127.0.0.1");
  }
  const std::unique_ptr<addrinfo, AddrInfoFree> info(found);
  fd_ = ::socket(info->ai_family, info->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK,
                 info->ai_protocol);
  if (fd_ < 0) throw ListenError("cannot listen on " + where + ": " + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  if (::bind(fd_, info->ai_addr, info->ai_addrlen) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EADDRINUSE) {
      throw ListenError("port " + std::to_string(port) + " is in use on " + address +
                        " (another dashboard or server listens there); stop it or choose "
                        "another port with --port");
    }
    if (error == EACCES) {
      throw ListenError("cannot listen on " + where +
                        ": permission denied (ports below 1024 need privileges); choose a "
                        "port of 1024 or more with --port");
    }
    if (error == EADDRNOTAVAIL) {
      throw ListenError("cannot listen on " + where + ": " + address +
                        " is not an address of this machine; use --bind 127.0.0.1");
    }
    throw ListenError("cannot listen on " + where + ": " + std::strerror(error));
  }
  if (::listen(fd_, backlog) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw ListenError("cannot listen on " + where + ": " + std::strerror(error));
  }
  sockaddr_storage bound{};
  socklen_t length = sizeof(bound);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  AddressText(bound, &port_);
  loopback_ = IsLoopback(info->ai_addr);
}

ListenSocket::~ListenSocket() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace sampleline::messaging::dashboard
