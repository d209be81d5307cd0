// The viewer's HTTP + WebSocket server (Boost.Beast): static files of the page and one JSON stream
// per page, on one thread of its own.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace passid::view {

struct WebServerOptions {
  std::string address = "127.0.0.1";  ///< the address to listen on (loopback unless asked)
  unsigned short port = 8765;         ///< 0: any free port (port() tells which)
  std::string static_dir{};           ///< the page's files (index.html, view.js, view.css)
  /// Messages waiting for one page beyond which droppable ones (poses) are dropped and counted;
  /// at 16x this a page is disconnected (its stream would no longer be complete).
  std::size_t max_queue = 512;
};

/// Called on the server's thread: a page connected (`client` is its id), or sent a text frame.
struct WebServerHandlers {
  std::function<void(int client)> on_open;
  std::function<void(int client, const std::string& text)> on_message;
};

/// GET / and GET /<file> serve static_dir's files (names of [A-Za-z0-9._-] only, else 404);
/// GET /ws upgrades to a WebSocket. send() and broadcast() may be called from any thread; called
/// on the server's thread they queue at once, else they are posted to it.
class WebServer {
 public:
  /// Binds and starts serving; raises std::runtime_error naming the address and port when it
  /// cannot listen, or the directory when static_dir has no index.html.
  WebServer(WebServerOptions options, WebServerHandlers handlers);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  unsigned short port() const;
  /// One text frame to one page. droppable: may be dropped (and counted, the page is told) when
  /// the page is slow; otherwise it is always queued.
  void send(int client, std::string text, bool droppable = false);
  void broadcast(std::string text, bool droppable = false);
  int clients() const;
  /// Calls `tick` on the server's thread every `period` from now on (the handlers' thread too: what
  /// a tick and on_open send reaches each page in the order they ran).
  void every(std::chrono::milliseconds period, std::function<void()> tick);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A server whose handlers and 10 ms tick are `source`'s onOpen, onMessage and tick (the live and
/// the replay view): all three run on the server's thread. An exception in one of them (a page's
/// malformed message, a run folder's bad value) is told to the pages as a status and on stderr
/// (once while it repeats), and the server goes on.
template <class Source>
std::unique_ptr<WebServer> serveSource(WebServerOptions options, Source* source) {
  auto server = std::make_shared<std::atomic<WebServer*>>(nullptr);  // set below
  auto last = std::make_shared<std::string>();
  const auto guarded = [server, last](const char* what, int client, auto&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      const std::string text = std::string("passid view: ") + what + ": " + e.what();
      WebServer* const to = server->load();
      if (text == *last || to == nullptr) return;
      *last = text;
      std::cerr << text << std::endl;
      const std::string status = nlohmann::json{{"type", "status"}, {"text", text}}.dump();
      if (client < 0)
        to->broadcast(status);
      else
        to->send(client, status);
    }
  };
  auto out = std::make_unique<WebServer>(
      std::move(options), WebServerHandlers{[source, guarded](int client) {
                                              guarded("a page's start", client,
                                                      [&] { source->onOpen(client); });
                                            },
                                            [source, guarded](int client, const std::string& text) {
                                              guarded("a page's message", client,
                                                      [&] { source->onMessage(client, text); });
                                            }});
  server->store(out.get());
  out->every(std::chrono::milliseconds(10),
             [source, guarded] { guarded("the stream", -1, [&] { source->tick(); }); });
  return out;
}

}  // namespace passid::view
