// A video file read back with libavformat and libavcodec, every frame as RGB: what a player gets.
// Test-only: the program's only libav* user is src/video/.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <stdexcept>
#include <string>
#include <vector>

#include "render/image.h"

namespace amr::test {

struct DecodedVideo {
  std::string codec;
  double duration_s = 0;  // the container's
  double fps = 0;         // the stream's average frame rate
  std::vector<Image> frames;
};

inline DecodedVideo decodeVideo(const std::string& path) {
  DecodedVideo out;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0)
    throw std::runtime_error("libavformat cannot open " + path);
  if (avformat_find_stream_info(fmt, nullptr) < 0) throw std::runtime_error("no stream info");
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) throw std::runtime_error("no video stream in " + path);
  AVStream* st = fmt->streams[s];
  const AVCodec* dec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, st->codecpar);
  if (avcodec_open2(ctx, dec, nullptr) < 0) throw std::runtime_error("cannot open the decoder");
  out.codec = dec->name;
  out.duration_s = static_cast<double>(fmt->duration) / AV_TIME_BASE;
  out.fps = av_q2d(st->avg_frame_rate);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* f = av_frame_alloc();
  SwsContext* sws = nullptr;
  const auto drain = [&] {
    while (avcodec_receive_frame(ctx, f) == 0) {
      Image img;
      img.width = f->width;
      img.height = f->height;
      img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
      sws = sws_getCachedContext(sws, f->width, f->height, static_cast<AVPixelFormat>(f->format),
                                 f->width, f->height, AV_PIX_FMT_RGB24, SWS_POINT, nullptr, nullptr,
                                 nullptr);
      uint8_t* dst[1] = {img.rgb.data()};
      const int stride[1] = {3 * img.width};
      sws_scale(sws, f->data, f->linesize, 0, f->height, dst, stride);
      out.frames.push_back(std::move(img));
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s && avcodec_send_packet(ctx, pkt) == 0) drain();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  drain();
  sws_freeContext(sws);
  av_frame_free(&f);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return out;
}

}  // namespace amr::test
