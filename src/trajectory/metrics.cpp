// Trajectory metrics (evo's semantics): association by nearest stamp, Umeyama alignment, APE and
// RPE through the pose kernels.
#include "rigidbatch/trajectory/metrics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "rigidbatch/error.hpp"
#include "rigidbatch/quat.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/so3.hpp"
#include "rigidbatch/tq.hpp"

namespace rigidbatch::trajectory {

namespace {
void require_matrix(const pose_stream<double>& tr, const char* fn, const char* arg) {
  if (tr.repr != rotation::matrix)
    throw error(std::string("rigidbatch::trajectory::") + fn + ": '" + arg +
                "' holds quaternions; convert it with to_matrix()");
}
void require_same_size(const pose_stream<double>& a, const pose_stream<double>& b, const char* fn) {
  if (a.size() != b.size())
    throw error(std::string("rigidbatch::trajectory::") + fn + ": 'est' has " + std::to_string(b.size()) +
                " poses but 'ref' has " + std::to_string(a.size()));
}
void require_increasing(const std::vector<double>& s, const char* arg) {
  for (std::size_t i = 1; i < s.size(); ++i)
    if (!(s[i] >= s[i - 1]))
      throw error(std::string("rigidbatch::trajectory::associate: the stamps of '") + arg +
                  "' decrease at index " + std::to_string(i) + " (they must be sorted)");
}
}  // namespace

statistics compute_statistics(const std::vector<double>& e) {
  if (e.empty()) throw error("rigidbatch::trajectory::compute_statistics: 'errors' is empty");
  statistics s;
  s.pairs = e.size();
  const double n = static_cast<double>(e.size());
  double sum = 0, sum2 = 0;
  s.min = s.max = e[0];
  for (double x : e) {
    sum += x;
    sum2 += x * x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean = sum / n;
  s.rmse = std::sqrt(sum2 / n);
  // Population deviation from the centred sum (no cancellation of sum2/n - mean^2).
  double c2 = 0;
  for (double x : e) c2 += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(c2 / n);
  std::vector<double> sorted = e;
  const std::size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(mid), sorted.end());
  s.median = sorted[mid];
  if (sorted.size() % 2 == 0)
    s.median = (*std::max_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(mid)) + s.median) / 2;
  return s;
}

association associate(const std::vector<double>& ref, const std::vector<double>& est, double max_diff) {
  require_increasing(ref, "ref");
  require_increasing(est, "est");
  if (!(max_diff >= 0)) throw error("rigidbatch::trajectory::associate: 'max_diff' must be >= 0");
  // evo matches every stamp of the shorter stream to its nearest in the longer (the estimate is
  // the shorter one when the lengths are equal).
  const bool est_longer = est.size() > ref.size();
  const std::vector<double>& shorter = est_longer ? ref : est;
  const std::vector<double>& longer = est_longer ? est : ref;
  association a;
  std::size_t j = 0;
  for (std::size_t i = 0; i < shorter.size(); ++i) {
    const double s = shorter[i];
    while (j < longer.size() && longer[j] < s) ++j;  // first stamp >= s
    std::size_t best;
    if (j == longer.size()) best = j - 1;
    else if (j == 0) best = 0;
    else best = std::fabs(longer[j - 1] - s) <= std::fabs(longer[j] - s) ? j - 1 : j;  // the earlier on a tie
    while (best > 0 && longer[best - 1] == longer[best]) --best;  // repeated stamps: the first, as argmin
    if (longer.empty() || !(std::fabs(longer[best] - s) <= max_diff)) continue;
    (est_longer ? a.ref : a.est).push_back(i);
    (est_longer ? a.est : a.ref).push_back(best);
  }
  if (a.ref.empty())
    throw error("rigidbatch::trajectory::associate: no pair of stamps within max_diff = " + std::to_string(max_diff) +
                " s");
  return a;
}

association associate_by_index(std::size_t ref_size, std::size_t est_size) {
  association a;
  const std::size_t n = std::min(ref_size, est_size);
  for (std::size_t i = 0; i < n; ++i) {
    a.ref.push_back(i);
    a.est.push_back(i);
  }
  return a;
}

pose_stream<double> select(const pose_stream<double>& tr, const std::vector<std::size_t>& index) {
  for (std::size_t i : index)
    if (i >= tr.size())
      throw error("rigidbatch::trajectory::select: index " + std::to_string(i) + " past the " +
                  std::to_string(tr.size()) + " poses");
  pose_stream<double> out;
  out.repr = tr.repr;
  const std::size_t n = index.size();
  auto gather = [&](const auto& from, auto& to) {
    to.resize(n);
    for (std::size_t j = 0; j < n; ++j) to[j] = from[index[j]];
  };
  gather(tr.stamps, out.stamps);
  if (!tr.stamps_ns.empty()) gather(tr.stamps_ns, out.stamps_ns);
  for (std::size_t k = 0; k < tr.plane_count(); ++k) gather(tr.planes[k], out.planes[k]);
  return out;
}

similarity align(const pose_stream<double>& ref, const pose_stream<double>& est, alignment kind) {
  require_matrix(ref, "align", "ref");
  require_matrix(est, "align", "est");
  require_same_size(ref, est, "align");
  similarity S;
  if (kind == alignment::none) return S;
  const std::size_t n = ref.size();
  if (n < 3) throw error("rigidbatch::trajectory::align: needs at least 3 pairs, has " + std::to_string(n));
  Eigen::Matrix3Xd src(3, static_cast<Eigen::Index>(n)), dst(3, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      src(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = est.planes[9 + k][i];
      dst(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = ref.planes[9 + k][i];
    }
  const Eigen::Matrix4d T = Eigen::umeyama(src, dst, kind == alignment::sim3);
  const Eigen::Matrix3d sR = T.topLeftCorner<3, 3>();
  S.scale = kind == alignment::sim3 ? std::cbrt(sR.determinant()) : 1.0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) S.R[static_cast<std::size_t>(3 * r + c)] = sR(r, c) / S.scale;
    S.t[static_cast<std::size_t>(r)] = T(r, 3);
  }
  return S;
}

pose_stream<double> apply(const similarity& S, const pose_stream<double>& est) {
  require_matrix(est, "apply", "est");
  pose_stream<double> out = est;
  const std::size_t n = est.size();
  // Rotations: R_S R_est, one fixed rotation composed with every pose (se3_compose of a repeated
  // pose would move 12 more planes for nothing).
  double Rs[9];
  for (std::size_t k = 0; k < 9; ++k) Rs[k] = S.R[k];
  rot3_view<double> Rout = components<9>(out.poses(), 0);
  const_rot3_view<double> Rin = components<9>(est.poses(), 0);
  for (std::size_t c = 0; c < 3; ++c) {
    // column c of R_est as points: R_S times it is column c of the product
    const_vec3_view<double> col({Rin.plane[c], Rin.plane[3 + c], Rin.plane[6 + c]}, n);
    vec3_view<double> dcol({Rout.plane[c], Rout.plane[3 + c], Rout.plane[6 + c]}, n);
    so3_apply(Rs, col, dcol);
  }
  // Positions: scale R p + t, one pose (scale R, t) for the whole cloud.
  double g[12];
  for (std::size_t k = 0; k < 9; ++k) g[k] = S.scale * S.R[k];
  for (std::size_t k = 0; k < 3; ++k) g[9 + k] = S.t[k];
  se3_transform_points(g, components<3>(est.poses(), 9), components<3>(out.poses(), 9));
  return out;
}

std::vector<double> ape_translation(const pose_stream<double>& ref, const pose_stream<double>& est) {
  require_matrix(ref, "ape_translation", "ref");
  require_matrix(est, "ape_translation", "est");
  require_same_size(ref, est, "ape_translation");
  // |t(ref^-1 est)| = |R_ref^T (p_est - p_ref)| = |p_est - p_ref|.
  std::vector<double> e(ref.size());
  const auto& P = ref.planes;
  const auto& Q = est.planes;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const double dx = Q[9][i] - P[9][i], dy = Q[10][i] - P[10][i], dz = Q[11][i] - P[11][i];
    e[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return e;
}

namespace {

// The RPE loop for 12-plane poses (se3_relative, so3_log of the error's R) or 7-plane t + q
// (tq_relative, quat_to_rotvec of the error's q): the same pairs, the same errors to rounding.
template <std::size_t K>
void rpe_blocks(const pose_stream<double>& ref, const pose_stream<double>& est, std::size_t delta, relation rel,
                std::vector<double>& e) {
  constexpr bool tq = K == 7;
  constexpr std::size_t t0 = tq ? 0 : 9;  // first translation plane
  using batch = soa_batch<double, K>;
  const std::size_t m = e.size();
  // In blocks of pairs that stay in L2 (five batches of 4 Ki poses, at most 2 MB): large
  // streams then cost no page faults for temporaries the size of the stream.
  constexpr std::size_t block = 4096;
  batch a0(block), a1(block), b0(block), b1(block), err(block);
  vec3_batch<double> phi(block);
  const double unit = rel == relation::angle_deg ? 180.0 / M_PI : 1.0;
  auto relative = [](const auto& a, const auto& b, const auto& c) {
    if constexpr (tq)
      tq_relative(a, b, c);
    else
      se3_relative(a, b, c);
  };
  for (std::size_t first = 0; first < m; first += block) {
    const std::size_t n = std::min(block, m - first);
    // Frames first, ..., first + n (in units of delta): pairs (i, i + 1) of them.
    auto gather = [&](const pose_stream<double>& tr, std::size_t offset, batch& to) {
      for (std::size_t k = 0; k < K; ++k) {
        const double* from = tr.planes[k].data() + (first + offset) * delta;
        double* dst = to.plane(k);
        for (std::size_t i = 0; i < n; ++i) dst[i] = from[i * delta];
      }
      return to.view().subview(0, n);
    };
    const auto r0 = gather(ref, 0, a0), r1 = gather(ref, 1, a1), e0 = gather(est, 0, b0), e1 = gather(est, 1, b1);
    auto out = err.view().subview(0, n);
    relative(r0, r1, a0.view().subview(0, n));  // ref_i^-1 ref_j, in place
    relative(e0, e1, b0.view().subview(0, n));  // est_i^-1 est_j
    relative(a0.view().subview(0, n), b0.view().subview(0, n), out);  // (ref_i^-1 ref_j)^-1 (est_i^-1 est_j)
    if (rel == relation::trans) {
      for (std::size_t i = 0; i < n; ++i)
        e[first + i] = std::sqrt(err(i, t0) * err(i, t0) + err(i, t0 + 1) * err(i, t0 + 1) +
                                 err(i, t0 + 2) * err(i, t0 + 2));
      continue;
    }
    if constexpr (tq)
      quat_to_rotvec(components<4>(out, 3), phi.view().subview(0, n));
    else
      so3_log(components<9>(out, 0), phi.view().subview(0, n));
    for (std::size_t i = 0; i < n; ++i)
      e[first + i] = unit * std::sqrt(phi(i, 0) * phi(i, 0) + phi(i, 1) * phi(i, 1) + phi(i, 2) * phi(i, 2));
  }
}

}  // namespace

std::vector<double> rpe(const pose_stream<double>& ref, const pose_stream<double>& est, std::size_t delta,
                        relation rel) {
  if (ref.repr != est.repr)
    throw error("rigidbatch::trajectory::rpe: 'ref' and 'est' hold different rotations (quaternions and "
                "matrices); convert one with to_matrix() or to_quaternion()");
  require_same_size(ref, est, "rpe");
  if (delta == 0) throw error("rigidbatch::trajectory::rpe: 'delta' must be at least 1");
  // Frames 0, d, 2d, ...: pairs (k d, (k + 1) d).
  const std::size_t frames = ref.size() == 0 ? 0 : (ref.size() - 1) / delta + 1;
  if (frames < 2)
    throw error("rigidbatch::trajectory::rpe: " + std::to_string(ref.size()) + " poses give no pair at delta " +
                std::to_string(delta));
  std::vector<double> e(frames - 1);
  if (ref.repr == rotation::quaternion)
    rpe_blocks<7>(ref, est, delta, rel, e);
  else
    rpe_blocks<12>(ref, est, delta, rel, e);
  return e;
}

}  // namespace rigidbatch::trajectory
