#include "sim/fast/fast_csim.h"

#include <stdexcept>

#include "hls/fast/fast_accel.h"
#include "sim/fast/fast_frame.h"

namespace covis::sim {

FastAccelResult RunFastAccelCsimRaw(const std::vector<drivers::FastPixel>& beats, uint32_t width, uint32_t height,
                                    uint32_t threshold) {
  hls::stream<FastPixelBeat> src("src");
  for (const drivers::FastPixel& pixel : beats) {
    FastPixelBeat beat;
    beat.data = pixel.data;
    beat.user = pixel.user ? 1 : 0;
    beat.last = pixel.last ? 1 : 0;
    src.write(beat);
  }
  hls::stream<FastCornerBeat> out("corners");
  ap_uint<32> corner_count = 0;
  ap_uint<32> status = 0;
  fast_accel(src, out, width, height, threshold, corner_count, status);

  FastAccelResult result;
  result.pixels_consumed = beats.size() - src.size();
  result.corner_count = corner_count.to_uint();
  result.status = status.to_uint();
  drivers::FastCornerDecoder decoder;
  while (!out.empty()) {
    const FastCornerBeat beat = out.read();
    if (beat.keep != 0xFu || beat.strb != 0xFu) {
      throw std::logic_error("fast_accel C-sim: a corner beat with TKEEP/TSTRB not all ones (the RTL drives all ones)");
    }
    decoder.Push(beat.data.to_uint(), beat.last != 0);
  }
  result.corners = decoder.corners();
  result.terminated = decoder.terminated();
  result.stream_error = decoder.StreamError();
  return result;
}

FastAccelResult RunFastAccelCsim(const cv::Mat& gray, uint32_t threshold) {
  return RunFastAccelCsimRaw(PackFrame(gray), static_cast<uint32_t>(gray.cols), static_cast<uint32_t>(gray.rows),
                             threshold);
}

}  // namespace covis::sim
