#pragma once
// What the preview server does for a request, without HTTP: the page's settings come
// as the argv of the equivalent `stipple` command, are parsed by the main command's own
// options (cli/app.hpp) into its job, and run through the same pipeline and writers
// (runStippleJob) into a private folder, whose bytes are the answer.
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "cli/preview_pipeline.hpp"

namespace stipple {

struct PreviewResult {
  int status = 200;          // 200, 400 (the command line's message in `error`), 409 (superseded)
  std::string body;          // the file's bytes
  std::string contentType;
  std::string error;         // "stipple: ..." as the command line prints it
  std::string reportJson;    // points, per-stage milliseconds, warnings
};

// The image the preview draws: its name as the command line gives it, and the file.
struct PreviewImage {
  std::string name;
  std::filesystem::path path;
};

inline constexpr size_t kMaxUploadBytes = 256u << 20;

class PreviewSession {
 public:
  // Throws UserError when `image` cannot be read as an image (the command line's message).
  explicit PreviewSession(const std::string& image);
  ~PreviewSession();  // removes the private folder
  PreviewSession(const PreviewSession&) = delete;
  PreviewSession& operator=(const PreviewSession&) = delete;

  // The drawing (format svg, png, pdf, csv) or the importance map (format "importance",
  // a PNG) of `argv` ("stipple" IMAGE OPTIONS...). A request whose id is lower than one
  // already received is dropped (409) before it starts: only the latest counts.
  // A draft (while a slider is dragged) is the same drawing without the relaxation
  // iterations (--relax 0, the table kept); its report says "draft": true.
  // Drawn through PreviewPipeline, which keeps what the change left valid.
  PreviewResult render(const std::vector<std::string>& argv, const std::string& format, uint64_t requestId,
                       bool draft = false);
  // The same for a download (the export buttons): never dropped.
  PreviewResult exportFile(const std::vector<std::string>& argv, const std::string& format);
  // Makes the upload the image drawn, once it reads as an image; else the message.
  PreviewResult upload(const std::string& fileName, const std::string& bytes);
  // The current image as an sRGB PNG (at most kInputPreviewSide pixels a side).
  PreviewResult inputPicture();
  std::string imageName();

 private:
  enum class Mode { Export, Full, Draft };
  PreviewResult run(const std::vector<std::string>& argv, const std::string& format, Mode mode);
  std::string userMessage(const std::exception& error, const std::vector<std::string>& arguments) const;
  void loadInputPicture(const PreviewImage& image);

  std::filesystem::path folder_;
  std::mutex lock_;  // one job at a time: they share the folder and the pixel limit
  PreviewImage image_;
  PreviewPipeline pipeline_;
  std::string inputPng_;
  uint64_t latestRequest_ = 0;
  std::mutex latestLock_;
  double pixelLimit_;
  unsigned uploads_ = 0;
};

}  // namespace stipple
