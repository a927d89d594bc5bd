// Fuzz target: bytes as a client sends them to the dashboard, through the request path of
// its server (issue 33 finding 3): the gatekeeper's vetting (request_head.h), then
// cpp-httplib's parsing and routing of what the gatekeeper passes on, in GuardedServer,
// on a stream in memory. The input up to its first empty line is the header block (the
// gatekeeper reads at most max_header_bytes of it), the rest pipelined bytes. Contract:
//  - vetting never throws, and an admitted block vets to itself (the path is decoded once);
//  - httplib routes an admitted request to /events exactly when the gatekeeper classified
//    it as an event stream (classification and routing on one decoding);
//  - httplib parses every admitted block (it never answers 400 to one);
//  - an answer is at most the served file once and its header: several ranges never
//    multiply it.

#include <cstdint>
#include <string>
#include <string_view>

#include "messaging/dashboard/guarded_server.h"
#include "messaging/dashboard/request_head.h"
#include "messaging/dashboard/server_limits.h"

namespace {

using sampleline::messaging::dashboard::GuardedServer;
using sampleline::messaging::dashboard::RequestKind;
using sampleline::messaging::dashboard::ServerLimits;
using sampleline::messaging::dashboard::VettedRequest;

constexpr std::size_t kFileBytes = 4096;  // the one file the probe serves
constexpr std::size_t kHeaderRoom = 1024;

// One request's connection, in memory: reads the given bytes, keeps what is written.
class MemoryStream : public httplib::Stream {
 public:
  explicit MemoryStream(std::string input) : input_(std::move(input)) {}
  bool is_readable() const override { return at_ < input_.size(); }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, size_t size) override {
    const std::size_t n = std::min(size, input_.size() - at_);
    input_.copy(ptr, n, at_);
    at_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    output_.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 40000;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 8080;
  }
  socket_t socket() const override { return INVALID_SOCKET; }
  const std::string& output() const { return output_; }

 private:
  std::string input_;
  std::size_t at_ = 0;
  std::string output_;
};

// The dashboard's server with probe routes of the dashboard's two shapes: the stream,
// and one file name per path segment (dashboard.cc), a compressible file.
class ProbeServer : public GuardedServer {
 public:
  ProbeServer() : GuardedServer(ServerLimits{}) {
    Get("/events", [this](const httplib::Request&, httplib::Response& res) {
      routed_to_stream_ = true;
      res.set_content("retry: 1000\n\n", "text/event-stream");
    });
    Get(R"(/([^/]*))", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(std::string(kFileBytes, 'a'), "text/javascript; charset=utf-8");
    });
  }
  // What httplib answers to the stream's one request; whether it reached /events.
  std::string Answer(const std::string& input, bool* routed_to_stream) {
    routed_to_stream_ = false;
    MemoryStream stream(input);
    bool connection_closed = false;
    process_request(stream, true, connection_closed, nullptr);
    *routed_to_stream = routed_to_stream_;
    return stream.output();
  }

 private:
  bool routed_to_stream_ = false;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static ProbeServer server;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t end = bytes.find("\r\n\r\n");
  if (end == std::string_view::npos || end + 4 > ServerLimits{}.max_header_bytes) return 0;
  const std::string_view block = bytes.substr(0, end + 4);
  const VettedRequest vetted = sampleline::messaging::dashboard::VetRequestHead(block);
  if (!vetted.admitted) {
    if (vetted.status < 400 || vetted.status > 499) __builtin_trap();
    return 0;
  }
  const VettedRequest again = sampleline::messaging::dashboard::VetRequestHead(vetted.head);
  if (!again.admitted || again.head != vetted.head || again.kind != vetted.kind) __builtin_trap();

  bool routed_to_stream = false;
  const std::string answer =
      server.Answer(vetted.head + std::string(bytes.substr(end + 4)), &routed_to_stream);
  if (routed_to_stream != (vetted.kind == RequestKind::kEventStream)) __builtin_trap();
  if (answer.starts_with("HTTP/1.1 400")) __builtin_trap();
  if (answer.size() > kFileBytes + kHeaderRoom) __builtin_trap();
  return 0;
}
