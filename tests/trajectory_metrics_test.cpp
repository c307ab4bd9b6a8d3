// Trajectory metrics: association, alignment, APE and RPE on synthetic streams with known
// answers, and on the real TUM RGB-D trajectories against the values evo reports for them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <ostream>
#include <random>

#include "rigidbatch/error.hpp"
#include "rigidbatch/trajectory/io.hpp"
#include "rigidbatch/trajectory/metrics.hpp"

namespace rigidbatch::test {
namespace {

using namespace rigidbatch::trajectory;


// A smooth random walk of n poses in the matrix representation, stamps 0.1 s apart from t0.
pose_stream<double> walk(std::size_t n, unsigned seed, double t0 = 100) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> g(0, 0.05);
  pose_stream<double> tr;
  double p[3] = {0, 0, 0}, q[4] = {1, 0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    for (double& c : p) c += g(gen) + 0.02;
    for (double& c : q) c += g(gen);
    tr.stamps.push_back(t0 + 0.1 * double(i));
    for (std::size_t k = 0; k < 3; ++k) tr.planes[k].push_back(p[k]);
    for (std::size_t k = 0; k < 4; ++k) tr.planes[3 + k].push_back(q[k]);  // normalised by to_matrix
  }
  return to_matrix(tr);
}

TEST(TrajectoryMetrics, StatisticsOfAKnownList) {
  const statistics s = compute_statistics({3, 1, 4, 1, 5, 9});
  EXPECT_EQ(s.pairs, 6u);
  EXPECT_DOUBLE_EQ(s.mean, 23.0 / 6);
  EXPECT_DOUBLE_EQ(s.median, 3.5);  // mean of the middle two of 1 1 3 4 5 9
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(133.0 / 6));
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(133.0 / 6 - (23.0 / 6) * (23.0 / 6)));
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 9);
  EXPECT_DOUBLE_EQ(compute_statistics({2, 7, 5}).median, 5);
  EXPECT_THROW(compute_statistics({}), rigidbatch::error);
}

TEST(TrajectoryMetrics, AssociationTakesTheNearestStampWithinMaxDiff) {
  const std::vector<double> ref = {0.0, 1.0, 2.0, 2.0, 3.0, 4.0, 5.0};
  const std::vector<double> est = {0.004, 1.5, 1.995, 4.02};
  // est is shorter: each est stamp picks its nearest ref stamp; 1.5 is 0.5 from both (too far),
  // 1.995 takes the first of the repeated 2.0, 4.02 is beyond 0.01.
  association a = associate(ref, est, 0.01);
  EXPECT_EQ(a.est, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(a.ref, (std::vector<std::size_t>{0, 2}));
  // A tie goes to the earlier stamp; a longer estimate is matched from the reference's side.
  association b = associate({1.0, 2.0}, {0.5, 1.5, 2.5}, 0.5);
  EXPECT_EQ(b.ref, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(b.est, (std::vector<std::size_t>{0, 1}));
  EXPECT_THROW(associate({1.0, 0.5}, {1.0}, 0.1), rigidbatch::error);
  EXPECT_THROW(associate({1.0, 2.0}, {5.0}, 0.1), rigidbatch::error);
  EXPECT_EQ(associate_by_index(5, 3).ref, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(TrajectoryMetrics, AlignmentUndoesAKnownSimilarity) {
  const auto ref = walk(400, 1);
  similarity S;
  // A rotation about (1, 2, 2)/3 by 0.7 rad, a translation and a scale.
  const double c = std::cos(0.7), s = std::sin(0.7), x = 1.0 / 3, y = 2.0 / 3, z = 2.0 / 3;
  S.R = {c + x * x * (1 - c),     x * y * (1 - c) - z * s, x * z * (1 - c) + y * s,
         y * x * (1 - c) + z * s, c + y * y * (1 - c),     y * z * (1 - c) - x * s,
         z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)};
  S.t = {3, -1, 0.5};
  S.scale = 1.7;
  const auto moved = apply(S, ref);
  // APE of the moved stream without alignment is large; with Sim(3) it vanishes to rounding
  // (positions of size ~10: 1e-12 is a few thousand ulps of the fit's accumulated sums).
  EXPECT_GT(compute_statistics(ape_translation(ref, moved)).rmse, 1.0);
  const auto sim = apply(align(ref, moved, alignment::sim3), moved);
  EXPECT_LT(compute_statistics(ape_translation(ref, sim)).max, 1e-12);
  // SE(3) alignment cannot undo the scale, but recovers the rotation of a rigidly moved copy.
  S.scale = 1;
  const auto rigid = apply(S, ref);
  const similarity back = align(ref, rigid, alignment::se3);
  EXPECT_EQ(back.scale, 1);
  EXPECT_LT(compute_statistics(ape_translation(ref, apply(back, rigid))).max, 1e-12);
  // RPE does not see a rigid motion of the whole stream.
  EXPECT_LT(compute_statistics(rpe(ref, rigid, 1, relation::trans)).max, 1e-12);
  // The residual rotations are the identity up to the rounding of the products (entries ~1e-16);
  // so3_log takes their angle from atan2, not acos, so it stays that small.
  EXPECT_LT(compute_statistics(rpe(ref, rigid, 3, relation::angle_rad)).max, 1e-12);
  EXPECT_THROW(align(select(ref, {0, 1}), select(rigid, {0, 1}), alignment::se3), rigidbatch::error);
}

TEST(TrajectoryMetrics, RpeUsesNonOverlappingFramePairs) {
  // est = ref with one pose moved 0.5 along x: at delta 1 it shows in the two pairs around it;
  // at delta 2 frames 0, 2, 4, ... are compared and an odd frame is never seen.
  auto ref = walk(11, 2);
  auto est = ref;
  est.planes[9][5] += 0.5;
  auto e1 = rpe(ref, est, 1, relation::trans);
  ASSERT_EQ(e1.size(), 10u);
  for (std::size_t i = 0; i < e1.size(); ++i) EXPECT_NEAR(e1[i], i == 4 || i == 5 ? 0.5 : 0.0, 1e-12) << i;
  auto e2 = rpe(ref, est, 2, relation::trans);
  ASSERT_EQ(e2.size(), 5u);
  for (double e : e2) EXPECT_NEAR(e, 0.0, 1e-12);
  EXPECT_THROW(rpe(ref, est, 0, relation::trans), rigidbatch::error);
  EXPECT_THROW(rpe(ref, est, 11, relation::trans), rigidbatch::error);
}

// On quaternion streams rpe runs on 7 planes (tq_relative, quat_to_rotvec): the errors of the
// 12-plane route to rounding, over several blocks of pairs, for every relation and two deltas.
TEST(TrajectoryMetrics, RpeOnQuaternionsIsRpeOnMatrices) {
  auto ref = walk(10001, 2);
  auto est = ref;
  for (std::size_t i = 0; i < est.size(); ++i) {
    est.planes[9][i] += 1e-3 * std::sin(0.37 * double(i));
    est.planes[10][i] -= 2e-3 * std::cos(0.11 * double(i));
  }
  // A small rotation error on every pose: R <- R Rx(eps_i).
  for (std::size_t i = 0; i < est.size(); ++i) {
    const double a = 1e-3 * std::sin(0.05 * double(i)), c = std::cos(a), s = std::sin(a);
    for (std::size_t r = 0; r < 3; ++r) {
      double& y = est.planes[3 * r + 1][i];
      double& z = est.planes[3 * r + 2][i];
      const double y0 = y, z0 = z;
      y = c * y0 + s * z0;
      z = -s * y0 + c * z0;
    }
  }
  const auto rq = to_quaternion(ref), eq = to_quaternion(est);
  for (relation rel : {relation::trans, relation::angle_rad, relation::angle_deg})
    for (std::size_t d : {std::size_t(1), std::size_t(3)}) {
      const auto m = rpe(ref, est, d, rel), q = rpe(rq, eq, d, rel);
      ASSERT_EQ(m.size(), q.size());
      double worst = 0, largest = 0;
      for (std::size_t i = 0; i < m.size(); ++i) {
        worst = std::max(worst, std::fabs(m[i] - q[i]));
        largest = std::max(largest, m[i]);
      }
      EXPECT_GT(largest, 1e-4) << "the errors are not all zero";
      // Products of poses with translations up to ~1e3 (the walk): rounding relative to that.
      EXPECT_LE(worst, 1e-11 * (rel == relation::angle_deg ? 180 / M_PI : 1)) << int(rel) << " delta " << d;
    }
  EXPECT_THROW(rpe(ref, eq, 1, relation::trans), rigidbatch::error);
}

// ---- the real trajectories -------------------------------------------------------------------

struct expected {
  const char* ref;
  const char* est;
  std::size_t pairs;
  double ape_se3_rmse, ape_se3_mean, ape_se3_max, ape_none_rmse, rpe_trans_rmse, rpe_angle_deg_rmse;
  double ape_sim3_rmse;  // 0: not stated
};

// evo's values (issue 11), --max-diff 0.01, RPE at delta 1 frame.
constexpr expected real_data[] = {
    {"fr2_desk_groundtruth.txt", "fr2_desk_ORB.txt", 2174, 0.00811897756, 0.00749177687, 0.0242995937, 3.17399354,
     0.00349032137, 0.280519226, 0.00612316303},
    {"freiburg1_xyz-groundtruth.txt", "freiburg1_xyz-rgbdslam.txt", 785, 0.0134700888, 0.0120244987, 0.0347595459,
     0.0200794184, 0.00576437085, 0.353613161, 0},
};

// Named by its files in test listings (gtest would print the struct's bytes).
void PrintTo(const expected& x, std::ostream* os) { *os << x.ref << " vs " << x.est; }

class TrajectoryRealData : public ::testing::TestWithParam<expected> {};
INSTANTIATE_TEST_SUITE_P(Evo, TrajectoryRealData, ::testing::ValuesIn(real_data),
                         [](const auto& p) {
                           const std::string name = p.param.ref;
                           return name.substr(0, name.find("groundtruth") - 1);  // fr2_desk, freiburg1_xyz
                         });

// The values are given to 9 significant digits: relative 1e-8 is the rounding of the last one
// plus margin; the angles to 1e-7 as the issue states.
void expect_relative(double got, double want, double rel, const char* what) {
  EXPECT_LE(std::fabs(got - want), rel * want) << what << ": " << got << " vs " << want;
}

TEST_P(TrajectoryRealData, MatchesEvo) {
  const std::filesystem::path dir = RIGIDBATCH_TRAJECTORY_DATA;
  const expected& x = GetParam();
  if (!std::filesystem::exists(dir / x.ref)) GTEST_SKIP() << "no trajectory data at " << dir << ": skipped";
  read_options opt;
  opt.repr = rotation::matrix;
  const auto ref = read_trajectory<double>((dir / x.ref).string(), opt);
  const auto est = read_trajectory<double>((dir / x.est).string(), opt);
  const association a = associate(ref.stamps, est.stamps, 0.01);
  ASSERT_EQ(a.ref.size(), x.pairs);
  const auto r = select(ref, a.ref), e = select(est, a.est);

  const statistics none = compute_statistics(ape_translation(r, e));
  expect_relative(none.rmse, x.ape_none_rmse, 1e-8, "APE rmse, no alignment");
  const statistics se3 = compute_statistics(ape_translation(r, apply(align(r, e, alignment::se3), e)));
  expect_relative(se3.rmse, x.ape_se3_rmse, 1e-8, "APE rmse, SE(3)");
  expect_relative(se3.mean, x.ape_se3_mean, 1e-8, "APE mean, SE(3)");
  expect_relative(se3.max, x.ape_se3_max, 1e-8, "APE max, SE(3)");
  EXPECT_EQ(se3.pairs, x.pairs);
  if (x.ape_sim3_rmse > 0) {
    const statistics sim3 = compute_statistics(ape_translation(r, apply(align(r, e, alignment::sim3), e)));
    expect_relative(sim3.rmse, x.ape_sim3_rmse, 1e-8, "APE rmse, Sim(3)");
  }
  expect_relative(compute_statistics(rpe(r, e, 1, relation::trans)).rmse, x.rpe_trans_rmse, 1e-8, "RPE trans rmse");
  expect_relative(compute_statistics(rpe(r, e, 1, relation::angle_deg)).rmse, x.rpe_angle_deg_rmse, 1e-7,
                  "RPE angle rmse (deg)");
  // The same from the files read as quaternions (the 7-plane route of rpe).
  read_options qopt;
  qopt.repr = rotation::quaternion;
  const auto rq = select(read_trajectory<double>((dir / x.ref).string(), qopt), a.ref);
  const auto eq = select(read_trajectory<double>((dir / x.est).string(), qopt), a.est);
  expect_relative(compute_statistics(rpe(rq, eq, 1, relation::trans)).rmse, x.rpe_trans_rmse, 1e-8,
                  "RPE trans rmse, quaternions");
  expect_relative(compute_statistics(rpe(rq, eq, 1, relation::angle_deg)).rmse, x.rpe_angle_deg_rmse, 1e-7,
                  "RPE angle rmse (deg), quaternions");
}

}  // namespace
}  // namespace rigidbatch::test
