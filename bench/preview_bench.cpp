// The preview's server-side answer to one slider change: POST /api/render over loopback
// to an in-process server, which parses the argv and runs the job (camera.png, 512^2).
// Compare with BM_MainJob (pipeline_bench.cpp), the same job without HTTP.
#include <benchmark/benchmark.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <thread>

#include "cli/preview_server.hpp"

namespace stipple {
namespace {

void BM_PreviewRequest(benchmark::State& state, const char* format, const char* relax, bool draft = false) {
  PreviewServer server(std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png");
  const int port = server.bind(0);
  std::thread serving([&server] { server.run(); });
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(600, 0);
  uint64_t id = 0;
  size_t bytes = 0;
  for (auto _ : state) {
    const nlohmann::json request{{"argv", {"stipple", std::string(STIPPLE_SOURCE_DIR) + "/samples/camera.png", "-n",
                                           std::to_string(state.range(0)), "--relax", relax}},
                                 {"format", format},
                                 {"id", ++id},
                                 {"draft", draft}};
    const httplib::Result r = client.Post("/api/render", request.dump(), "application/json");
    if (!r || r->status != 200) {
      state.SkipWithError("the request failed");
      break;
    }
    bytes = r->body.size();
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  server.stop();
  serving.join();
}
BENCHMARK_CAPTURE(BM_PreviewRequest, svg, "svg", "3")->Arg(20'000)->Arg(200'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PreviewRequest, png, "png", "3")->Arg(20'000)->Arg(200'000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PreviewRequest, png_relax0, "png", "0")->Arg(20'000)->Unit(benchmark::kMillisecond);
// The draft while a slider moves (relax 0, the dots sampled, an uncompressed PNG).
BENCHMARK_CAPTURE(BM_PreviewRequest, png_draft, "png", "3", true)->Arg(20'000)->Arg(200'000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace stipple
