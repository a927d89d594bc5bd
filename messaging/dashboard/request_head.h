#pragma once

// The gatekeeper's reading of one request header block (guarded_server.h), before any
// worker or cpp-httplib sees it (issue 33 finding 3):
//
// - The request is parsed strictly (one space between method, target and version, CRLF
//   lines, token header names, no control characters) and its path is percent-decoded
//   once. Routing and classification both use that one decoding: the block handed on to
//   httplib carries the decoded path, which has nothing left to decode, so `/%65vents` is
//   `/events` for both (it was a file to the gatekeeper and a stream to httplib).
// - Only GET and HEAD are served; no route takes a body, so a request announcing one
//   (Content-Length other than 0, any Transfer-Encoding) is refused at once with 413: no
//   worker ever waits for a body trickled at a byte a second.
// - At most one byte range: a Range header with several ranges (`bytes=0-,0-,...`, each a
//   copy of the whole file in httplib's multipart answer) or a malformed one is dropped,
//   and the whole file is served (RFC 7233 section 3.1 lets a server ignore Range).
// - Of the other headers only what httplib acts on is passed on, normalised: Connection
//   (close or Keep-Alive) and Accept-Encoding as gzip alone (httplib's brotli costs 0.5 s
//   of CPU and 10 MB per response of chart.umd.js; gzip 15 ms).

#include <string>
#include <string_view>

namespace sampleline::messaging::dashboard {

/// Which worker budget serves an admitted request.
enum class RequestKind {
  kEventStream,  // GET /events
  kOther,        // the page's files, the status, anything else
};

/// Why a request was refused (each has a counter in ServerStats).
// (request_head.cc answers each from a table in this order.)
enum class RequestRefusal {
  kMalformed,  // 400: not a request line and headers we can read
  kMethod,     // 405: a method other than GET and HEAD
  kBody,       // 413: a request body was announced
  kPath,       // 404: a decoded path with a byte no route can match
};

struct VettedRequest {
  bool admitted = false;
  RequestKind kind = RequestKind::kOther;
  /// Admitted: the header block to hand to httplib (ends with an empty line).
  std::string head;
  /// A Range header was dropped (several ranges, or malformed).
  bool range_dropped = false;
  /// Refused: the answer to send before closing.
  RequestRefusal refusal = RequestRefusal::kMalformed;
  int status = 0;
  std::string_view reason;  // "Bad Request"
  std::string_view text;    // a line for the person who sent it
};

/// `block`: a request line and header lines up to and including the empty line
/// ("...\r\n\r\n"); anything else is refused as malformed.
VettedRequest VetRequestHead(std::string_view block);

}  // namespace sampleline::messaging::dashboard
