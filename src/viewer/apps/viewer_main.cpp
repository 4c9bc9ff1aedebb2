// botlab_viewer: a web page showing the robot live, and an MBot Bridge WebSocket server, on one
// port (default 5005). See the README (the live viewer).
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <map>
#include <stdexcept>
#include <mutex>
#include <spdlog/spdlog.h>
#include <thread>
#include <vector>

#include "common/cli.hpp"
#include <lcm/lcm.h>

#include "common/lcm_url.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "common/time.hpp"
#include "viewer/bridge_hub.hpp"
#include "viewer/viewer_params.hpp"
#include "viewer/web_server.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

std::string hostname() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "";
  return buf;
}

// Every channel, with its name (LcmBus hands callbacks the bytes only): LCM's C API directly.
class Lcm {
 public:
  explicit Lcm(const std::string& url) : lcm_(lcm_create(url.c_str())) {
    if (!lcm_) throw std::runtime_error("viewer: cannot open LCM at " + url);
  }
  ~Lcm() { lcm_destroy(lcm_); }
  Lcm(const Lcm&) = delete;
  Lcm& operator=(const Lcm&) = delete;
  template <class F>
  void subscribe_all(F* callback) {
    lcm_subscribe(lcm_, ".*", [](const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
      (*static_cast<F*>(user))(channel, static_cast<const uint8_t*>(rbuf->data), static_cast<size_t>(rbuf->data_size));
    }, callback);
  }
  int handle_timeout(int ms) { return lcm_handle_timeout(lcm_, ms); }
  void publish(const std::string& channel, const std::vector<uint8_t>& data) {
    lcm_publish(lcm_, channel.c_str(), data.data(), static_cast<unsigned int>(data.size()));
  }

 private:
  lcm_t* lcm_;
};

class ServerOutput : public botlab::viewer::BridgeOutput {
 public:
  ServerOutput(botlab::viewer::WebServer& server, Lcm& bus) : server_(server), bus_(bus) {}
  void send(botlab::viewer::ClientId client, const botlab::viewer::Payload& payload, bool binary) override {
    server_.send(client, payload, binary);
  }
  size_t buffered_bytes(botlab::viewer::ClientId client) const override { return server_.buffered_bytes(client); }
  void publish(const std::string& channel, const std::vector<uint8_t>& data) override {
    bus_.publish(channel, data);
  }

 private:
  botlab::viewer::WebServer& server_;
  Lcm& bus_;
};
}  // namespace

int main(int argc, char** argv) {
  using namespace botlab;
  botlab::cli::App app{"botlab_viewer: live web viewer and MBot Bridge server (HTTP + WebSocket on one port)"};
  std::string url;
  add_lcm_url_option(app, url);
  std::string web_root = std::string(BOTLAB_REPO_DIR) + "/src/viewer/web";
  app.add_option("--web-root", web_root, "directory of the page's files");
  viewer::ViewerParams params;
  params::Binder binder(app);
  binder.bind("viewer", params);
  return run_main(app, argc, argv, "viewer", [&] {
    try {
      if (!binder.apply()) return 0;
    } catch (const params::ParamError& e) {
      spdlog::error("{}", e.what());
      return 2;
    }
    if (params.port < 0 || params.port > 65535 || !(params.deadman_timeout_s > 0.0) || params.tile_size < 4 ||
        params.max_client_buffer_kb < 1) {
      spdlog::error("viewer: port must be 0..65535, deadman_timeout_s > 0, tile_size >= 4, max_client_buffer_kb >= 1");
      return 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::signal(SIGPIPE, SIG_IGN);

    Lcm bus(resolve_lcm_url(url));
    viewer::BridgeHub* hub_ptr = nullptr;
    viewer::WebServer server(web_root, {
        [&](uint64_t id) { hub_ptr->on_open(id); },
        [&](uint64_t id) { hub_ptr->on_close(id, monotonic_us()); },
        [&](uint64_t id, const std::string& payload, bool binary) {
          if (!binary) hub_ptr->on_text(id, payload, monotonic_us());
        },
    });
    ServerOutput output(server, bus);
    viewer::HubOptions options;
    options.deadman_timeout_us = static_cast<int64_t>(params.deadman_timeout_s * 1e6);
    options.max_buffered_bytes = static_cast<size_t>(params.max_client_buffer_kb) * 1024;
    options.tile_size = params.tile_size;
    options.hostname = hostname();
    viewer::BridgeHub hub(output, options);
    hub_ptr = &hub;

    // LCM arrives on its own thread. Only the newest message per channel waits for the server
    // thread, so a burst the server cannot keep up with is coalesced, not queued without bound.
    std::mutex mutex;
    std::map<std::string, std::vector<uint8_t>> pending;
    bool drain_posted = false;
    auto drain = [&] {
      std::map<std::string, std::vector<uint8_t>> batch;
      {
        std::lock_guard<std::mutex> lock(mutex);
        batch.swap(pending);
        drain_posted = false;
      }
      const int64_t now = monotonic_us();
      for (const auto& [channel, data] : batch) hub.on_lcm(channel, data.data(), data.size(), now);
    };
    auto on_lcm = [&](const char* channel, const uint8_t* data, size_t size) {
      std::lock_guard<std::mutex> lock(mutex);
      pending[channel].assign(data, data + size);
      if (!drain_posted) {
        drain_posted = true;
        server.post(drain);
      }
    };
    bus.subscribe_all(&on_lcm);
    std::atomic<bool> lcm_stop{false};
    std::thread lcm_thread([&] {
      while (!lcm_stop) {
        if (bus.handle_timeout(100) < 0) {
          spdlog::error("viewer: LCM handle failed");
          g_stop = true;
          return;
        }
      }
    });
    struct Joiner {  // stops the LCM thread on every way out, before the server goes
      std::atomic<bool>& stop;
      std::thread& thread;
      ~Joiner() {
        stop = true;
        if (thread.joinable()) thread.join();
      }
    } joiner{lcm_stop, lcm_thread};

    // Listen only once LCM is subscribed: a client that can connect also sees what is published.
    server.listen(params.address, static_cast<uint16_t>(params.port));
    int64_t last_status = monotonic_us();
    server.every(50, [&] {
      hub.tick(monotonic_us());
      if (g_stop) {
        hub.stop_all_driving();
        server.stop();
      }
      if (monotonic_us() - last_status > 30'000'000) {
        last_status = monotonic_us();
        const auto s = hub.stats();
        spdlog::info("viewer: {} clients, {} channels, {} LCM messages, {} sent, {} skipped (slow clients)", s.clients,
                     s.channels, s.lcm_messages, s.sent, s.dropped);
      }
    });
    spdlog::info("botlab_viewer: http://{}:{}/ (MBot Bridge WebSocket on the same port)",
                 params.address == "0.0.0.0" ? hostname() : params.address, server.port());
    server.run();
    return 0;
  });
}
