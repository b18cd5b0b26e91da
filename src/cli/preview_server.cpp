#include "cli/preview_server.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "params/param_json.hpp"
#include "util/error.hpp"

namespace stipple {

namespace {

// The page: src/cli/preview_page.html, embedded at build time (cmake/preview_page.inc.in).
const char* const kPage =
#include "preview_page.inc"
    ;

void answerError(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(nlohmann::json{{"error", message}}.dump(-1, ' ', true), "application/json");
}

void answer(httplib::Response& res, const PreviewResult& r) {
  if (r.status != 200) return answerError(res, r.status, r.error);
  res.set_header("Cache-Control", "no-store");
  if (!r.reportJson.empty()) res.set_header("X-Stipple-Report", r.reportJson);
  res.set_content(r.body, r.contentType.c_str());
}

// The body of /api/render and /api/export: {"argv": ["stipple", IMAGE, ...], "format": "svg", "id": 7,
// "draft": false}; an export ignores id and draft.
struct DrawingRequest {
  std::vector<std::string> argv;
  std::string format;
  uint64_t id = 0;
  bool draft = false;  // a slider being dragged: relax 0
};

DrawingRequest parseDrawingRequest(const std::string& body) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (!j.is_object() || !j.contains("argv") || !j["argv"].is_array() || !j.contains("format") ||
      !j["format"].is_string())
    throw UserError("a request wants {\"argv\": [\"stipple\", ...], \"format\": \"svg\"}");
  DrawingRequest request;
  for (const nlohmann::json& word : j["argv"]) {
    if (!word.is_string()) throw UserError("every word of argv must be a string");
    request.argv.push_back(word.get<std::string>());
  }
  request.format = j["format"].get<std::string>();
  if (j.contains("id")) {
    if (!j["id"].is_number_unsigned()) throw UserError("id must be a whole number");
    request.id = j["id"].get<uint64_t>();
  }
  if (j.contains("draft")) {
    if (!j["draft"].is_boolean()) throw UserError("draft must be true or false");
    request.draft = j["draft"].get<bool>();
  }
  return request;
}

// The page and the requests come from this server's own origin: a Host naming another
// (a DNS rebinding page) is refused.
bool hostIsOurs(const httplib::Request& req, int port) {
  const std::string host = req.get_header_value("Host");
  const size_t colon = host.rfind(':');
  if (colon == std::string::npos || host.substr(colon + 1) != std::to_string(port)) return false;
  const std::string name = host.substr(0, colon);
  return name == "127.0.0.1" || name == "localhost";
}

}  // namespace

PreviewServer::PreviewServer(const std::string& image)
    : session_(image), server_(std::make_unique<httplib::Server>()), params_(parameterModelJson()) {
  addRoutes();
}

PreviewServer::~PreviewServer() = default;

void PreviewServer::addRoutes() {
  httplib::Server& s = *server_;
  s.set_payload_max_length(kMaxUploadBytes + (1u << 20));
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (hostIsOurs(req, port_)) return httplib::Server::HandlerResponse::Unhandled;
    answerError(res, 403, "this server answers only at " + address());
    return httplib::Server::HandlerResponse::Handled;
  });
  s.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(kPage, "text/html; charset=utf-8"); });
  s.Get("/api/params", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(params_, "application/json");
  });
  s.Get("/api/image", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(nlohmann::json{{"name", session_.imageName()}}.dump(-1, ' ', true), "application/json");
  });
  s.Get("/api/input", [this](const httplib::Request&, httplib::Response& res) { answer(res, session_.inputPicture()); });
  const auto drawing = [this](bool download) {
    return [this, download](const httplib::Request& req, httplib::Response& res) {
      DrawingRequest request;
      try {
        request = parseDrawingRequest(req.body);
      } catch (const UserError& e) {
        return answerError(res, 400, e.what());
      }
      if (!download) return answer(res, session_.render(request.argv, request.format, request.id, request.draft));
      const PreviewResult r = session_.exportFile(request.argv, request.format);
      const std::string stem = std::filesystem::path(session_.imageName()).stem().string();
      if (r.status == 200)
        res.set_header("Content-Disposition", "attachment; filename=\"" + stem + "." + request.format + "\"");
      answer(res, r);
    };
  };
  s.Post("/api/render", drawing(false));
  s.Post("/api/export", drawing(true));
  s.Post("/api/upload", [this](const httplib::Request& req, httplib::Response& res) {
    answer(res, session_.upload(req.get_param_value("name"), req.body));
  });
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;  // an answer of ours
    if (res.status == 413) return answerError(res, 413, "stipple: the file is larger than the preview's upload limit");
    answerError(res, res.status, res.status == 404 ? "not found" : "bad request");
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr error) {
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      answerError(res, 500, std::string("stipple: ") + e.what());
    } catch (...) {
      answerError(res, 500, "stipple: internal error");
    }
  });
}

int PreviewServer::bind(int port) {
  const int bound = port == 0 ? server_->bind_to_any_port("127.0.0.1")
                              : server_->bind_to_port("127.0.0.1", port) ? port : -1;
  if (bound <= 0) throw UserError("--port " + std::to_string(port) + ": cannot listen on 127.0.0.1 (in use?)");
  port_ = bound;
  return bound;
}

std::string PreviewServer::address() const {
  std::string address = "http://127.0.0.1:";
  address += std::to_string(port_);
  address += '/';
  return address;
}

void PreviewServer::run() { server_->listen_after_bind(); }

void PreviewServer::stop() { server_->stop(); }

}  // namespace stipple
