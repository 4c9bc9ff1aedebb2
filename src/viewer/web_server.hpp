#pragma once
// HTTP and WebSocket on one port (websocketpp over standalone asio): GET serves the files of a
// web root, and WebSocket connections carry frames to and from callbacks. Everything runs on one
// thread (run()); other threads hand work to it with post(). The interface is plain C++17, and
// websocketpp stays inside web_server.cpp (it does not build as C++20 in Debian 12).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace botlab::viewer {

class WebServer {
 public:
  struct Callbacks {
    std::function<void(uint64_t client)> on_open;
    std::function<void(uint64_t client)> on_close;
    std::function<void(uint64_t client, const std::string& payload, bool binary)> on_message;
  };

  WebServer(std::string web_root, Callbacks callbacks);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  /// Binds the port (0 = any free one). Throws std::runtime_error naming the port on failure.
  void listen(const std::string& address, uint16_t port);
  uint16_t port() const;

  /// Serves until stop(). Call from one thread only.
  void run();
  /// Thread-safe: closes every connection and makes run() return.
  void stop();
  /// Thread-safe: runs fn on the server thread.
  void post(std::function<void()> fn);
  /// Calls fn on the server thread every period_ms (from run() on).
  void every(int period_ms, std::function<void()> fn);

  // Server thread only.
  void send(uint64_t client, const std::shared_ptr<const std::string>& payload, bool binary);
  size_t buffered_bytes(uint64_t client) const;
  size_t connections() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A small blocking WebSocket client (for tests and tools): frames arrive on a background
/// thread and queue up until receive() takes them.
class WebSocketClient {
 public:
  struct Frame {
    std::string payload;
    bool binary = false;
  };
  WebSocketClient();
  ~WebSocketClient();
  WebSocketClient(const WebSocketClient&) = delete;
  WebSocketClient& operator=(const WebSocketClient&) = delete;

  /// Connects to ws://host:port/ ; false if not open within timeout_s.
  bool connect(const std::string& host, uint16_t port, double timeout_s);
  bool send_text(const std::string& text);
  /// The next frame, waiting up to timeout_s; false on timeout or closed connection.
  bool receive(Frame& frame, double timeout_s);
  void close();
  bool is_open() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace botlab::viewer
