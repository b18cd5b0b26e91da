#include "cli/preview_command.hpp"

#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/preview_server.hpp"

namespace stipple {

namespace {

struct PreviewCommand {
  std::string image;
  int port = 8080;
};

// Ctrl-C or a TERM stops the server cleanly, so that its private folder is removed.
void serveUntilSignalled(PreviewServer& server) {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);  // the server's threads inherit the mask
  std::thread serving([&server] { server.run(); });
  int received = 0;
  sigwait(&signals, &received);
  server.stop();
  serving.join();
}

}  // namespace

void registerPreviewCommand(CLI::App& app) {
  auto command = std::make_shared<PreviewCommand>();
  CLI::App* sub = app.add_subcommand("preview", "Tune a stipple in the browser: a local page with live controls "
                                                "(http://127.0.0.1:PORT/, loopback only)");
  sub->add_option("image", command->image, "The image to draw (another can be dropped on the page)")->required();
  sub->add_option("--port", command->port, "TCP port on 127.0.0.1; 0 picks a free one (default 8080)")
      ->check(CLI::Range(0, 65535));
  sub->callback([command] {
    PreviewServer server(command->image);
    server.bind(command->port);
    std::cout << server.address() << std::endl;  // the one line a script waits for
    serveUntilSignalled(server);
  });
}

}  // namespace stipple
