#pragma once
// One image too large for memory, sampled band by band (docs/cluster.md): the image is
// read in bands of rows through the image module's band reader, each band sampled with
// the whole image's domain and magnitude (the sampler's root is anchored in image
// coordinates), moved by the relaxation table with a halo of neighbouring rows, and its
// marks written before the next band is read. Memory holds one band, not the image.
//
// Passes: the first reads every band for what the marks and -n need (the map's
// integral, the candidates' ratios value / I, the point count); the second samples and
// draws. A tile run (--tile K/N) draws only its share of the bands, with the same first
// pass (computed, or read from --stream-plan), so `stipple merge` joins the tiles into
// the bytes one streamed run writes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/geometry.hpp"
#include "pipeline/stipple_job.hpp"

namespace stipple {

struct TileChoice {
  int index = 1, count = 1;  // tile K of N, 1 <= K <= N
};
// "K/N" as --tile takes it. Throws UserError.
TileChoice parseTile(const std::string& text);

struct StreamOptions {
  int bandRows = 0;      // rows a band (--band-rows)
  TileChoice tile;       // --tile
  std::string planPath;  // --stream-plan: read when it exists, else written
};

// What the first pass finds for one layer (an ink of a colour mode): the same for every
// tile of one image and request.
struct StreamPlan {
  int width = 0, height = 0, bandRows = 0;
  std::string request;      // "n=20000" or "m=1e+07": a plan answers one request
  double integral = 0;      // Σ I over the picture, band by band
  double magnitude = 0;     // sampling magnitude (-m; for -n the candidates')
  double cutRatio = 0;      // -n: a candidate is kept when (ratio, value) < (cutRatio, cutValue)
  uint64_t cutValue = 0;
  bool cut = false;         // false: every candidate is kept
  size_t points = 0;        // in the whole layer
  // Not in the file: the layer's ink (inksOf's index) and its shift in the tiling (inkShift).
  size_t ink = 0;
  Vec2 inkShift;
};
std::string formatStreamPlan(const StreamPlan& plan);
StreamPlan parseStreamPlan(const std::string& text, const std::string& path);

// Bands [first, last) of tile K/N among `bands`.
std::pair<int, int> tileBands(int bands, TileChoice tile);

// Streams `input` to `output` (.svg, .csv, .pdf or .png). Every style streams: a band's
// map is read with the rows its style reads around the band's points (StyleInfo::
// bandNeeds: the orientation's structure tensor), and strokes' automatic width is summed
// from every band's mark areas in a pass of its own, so the marks are the in-memory run's.
// Colour modes stream too, one layer an ink: each band is read once and separated into
// every ink's rows, each layer sampled with the whole image's domain moved by its ink's
// shift and its own plan (-n: N shared among the inks by their integrals, as in memory).
// UserError for what cannot be streamed: colour modes with --tile or --stream-plan or
// strokes' automatic width, filters that need the whole
// picture (BandChain), relaxation iterations (--relax 0), style options that need every
// mark (calibrate, modulate; calibrate is on by default for ellipses, strokes and glyph,
// modulate for glyph), a PNG or PDF of marks other than dots, --plotter.
StippleReport runStreamedJob(const std::string& input, const std::string& output, const StippleJob& job,
                             const StreamOptions& stream);

}  // namespace stipple
