#include "io/image_codec.hpp"

#include <dlfcn.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <OpenImageIO/oiioversion.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <new>
#include <optional>
#include <set>
#include <system_error>

#include "io/direct_readers.hpp"
#include "util/error.hpp"
#include "util/pixel_limit.hpp"
#include "util/text.hpp"

// Defined when this program links the codec's code itself (oiio_codec.cpp); null in the
// binary, which opens the module instead.
extern "C" const stipple::ImageCodec* stipple_oiio_codec() __attribute__((weak));

namespace stipple {
namespace {

constexpr const char* kModuleName = "stipple_oiio.so";

// Where the module may be: beside the executable (the build tree), in the library folder
// of the install it belongs to, beside the shared object holding this code (a Python
// module), then the library folder it was installed to.
std::vector<std::filesystem::path> moduleCandidates() {
  std::vector<std::filesystem::path> out;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    out.push_back(exe.parent_path() / kModuleName);
#ifdef STIPPLE_MODULE_FROM_BIN  // an installed tree moved elsewhere: bin/../lib/stipple
    out.push_back((exe.parent_path() / STIPPLE_MODULE_FROM_BIN / kModuleName).lexically_normal());
#endif
  }
  Dl_info self{};
  if (dladdr(reinterpret_cast<const void*>(&moduleCandidates), &self) != 0 && self.dli_fname != nullptr &&
      std::filesystem::path(self.dli_fname).is_absolute()) {  // never a folder relative to the working one
    const std::filesystem::path object = std::filesystem::path(self.dli_fname).parent_path() / kModuleName;
    if (std::find(out.begin(), out.end(), object) == out.end()) out.push_back(object);
  }
#ifdef STIPPLE_MODULE_DIR
  out.push_back(std::filesystem::path(STIPPLE_MODULE_DIR) / kModuleName);
#endif
  return out;
}

// Under an address-space limit (ulimit -v) the module's ~200 libraries may not fit, and
// one of them (log4cplus) starts a thread from its initialiser, whose failure there is
// std::terminate, past any handler. So the room is tried first, with a reservation that
// costs nothing (no access, no backing): loading added 402 MB of address space and 4
// threads on Debian 12's OpenImageIO 2.4 (VmSize before and after); 416 MB leaves a margin.
void requireRoomForTheModule() {
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return;
  constexpr size_t kModuleAddressSpace = size_t{416} << 20;
  void* room = mmap(nullptr, kModuleAddressSpace, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (room == MAP_FAILED) throw std::bad_alloc();
  munmap(room, kModuleAddressSpace);
}

const ImageCodec* openModule() {
  requireRoomForTheModule();
  std::string tried, reason = "not found";
  for (const std::filesystem::path& candidate : moduleCandidates()) {
    tried += (tried.empty() ? "" : ", ") + candidate.string();
    std::error_code error;
    if (!std::filesystem::exists(candidate, error)) continue;
    // Never closed: OpenImageIO keeps threads and caches until the process ends.
    void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      reason = firstLine(dlerror());
      break;
    }
    using Entry = const ImageCodec* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "stipple_oiio_codec"));
    if (entry == nullptr) {
      reason = candidate.string() + " has no entry point stipple_oiio_codec";
      break;
    }
    return entry();
  }
  throw UserError(std::string("cannot load the image module ") + kModuleName + " (" + reason +
                  "; looked in " + tried + "): reinstall stipple");
}

std::mutex g_loading;
std::atomic<const ImageCodec*> g_codec{nullptr};

}  // namespace

const ImageCodec& imageCodec() {
  if (const ImageCodec* codec = g_codec.load(std::memory_order_acquire)) return *codec;
  const std::lock_guard<std::mutex> lock(g_loading);
  if (const ImageCodec* codec = g_codec.load(std::memory_order_relaxed)) return *codec;
  const ImageCodec* codec = stipple_oiio_codec != nullptr ? stipple_oiio_codec() : openModule();
  g_codec.store(codec, std::memory_order_release);
  return *codec;
}

LinearImage readLinearImage(const std::string& path, const ReadOptions& options) {
  // PNG and JPEG without the module where the binary's own readers take them.
  if (std::optional<LinearImage> image = readDirectly(path, options, pixelLimit())) return std::move(*image);
  return imageCodec().read(path, options, pixelLimit());
}

cv::Size readDisplayedSize(const std::string& path) {
  if (std::optional<cv::Size> size = readSizeDirectly(path, pixelLimit())) return *size;
  return imageCodec().displayedSize(path, pixelLimit());
}

std::unique_ptr<ImageBands> openImageBands(const std::string& path, const ReadOptions& options, int bandRows) {
  return imageCodec().openBands(path, options, pixelLimit(), bandRows);
}

// OpenImageIO's "extension_list": "tiff:tif,tiff;openexr:exr;...".
const std::set<std::string>& readableImageExtensions() {
  static const std::set<std::string> extensions = [] {
    std::set<std::string> out;
    const std::string list = imageCodec().extensionList();
    for (size_t pos = 0; pos < list.size();) {
      const size_t end = std::min(list.find(';', pos), list.size());
      const std::string entry = list.substr(pos, end - pos);
      const size_t colon = entry.find(':');
      std::string exts = colon == std::string::npos ? entry : entry.substr(colon + 1);
      for (size_t p = 0; p <= exts.size();) {
        const size_t comma = std::min(exts.find(',', p), exts.size());
        if (comma > p) out.insert(lowercase(exts.substr(p, comma - p)).insert(0, 1, '.'));
        p = comma + 1;
      }
      pos = end + 1;
    }
    return out;
  }();
  return extensions;
}

const char* openImageIoBuiltVersion() { return OIIO_VERSION_STRING; }

}  // namespace stipple
