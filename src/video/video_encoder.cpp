#include "video/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
}

#include <cstdint>

namespace amr {
namespace {

struct Option {
  const char* key;
  const char* value;
};
struct Codec {
  VideoFormat format;
  Option options[4];  // the encoder's speed and quality: fast, small for flat-shaded frames
};
// ultrafast: a frame encodes in well under a millisecond at the videos' size. CRF 28, not x264's
// default 23: the flat-shaded frames keep their text and edges sharp at about half the file size,
// and x264 spends a tenth less time a frame. VP9: libvpx's realtime mode at its fastest, CRF 32
// (its scale is not x264's).
const Codec kCodecs[] = {
    {{"libx264", "mp4", "mp4", "video/mp4"},
     {{"preset", "ultrafast"}, {"crf", "28"}, {nullptr, nullptr}, {nullptr, nullptr}}},
    {{"libvpx-vp9", "webm", "webm", "video/webm"},
     {{"deadline", "realtime"}, {"cpu-used", "8"}, {"crf", "32"}, {"b", "0"}}},
};

const Codec& chosenCodec() {
  static const Codec* chosen = [] {
    av_log_set_level(AV_LOG_ERROR);  // not x264's statistics on the terminal after every video
    for (const Codec& c : kCodecs)
      if (avcodec_find_encoder_by_name(c.format.encoder)) return &c;
    return static_cast<const Codec*>(nullptr);
  }();
  if (!chosen) throw VideoError("libavcodec has neither libx264 nor libvpx-vp9: no video");
  return *chosen;
}

// RGB to BT.601 limited-range 4:2:0 (what swscale gives by default and players assume for a
// video of this size), in 8-bit fixed point: Y of each pixel, Cb and Cr of each 2×2 block's mean.
// Compiled also for AVX2, chosen when the processor has it (integer arithmetic: the same bytes
// either way): its vector shuffles take the RGB triples eight at a time, five times faster than the
// baseline x86-64 build, which keeps them one at a time.
__attribute__((target_clones("avx2", "default"))) void rgbToYuv420(const Image& img, AVFrame* f) {
  const int w = img.width, h = img.height;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* p = img.at(0, y);
    std::uint8_t* out = f->data[0] + static_cast<ptrdiff_t>(y) * f->linesize[0];
    for (int x = 0; x < w; ++x, p += 3)
      out[x] = static_cast<std::uint8_t>(((66 * p[0] + 129 * p[1] + 25 * p[2] + 128) >> 8) + 16);
  }
  for (int y = 0; y < h / 2; ++y) {
    const std::uint8_t *p0 = img.at(0, 2 * y), *p1 = img.at(0, 2 * y + 1);
    std::uint8_t* cb = f->data[1] + static_cast<ptrdiff_t>(y) * f->linesize[1];
    std::uint8_t* cr = f->data[2] + static_cast<ptrdiff_t>(y) * f->linesize[2];
    for (int x = 0; x < w / 2; ++x, p0 += 6, p1 += 6) {
      const int r = p0[0] + p0[3] + p1[0] + p1[3], g = p0[1] + p0[4] + p1[1] + p1[4],
                b = p0[2] + p0[5] + p1[2] + p1[5];  // four pixels' sums
      // The offset 128 inside the shift: a non-negative sum, rounded at 512.
      cb[x] = static_cast<std::uint8_t>((-38 * r - 74 * g + 112 * b + (128 << 10) + 512) >> 10);
      cr[x] = static_cast<std::uint8_t>((112 * r - 94 * g - 18 * b + (128 << 10) + 512) >> 10);
    }
  }
}

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

const VideoFormat& videoFormat() { return chosenCodec().format; }

struct VideoEncoder::Impl {
  std::string path;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int width = 0, height = 0;
  int64_t next_pts = 0;
  bool file_open = false, finished = false;

  void check(int code, const char* what) const {
    if (code < 0) throw VideoError("'" + path + "': " + what + ": " + avError(code));
  }
  // Sends `f` (null: the end) and writes every packet the encoder has ready.
  void encode(const AVFrame* f) {
    check(avcodec_send_frame(enc, f), "encoding a frame");
    for (;;) {
      const int r = avcodec_receive_packet(enc, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "encoding a frame");
      packet->duration = 1;  // a frame's time: else MP4 gives the last frame none, drops it
      av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(fmt, packet), "writing a frame");
    }
  }
  ~Impl() {
    if (file_open) avio_closep(&fmt->pb);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    avformat_free_context(fmt);
  }
};

VideoEncoder::VideoEncoder(const std::string& path, int width_px, int height_px, int fps)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.width = width_px;
  m.height = height_px;
  if (width_px <= 0 || height_px <= 0 || width_px % 2 || height_px % 2 || fps <= 0)
    throw VideoError("'" + path + "': a video needs an even, positive size and a frame rate, got " +
                     std::to_string(width_px) + "x" + std::to_string(height_px) + " at " +
                     std::to_string(fps) + " fps");
  const Codec& codec = chosenCodec();
  m.check(avformat_alloc_output_context2(&m.fmt, nullptr, codec.format.muxer, path.c_str()),
          "choosing the container");
  m.fmt->flags |= AVFMT_FLAG_BITEXACT;  // no library version strings: the same run, the same bytes
  const AVCodec* c = avcodec_find_encoder_by_name(codec.format.encoder);
  m.stream = avformat_new_stream(m.fmt, nullptr);
  m.enc = avcodec_alloc_context3(c);
  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (!m.stream || !m.enc || !m.frame || !m.packet)
    throw VideoError("'" + path + "': out of memory");
  m.enc->width = width_px;
  m.enc->height = height_px;
  m.enc->time_base = AVRational{1, fps};
  m.enc->framerate = AVRational{fps, 1};
  m.enc->pix_fmt = AV_PIX_FMT_YUV420P;  // what every browser decodes
  m.enc->gop_size = 2 * fps;            // a key frame every 2 s: seeking stays quick
  m.enc->thread_count = 1;  // the run's threads render several videos at once; and deterministic
  m.enc->flags |= AV_CODEC_FLAG_BITEXACT;
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  for (const Option& o : codec.options)
    if (o.key)
      m.check(av_opt_set(m.enc, o.key, o.value, AV_OPT_SEARCH_CHILDREN), "setting an option");
  m.check(avcodec_open2(m.enc, c, nullptr), "opening the encoder");
  m.check(avcodec_parameters_from_context(m.stream->codecpar, m.enc), "describing the stream");
  m.stream->time_base = m.enc->time_base;
  m.frame->format = m.enc->pix_fmt;
  m.frame->width = width_px;
  m.frame->height = height_px;
  m.check(av_frame_get_buffer(m.frame, 0), "allocating a frame");
  m.check(avio_open(&m.fmt->pb, path.c_str(), AVIO_FLAG_WRITE), "opening the file");
  m.file_open = true;
  AVDictionary* mux = nullptr;
  if (std::string(codec.format.muxer) == "mp4")  // the index first: a browser plays at once
    av_dict_set(&mux, "movflags", "+faststart", 0);
  const int r = avformat_write_header(m.fmt, &mux);
  av_dict_free(&mux);
  m.check(r, "writing the header");
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::add(const Image& img) {
  Impl& m = *impl_;
  if (img.width != m.width || img.height != m.height)
    throw VideoError("'" + m.path + "': a frame of " + std::to_string(img.width) + "x" +
                     std::to_string(img.height) + " in a video of " + std::to_string(m.width) +
                     "x" + std::to_string(m.height));
  m.check(av_frame_make_writable(m.frame), "reusing a frame");
  rgbToYuv420(img, m.frame);
  m.frame->pts = m.next_pts++;
  m.encode(m.frame);
}

void VideoEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.finished = true;
  m.encode(nullptr);
  m.check(av_write_trailer(m.fmt), "writing the index");
  m.file_open = false;
  m.check(avio_closep(&m.fmt->pb), "closing the file");
}

}  // namespace amr
