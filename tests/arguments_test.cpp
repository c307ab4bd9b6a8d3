// Bad calls: an exception naming the function, the argument and the sizes, thrown before any
// output is written.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rigidbatch/cloud.hpp"
#include "rigidbatch/error.hpp"
#include "rigidbatch/so3.hpp"

namespace rigidbatch {
namespace {

// Runs f, expects rigidbatch::error, and checks the message holds every fragment.
template <class F>
void expect_error(F f, std::initializer_list<const char*> fragments) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const rigidbatch::error& e) {
    const std::string m = e.what();
    for (const char* s : fragments) EXPECT_NE(m.find(s), std::string::npos) << "'" << s << "' not in: " << m;
  }
}

template <class T, std::size_t K>
void fill(soa_batch<T, K>& b, T v) {
  for (std::size_t k = 0; k < K; ++k)
    for (std::size_t i = 0; i < b.size(); ++i) b(i, k) = v;
}
template <class T, std::size_t K>
bool all_equal(const soa_batch<T, K>& b, T v) {
  for (std::size_t k = 0; k < K; ++k)
    for (std::size_t i = 0; i < b.size(); ++i)
      if (b(i, k) != v) return false;
  return true;
}

TEST(Arguments, ErrorIsAnInvalidArgument) {
  static_assert(std::is_base_of_v<std::invalid_argument, rigidbatch::error>);
  vec3_batch<float> phi(3);
  rot3_batch<float> R(4);
  EXPECT_THROW(so3_exp(phi, R), std::invalid_argument);
}

TEST(Arguments, SizeMismatchNamesBothArgumentsAndSizes) {
  vec3_batch<double> phi(8);
  rot3_batch<double> R(7);
  fill(R, 5.0);
  expect_error([&] { so3_exp(phi, R); }, {"rigidbatch::so3_exp", "'R'", "7", "'phi'", "8"});
  EXPECT_TRUE(all_equal(R, 5.0)) << "output written before the error";

  rot3_batch<float> A(4), B(5), C(4);
  expect_error([&] { so3_compose(A, B, C); }, {"so3_compose", "'B'", "5", "'A'", "4"});
}

TEST(Arguments, NullPlaneWithElementsIsAnError) {
  vec3_batch<float> phi(4);
  rot3_batch<float> R(4);
  rot3_view<float> v = R.view();
  v.plane[3] = nullptr;
  expect_error([&] { so3_exp(phi, v); }, {"so3_exp", "plane 3 of 'R'", "null"});
  const_vec3_view<float> p = phi.view();
  p.plane[0] = nullptr;
  expect_error([&] { so3_exp(p, R); }, {"plane 0 of 'phi'", "null"});
}

TEST(Arguments, EmptyBatchesNeedNoMemory) {
  const_vec3_view<float> phi({nullptr, nullptr, nullptr}, 0);
  rot3_view<float> R;
  EXPECT_NO_THROW(so3_exp(phi, R));
  EXPECT_NO_THROW(so3_log(R, vec3_view<float>()));
}

TEST(Arguments, OverlappingOutputsAreAnError) {
  vec3_batch<double> phi(16);
  rot3_batch<double> R(16);
  fill(R, 3.0);
  rot3_view<double> v = R.view();
  v.plane[4] = v.plane[2] + 5;  // planes 2 and 4 share 11 elements
  expect_error([&] { so3_exp(phi, v); }, {"so3_exp", "output plane 2 of 'R' overlaps output plane 4 of 'R'"});
  EXPECT_TRUE(all_equal(R, 3.0)) << "output written before the error";
}

TEST(Arguments, OutputPartlyOverlappingAnInputIsAnError) {
  rot3_batch<float> R(16);
  vec3_batch<float> phi(17);
  vec3_view<float> shifted = phi.view().subview(1, 16);
  const_vec3_view<float> input = phi.view().subview(0, 16);
  expect_error([&] { so3_apply(R, input, shifted); }, {"so3_apply", "partly overlaps input", "'p'"});
}

// Clouds are written whole points at a time (padding copied), so an output that starts inside the
// input without being it is refused before anything is written: shifted by one scalar, its x y z
// planes are the input's y z and padding planes (which the plane checks take for in-place use);
// shifted by a whole point, its planes partly overlap the input's.
TEST(Arguments, CloudOverlappingItsInputIsAnError) {
  const float g[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const float R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<float> buf(4 * 9, 7.0f);
  for (const auto& [shift, says] : {std::pair<std::size_t, const char*>{1, "'q' overlaps 'p' without being it"},
                                    std::pair<std::size_t, const char*>{4, "partly overlaps input 'p'"}}) {
    expect_error([&] { se3_transform_points(g, buf.data(), buf.data() + shift, 8, 4); }, {"se3_transform_points", says});
    expect_error([&] { so3_apply(R, buf.data() + shift, buf.data(), 8, 4); }, {"so3_apply", says});
  }
  for (float v : buf) ASSERT_EQ(v, 7.0f) << "written before the error";
}

}  // namespace
}  // namespace rigidbatch
