// Culling: two-view points that the following keyframes do not confirm leave the map (see
// VisualOdometryOptions::cull_unconfirmed_after).
#include "sw/sfm/visual_odometry.h"

namespace covis::sfm {

int VisualOdometry::CullUnconfirmedPoints(int keyframe) {
  const int created_at = keyframe - options_.cull_unconfirmed_after;
  // The initial map is not culled: the keyframes right after it are what all later structure is built from.
  if (options_.cull_unconfirmed_after <= 0 || created_at <= segment_first_keyframe_) return 0;
  int culled = 0;
  for (int p : map_.keyframes[created_at].point_of) {
    if (p < 0) continue;
    MapPoint& mp = map_.points[p];
    // Created at `created_at` = its second (newer) view is that keyframe; nothing has observed it since.
    if (mp.bad || mp.observations.size() != 2 || mp.observations[1].keyframe != created_at) continue;
    for (const Observation& o : mp.observations) map_.keyframes[o.keyframe].point_of[o.keypoint] = -1;
    mp.observations.clear();
    mp.bad = true;
    ++culled;
  }
  return culled;
}

}  // namespace covis::sfm
