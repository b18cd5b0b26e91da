#pragma once
// `stipple preview`'s HTTP server (cpp-httplib), on 127.0.0.1 only: the page, the
// parameter model it builds its controls from, and the drawings of PreviewSession.
#include <memory>
#include <string>

#include "cli/preview_session.hpp"

namespace httplib {
class Server;
}

namespace stipple {

class PreviewServer {
 public:
  explicit PreviewServer(const std::string& image);  // UserError when the image cannot be read
  ~PreviewServer();
  PreviewServer(const PreviewServer&) = delete;
  PreviewServer& operator=(const PreviewServer&) = delete;

  // Binds 127.0.0.1:port (0: a free port) and returns the port; UserError when it cannot.
  int bind(int port);
  std::string address() const;  // http://127.0.0.1:PORT/
  void run();   // answers requests until stop()
  void stop();  // from any thread

 private:
  void addRoutes();
  PreviewSession session_;
  std::unique_ptr<httplib::Server> server_;
  std::string params_;
  int port_ = 0;
};

}  // namespace stipple
