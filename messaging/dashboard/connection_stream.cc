#include "messaging/dashboard/connection_stream.h"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "messaging/dashboard/listen_socket.h"

namespace sampleline::messaging::dashboard {

ConnectionStream::ConnectionStream(int fd, std::string peer_ip, int peer_port, std::string buffered,
                                   Clock::time_point read_deadline,
                                   std::chrono::milliseconds write_timeout,
                                   std::optional<Clock::time_point> write_deadline)
    : fd_(fd),
      peer_ip_(std::move(peer_ip)),
      peer_port_(peer_port),
      buffered_(std::move(buffered)),
      read_deadline_(read_deadline),
      write_timeout_(write_timeout),
      write_deadline_(write_deadline) {}

bool ConnectionStream::WaitFor(short events, Clock::time_point until) const {
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd_, events, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (n > 0) {
      // A hung-up socket cannot be written (also one the gatekeeper shut down to evict
      // its stream, guarded_server.cc); for reading it is the end, which read() returns.
      if (events == POLLOUT && (p.revents & (POLLHUP | POLLERR)) != 0) return false;
      return (p.revents & (events | POLLHUP | POLLERR)) != 0;
    }
    if (n < 0 && errno != EINTR) return false;
  }
}

ConnectionStream::Clock::time_point ConnectionStream::WriteUntil() const {
  const Clock::time_point per_write = Clock::now() + write_timeout_;
  return write_deadline_ ? std::min(per_write, *write_deadline_) : per_write;
}

bool ConnectionStream::is_readable() const {
  return consumed_ < buffered_.size() || WaitFor(POLLIN, read_deadline_);
}

bool ConnectionStream::is_writable() const { return WaitFor(POLLOUT, WriteUntil()); }

ssize_t ConnectionStream::read(char* ptr, size_t size) {
  if (consumed_ < buffered_.size()) {
    const std::size_t n = std::min(size, buffered_.size() - consumed_);
    std::memcpy(ptr, buffered_.data() + consumed_, n);
    consumed_ += n;
    return static_cast<ssize_t>(n);
  }
  while (true) {
    if (!WaitFor(POLLIN, read_deadline_)) return -1;
    const ssize_t n = ::recv(fd_, ptr, size, MSG_DONTWAIT);
    if (n >= 0) return n;
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return -1;
  }
}

ssize_t ConnectionStream::write(const char* ptr, size_t size) {
  // cpp-httplib calls write() until everything is out and treats -1 as failure; never
  // return 0, it would call again forever.
  const Clock::time_point until = WriteUntil();
  while (true) {
    if (!WaitFor(POLLOUT, until)) return -1;
    const ssize_t n = ::send(fd_, ptr, size, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n > 0) return n;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return -1;
  }
}

void ConnectionStream::get_remote_ip_and_port(std::string& ip, int& port) const {
  ip = peer_ip_;
  port = peer_port_;
}

void ConnectionStream::get_local_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage address{};
  socklen_t length = sizeof(address);
  ip.clear();
  port = 0;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length) != 0) return;
  ip = AddressText(address, &port);
}

std::string ConnectionStream::TakeBuffered() {
  std::string rest = buffered_.substr(consumed_);
  buffered_.clear();
  consumed_ = 0;
  return rest;
}

}  // namespace sampleline::messaging::dashboard
