#include "sw/cosim/fast_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "sim/fast/fast_csim.h"
#include "sim/fast/fast_frame.h"
#include "sw/fast/fast9.h"
#include "sw/fast/fast_accel_engine.h"

namespace covis::cosim {

namespace {

// Built with a stream: GCC 12 gives a false -Wrestrict on chains of std::string operator+ here.
std::string Diff(const char* what, const std::vector<FastCorner>& a, const std::vector<FastCorner>& b) {
  std::ostringstream out;
  auto describe = [&out](const FastCorner& c) { out << "(" << c.x << "," << c.y << " s" << int{c.score} << ")"; };
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    if (!(a[i] == b[i])) {
      out << what << " #" << i << " ";
      describe(a[i]);
      out << " vs ";
      describe(b[i]);
      return out.str();
    }
  }
  if (a.size() != b.size()) out << what << " " << a.size() << " vs " << b.size() << " corners";
  return out.str();
}

}  // namespace

FastCheck CheckFastOnImage(const cv::Mat& gray, uint32_t threshold, sim::FastTwin* twin) {
  FastCheck c;
  c.width = gray.cols;
  c.height = gray.rows;
  FastOptions fo;
  fo.threshold = static_cast<int>(threshold);
  const std::vector<FastCorner> golden = DetectFast9(gray, fo);
  const sim::FastAccelResult hls = sim::RunFastAccelCsim(gray, threshold);
  const sim::TwinResult rtl = twin->Run(sim::PackFrame(gray), gray.cols, gray.rows, threshold);
  c.golden_corners = golden.size();
  c.hls_corners = hls.corners.size();
  c.rtl_corners = rtl.corners.size();
  c.cycles = rtl.cycles;
  std::string why = Diff("HLS/golden", ToFastCorners(hls.corners), golden);
  if (why.empty()) why = Diff("RTL/golden", ToFastCorners(rtl.corners), golden);
  if (why.empty() && rtl.corner_count != golden.size()) why = "CORNER_COUNT " + std::to_string(rtl.corner_count);
  if (why.empty() && (rtl.status != 0 || hls.status != 0)) {
    why = "status RTL " + std::to_string(rtl.status) + " HLS " + std::to_string(hls.status);
  }
  if (why.empty() && !rtl.terminated) why = "RTL stream: " + rtl.stream_error;
  if (why.empty() && !hls.terminated) why = "HLS stream: " + hls.stream_error;
  c.mismatch = why;
  c.equal = why.empty();
  return c;
}

FastCheckTable::FastCheckTable(std::ostream& out, double clock_mhz) : out_(out), clock_mhz_(clock_mhz) {
  char line[160];
  std::snprintf(line, sizeof(line), "%-16s %-10s %8s  %-15s %10s %12s\n", "image", "size", "corners",
                "golden=HLS=RTL", "cycles", "cycles/pixel");
  out_ << line;
}

void FastCheckTable::Add(const std::string& image, const FastCheck& c) {
  const uint64_t pixels = static_cast<uint64_t>(c.width) * c.height;
  char size[32], line[256];
  std::snprintf(size, sizeof(size), "%dx%d", c.width, c.height);
  std::snprintf(line, sizeof(line), "%-16s %-10s %8zu  %-15s %10llu %12.4f", image.c_str(), size, c.golden_corners,
                c.equal ? "yes" : "NO", static_cast<unsigned long long>(c.cycles),
                pixels ? static_cast<double>(c.cycles) / static_cast<double>(pixels) : 0.0);
  out_ << line;
  if (!c.equal) out_ << "  " << c.mismatch;
  out_ << "\n";
  out_.flush();
  ++rows_;
  mismatches_ += c.equal ? 0 : 1;
  cycles_ += c.cycles;
  pixels_ += pixels;
}

int FastCheckTable::Finish() {
  char line[256];
  std::snprintf(line, sizeof(line),
                "%d image(s), %d mismatch(es); %llu cycles for %llu pixels = %.4f cycles/pixel; simulated fabric "
                "time at %.0f MHz: %.3f ms total, %.3f ms per image\n",
                rows_, mismatches_, static_cast<unsigned long long>(cycles_), static_cast<unsigned long long>(pixels_),
                pixels_ ? static_cast<double>(cycles_) / static_cast<double>(pixels_) : 0.0, clock_mhz_,
                static_cast<double>(cycles_) / (clock_mhz_ * 1e3),
                rows_ ? static_cast<double>(cycles_) / (clock_mhz_ * 1e3) / rows_ : 0.0);
  out_ << line;
  return mismatches_ == 0 ? 0 : 1;
}

}  // namespace covis::cosim
