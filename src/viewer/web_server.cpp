// Built as C++17: websocketpp 0.8.2 (Debian 12) does not compile as C++20.
#include "viewer/web_server.hpp"

#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>
#include <websocketpp/server.hpp>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace botlab::viewer {

namespace {
using Server = websocketpp::server<websocketpp::config::asio>;
using Client = websocketpp::client<websocketpp::config::asio_client>;
using Hdl = websocketpp::connection_hdl;

std::string content_type(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext == "html") return "text/html; charset=utf-8";
  if (ext == "js") return "text/javascript; charset=utf-8";
  if (ext == "css") return "text/css; charset=utf-8";
  if (ext == "png") return "image/png";
  if (ext == "svg") return "image/svg+xml";
  if (ext == "json") return "application/json";
  return "application/octet-stream";
}
}  // namespace

struct WebServer::Impl {
  std::string web_root;
  Callbacks callbacks;
  asio::io_context io;
  Server server;
  uint64_t next_id = 1;
  std::map<uint64_t, Hdl> by_id;
  std::map<Hdl, uint64_t, std::owner_less<Hdl>> ids;
  std::vector<std::unique_ptr<asio::steady_timer>> timers;

  Server::connection_ptr connection(uint64_t client) const {
    const auto it = by_id.find(client);
    if (it == by_id.end()) return nullptr;
    websocketpp::lib::error_code ec;
    auto con = const_cast<Server&>(server).get_con_from_hdl(it->second, ec);
    return ec ? nullptr : con;
  }

  void serve_http(Hdl hdl) {
    auto con = server.get_con_from_hdl(hdl);
    std::string path = con->get_resource();
    if (const auto q = path.find_first_of("?#"); q != std::string::npos) path.resize(q);
    if (path == "/" || path.empty()) path = "/index.html";
    const bool safe = path.find("..") == std::string::npos && path.find('\\') == std::string::npos;
    std::ifstream in;
    if (safe) in.open(web_root + path, std::ios::binary);
    if (!safe || !in) {
      con->set_status(websocketpp::http::status_code::not_found);
      con->append_header("Content-Type", "text/plain; charset=utf-8");
      con->set_body("not found: " + path + "\n");
      return;
    }
    std::ostringstream body;
    body << in.rdbuf();
    con->set_status(websocketpp::http::status_code::ok);
    con->append_header("Content-Type", content_type(path));
    con->append_header("Cache-Control", "no-cache");
    con->set_body(body.str());
  }

  void schedule(asio::steady_timer& timer, int period_ms, std::function<void()> fn) {
    timer.expires_after(std::chrono::milliseconds(period_ms));
    timer.async_wait([this, &timer, period_ms, fn = std::move(fn)](const std::error_code& ec) {
      if (ec) return;
      fn();
      schedule(timer, period_ms, fn);
    });
  }
};

WebServer::WebServer(std::string web_root, Callbacks callbacks) : impl_(std::make_unique<Impl>()) {
  impl_->web_root = std::move(web_root);
  impl_->callbacks = std::move(callbacks);
  Impl& d = *impl_;
  d.server.clear_access_channels(websocketpp::log::alevel::all);
  d.server.clear_error_channels(websocketpp::log::elevel::all);
  d.server.set_error_channels(websocketpp::log::elevel::fatal);
  d.server.init_asio(&d.io);
  d.server.set_reuse_addr(true);
  d.server.set_http_handler([&d](Hdl hdl) { d.serve_http(hdl); });
  d.server.set_open_handler([&d](Hdl hdl) {
    const uint64_t id = d.next_id++;
    d.by_id[id] = hdl;
    d.ids[hdl] = id;
    if (d.callbacks.on_open) d.callbacks.on_open(id);
  });
  auto gone = [&d](Hdl hdl) {
    const auto it = d.ids.find(hdl);
    if (it == d.ids.end()) return;
    const uint64_t id = it->second;
    d.ids.erase(it);
    d.by_id.erase(id);
    if (d.callbacks.on_close) d.callbacks.on_close(id);
  };
  d.server.set_close_handler(gone);
  d.server.set_fail_handler(gone);
  d.server.set_message_handler([&d](Hdl hdl, Server::message_ptr msg) {
    const auto it = d.ids.find(hdl);
    if (it == d.ids.end() || !d.callbacks.on_message) return;
    d.callbacks.on_message(it->second, msg->get_payload(), msg->get_opcode() == websocketpp::frame::opcode::binary);
  });
}

WebServer::~WebServer() = default;

void WebServer::listen(const std::string& address, uint16_t port) {
  std::error_code aec;
  const auto addr = asio::ip::make_address(address, aec);
  if (aec) throw std::runtime_error("viewer: bad listen address '" + address + "'");
  websocketpp::lib::error_code ec;
  impl_->server.listen(asio::ip::tcp::endpoint(addr, port), ec);
  if (ec) throw std::runtime_error("viewer: cannot listen on " + address + ":" + std::to_string(port) + ": " + ec.message());
  impl_->server.start_accept(ec);
  if (ec) throw std::runtime_error("viewer: cannot accept on port " + std::to_string(port) + ": " + ec.message());
}

uint16_t WebServer::port() const {
  websocketpp::lib::asio::error_code ec;
  const auto ep = impl_->server.get_local_endpoint(ec);
  return ec ? 0 : ep.port();
}

void WebServer::run() { impl_->io.run(); }

void WebServer::stop() { impl_->io.stop(); }

void WebServer::post(std::function<void()> fn) { asio::post(impl_->io, std::move(fn)); }

void WebServer::every(int period_ms, std::function<void()> fn) {
  impl_->timers.push_back(std::make_unique<asio::steady_timer>(impl_->io));
  impl_->schedule(*impl_->timers.back(), period_ms, std::move(fn));
}

void WebServer::send(uint64_t client, const std::shared_ptr<const std::string>& payload, bool binary) {
  const auto it = impl_->by_id.find(client);
  if (it == impl_->by_id.end() || !payload) return;
  websocketpp::lib::error_code ec;
  impl_->server.send(it->second, payload->data(), payload->size(),
                     binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text, ec);
}

size_t WebServer::buffered_bytes(uint64_t client) const {
  const auto con = impl_->connection(client);
  return con ? con->get_buffered_amount() : 0;
}

size_t WebServer::connections() const { return impl_->by_id.size(); }

// ---- client -------------------------------------------------------------------------------------

struct WebSocketClient::Impl {
  Client client;
  Hdl hdl;
  std::thread thread;
  mutable std::mutex mutex;
  std::condition_variable cv;
  std::deque<Frame> frames;
  bool open = false;
  bool closed = false;
};

WebSocketClient::WebSocketClient() : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.client.clear_access_channels(websocketpp::log::alevel::all);
  d.client.clear_error_channels(websocketpp::log::elevel::all);
  d.client.init_asio();
  d.client.set_open_handler([&d](Hdl) {
    std::lock_guard<std::mutex> lock(d.mutex);
    d.open = true;
    d.cv.notify_all();
  });
  auto gone = [&d](Hdl) {
    std::lock_guard<std::mutex> lock(d.mutex);
    d.closed = true;
    d.open = false;
    d.cv.notify_all();
  };
  d.client.set_close_handler(gone);
  d.client.set_fail_handler(gone);
  d.client.set_message_handler([&d](Hdl, Client::message_ptr msg) {
    std::lock_guard<std::mutex> lock(d.mutex);
    d.frames.push_back(Frame{msg->get_payload(), msg->get_opcode() == websocketpp::frame::opcode::binary});
    d.cv.notify_all();
  });
}

WebSocketClient::~WebSocketClient() {
  close();
  impl_->client.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

bool WebSocketClient::connect(const std::string& host, uint16_t port, double timeout_s) {
  Impl& d = *impl_;
  websocketpp::lib::error_code ec;
  auto con = d.client.get_connection("ws://" + host + ":" + std::to_string(port) + "/", ec);
  if (ec) return false;
  d.hdl = con->get_handle();
  d.client.connect(con);
  d.thread = std::thread([&d] { d.client.run(); });
  std::unique_lock<std::mutex> lock(d.mutex);
  d.cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&d] { return d.open || d.closed; });
  return d.open;
}

bool WebSocketClient::send_text(const std::string& text) {
  if (!is_open()) return false;
  websocketpp::lib::error_code ec;
  impl_->client.send(impl_->hdl, text, websocketpp::frame::opcode::text, ec);
  return !ec;
}

bool WebSocketClient::receive(Frame& frame, double timeout_s) {
  Impl& d = *impl_;
  std::unique_lock<std::mutex> lock(d.mutex);
  d.cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&d] { return !d.frames.empty() || d.closed; });
  if (d.frames.empty()) return false;
  frame = std::move(d.frames.front());
  d.frames.pop_front();
  return true;
}

void WebSocketClient::close() {
  Impl& d = *impl_;
  if (!is_open()) return;
  websocketpp::lib::error_code ec;
  d.client.close(d.hdl, websocketpp::close::status::normal, "", ec);
  std::unique_lock<std::mutex> lock(d.mutex);
  d.cv.wait_for(lock, std::chrono::seconds(2), [&d] { return d.closed; });
}

bool WebSocketClient::is_open() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->open && !impl_->closed;
}

}  // namespace botlab::viewer
