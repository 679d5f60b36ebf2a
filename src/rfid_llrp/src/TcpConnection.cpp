#include "rfid_llrp/TcpConnection.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rfid_llrp {

namespace {
std::runtime_error systemError(const std::string& what) { return std::runtime_error(what + ": " + std::strerror(errno)); }
int timeoutMs(double s) { return s <= 0.0 ? 0 : static_cast<int>(s * 1000.0 + 0.5); }
}  // namespace

void TcpConnection::connect(const std::string& host, std::uint16_t port, double timeout_s) {
  close();
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (rc != 0) throw std::runtime_error("cannot resolve " + host + ": " + ::gai_strerror(rc));
  std::string last = "no address";
  for (addrinfo* a = found; a; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) { last = std::strerror(errno); continue; }
    const int flags = ::fcntl(fd, F_GETFL, 0);
    ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
    int r = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (r < 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      r = ::poll(&p, 1, timeoutMs(timeout_s));
      if (r == 0) { ::close(fd); last = "connection timed out"; continue; }
      int err = 0;
      socklen_t len = sizeof(err);
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
      if (r < 0 || err != 0) { ::close(fd); last = std::strerror(err ? err : errno); continue; }
    } else if (r < 0) {
      last = std::strerror(errno);
      ::close(fd);
      continue;
    }
    ::fcntl(fd, F_SETFL, flags);
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    fd_ = fd;
    break;
  }
  ::freeaddrinfo(found);
  if (fd_ < 0) throw std::runtime_error("cannot connect to " + host + ":" + std::to_string(port) + ": " + last);
}

void TcpConnection::sendAll(const std::vector<std::uint8_t>& data) {
  if (fd_ < 0) throw std::runtime_error("send: not connected");
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw systemError("send");
    }
    sent += static_cast<std::size_t>(n);
  }
}

bool TcpConnection::receive(std::vector<std::uint8_t>& out, double timeout_s) {
  if (fd_ < 0) throw std::runtime_error("receive: not connected");
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeoutMs(timeout_s));
  if (r == 0) return false;
  if (r < 0) {
    if (errno == EINTR) return false;
    throw systemError("poll");
  }
  std::uint8_t buf[65536];
  const ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
  if (n == 0) throw std::runtime_error("the reader closed the connection");
  if (n < 0) {
    if (errno == EINTR || errno == EAGAIN) return false;
    throw systemError("recv");
  }
  out.insert(out.end(), buf, buf + n);
  return true;
}

void TcpConnection::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

}  // namespace rfid_llrp
