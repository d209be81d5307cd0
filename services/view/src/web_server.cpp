// Boost.Beast on one io_context thread: an acceptor, an HTTP session per connection that serves a
// file or hands its socket to a WebSocket session; every write of a session is queued and sent in
// order from the io thread.
#include "passid/view/web_server.hpp"

#include <atomic>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cctype>
#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace passid::view {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

const char* contentType(const std::string& name) {
  const auto ext = std::filesystem::path(name).extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".json") return "application/json";
  return "application/octet-stream";
}

/// The file a request target names in the static directory, or "" (404): "/" is index.html; a
/// name of letters, digits, '.', '_' and '-' only, so no path leaves the directory.
std::string staticFile(const std::string& dir, std::string target) {
  if (const auto q = target.find('?'); q != std::string::npos) target.resize(q);
  if (target == "/") target = "/index.html";
  if (target.size() < 2 || target[0] != '/') return "";
  const std::string name = target.substr(1);
  if (name.front() == '.') return "";
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      return "";
  const std::string path = dir + "/" + name;
  return std::filesystem::is_regular_file(path) ? path : "";
}

}  // namespace

struct WebServer::Impl {
  struct WsSession;
  WebServerOptions options;
  WebServerHandlers handlers;
  asio::io_context io{1};
  tcp::acceptor acceptor{io};
  std::map<int, std::shared_ptr<WsSession>> sessions;  // io thread only
  std::atomic<int> session_count{0};
  int next_id = 1;
  std::thread thread;
  std::vector<std::shared_ptr<std::function<void(beast::error_code)>>> timers;  // kept alive

  struct WsSession : std::enable_shared_from_this<WsSession> {
    WsSession(Impl& impl, tcp::socket socket, int id) : impl(impl), ws(std::move(socket)), id(id) {}
    Impl& impl;
    websocket::stream<beast::tcp_stream> ws;
    int id;
    beast::flat_buffer read_buffer;
    std::deque<std::shared_ptr<const std::string>> queue;
    bool writing = false, open = false, closing = false;
    unsigned long dropped = 0, dropped_told = 0;
    Clock::time_point last_told{};

    void start(http::request<http::string_body> request) {
      ws.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
      ws.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
        if (ec) return;
        self->open = true;
        self->impl.sessions[self->id] = self;
        self->impl.session_count = static_cast<int>(self->impl.sessions.size());
        if (self->impl.handlers.on_open) self->impl.handlers.on_open(self->id);
        self->read();
        self->flush();
      });
    }
    void read() {
      ws.async_read(read_buffer, [self = shared_from_this()](beast::error_code ec, std::size_t) {
        if (ec) return self->close();
        const std::string text = beast::buffers_to_string(self->read_buffer.data());
        self->read_buffer.consume(self->read_buffer.size());
        if (self->impl.handlers.on_message) self->impl.handlers.on_message(self->id, text);
        self->read();
      });
    }
    void enqueue(std::shared_ptr<const std::string> text, bool droppable) {
      if (closing) return;
      const std::size_t limit = impl.options.max_queue;
      if (droppable && queue.size() >= limit) {
        ++dropped;
      } else if (queue.size() >= 16 * limit) {
        // the page no longer keeps up with what must not be dropped: its stream would have holes
        closing = true;
        ws.async_close(websocket::close_reason(websocket::close_code::try_again_later,
                                               "passid view: the page fell behind the stream"),
                       [self = shared_from_this()](beast::error_code) { self->close(); });
        return;
      } else {
        queue.push_back(std::move(text));
      }
      if (dropped != dropped_told && Clock::now() - last_told > std::chrono::seconds(1)) {
        dropped_told = dropped;
        last_told = Clock::now();
        std::ostringstream o;
        o << R"({"type":"status","text":"the page was slow: poses dropped","dropped":)" << dropped
          << "}";
        queue.push_back(std::make_shared<const std::string>(o.str()));
      }
      flush();
    }
    void flush() {
      if (writing || !open || closing || queue.empty()) return;
      writing = true;
      ws.text(true);
      ws.async_write(asio::buffer(*queue.front()),
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       self->writing = false;
                       if (ec) return self->close();
                       self->queue.pop_front();
                       self->flush();
                     });
    }
    void close() {
      if (impl.sessions.erase(id) > 0) impl.session_count = static_cast<int>(impl.sessions.size());
      open = false;
    }
  };

  struct HttpSession : std::enable_shared_from_this<HttpSession> {
    HttpSession(Impl& impl, tcp::socket socket) : impl(impl), stream(std::move(socket)) {}
    Impl& impl;
    beast::tcp_stream stream;
    beast::flat_buffer buffer;
    http::request<http::string_body> request;
    std::shared_ptr<http::response<http::string_body>> response;

    void read() {
      request = {};
      stream.expires_after(std::chrono::seconds(30));
      http::async_read(stream, buffer, request,
                       [self = shared_from_this()](beast::error_code ec, std::size_t) {
                         if (ec) return;
                         self->handle();
                       });
    }
    void handle() {
      if (websocket::is_upgrade(request)) {
        if (request.target() != "/ws") return reply(http::status::not_found, "no such stream\n");
        stream.expires_never();
        const int id = impl.next_id++;
        std::make_shared<WsSession>(impl, stream.release_socket(), id)->start(std::move(request));
        return;
      }
      if (request.method() != http::verb::get && request.method() != http::verb::head)
        return reply(http::status::method_not_allowed, "GET only\n");
      const std::string path = staticFile(impl.options.static_dir, std::string(request.target()));
      if (path.empty()) return reply(http::status::not_found, "not found\n");
      std::ifstream in(path, std::ios::binary);
      std::ostringstream body;
      body << in.rdbuf();
      reply(http::status::ok, body.str(), contentType(path));
    }
    void reply(http::status status, std::string body, const char* type = "text/plain") {
      response = std::make_shared<http::response<http::string_body>>(status, request.version());
      response->set(http::field::server, "passid view");
      response->set(http::field::content_type, type);
      response->set(http::field::cache_control, "no-store");
      response->keep_alive(request.keep_alive());
      response->body() = std::move(body);
      response->prepare_payload();
      http::async_write(stream, *response,
                        [self = shared_from_this()](beast::error_code ec, std::size_t) {
                          if (ec) return;
                          if (!self->response->keep_alive()) {
                            beast::error_code ignored;
                            self->stream.socket().shutdown(tcp::socket::shutdown_send, ignored);
                            return;
                          }
                          self->read();
                        });
    }
  };

  void accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec) return;  // the acceptor was closed
      std::make_shared<HttpSession>(*this, std::move(socket))->read();
      accept();
    });
  }
};

WebServer::WebServer(WebServerOptions options, WebServerHandlers handlers)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->handlers = std::move(handlers);
  const auto& o = impl_->options;
  if (!std::filesystem::is_regular_file(o.static_dir + "/index.html"))
    throw std::runtime_error("passid view: no index.html in the page's directory '" + o.static_dir +
                             "' (was the page built? see services/view/README.md)");
  beast::error_code ec;
  const auto address = asio::ip::make_address(o.address, ec);
  if (ec) throw std::runtime_error("passid view: --address '" + o.address + "': " + ec.message());
  const tcp::endpoint endpoint(address, o.port);
  auto& acceptor = impl_->acceptor;
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("passid view: cannot listen on " + o.address + ":" +
                             std::to_string(o.port) + ": " + ec.message());
  impl_->accept();
  impl_->thread = std::thread([this] { impl_->io.run(); });
}

WebServer::~WebServer() {
  asio::post(impl_->io, [this] {
    beast::error_code ignored;
    impl_->acceptor.close(ignored);
    for (auto& [id, s] : impl_->sessions) beast::get_lowest_layer(s->ws).close();
    impl_->sessions.clear();
  });
  // the sessions' handlers end with their sockets; stop() covers a page that never answers
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  impl_->io.stop();
  impl_->thread.join();
}

unsigned short WebServer::port() const {
  return impl_->acceptor.local_endpoint().port();
}

int WebServer::clients() const {
  return impl_->session_count.load();
}

void WebServer::send(int client, std::string text, bool droppable) {
  auto shared = std::make_shared<const std::string>(std::move(text));
  auto deliver = [this, client, shared, droppable] {
    const auto it = impl_->sessions.find(client);
    if (it != impl_->sessions.end()) it->second->enqueue(shared, droppable);
  };
  if (impl_->io.get_executor().running_in_this_thread()) return deliver();
  asio::post(impl_->io, std::move(deliver));
}

void WebServer::broadcast(std::string text, bool droppable) {
  auto shared = std::make_shared<const std::string>(std::move(text));
  auto deliver = [this, shared, droppable] {
    // a session that fails its write leaves the map inside enqueue: iterate over a copy
    const auto sessions = impl_->sessions;
    for (auto& [id, s] : sessions) s->enqueue(shared, droppable);
  };
  if (impl_->io.get_executor().running_in_this_thread()) return deliver();
  asio::post(impl_->io, std::move(deliver));
}

void WebServer::every(std::chrono::milliseconds period, std::function<void()> tick) {
  auto timer = std::make_shared<asio::steady_timer>(impl_->io);
  auto f = std::make_shared<std::function<void(beast::error_code)>>();
  *f = [timer, period, tick = std::move(tick), weak = std::weak_ptr(f)](beast::error_code ec) {
    if (ec) return;
    tick();
    timer->expires_at(timer->expiry() + period);
    if (auto self = weak.lock()) timer->async_wait(*self);
  };
  impl_->timers.push_back(f);
  asio::post(impl_->io, [timer, period, f] {
    timer->expires_after(period);
    timer->async_wait(*f);
  });
}

}  // namespace passid::view
