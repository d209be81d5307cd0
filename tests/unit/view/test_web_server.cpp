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
