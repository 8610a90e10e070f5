#pragma once
// The one error type of the net stage. what() is a single line naming the peer and the reason,
// e.g. "cannot connect to 127.0.0.1:3100: connection refused"; an app prints it and exits
// non-zero.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace strider::net {

enum class NetErrorKind : std::uint8_t {
  Resolve,    // host name not found
  Refused,    // nobody listens on the port
  Timeout,    // connect, read or write took longer than its timeout
  Closed,     // the peer closed the connection (between frames or mid-frame)
  Reset,      // the peer reset the connection
  BadFrame,   // zero-length or oversized frame
  Io,         // any other socket error (bind failure, address in use, ...)
};

class NetError : public std::runtime_error {
 public:
  NetError(NetErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  NetErrorKind kind() const { return kind_; }

 private:
  NetErrorKind kind_;
};

}  // namespace strider::net
