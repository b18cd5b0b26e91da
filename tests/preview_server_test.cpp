// The preview server's request handling, in-process over loopback (httplib::Client):
// drawings equal the command line's, its messages are the command line's, bad requests
// get an error answer and the server stays up.
#include "cli/preview_server.hpp"

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <fstream>
#include <set>
#include <thread>

#include "pipeline/stipple_job.hpp"
#include "test_support.hpp"

namespace stipple {
namespace {

using testing::TempDir;
using nlohmann::json;

std::vector<float> gradient(int w, int h) {
  std::vector<float> pixels;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) pixels.push_back(float(x + y) / float(w + h));
  return pixels;
}

class PreviewServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    image_ = dir_ / "ramp.png";
    testing::writeImage(image_, 64, 48, 1, gradient(64, 48));
    server_ = std::make_unique<PreviewServer>(image_);
    port_ = server_->bind(0);
    serving_ = std::thread([this] { server_->run(); });
  }
  void TearDown() override {
    server_->stop();
    serving_.join();
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(60, 0);
    return c;
  }
  httplib::Result render(const std::vector<std::string>& options, const std::string& format = "svg",
                         const char* path = "/api/render", bool draft = false) {
    std::vector<std::string> argv{"stipple", image_};
    argv.insert(argv.end(), options.begin(), options.end());
    return client().Post(path, json{{"argv", argv}, {"format", format}, {"id", ++id_}, {"draft", draft}}.dump(),
                         "application/json");
  }
  // What `stipple IMAGE OPTIONS -o cli.FORMAT` writes.
  std::string commandLineDrawing(const std::string& options, const std::string& format = "svg") {
    const std::string out = dir_ / ("cli." + format);
    EXPECT_EQ(testing::runStipple(testing::quoted(image_) + " " + options + " -o " + testing::quoted(out)).exitCode, 0);
    return testing::readFile(out);
  }
  static std::string errorOf(const httplib::Result& r) { return json::parse(r->body).at("error").get<std::string>(); }
  // What `stipple IMAGE OPTIONS` prints on stderr (its one line, without the newline).
  std::string commandLineError(const std::string& options) {
    const testing::RunResult run = testing::runStipple(testing::quoted(image_) + " " + options + " -o " +
                                                       testing::quoted(dir_ / "cli.svg"));
    EXPECT_NE(run.exitCode, 0);
    return run.err.substr(0, run.err.find('\n'));
  }

  TempDir dir_;
  std::string image_;
  std::unique_ptr<PreviewServer> server_;
  int port_ = 0;
  uint64_t id_ = 0;
  std::thread serving_;
};

size_t count(const std::string& text, const std::string& word) {
  size_t n = 0;
  for (size_t at = 0; (at = text.find(word, at)) != std::string::npos; at += word.size()) ++n;
  return n;
}

TEST_F(PreviewServerTest, ParamsListEveryStyleFilterAndThePointCount) {
  const auto r = client().Get("/api/params");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const json model = json::parse(r->body);
  const auto points = std::find_if(model["options"].begin(), model["options"].end(),
                                   [](const json& p) { return p["name"] == "points"; });
  ASSERT_NE(points, model["options"].end());
  EXPECT_EQ((*points)["flags"], json({"-n", "--points"}));
  EXPECT_EQ((*points)["scale"], "log");
  EXPECT_EQ((*points)["max"], double(kMaxPoints));
  std::set<std::string> styles, filters;
  for (const json& s : model["styles"]) styles.insert(s["name"].get<std::string>());
  for (const json& f : model["filters"]) filters.insert(f["name"].get<std::string>());
  EXPECT_TRUE(styles.count("dots") && styles.count("glyph"));
  EXPECT_TRUE(filters.count("blur") && filters.count("gamma"));
}

TEST_F(PreviewServerTest, DrawingEqualsWhatTheCommandLineWrites) {
  for (const std::string format : {"svg", "csv"}) {
    const auto r = render({"-n", "300", "--style", "squares", "--filter", "gamma=1.5"}, format);
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    const std::string out = dir_ / ("cli." + format);
    ASSERT_EQ(testing::runStipple(testing::quoted(image_) + " -n 300 --style squares --filter gamma=1.5 -o " +
                                  testing::quoted(out)).exitCode, 0);
    EXPECT_EQ(r->body, testing::readFile(out)) << format;
  }
  const auto svg = render({"-n", "300"});
  EXPECT_EQ(count(svg->body, "<circle"), 300u);
  const json report = json::parse(svg->get_header_value("X-Stipple-Report"));
  EXPECT_EQ(report["points"], 300);
  EXPECT_GE(report["relax_ms"].get<double>(), 0);
}

// The session keeps the maps, the points and the style while their inputs are unchanged:
// each change redraws only the stages after it, and every drawing is still the command line's.
TEST_F(PreviewServerTest, ChangesReuseTheStagesTheyLeaveValidAndStillEqualTheCommandLine) {
  struct Step {
    std::vector<std::string> options;
    bool maps, points, style;  // kept from the drawing before
  };
  const std::vector<Step> steps{
      {{"-n", "300"}, false, false, false},
      {{"-n", "300", "--style", "squares"}, true, true, false},
      {{"-n", "300", "--style", "squares", "--width", "40mm"}, true, true, true},
      {{"-n", "500", "--style", "squares"}, true, false, true},
      {{"-n", "500", "--style", "squares", "--filter", "gamma=1.5"}, false, false, true},
      {{"-n", "500", "--style", "squares", "--filter", "gamma=1.5", "--relax", "1"}, true, false, true},
      {{"-n", "500", "--filter", "gamma=1.5", "--relax", "1"}, true, true, false},
      {{"-n", "500", "--filter", "gamma=1.5", "--relax", "1", "--invert"}, false, false, true},  // invert is a filter too
  };
  for (const Step& step : steps) {
    std::string words;
    for (const std::string& w : step.options) words += w + " ";
    const auto r = render(step.options);
    ASSERT_EQ(r->status, 200) << r->body;
    const json kept = json::parse(r->get_header_value("X-Stipple-Report")).at("kept");
    EXPECT_EQ(kept["maps"], step.maps) << words;
    EXPECT_EQ(kept["points"], step.points) << words;
    EXPECT_EQ(kept["style"], step.style) << words;
    EXPECT_EQ(r->body, commandLineDrawing(words)) << words;
  }
}

// A draft (a slider being dragged) is --relax 0 with the table; the export is the full job.
TEST_F(PreviewServerTest, ADraftIsTheDrawingWithoutRelaxationAndTheExportIsFull) {
  const auto draft = render({"-n", "400"}, "svg", "/api/render", true);
  ASSERT_EQ(draft->status, 200) << draft->body;
  const json report = json::parse(draft->get_header_value("X-Stipple-Report"));
  EXPECT_EQ(report["draft"], true);
  EXPECT_EQ(report["relax_iterations"], 0);
  EXPECT_EQ(draft->body, commandLineDrawing("-n 400 --relax 0"));
  const std::string full = commandLineDrawing("-n 400");
  EXPECT_NE(draft->body, full);
  EXPECT_EQ(render({"-n", "400"}, "svg", "/api/export", true)->body, full);
  const auto settled = render({"-n", "400"});
  EXPECT_EQ(json::parse(settled->get_header_value("X-Stipple-Report"))["draft"], false);
  EXPECT_EQ(settled->body, full);
}

TEST_F(PreviewServerTest, ImportanceViewIsAPngAndExportIsADownload) {
  const auto importance = render({"-n", "100"}, "importance");
  ASSERT_EQ(importance->status, 200) << importance->body;
  EXPECT_EQ(importance->body.substr(1, 3), "PNG");
  const auto pdf = render({"-n", "100"}, "pdf", "/api/export");
  ASSERT_EQ(pdf->status, 200) << pdf->body;
  EXPECT_EQ(pdf->body.substr(0, 5), "%PDF-");
  EXPECT_EQ(pdf->get_header_value("Content-Disposition"), "attachment; filename=\"ramp.pdf\"");
}

TEST_F(PreviewServerTest, HugeCountsAndBadValuesGetTheCommandLinesMessage) {
  for (const std::string n : {"1000000000", "1e300", "nan", "-5"}) {
    const auto r = render({"-n", n});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400);
    EXPECT_EQ(errorOf(r), commandLineError("-n " + n)) << n;
  }
  const auto style = render({"--style-opt", "size=-3"});
  EXPECT_EQ(style->status, 400);
  EXPECT_EQ(errorOf(style), commandLineError("--style-opt size=-3"));
  const auto filter = render({"--filter", "blur=radius:1e9"});
  EXPECT_EQ(filter->status, 400);
  EXPECT_EQ(errorOf(filter), commandLineError("--filter blur=radius:1e9"));
}

TEST_F(PreviewServerTest, RequestsOutsideWhatItWasGivenAreRefused) {
  httplib::Client c = client();
  const auto other = c.Post("/api/render", json{{"argv", {"stipple", "/etc/passwd"}}, {"format", "svg"}, {"id", 1}}.dump(),
                            "application/json");
  EXPECT_EQ(other->status, 400);
  EXPECT_NE(errorOf(other).find("the preview draws"), std::string::npos);
  EXPECT_EQ(render({"-o", "/tmp/x.svg"})->status, 400);
  EXPECT_EQ(render({"--save-importance", "/tmp/x.png"})->status, 400);
  EXPECT_EQ(render({}, "exe")->status, 400);
  EXPECT_EQ(c.Post("/api/render", "not json", "application/json")->status, 400);
  EXPECT_EQ(c.Post("/api/render", R"({"argv": [1, 2], "format": "svg"})", "application/json")->status, 400);
  EXPECT_EQ(c.Post("/api/render", R"({"argv": ["ls", "-l"], "format": "svg", "id": 99})", "application/json")->status,
            400);
  for (const char* path : {"/../etc/passwd", "/api/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/ramp.png",
                           "/api/input/../../ramp.png", "/api/params/.."})
    EXPECT_EQ(c.Get(path)->status, 404) << path;
  httplib::Headers foreign{{"Host", "evil.example:" + std::to_string(port_)}};
  EXPECT_EQ(c.Get("/api/params", foreign)->status, 403);
  EXPECT_EQ(c.Get("/api/params")->status, 200);  // still up
}

TEST_F(PreviewServerTest, AnOlderRequestThanOneReceivedIsDropped) {
  httplib::Client c = client();
  const auto body = [&](int id) {
    return json{{"argv", {"stipple", image_, "-n", "50"}}, {"format", "svg"}, {"id", id}}.dump();
  };
  EXPECT_EQ(c.Post("/api/render", body(10), "application/json")->status, 200);
  EXPECT_EQ(c.Post("/api/render", body(5), "application/json")->status, 409);
  EXPECT_EQ(c.Post("/api/render", body(11), "application/json")->status, 200);
}

TEST_F(PreviewServerTest, ABrokenUploadGivesTheReadersMessageAndKeepsTheImage) {
  httplib::Client c = client();
  const auto broken = c.Post("/api/upload?name=broken.png", "not a png at all", "application/octet-stream");
  ASSERT_TRUE(broken);
  EXPECT_EQ(broken->status, 400);
  testing::writeImage(dir_ / "broken.png", 1, 1, 1, {0.f});
  std::ofstream(dir_ / "broken.png", std::ios::binary) << "not a png at all";
  const testing::RunResult cli = testing::runStipple(testing::quoted(dir_ / "broken.png") + " -o " +
                                                     testing::quoted(dir_ / "b.svg"));
  std::string expected = cli.err.substr(0, cli.err.find('\n'));
  expected.replace(expected.find(dir_ / "broken.png"), (dir_ / "broken.png").size(), "broken.png");
  EXPECT_EQ(errorOf(broken), expected);
  EXPECT_EQ(json::parse(c.Get("/api/image")->body)["name"], image_);
}

TEST_F(PreviewServerTest, AnUploadBecomesTheImageDrawn) {
  testing::writeImage(dir_ / "dark.png", 32, 32, 1, std::vector<float>(32 * 32, 0.2f));
  httplib::Client c = client();
  const auto up = c.Post("/api/upload?name=../../dark.png", testing::readFile(dir_ / "dark.png"), "image/png");
  ASSERT_EQ(up->status, 200) << up->body;
  EXPECT_EQ(json::parse(up->body)["name"], "dark.png");  // no folders in the name
  const auto r = c.Post("/api/render", json{{"argv", {"stipple", "dark.png", "-n", "40"}}, {"format", "svg"}, {"id", 1}}.dump(),
                        "application/json");
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_NE(r->body.find("viewBox=\"0 0 32 32\""), std::string::npos);
  EXPECT_EQ(render({"-n", "40"})->status, 400);  // the first image is no longer the one drawn
}

// 1000 requests at once from 8 connections: every one answered, the server still up.
TEST_F(PreviewServerTest, ABurstOfAThousandRequestsIsAllAnswered) {
  std::atomic<int> answered{0}, wrong{0};
  std::atomic<uint64_t> id{1000};
  std::vector<std::thread> clients;
  for (int t = 0; t < 8; ++t)
    clients.emplace_back([&, t] {
      httplib::Client c = client();
      for (int i = 0; i < 125; ++i) {
        int want = 0;
        const auto send = [&]() -> httplib::Result {
          switch ((t + i) % 5) {
            case 0: want = 404; return c.Get("/../etc/passwd");
            case 1: want = 200; return c.Get("/api/params");
            case 2:
              want = 400;
              return c.Post("/api/render",
                            json{{"argv", {"stipple", image_, "-n", "1e12"}}, {"format", "svg"}, {"id", ++id}}.dump(),
                            "application/json");
            case 3: want = 400; return c.Post("/api/render", "{", "application/json");
            default:
              want = 200;
              return c.Post("/api/render",
                            json{{"argv", {"stipple", image_, "-n", "20"}}, {"format", "svg"}, {"id", ++id}}.dump(),
                            "application/json");
          }
        };
        const httplib::Result r = send();
        // A drawing overtaken by a newer id is dropped, and told so.
        if (r && (want == 200 || want == 400) && (t + i) % 5 != 3 && r->status == 409) want = 409;
        if (r) ++answered;
        if (!r || r->status != want) ++wrong;
      }
    });
  for (std::thread& c : clients) c.join();
  EXPECT_EQ(answered, 1000);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(client().Get("/api/params")->status, 200);
}

TEST(PreviewCommandTest, AMissingImageIsOneLineAndNoServer) {
  const testing::RunResult r = testing::runStipple("preview /nonexistent/none.png --port 0");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/none.png"), std::string::npos) << r.err;
}

// A draft PNG is the command line's PNG of the same settings without relaxation,
// stored (--png-level 0), byte for byte: every PNG's dots are disc samples
// (render/disc_coverage.hpp), so the draft is not drawn in a cheaper way of its own. At
// 20 000 points on a 512^2 photo and at 200 000 (dots smaller than a pixel).
TEST(PreviewDraftPng, ADraftPngIsTheCommandLinesPngWithoutRelaxation) {
  const std::string photo = testing::samplePath("camera.png");
  PreviewServer server(photo);
  const int port = server.bind(0);
  std::thread serving([&server] { server.run(); });
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(120, 0);
  const TempDir dir;
  for (const int points : {20000, 200000}) {
    const json request{{"argv", {"stipple", photo, "-n", std::to_string(points)}}, {"format", "png"},
                       {"id", points}, {"draft", true}};
    const auto draft = client.Post("/api/render", request.dump(), "application/json");
    ASSERT_TRUE(draft && draft->status == 200);
    const std::string fullPath = dir / "full.png";
    ASSERT_EQ(testing::runStipple(testing::quoted(photo) + " -n " + std::to_string(points) +
                                  " --relax 0 --png-level 0 -o " + testing::quoted(fullPath)).exitCode, 0);
    EXPECT_TRUE(draft->body == testing::readFile(fullPath)) << points << " points";
    const std::string relaxedPath = dir / "relaxed.png";
    ASSERT_EQ(testing::runStipple(testing::quoted(photo) + " -n " + std::to_string(points) + " --png-level 0 -o " +
                                  testing::quoted(relaxedPath)).exitCode, 0);
    EXPECT_FALSE(draft->body == testing::readFile(relaxedPath)) << "the draft is not relaxed";
  }
  server.stop();
  serving.join();
}

}  // namespace
}  // namespace stipple
