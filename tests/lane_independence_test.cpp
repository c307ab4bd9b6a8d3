// Lane independence: an element's outputs are the same bits whatever its neighbours in the batch
// hold (NaN, Inf, huge angles, zeros). Every operation of the table, on every instruction set,
// float and double: a hostile batch computed whole is compared, element by element, with each
// element computed alone (n = 1, where the padding lanes are copies of the element itself).
// NaN counts as one value (see same()).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/euler.hpp"
#include "rigidbatch/quat.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/so3.hpp"
#include "support/isa_test.hpp"
#include "support/valid_inputs.hpp"

namespace rigidbatch::test {
namespace {

class LaneIndependence : public IsaTest {};
RIGIDBATCH_INSTANTIATE_FOR_EVERY_ISA(LaneIndependence);

// One element of a hostile batch: valid most of the time, otherwise a NaN or an Inf in one
// component, a valid value scaled to a large angle (500, 1e4, 1e30), an angle just past pi's
// multiples, or zero.
void hostile_value(const std::string& kind, std::mt19937_64& rng, double* v, std::size_t planes) {
  valid_value(kind, rng, v, planes);
  const std::size_t k = std::uniform_int_distribution<std::size_t>(0, planes - 1)(rng);
  switch (std::uniform_int_distribution<int>(0, 9)(rng)) {
    case 0: v[k] = std::numeric_limits<double>::quiet_NaN(); break;
    case 1: v[k] = -std::numeric_limits<double>::infinity(); break;
    case 2: for (std::size_t j = 0; j < planes; ++j) v[j] *= 500; break;
    case 3: for (std::size_t j = 0; j < planes; ++j) v[j] *= 1e4; break;
    case 4: v[k] = 1e30; break;
    case 5: v[k] = 6.283185307179586 * std::uniform_int_distribution<int>(1, 5)(rng); break;
    case 6: for (std::size_t j = 0; j < planes; ++j) v[j] = 0; break;
    default: break;  // valid
  }
}

// The same bits, or both NaN: the sign and payload of a NaN are not part of any result (IEEE
// 754 leaves them open, and the compiler may swap the operands of a commutative operation
// differently in the loop body and in the tail, which picks the other NaN's sign).
template <class T>
bool same(const T& a, const T& b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof(T)) == 0;
}

std::string elem_name(const char* entry, std::size_t i, std::size_t k, std::size_t n) {
  return std::string(entry) + " element " + std::to_string(i) + " of " + std::to_string(n) + ", output plane " +
         std::to_string(k);
}

template <class T>
void check_every_operation(const std::string& isa) {
  const std::size_t w = register_width<T>(isa);
  const std::size_t n = 7 * w + 3;  // whole registers, then a tail
  for (const operation_info& op : operations()) {
    std::mt19937_64 rng(23);
    op_planes<T> batch(op, n, [&](const std::string& kind, std::size_t, double* v, std::size_t planes) {
      hostile_value(kind, rng, v, planes);
    });
    op_planes<T> alone = batch;
    batch.run();
    std::size_t differing = 0;
    for (std::size_t i = 0; i < n; ++i) {
      alone.run(i, 1);
      for (std::size_t k = 0; k < op.outputs; ++k)
        if (!same(batch.out[k][i], alone.out[k][i]) && differing++ < 5)
          ADD_FAILURE() << elem_name(op.entry, i, k, n) << ": " << batch.out[k][i] << " in the batch, "
                        << alone.out[k][i] << " alone";
    }
    EXPECT_EQ(differing, 0u) << op.entry << " (" << (sizeof(T) == 4 ? "float" : "double") << ")";
  }
}
TEST_P(LaneIndependence, EveryElementOfAHostileBatchIsTheElementAlone) {
  check_every_operation<float>(GetParam());
  check_every_operation<double>(GetParam());
}

// The cases the independence probe found, with their neighbour as element 0 and the element
// that moved as element 1 (the same register on every instruction set).
template <class T, std::size_t K, std::size_t KO, class F>
void expect_unmoved(F f, const T (&neighbour)[K], const T (&element)[K], const char* what) {
  soa_batch<T, K> two(2), one(1);
  for (std::size_t k = 0; k < K; ++k) {
    two(0, k) = neighbour[k];
    two(1, k) = element[k];
    one(0, k) = element[k];
  }
  soa_batch<T, KO> out2(2), out1(1);
  f(two, out2);
  f(one, out1);
  for (std::size_t k = 0; k < KO; ++k)
    EXPECT_TRUE(same(out2(1, k), out1(0, k)))
        << what << " plane " << k << ": " << out2(1, k) << " beside the neighbour, " << out1(0, k) << " alone";
}

TEST_P(LaneIndependence, ReproCasesOfTheProbe) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float phi1[3] = {2.6f, -5.8f, 0.2f};
  for (const auto& phi0 : {std::array<float, 3>{nan, 0.2f, 0.3f}, std::array<float, 3>{500, 0.2f, 0.3f}}) {
    const float n0[3] = {phi0[0], phi0[1], phi0[2]};
    expect_unmoved<float, 3, 9>([](auto& a, auto& b) { so3_exp(a, b); }, n0, phi1, "float so3_exp");
    expect_unmoved<float, 3, 4>([](auto& a, auto& b) { quat_from_rotvec(a, b); }, n0, phi1, "float quat_from_rotvec");
    expect_unmoved<float, 3, 9>([](auto& a, auto& b) { euler_zyx_to_rot3(a, b); }, n0, phi1,
                                "float euler_zyx_to_rot3");
    expect_unmoved<float, 3, 9>([](auto& a, auto& b) { euler_xyz_to_rot3(a, b); }, n0, phi1,
                                "float euler_xyz_to_rot3");
    expect_unmoved<float, 3, 4>([](auto& a, auto& b) { euler_zyx_to_quat(a, b); }, n0, phi1,
                                "float euler_zyx_to_quat");
    const float xi0[6] = {1, 2, 3, n0[0], n0[1], n0[2]}, xi1[6] = {0.5f, -1, 2, phi1[0], phi1[1], phi1[2]};
    expect_unmoved<float, 6, 12>([](auto& a, auto& b) { se3_exp(a, b); }, xi0, xi1, "float se3_exp");
  }
  const double two_pi[3] = {0, 0, 6.283185307179586}, far[3] = {0, 0, 1e4};
  expect_unmoved<double, 3, 9>([](auto& a, auto& b) { so3_exp(a, b); }, far, two_pi, "double so3_exp");
  expect_unmoved<double, 3, 4>([](auto& a, auto& b) { quat_from_rotvec(a, b); }, far, two_pi,
                               "double quat_from_rotvec");
}

// The same hostile batches give the same bits on AVX2 and AVX-512, for every operation: both
// evaluate the same formulas with the same fused multiply-adds (kernels compiled with
// -ffp-contract=off, every fma written) and the same lane-by-lane decisions.
template <class T>
void check_avx2_matches_avx512_everywhere() {
  const std::size_t n = 1003;
  for (const operation_info& op : operations()) {
    std::mt19937_64 rng(29);
    op_planes<T> a(op, n, [&](const std::string& kind, std::size_t, double* v, std::size_t planes) {
      hostile_value(kind, rng, v, planes);
    });
    op_planes<T> b = a;
    force_isa("avx2");
    a.run();
    force_isa("avx512");
    b.run();
    reset_isa();
    std::size_t differing = 0;
    for (std::size_t k = 0; k < op.outputs; ++k)
      for (std::size_t i = 0; i < n; ++i)
        if (!same(a.out[k][i], b.out[k][i]) && differing++ < 3)
          ADD_FAILURE() << elem_name(op.entry, i, k, n) << ": " << a.out[k][i] << " on avx2, " << b.out[k][i]
                        << " on avx512";
    EXPECT_EQ(differing, 0u) << op.entry << " (" << (sizeof(T) == 4 ? "float" : "double") << ")";
  }
}
TEST(Isas, EveryOperationGivesTheSameBitsOnAvx2AndAvx512) {
  const auto isas = available_isas();
  for (const char* isa : {"avx2", "avx512"})
    if (std::find(isas.begin(), isas.end(), isa) == isas.end()) GTEST_SKIP() << "no " << isa << " here or in this build";
  check_avx2_matches_avx512_everywhere<float>();
  check_avx2_matches_avx512_everywhere<double>();
}

}  // namespace
}  // namespace rigidbatch::test
