// A video file written frame by frame through FFmpeg's libraries (libavcodec, libavformat):
// H.264 in MP4 where libavcodec has libx264, else VP9 in WebM. The only code that
// includes libav*. Output is deterministic: one encoder thread, bit-exact flags, no dates.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "render/image.h"

namespace amr {

struct VideoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct VideoFormat {
  const char* encoder;    // libavcodec's name for it
  const char* muxer;      // libavformat's
  const char* extension;  // of the file, without the dot
  const char* mime;       // for <video><source type=...>
};

// The format this libavcodec writes: H.264 in MP4 if it has libx264, else VP9 in WebM; throws
// VideoError if it has neither.
const VideoFormat& videoFormat();

class VideoEncoder {
 public:
  // Opens `path` for frames of width × height pixels (both even: 4:2:0 chroma halves them) at
  // `fps` frames a second. Throws VideoError.
  VideoEncoder(const std::string& path, int width_px, int height_px, int fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add(const Image& frame);  // the size given at opening; throws VideoError
  // Encodes what is buffered and closes the file; throws VideoError (a full disk shows here).
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace amr
