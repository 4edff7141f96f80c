#include "hls/fast/fast_csim.h"

#include "hls/fast/fast_accel.h"
#include "sw/core/error.h"

namespace covis {

std::vector<FastPixelBeat> PackFrame(const cv::Mat& gray) {
  if (gray.empty()) throw InputError("FAST accelerator input: empty image");
  if (gray.type() != CV_8UC1) {
    throw InputError("FAST accelerator input: expected an 8-bit single-channel image, got type " +
                     std::to_string(gray.type()));
  }
  std::vector<FastPixelBeat> beats;
  beats.reserve(static_cast<size_t>(gray.rows) * gray.cols);
  for (int y = 0; y < gray.rows; ++y) {
    const uint8_t* row = gray.ptr<uint8_t>(y);
    for (int x = 0; x < gray.cols; ++x) {
      FastPixelBeat beat;
      beat.data = row[x];
      beat.user = (x == 0 && y == 0) ? 1 : 0;
      beat.last = (x == gray.cols - 1) ? 1 : 0;
      beats.push_back(beat);
    }
  }
  return beats;
}

void FastCornerDecoder::Push(uint32_t data, bool last) {
  if (!error_.empty()) return;
  if (terminated_) {
    error_ = "beat after the terminator (data 0x" + std::to_string(data) + ")";
    return;
  }
  if (FastIsTerminator(data)) {
    if (!last) {
      error_ = "terminator record without TLAST after " + std::to_string(corners_.size()) + " corners";
      return;
    }
    terminated_ = true;
    return;
  }
  if (last) {
    error_ = "TLAST on a corner record (index " + std::to_string(corners_.size()) + ") instead of the terminator";
    return;
  }
  const FastRecord r = FastUnpackCorner(data);
  corners_.push_back({static_cast<int32_t>(r.x), static_cast<int32_t>(r.y), static_cast<uint8_t>(r.score)});
}

FastAccelResult RunFastAccelCsimRaw(const std::vector<FastPixelBeat>& beats, uint32_t width, uint32_t height,
                                    uint32_t threshold) {
  hls::stream<FastPixelBeat> src("src");
  for (const auto& beat : beats) src.write(beat);
  hls::stream<FastCornerBeat> out("corners");
  ap_uint<32> corner_count = 0;
  ap_uint<32> status = 0;
  fast_accel(src, out, width, height, threshold, corner_count, status);

  FastAccelResult result;
  result.pixels_consumed = beats.size() - src.size();
  result.corner_count = corner_count.to_uint();
  result.status = status.to_uint();
  FastCornerDecoder decoder;
  while (!out.empty()) {
    const FastCornerBeat beat = out.read();
    decoder.Push(beat.data.to_uint(), beat.last != 0);
  }
  result.corners = decoder.corners();
  result.terminated = decoder.terminated();
  result.stream_error = decoder.terminated() ? "" : (decoder.error().empty() ? "no terminator" : decoder.error());
  return result;
}

FastAccelResult RunFastAccelCsim(const cv::Mat& gray, uint32_t threshold) {
  return RunFastAccelCsimRaw(PackFrame(gray), static_cast<uint32_t>(gray.cols), static_cast<uint32_t>(gray.rows),
                             threshold);
}

}  // namespace covis
