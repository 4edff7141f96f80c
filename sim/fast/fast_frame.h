#pragma once
// An 8-bit grey image as the FAST kernel's pixel stream (drivers/fast/fast_records.h), for the C-simulation runner
// and the RTL twin, which both consume exactly these beats.

#include <vector>

#include <opencv2/core.hpp>

#include "drivers/fast/fast_records.h"

namespace covis::sim {

// One beat per pixel, raster order, TUSER on the first pixel, TLAST at every line end. Requires a non-empty
// CV_8UC1 image (InputError otherwise); does not check the size against the IP's limits (the kernel does).
std::vector<drivers::FastPixel> PackFrame(const cv::Mat& gray);

}  // namespace covis::sim
