#pragma once

// One HTTP request's view of a connection, for cpp-httplib's request processing: the
// request's bytes the gatekeeper already read (the whole header block) come first, then
// the socket, every read against one deadline (a slow-loris body cannot hold a worker) and
// every write against a timeout per write and, for a file, a deadline for the whole
// response (a client that reads a byte now and then cannot hold a worker either). A socket
// that is hung up (or shut down by the gatekeeper) is not writable.

#include <httplib.h>

#include <chrono>
#include <optional>
#include <string>

namespace sampleline::messaging::dashboard {

class ConnectionStream : public httplib::Stream {
 public:
  using Clock = std::chrono::steady_clock;

  /// `fd` stays open (the caller owns it); `buffered` holds bytes read ahead.
  ConnectionStream(int fd, std::string peer_ip, int peer_port, std::string buffered,
                   Clock::time_point read_deadline, std::chrono::milliseconds write_timeout,
                   std::optional<Clock::time_point> write_deadline);

  bool is_readable() const override;
  bool is_writable() const override;
  ssize_t read(char* ptr, size_t size) override;
  ssize_t write(const char* ptr, size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  socket_t socket() const override { return fd_; }

  /// Bytes read ahead but not consumed (the start of a pipelined next request).
  std::string TakeBuffered();

 private:
  /// Waits until the socket has `events` (POLLIN/POLLOUT) or `until` passes.
  bool WaitFor(short events, Clock::time_point until) const;
  Clock::time_point WriteUntil() const;

  int fd_;
  std::string peer_ip_;
  int peer_port_;
  std::string buffered_;
  std::size_t consumed_ = 0;
  Clock::time_point read_deadline_;
  std::chrono::milliseconds write_timeout_;
  std::optional<Clock::time_point> write_deadline_;
};

}  // namespace sampleline::messaging::dashboard
