// A blocking-with-timeouts TCP client socket (POSIX), enough for one LLRP connection: connect with a
// timeout, send everything, receive what is there within a timeout. Errors are std::runtime_error with
// the system's reason. ROS-free.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rfid_llrp {

class TcpConnection {
 public:
  TcpConnection() = default;
  ~TcpConnection() { close(); }
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;

  // Throws std::runtime_error (name resolution, refused, timeout).
  void connect(const std::string& host, std::uint16_t port, double timeout_s);
  void sendAll(const std::vector<std::uint8_t>& data);
  // Waits at most timeout_s for data; appends what arrived to `out`. Returns false on timeout; throws when
  // the peer closed the connection or on an error.
  bool receive(std::vector<std::uint8_t>& out, double timeout_s);
  void close();
  bool open() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace rfid_llrp
