#include "messaging/dashboard/guarded_server.h"

#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "messaging/dashboard/connection_stream.h"
#include "messaging/dashboard/request_head.h"

namespace sampleline::messaging::dashboard {
namespace {

constexpr std::string_view kHeaderEnd = "\r\n\r\n";

// A short answer from the gatekeeper itself (it never waits on a socket): what does not
// fit into the socket's send buffer at once is not sent.
void QuickReply(int fd, int status, std::string_view reason, std::string_view text,
                std::string_view extra_headers = "Retry-After: 2\r\n") {
  std::string reply = "HTTP/1.1 " + std::to_string(status) + " " + std::string(reason) +
                      "\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: " +
                      std::to_string(text.size()) + "\r\nConnection: close\r\n" +
                      std::string(extra_headers) + "\r\n" + std::string(text);
  [[maybe_unused]] const ssize_t sent =
      ::send(fd, reply.data(), reply.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
}

}  // namespace

GuardedServer::GuardedServer(ServerLimits limits)
    : limits_(std::move(limits)),
      stream_slots_(limits_.stream_threads, limits_.max_streams_per_client,
                    limits_.stream_min_life) {
  limits_.max_connections = std::max<std::size_t>(limits_.max_connections, 1);
  limits_.max_connections_per_client = std::max<std::size_t>(limits_.max_connections_per_client, 1);
  // Connection handling is ours (Serve()); httplib only parses and routes.
  set_keep_alive_max_count(static_cast<std::size_t>(std::max(limits_.keep_alive_requests, 1)));
  set_payload_max_length(0);  // the routes take no body (request_head.h refuses one)
}

GuardedServer::~GuardedServer() { Shutdown(); }

void GuardedServer::Listen(const std::string& address, int port) {
  listen_ = std::make_unique<ListenSocket>(address, port, limits_.listen_backlog);
}

void GuardedServer::Start() {
  if (started_ || !listen_) return;
  epoll_fd_ = ::epoll_create1(EPOLL_CLOEXEC);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (epoll_fd_ < 0 || wake_fd_ < 0) throw std::runtime_error("dashboard: epoll/eventfd failed");
  epoll_event event{};
  event.events = EPOLLIN;
  event.data.fd = listen_->fd();
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, listen_->fd(), &event);
  event.data.fd = wake_fd_;
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, wake_fd_, &event);
  // httplib ends chunked (event-stream) responses once svr_sock_ is invalid; it must hold
  // a valid socket while we serve.
  svr_sock_ = listen_->fd();
  // Streams are admitted within stream_threads (stream_slots_); one admitted in place of
  // an evicted stream waits in the queue until the evicted one's worker has seen its
  // socket shut down (at most a NextChunk wait, dashboard.cc).
  stream_pool_ = std::make_unique<WorkPool>(limits_.stream_threads, limits_.stream_threads);
  file_pool_ = std::make_unique<WorkPool>(limits_.file_threads, limits_.file_queue);
  started_ = true;
  gatekeeper_ = std::thread([this] { GatekeeperLoop(); });
}

void GuardedServer::Shutdown() {
  if (!started_) return;
  started_ = false;
  stopping_.store(true);
  svr_sock_ = INVALID_SOCKET;  // ends every event stream still writing
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t w = ::write(wake_fd_, &one, sizeof(one));
  if (gatekeeper_.joinable()) gatekeeper_.join();
  stream_pool_->Shutdown();
  file_pool_->Shutdown();
  // Workers that finished after the gatekeeper stopped handed their connections back.
  std::vector<ConnectionPtr> returned;
  {
    std::lock_guard<std::mutex> lock(returned_mutex_);
    returned.swap(returned_);
  }
  for (const ConnectionPtr& c : returned) Close(c);
  ::close(epoll_fd_);
  ::close(wake_fd_);
  epoll_fd_ = wake_fd_ = -1;
  listen_.reset();
}

bool GuardedServer::process_and_close_socket(socket_t sock) {
  ::close(sock);
  return false;
}

void GuardedServer::GatekeeperLoop() {
  std::vector<epoll_event> events(256);
  Clock::time_point next_expiry_check = Clock::now();
  while (!stopping_.load()) {
    const int n = ::epoll_wait(epoll_fd_, events.data(), static_cast<int>(events.size()), 50);
    for (int i = 0; i < n; ++i) {
      const int fd = events[static_cast<std::size_t>(i)].data.fd;
      if (fd == listen_->fd()) {
        AcceptAll();
      } else if (fd == wake_fd_) {
        std::uint64_t count = 0;
        [[maybe_unused]] const ssize_t r = ::read(wake_fd_, &count, sizeof(count));
        std::vector<ConnectionPtr> returned;
        {
          std::lock_guard<std::mutex> lock(returned_mutex_);
          returned.swap(returned_);
        }
        for (const ConnectionPtr& c : returned) {
          Watch(c);
          // A pipelined request may already be complete in the buffer.
          if (c->buffer.find(kHeaderEnd) != std::string::npos) Dispatch(c);
        }
      } else if (auto it = waiting_.find(fd); it != waiting_.end()) {
        ReadSome(ConnectionPtr(it->second));
      }
    }
    const Clock::time_point now = Clock::now();
    if (now >= next_expiry_check) {
      ExpireWaiting(now);
      next_expiry_check = now + std::chrono::milliseconds(50);
    }
  }
  std::vector<ConnectionPtr> left;
  for (const auto& [fd, c] : waiting_) left.push_back(c);
  for (const ConnectionPtr& c : left) {
    Unwatch(c);
    Close(c);
  }
}

void GuardedServer::AcceptAll() {
  // A bounded number per round, so that a connection storm cannot starve the reads.
  for (int round = 0; round < 256; ++round) {
    sockaddr_storage address{};
    socklen_t length = sizeof(address);
    const int fd = ::accept4(listen_->fd(), reinterpret_cast<sockaddr*>(&address), &length,
                             SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EINTR || errno == ECONNABORTED) continue;
      if ((errno == EMFILE || errno == ENFILE) && EvictOldestWaiting()) continue;
      return;  // EAGAIN: all taken; out of descriptors: the backlog keeps the rest
    }
    ++counters_.accepted;
    auto c = std::make_shared<Connection>();
    c->fd = fd;
    c->ip = AddressText(address, &c->port);
    c->deadline = Clock::now() + limits_.request_timeout;
    enum class Room { kYes, kClientFull, kServerFull };
    Room room = Room::kYes;
    {
      std::lock_guard<std::mutex> lock(table_mutex_);
      const auto it = per_client_.find(c->ip);
      const std::size_t has = it == per_client_.end() ? 0 : it->second;
      if (has >= limits_.max_connections_per_client) {
        room = Room::kClientFull;
      } else if (open_ >= limits_.max_connections) {
        room = Room::kServerFull;
      } else {
        ++per_client_[c->ip];
        ++open_;
      }
    }
    if (room == Room::kServerFull && EvictOldestWaiting()) {
      std::lock_guard<std::mutex> lock(table_mutex_);
      ++per_client_[c->ip];
      ++open_;
      room = Room::kYes;
    }
    if (room != Room::kYes) {
      ++(room == Room::kClientFull ? counters_.refused_per_client : counters_.refused_full);
      ::close(fd);
      continue;
    }
    Watch(c);
  }
}

void GuardedServer::Watch(const ConnectionPtr& c) {
  epoll_event event{};
  event.events = EPOLLIN | EPOLLRDHUP;
  event.data.fd = c->fd;
  if (::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, c->fd, &event) != 0) {
    Close(c);
    return;
  }
  waiting_[c->fd] = c;
  counters_.waiting.store(waiting_.size());
}

void GuardedServer::Unwatch(const ConnectionPtr& c) {
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->fd, nullptr);
  waiting_.erase(c->fd);
  counters_.waiting.store(waiting_.size());
}

void GuardedServer::ReadSome(const ConnectionPtr& c) {
  char data[4096];
  const std::size_t room =
      limits_.max_header_bytes + 1 - std::min(c->buffer.size(), limits_.max_header_bytes);
  const ssize_t n = ::recv(c->fd, data, std::min(room, sizeof(data)), MSG_DONTWAIT);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return;
  if (n <= 0) {  // closed by the client, or broken
    Unwatch(c);
    Close(c);
    return;
  }
  const std::size_t search_from = c->buffer.size() < 3 ? 0 : c->buffer.size() - 3;
  c->buffer.append(data, static_cast<std::size_t>(n));
  if (c->buffer.find(kHeaderEnd, search_from) != std::string::npos) {
    Dispatch(c);
  } else if (c->buffer.size() > limits_.max_header_bytes) {
    ++counters_.headers_too_large;
    QuickReply(c->fd, 431, "Request Header Fields Too Large", "request header too large\n");
    Unwatch(c);
    Close(c);
  }
}

void GuardedServer::Dispatch(const ConnectionPtr& c) {
  Unwatch(c);
  if (!Vet(c) || (c->stream && !AdmitStream(c))) return;
  WorkPool& pool = c->stream ? *stream_pool_ : *file_pool_;
  if (!pool.TryPost([this, c] { Serve(c); })) {
    ++(c->stream ? counters_.streams_busy : counters_.files_busy);
    QuickReply(c->fd, 503, "Service Unavailable",
               c->stream ? "too many dashboard clients\n" : "dashboard busy, try again\n");
    Close(c);
    return;
  }
  ++counters_.requests;
}

bool GuardedServer::Vet(const ConnectionPtr& c) {
  const std::size_t end = c->buffer.find(kHeaderEnd) + kHeaderEnd.size();
  VettedRequest vetted = VetRequestHead(std::string_view(c->buffer).substr(0, end));
  if (!vetted.admitted) {
    const bool body = vetted.refusal == RequestRefusal::kBody;
    ++(body ? counters_.bodies_refused : counters_.requests_refused);
    QuickReply(c->fd, vetted.status, vetted.reason, vetted.text,
               vetted.refusal == RequestRefusal::kMethod ? "Allow: GET, HEAD\r\n" : "");
    Close(c);
    return false;
  }
  if (vetted.range_dropped) ++counters_.ranges_dropped;
  // Bytes after the block are the next pipelined request (no request has a body).
  c->buffer = std::move(vetted.head) + c->buffer.substr(end);
  c->stream = vetted.kind == RequestKind::kEventStream;
  return true;
}

bool GuardedServer::AdmitStream(const ConnectionPtr& c) {
  StreamSlots::Admission admission;
  {
    std::lock_guard<std::mutex> lock(table_mutex_);
    c->id = ++next_stream_id_;
    admission = stream_slots_.Admit(c->id, c->ip, Clock::now());
    if (admission.admitted) streams_[c->id] = c;
    if (admission.evicted) {
      const auto it = streams_.find(*admission.evicted);
      if (it != streams_.end()) {
        // Its worker finds the socket unwritable (connection_stream.h) and ends the stream;
        // Close() (under this lock, so the descriptor is still this connection's) then
        // releases nothing more: the slot is already the newcomer's.
        if (it->second->fd >= 0) ::shutdown(it->second->fd, SHUT_RDWR);
        streams_.erase(it);
      }
    }
  }
  if (admission.evicted) ++counters_.streams_evicted;
  if (admission.admitted) return true;
  ++(admission.client_full ? counters_.refused_streams_per_client : counters_.streams_busy);
  c->stream = false;  // it holds no slot
  QuickReply(c->fd, 503, "Service Unavailable",
             admission.client_full ? "too many event streams from this address\n"
                                   : "too many dashboard clients\n");
  Close(c);
  return false;
}

void GuardedServer::ExpireWaiting(Clock::time_point now) {
  std::vector<ConnectionPtr> expired;
  for (const auto& [fd, c] : waiting_) {
    if (c->deadline <= now) expired.push_back(c);
  }
  for (const ConnectionPtr& c : expired) {
    // An idle keep-alive connection that sent nothing is simply done; one that started a
    // request and did not finish its header in time is the slow-loris case.
    if (!c->buffer.empty() || c->requests == 0) ++counters_.request_timeouts;
    Unwatch(c);
    Close(c);
  }
}

bool GuardedServer::EvictOldestWaiting() {
  ConnectionPtr oldest;
  for (const auto& [fd, c] : waiting_) {
    if (!oldest || c->deadline < oldest->deadline) oldest = c;
  }
  if (!oldest) return false;
  ++counters_.evicted;
  Unwatch(oldest);
  Close(oldest);
  return true;
}

void GuardedServer::Serve(const ConnectionPtr& c) {
  const Clock::time_point now = Clock::now();
  ++c->requests;
  const bool last = c->stream || c->requests >= limits_.keep_alive_requests || stopping_.load();
  bool client_closes = false;
  bool ok = false;
  std::string rest;
  {
    ConnectionStream stream(
        c->fd, c->ip, c->port, std::move(c->buffer), now + limits_.request_timeout,
        c->stream ? limits_.stream_write_timeout : limits_.response_timeout,
        c->stream ? std::nullopt
                  : std::optional<Clock::time_point>(now + limits_.response_timeout));
    try {
      ok = process_request(stream, last, client_closes, nullptr);
    } catch (...) {
      ok = false;  // httplib maps a route's exceptions to 500; anything else ends the connection
    }
    rest = stream.TakeBuffered();
  }
  if (!ok || last || client_closes || stopping_.load()) {
    Close(c);
    return;
  }
  c->buffer = std::move(rest);
  c->deadline = Clock::now() + limits_.request_timeout;
  GiveBack(c);
}

void GuardedServer::GiveBack(const ConnectionPtr& c) {
  {
    std::lock_guard<std::mutex> lock(returned_mutex_);
    if (!stopping_.load()) {
      returned_.push_back(c);
      const std::uint64_t one = 1;
      [[maybe_unused]] const ssize_t w = ::write(wake_fd_, &one, sizeof(one));
      return;
    }
  }
  Close(c);
}

void GuardedServer::Close(const ConnectionPtr& c) {
  std::lock_guard<std::mutex> lock(table_mutex_);
  if (c->fd < 0) return;
  ::close(c->fd);
  c->fd = -1;
  auto it = per_client_.find(c->ip);
  if (it != per_client_.end()) {
    if (it->second > 0) --it->second;
    if (it->second == 0) per_client_.erase(it);
  }
  if (c->stream) {
    stream_slots_.Release(c->id);
    streams_.erase(c->id);
  }
  if (open_ > 0) --open_;
}

ServerStats GuardedServer::Stats() const {
  ServerStats s;
  s.accepted = counters_.accepted.load();
  s.requests = counters_.requests.load();
  s.waiting = counters_.waiting.load();
  s.refused_per_client = counters_.refused_per_client.load();
  s.refused_streams_per_client = counters_.refused_streams_per_client.load();
  s.evicted = counters_.evicted.load();
  s.refused_full = counters_.refused_full.load();
  s.request_timeouts = counters_.request_timeouts.load();
  s.headers_too_large = counters_.headers_too_large.load();
  s.files_busy = counters_.files_busy.load();
  s.streams_busy = counters_.streams_busy.load();
  s.streams_evicted = counters_.streams_evicted.load();
  s.requests_refused = counters_.requests_refused.load();
  s.bodies_refused = counters_.bodies_refused.load();
  s.ranges_dropped = counters_.ranges_dropped.load();
  std::lock_guard<std::mutex> lock(table_mutex_);
  s.open = open_;
  return s;
}

}  // namespace sampleline::messaging::dashboard
