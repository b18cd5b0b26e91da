#include "cli/preview_command.hpp"

#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/preview_server.hpp"
#include "params/param_cli.hpp"

namespace stipple {

namespace {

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

std::vector<Param> previewParams() {
  return {
      textParam("image", "The image to draw (another can be dropped on the page)").byPosition().mandatory(),
      integerParam("port", "TCP port on 127.0.0.1; 0 picks a free one", 8080, 0, 65535).spelled({"--port"}),
  };
}

void registerPreviewCommand(CLI::App& app) {
  auto values = std::make_shared<ParamValues>(previewParams(), "preview", "option");
  CLI::App* sub = app.add_subcommand("preview", kPreviewSummary);
  addParamOptions(*sub, *values);
  sub->callback([values] {
    PreviewServer server(values->text("image"));
    server.bind(values->integer("port"));
    std::cout << server.address() << std::endl;  // the one line a script waits for
    serveUntilSignalled(server);
  });
}

}  // namespace stipple
