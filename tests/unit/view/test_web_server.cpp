// The viewer's server with a real HTTP client and a real WebSocket client (Boost.Beast's, sync).
#include <gtest/gtest.h>

#include <atomic>
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "passid/view/web_server.hpp"

namespace fs = std::filesystem;
namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

fs::path pageDir() {
  const fs::path d = fs::path(::testing::TempDir()) / ("view_page_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "index.html") << "<html>passid</html>";
  std::ofstream(d / "view.js") << "console.log(1);";
  std::ofstream(d.parent_path() / "secret.txt") << "no";
  return d;
}

std::pair<int, std::string> get(unsigned short port, const std::string& target) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  http::request<http::empty_body> req(http::verb::get, target, 11);
  req.set(http::field::host, "127.0.0.1");
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  http::read(stream, buffer, res);
  return {static_cast<int>(res.result_int()), res.body()};
}

}  // namespace

TEST(WebServer, ServesThePageFilesOnlyAndSaysWhyItCannotStart) {
  const auto dir = pageDir();
  passid::view::WebServer server({"127.0.0.1", 0, dir.string()}, {});
  EXPECT_EQ(get(server.port(), "/"), std::make_pair(200, std::string("<html>passid</html>")));
  EXPECT_EQ(get(server.port(), "/view.js?x=1").first, 200);
  EXPECT_EQ(get(server.port(), "/missing.js").first, 404);
  EXPECT_EQ(get(server.port(), "/../secret.txt").first, 404);
  EXPECT_EQ(get(server.port(), "/%2e%2e/secret.txt").first, 404);
  EXPECT_EQ(get(server.port(), "/.hidden").first, 404);
  try {
    passid::view::WebServer taken({"127.0.0.1", server.port(), dir.string()}, {});
    FAIL() << "a second server on the same port started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1:"), std::string::npos);
  }
  EXPECT_THROW(passid::view::WebServer({"127.0.0.1", 0, (dir / "nothing").string()}, {}),
               std::runtime_error);
  EXPECT_THROW(passid::view::WebServer({"not-an-address", 0, dir.string()}, {}),
               std::runtime_error);
}

TEST(WebServer, APageGetsWhatOnOpenSendsThenBroadcastsInOrderAndIsHeard) {
  const auto dir = pageDir();
  std::mutex m;
  std::vector<std::string> heard;
  passid::view::WebServer* self = nullptr;
  passid::view::WebServer server({"127.0.0.1", 0, dir.string()},
                                 {[&](int client) { self->send(client, "hello"); },
                                  [&](int, const std::string& text) {
                                    std::lock_guard<std::mutex> l(m);
                                    heard.push_back(text);
                                  }});
  self = &server;
  std::atomic<int> ticks{0};
  server.every(std::chrono::milliseconds(10), [&] {
    if (server.clients() > 0 && ticks < 50) server.broadcast("tick " + std::to_string(ticks++));
  });
  asio::io_context io;
  websocket::stream<tcp::socket> ws(io);
  asio::connect(ws.next_layer(),
                tcp::resolver(io).resolve("127.0.0.1", std::to_string(server.port())));
  ws.handshake("127.0.0.1", "/ws");
  beast::flat_buffer b;
  ws.read(b);
  EXPECT_EQ(beast::buffers_to_string(b.data()), "hello");
  for (int i = 0; i < 50; ++i) {
    b.consume(b.size());
    ws.read(b);
    ASSERT_EQ(beast::buffers_to_string(b.data()), "tick " + std::to_string(i));
  }
  ws.write(asio::buffer(std::string(R"({"type":"set_param"})")));
  for (int i = 0; i < 100; ++i) {
    {
      std::lock_guard<std::mutex> l(m);
      if (!heard.empty()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::lock_guard<std::mutex> l(m);
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_EQ(heard[0], R"({"type":"set_param"})");
  EXPECT_EQ(server.clients(), 1);
}

TEST(WebServer, AnUpgradeElsewhereThanWsIsRefused) {
  const auto dir = pageDir();
  passid::view::WebServer server({"127.0.0.1", 0, dir.string()}, {});
  asio::io_context io;
  websocket::stream<tcp::socket> ws(io);
  asio::connect(ws.next_layer(),
                tcp::resolver(io).resolve("127.0.0.1", std::to_string(server.port())));
  EXPECT_ANY_THROW(ws.handshake("127.0.0.1", "/other"));
}

TEST(WebServer, ASlowPageLosesPosesCountedAndIsToldThenIsClosedRatherThanGivenHoles) {
  const auto dir = pageDir();
  passid::view::WebServerOptions options{"127.0.0.1", 0, dir.string()};
  options.max_queue = 4;
  passid::view::WebServer server(options, {});
  asio::io_context io;
  websocket::stream<tcp::socket> ws(io);
  asio::connect(ws.next_layer(),
                tcp::resolver(io).resolve("127.0.0.1", std::to_string(server.port())));
  ws.handshake("127.0.0.1", "/ws");
  for (int i = 0; i < 100 && server.clients() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  // 400 droppable frames of 256 KB while the page reads nothing: far beyond the socket buffers,
  // so the queue fills and poses are dropped
  const std::string big(256 * 1024, 'x');
  for (int i = 0; i < 400; ++i) server.broadcast(big, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  server.broadcast("after");  // the count so far is told right behind it (more than 1 s later)
  int frames = 0;
  long dropped = 0;
  bool after = false;
  for (int i = 0; i < 1000; ++i) {
    beast::flat_buffer b;
    ws.read(b);
    const std::string text = beast::buffers_to_string(b.data());
    if (text.rfind(R"({"type":"status")", 0) == 0) {
      dropped = std::max(dropped, std::stol(text.substr(text.find("\"dropped\":") + 10)));
      if (after) break;
    } else if (text == "after") {
      after = true;
    } else {
      ++frames;
    }
  }
  ASSERT_TRUE(after);
  EXPECT_GT(dropped, 0) << "no drop was told to the page";
  EXPECT_EQ(frames + dropped, 400) << "every pose either arrived or was counted dropped";
  // what may not be dropped is queued up to 16 x max_queue, then the page is closed with a reason
  for (int i = 0; i < 200; ++i) server.broadcast(big, false);
  beast::error_code ec;
  for (int i = 0; i < 1000 && !ec; ++i) {
    beast::flat_buffer b;
    ws.read(b, ec);
  }
  EXPECT_EQ(ec, websocket::error::closed) << ec.message();
  EXPECT_EQ(ws.reason().code, websocket::close_code::try_again_later);
  EXPECT_NE(std::string(ws.reason().reason.c_str()).find("fell behind"), std::string::npos);
}

namespace {
/// A source whose every message throws, as a handler would on a malformed page message.
struct Thrower {
  std::atomic<int> ticks{0};
  void onOpen(int) {}
  void onMessage(int, const std::string& text) { throw std::runtime_error("cannot read " + text); }
  void tick() { ++ticks; }
};
}  // namespace

TEST(WebServer, AHandlerThatThrowsIsToldToThePageAndTheServerGoesOn) {
  const auto dir = pageDir();
  Thrower source;
  auto server = passid::view::serveSource({"127.0.0.1", 0, dir.string()}, &source);
  asio::io_context io;
  websocket::stream<tcp::socket> ws(io);
  asio::connect(ws.next_layer(),
                tcp::resolver(io).resolve("127.0.0.1", std::to_string(server->port())));
  ws.handshake("127.0.0.1", "/ws");
  for (const std::string m : {"one", "two"}) {
    ws.write(asio::buffer(m));
    beast::flat_buffer b;
    ws.read(b);
    const std::string text = beast::buffers_to_string(b.data());
    EXPECT_NE(text.find("passid view: a page's message: cannot read " + m), std::string::npos)
        << text;
  }
  const int before = source.ticks;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_GT(source.ticks.load(), before) << "the server's thread stopped";
}
