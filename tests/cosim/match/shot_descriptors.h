#pragma once
// Real SHOT352 descriptors for the matcher cosimulation: the PCL tutorial's model (milk.pcd) and scene
// (milk_cartoon_all_small_clorox.pcd) through sw/recognize (ComputeShotFeatures, tutorial settings), finite rows
// only, quantised with match::QuantizeU8 at its default scale. Computed once per process.

#include <opencv2/core.hpp>

namespace covis::test {

struct ShotSet {
  cv::Mat model;  // CV_8UC1, rows x 352 (empty when the data is missing)
  cv::Mat scene;
  cv::Mat model_float, scene_float;  // the finite CV_32F rows they were quantised from
};

const ShotSet& RealShotDescriptors();

}  // namespace covis::test
