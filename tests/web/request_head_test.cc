// The gatekeeper's vetting of a request header block (messaging/dashboard/request_head.h),
// without sockets: issue 33 finding 3's requests and the parser's edges.

#include "messaging/dashboard/request_head.h"

#include <gtest/gtest.h>

#include <string>

namespace sampleline::messaging::dashboard {
namespace {

std::string Block(const std::string& request_line, const std::string& headers = "") {
  return request_line + "\r\n" + headers + "\r\n";
}

TEST(RequestHead, APlainGetIsPassedOnNormalised) {
  const VettedRequest r =
      VetRequestHead(Block("GET /dashboard.css HTTP/1.1", "Host: x\r\nUser-Agent: t\r\n"));
  ASSERT_TRUE(r.admitted);
  EXPECT_EQ(r.kind, RequestKind::kOther);
  // Host and User-Agent mean nothing to the routes: not passed on.
  EXPECT_EQ(r.head, "GET /dashboard.css HTTP/1.1\r\n\r\n");
}

TEST(RequestHead, EncodedEventsIsTheEventStreamForClassificationAndRouting) {
  // Issue 33: `/%65vents` was a file to the gatekeeper and /events to httplib's routing.
  for (const std::string target : {"/%65vents", "/%65%76ents", "/events?x=1", "/events#top"}) {
    const VettedRequest r = VetRequestHead(Block("GET " + target + " HTTP/1.1"));
    ASSERT_TRUE(r.admitted) << target;
    EXPECT_EQ(r.kind, RequestKind::kEventStream) << target;
    // httplib routes the path it is given; this one has nothing left to decode.
    EXPECT_EQ(r.head, "GET /events HTTP/1.1\r\n\r\n") << target;
  }
}

TEST(RequestHead, TargetsHttplibReadsOtherwiseAreRefused) {
  // httplib skips empty fields of the request line and of the target split at '?', so
  // "GET  /events" and "GET ?/events" were /events to it and a file to the gatekeeper.
  for (const std::string line :
       {"GET  /events HTTP/1.1", "GET ?/events HTTP/1.1", "GET /events  HTTP/1.1",
        "GET http://x/events HTTP/1.1", "GET /%zzvents HTTP/1.1", "GET /%6 HTTP/1.1",
        "GET /a%u0065 HTTP/1.1", "GET /events HTTP/2.0", "GET /events", "G\tET /events HTTP/1.1"}) {
    const VettedRequest r = VetRequestHead(Block(line));
    EXPECT_FALSE(r.admitted) << line;
    EXPECT_EQ(r.status, 400) << line;
  }
}

TEST(RequestHead, ADecodedPathNoRouteMatchesIsNotFound) {
  // Bytes outside the page's file names (dashboard.cc), decoded: no route serves them.
  for (const std::string target : {"/%00", "/a%20b", "/%2e%2e%5cx", "/caf%C3%A9"}) {
    const VettedRequest r = VetRequestHead(Block("GET " + target + " HTTP/1.1"));
    EXPECT_FALSE(r.admitted) << target;
    EXPECT_EQ(r.status, 404) << target;
  }
}

TEST(RequestHead, OnlyGetAndHeadAreServed) {
  EXPECT_TRUE(VetRequestHead(Block("HEAD / HTTP/1.1")).admitted);
  for (const std::string method : {"POST", "PUT", "DELETE", "OPTIONS", "PATCH", "BREW"}) {
    const VettedRequest r = VetRequestHead(Block(method + " / HTTP/1.1"));
    EXPECT_EQ(r.status, 405) << method;
    EXPECT_EQ(r.refusal, RequestRefusal::kMethod) << method;
  }
}

TEST(RequestHead, AnAnnouncedBodyIsRefusedAtOnce) {
  // Issue 33: 68 POST bodies trickled at 1 byte/s held every file worker. A GET with a
  // body is refused too: no route reads one.
  for (const std::string header :
       {"Content-Length: 100\r\n", "Transfer-Encoding: chunked\r\n", "Content-Length: 01\r\n"}) {
    const VettedRequest r = VetRequestHead(Block("GET / HTTP/1.1", header));
    EXPECT_EQ(r.status, 413) << header;
    EXPECT_EQ(r.refusal, RequestRefusal::kBody) << header;
  }
  EXPECT_EQ(VetRequestHead(Block("POST / HTTP/1.1", "Content-Length: 100\r\n")).status, 413);
  EXPECT_TRUE(VetRequestHead(Block("GET / HTTP/1.1", "Content-Length: 0\r\n")).admitted);
  EXPECT_EQ(VetRequestHead(Block("GET / HTTP/1.1", "Content-Length: -1\r\n")).status, 400);
}

TEST(RequestHead, SeveralRangesAreDroppedAndOneIsKept) {
  // Issue 33: 2,000 ranges "0-" made httplib answer 2,000 copies of chart.umd.js.
  std::string ranges = "bytes=0-";
  for (int i = 1; i < 2000; ++i) ranges += ",0-";
  VettedRequest r =
      VetRequestHead(Block("GET /chart.umd.js HTTP/1.1", "Range: " + ranges + "\r\n"));
  ASSERT_TRUE(r.admitted);
  EXPECT_TRUE(r.range_dropped);
  EXPECT_EQ(r.head, "GET /chart.umd.js HTTP/1.1\r\n\r\n");
  for (const std::string one : {"bytes=0-99", "bytes=100-", "bytes=-50", "Bytes= 3-4"}) {
    r = VetRequestHead(Block("GET /chart.umd.js HTTP/1.1", "Range: " + one + "\r\n"));
    ASSERT_TRUE(r.admitted) << one;
    EXPECT_FALSE(r.range_dropped) << one;
    EXPECT_NE(r.head.find("\r\nRange: bytes="), std::string::npos) << one;
  }
  // Malformed, reversed, too large for 64 bits, or two Range lines: dropped.
  for (const std::string bad : {"bytes=-", "bytes=5-3", "bytes=0-1,2-3", "items=0-1",
                                "bytes=99999999999999999999-", "bytes=0-1\r\nRange: bytes=0-1"}) {
    r = VetRequestHead(Block("GET /chart.umd.js HTTP/1.1", "Range: " + bad + "\r\n"));
    ASSERT_TRUE(r.admitted) << bad;
    EXPECT_TRUE(r.range_dropped) << bad;
    EXPECT_EQ(r.head.find("Range"), std::string::npos) << bad;
  }
}

TEST(RequestHead, ConnectionAndGzipArePassedOnBrotliIsNot) {
  VettedRequest r = VetRequestHead(
      Block("GET / HTTP/1.0", "connection: Keep-Alive\r\nAccept-Encoding: gzip, deflate, br\r\n"));
  ASSERT_TRUE(r.admitted);
  EXPECT_EQ(r.head, "GET / HTTP/1.0\r\nConnection: Keep-Alive\r\nAccept-Encoding: gzip\r\n\r\n");
  r = VetRequestHead(Block("GET / HTTP/1.1", "Connection: close\r\nAccept-Encoding: br\r\n"));
  EXPECT_EQ(r.head, "GET / HTTP/1.1\r\nConnection: close\r\n\r\n");
  r = VetRequestHead(Block("GET / HTTP/1.1", "Accept-Encoding: gzip;q=0, br\r\n"));
  EXPECT_EQ(r.head, "GET / HTTP/1.1\r\n\r\n");
}

TEST(RequestHead, MalformedHeaderLinesAreRefused) {
  for (const std::string headers : {"NoColon\r\n", "Bad Name: x\r\n", ": x\r\n", " folded: x\r\n",
                                    "X: a\x01b\r\n", "X: a\nY: b\r\n"}) {
    EXPECT_EQ(VetRequestHead(Block("GET / HTTP/1.1", headers)).status, 400) << headers;
  }
  // A block must be exactly the header lines and the empty line.
  EXPECT_EQ(VetRequestHead("GET / HTTP/1.1\r\n").status, 400);
  EXPECT_EQ(VetRequestHead("GET / HTTP/1.1\r\n\r\nextra").status, 400);
  EXPECT_EQ(VetRequestHead("").status, 400);
}

TEST(RequestHead, VettingTheVettedHeadChangesNothing) {
  // One decoding: what httplib is given vets to itself (the fuzz target checks it too).
  const VettedRequest first = VetRequestHead(
      Block("GET /%63hart.umd.js?v=2 HTTP/1.1", "Range: bytes=5-\r\nAccept-Encoding: GZIP\r\n"));
  ASSERT_TRUE(first.admitted);
  const VettedRequest again = VetRequestHead(first.head);
  ASSERT_TRUE(again.admitted);
  EXPECT_EQ(again.head, first.head);
  EXPECT_EQ(again.kind, first.kind);
}

}  // namespace
}  // namespace sampleline::messaging::dashboard
