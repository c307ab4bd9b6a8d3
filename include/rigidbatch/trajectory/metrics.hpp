#pragma once
// Trajectory metrics with the semantics of the evo project (github.com/MichaelGrupp/evo), computed
// with the library's kernels in double precision.
//
//   associate   pairs an estimate with a reference by timestamp: every pose of the shorter stream
//               is matched to the nearest stamp of the longer one (the earlier on a tie) and kept
//               when |difference| <= max_diff; a pose of the longer one may serve several pairs.
//   align       Umeyama's least-squares fit (Eigen::umeyama) of the estimate's positions onto the
//               reference's: a rotation and translation (se3) or also a scale (sim3).
//   ape         the translation part of ref_i^-1 est_i, i.e. |p_est,i - p_ref,i| after alignment.
//   rpe         over the frame pairs (0, d), (d, 2d), ... (evo's default, not all pairs):
//               E = (ref_i^-1 ref_j)^-1 (est_i^-1 est_j); the error is |t(E)| (trans) or the
//               angle of E's rotation (angle_rad, angle_deg). On matrix streams by se3_relative
//               and so3_log; on quaternion streams (both ref and est) by tq_relative and
//               quat_to_rotvec, the same errors to rounding and faster (7 planes a pose, not 12).
// Every other input is a trajectory in the matrix representation (to_matrix() converts).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "rigidbatch/trajectory/trajectory.hpp"

#pragma GCC visibility push(default)
namespace rigidbatch::trajectory {

struct statistics {
  std::size_t pairs = 0;  // number of errors the statistics are over
  double rmse = 0, mean = 0, median = 0, std = 0, min = 0, max = 0;
};
// Over any list of errors (population standard deviation; the median of an even count is the
// mean of the two middle values). Throws rigidbatch::error for an empty list.
statistics compute_statistics(const std::vector<double>& errors);

struct association {
  std::vector<std::size_t> ref, est;  // indices, pair k = (ref[k], est[k])
};
// Throws rigidbatch::error when the stamps are not sorted (repeated stamps are allowed: real
// ground truth has them), or no pair is found.
association associate(const std::vector<double>& ref_stamps, const std::vector<double>& est_stamps,
                      double max_diff);
// Pairs by index (KITTI: no stamps), the shorter length.
association associate_by_index(std::size_t ref_size, std::size_t est_size);
// The poses of the pairs, in pair order.
pose_stream<double> select(const pose_stream<double>& tr, const std::vector<std::size_t>& index);

enum class alignment { none, se3, sim3 };
struct similarity {
  std::array<double, 9> R{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major rotation
  std::array<double, 3> t{0, 0, 0};
  double scale = 1;
};
// x -> scale R x + t taking est's positions (of associated pairs) onto ref's. Needs 3 or more pairs
// (rigidbatch::error otherwise).
similarity align(const pose_stream<double>& ref, const pose_stream<double>& est, alignment kind);
// est' = S est: positions scale R p + t, rotations R R_est (evo's scale-then-transform).
pose_stream<double> apply(const similarity& S, const pose_stream<double>& est);

// Per-pair APE translation errors (ref and est already associated and aligned; same size).
std::vector<double> ape_translation(const pose_stream<double>& ref, const pose_stream<double>& est);

enum class relation { trans, angle_rad, angle_deg };
// Per-pair RPE errors at a step of delta frames.
std::vector<double> rpe(const pose_stream<double>& ref, const pose_stream<double>& est, std::size_t delta,
                        relation rel);

}  // namespace rigidbatch::trajectory
#pragma GCC visibility pop
