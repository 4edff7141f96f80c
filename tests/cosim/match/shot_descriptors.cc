#include "tests/cosim/match/shot_descriptors.h"

#include "sw/core/data_dir.h"
#include "sw/match/quantize.h"
#include "sw/recognize/shot_features.h"

namespace covis::test {

const ShotSet& RealShotDescriptors() {
  static const ShotSet set = [] {
    ShotSet s;
    const auto model = FindDataFile("pcl/milk.pcd");
    const auto scene = FindDataFile("pcl/milk_cartoon_all_small_clorox.pcd");
    if (!model || !scene) return s;
    s.model_float = ComputeShotFeatures(*model, ShotOptions::TutorialModel()).FiniteDescriptors();
    s.scene_float = ComputeShotFeatures(*scene, ShotOptions::TutorialScene()).FiniteDescriptors();
    const match::QuantizeOptions q;
    s.model = match::QuantizeU8(s.model_float, q);
    s.scene = match::QuantizeU8(s.scene_float, q);
    return s;
  }();
  return set;
}

}  // namespace covis::test
