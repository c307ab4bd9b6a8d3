// Hostile array-of-structs and view arguments: strides and counts whose byte extent overflows or
// runs past the address space, views whose extent would wrap, and outputs a byte off their input.
// Each must be a rigidbatch::error naming the argument, thrown before anything is written; the
// buffers sit against PROT_NONE guard pages, so a write outside them fails the test with SIGSEGV
// instead of passing silently.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <string>

#include "rigidbatch/cloud.hpp"
#include "rigidbatch/error.hpp"
#include "rigidbatch/layout.hpp"
#include "rigidbatch/pose_layout.hpp"
#include "rigidbatch/quat_layout.hpp"
#include "rigidbatch/so3.hpp"

namespace rigidbatch {
namespace {

constexpr std::size_t huge = std::numeric_limits<std::size_t>::max();

// One page of memory between two PROT_NONE pages.
class guarded_page {
 public:
  guarded_page() : page_(static_cast<std::size_t>(sysconf(_SC_PAGESIZE))) {
    void* m = mmap(nullptr, 3 * page_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) throw std::runtime_error("mmap failed");
    base_ = static_cast<char*>(m);
    mprotect(base_, page_, PROT_NONE);
    mprotect(base_ + 2 * page_, page_, PROT_NONE);
    std::memset(base_ + page_, 0x5a, page_);
  }
  ~guarded_page() { munmap(base_, 3 * page_); }
  guarded_page(const guarded_page&) = delete;
  guarded_page& operator=(const guarded_page&) = delete;
  // The page's first byte (a guard page right before it) and one past its last (one right after).
  char* begin() const { return base_ + page_; }
  char* end() const { return base_ + 2 * page_; }
  template <class T>
  T* first() const { return reinterpret_cast<T*>(begin()); }
  // The first of `count` scalars that end exactly at the page's end.
  template <class T>
  T* last(std::size_t count) const { return reinterpret_cast<T*>(end()) - count; }
  bool untouched() const {
    for (char* p = begin(); p != end(); ++p)
      if (*p != 0x5a) return false;
    return true;
  }

 private:
  std::size_t page_;
  char* base_;
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const error& e) {
    return e.what();
  }
  return "(no exception)";
}

// The message names the function and the argument, and says the extent does not fit.
void expect_too_large(const std::function<void()>& f, const std::string& function, const std::string& argument) {
  const std::string m = error_of(f);
  EXPECT_NE(m.find("rigidbatch::" + function + ":"), std::string::npos) << m;
  EXPECT_NE(m.find(argument), std::string::npos) << m;
  EXPECT_NE(m.find("runs past the end of the address space"), std::string::npos) << m;
}

template <class T>
void check_cloud_strides() {
  const T g[12] = {0, -1, 0, 1, 0, 0, 0, 0, 1, 5, 6, 7};
  const T R[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  guarded_page in, out;
  // size_t(-1) and size_t(-3) are "negative" strides: element 1 would sit 1 or 3 scalars before
  // the buffer's start, which the guard page before it would catch. Strides 2^61 and 2^62 make
  // (n - 1) * stride * sizeof(T) overflow or leave the address space.
  for (const std::size_t stride : {huge, huge - 2, std::size_t(1) << 61, std::size_t(1) << 62,
                                   std::size_t(1) << 58}) {
    for (const std::size_t n : {std::size_t(2), std::size_t(100)}) {
      SCOPED_TRACE("stride " + std::to_string(stride) + ", n " + std::to_string(n));
      expect_too_large([&] { se3_transform_points(g, in.first<T>(), out.first<T>(), n, stride); },
                       "se3_transform_points", "'p' (" + std::to_string(n) + " structs of " + std::to_string(stride));
      expect_too_large([&] { so3_apply(R, in.first<T>(), out.first<T>(), n, stride); }, "so3_apply", "'p'");
      // In place: the same cloud is input and output.
      expect_too_large([&] { so3_apply(R, out.first<T>(), out.first<T>(), n, stride); }, "so3_apply", "'p'");
    }
  }
  // A count whose packed extent overflows: 3 (n - 1) wraps to a small number.
  const std::size_t n_wraps = huge / 3 + 2;
  expect_too_large([&] { se3_transform_points(g, in.first<T>(), out.first<T>(), n_wraps); }, "se3_transform_points",
                   "'p'");
  expect_too_large([&] { so3_apply(R, in.first<T>(), out.first<T>(), n_wraps, 4); }, "so3_apply", "'p'");
  EXPECT_TRUE(in.untouched());
  EXPECT_TRUE(out.untouched());

  // A stride that fits: n whole structs (their scalars after x y z are copied) ending exactly at
  // the page's end are read and written, and nothing after them (the guard page) is.
  const std::size_t n = 5, stride = 7;
  T* p = in.last<T>(n * stride);
  T* q = out.last<T>(n * stride);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < stride; ++c) p[i * stride + c] = T(i + c);
  se3_transform_points(g, p, q, n, stride);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(q[i * stride + 0], -T(i + 1) + 5) << i;
    EXPECT_EQ(q[i * stride + 1], T(i) + 6) << i;
    EXPECT_EQ(q[i * stride + 2], T(i + 2) + 7) << i;
    for (std::size_t c = 3; c < stride; ++c) EXPECT_EQ(q[i * stride + c], T(i + c)) << i << " " << c;
  }
  // In place nothing past the last point's z is touched (records whose x is not their first
  // scalar): the page ends right after it, at strides that take the staged path and the in-layout one.
  for (const std::size_t s : {std::size_t(4), std::size_t(7)}) {
    const std::size_t m = 40;
    T* r = in.last<T>((m - 1) * s + 3);
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t c = 0; c < 3; ++c) r[i * s + c] = T(i + c);
    se3_transform_points(g, r, r, m, s);
    for (std::size_t i = 0; i < m; ++i) {
      EXPECT_EQ(r[i * s + 0], -T(i + 1) + 5) << s << " " << i;
      EXPECT_EQ(r[i * s + 2], T(i + 2) + 7) << s << " " << i;
    }
  }
}
TEST(HostileArguments, CloudStridesThatLeaveTheAddressSpaceAreErrors) {
  check_cloud_strides<float>();
  check_cloud_strides<double>();
}

template <class T>
void check_cloud_overlap() {
  const T g[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  guarded_page page;
  T* p = page.first<T>();
  const std::size_t n = 16;
  // An output starting 1, 2 or sizeof(T) - 1 bytes after its input straddles the input's scalars:
  // a partial overlap, for packed clouds and for 16-byte points.
  for (const std::size_t stride : {std::size_t(3), std::size_t(4)})
    for (std::size_t off = 1; off < sizeof(T); ++off) {
      T* q = reinterpret_cast<T*>(reinterpret_cast<char*>(p) + off);
      const std::string m = error_of([&] { se3_transform_points(g, p, q, n, stride); });
      EXPECT_NE(m.find("partly overlaps input 'p'"), std::string::npos) << "offset " << off << ": " << m;
      const std::string m2 = error_of([&] { se3_transform_points(g, q, p, n, stride); });
      EXPECT_NE(m2.find("partly overlaps input 'p'"), std::string::npos) << "offset -" << off << ": " << m2;
    }
  // A whole scalar or point off is a partial overlap too; the very same cloud is in-place use.
  EXPECT_NE(error_of([&] { se3_transform_points(g, p, p + 1, n); }).find("partly overlaps"), std::string::npos);
  EXPECT_NE(error_of([&] { se3_transform_points(g, p + 3, p, n); }).find("partly overlaps"), std::string::npos);
  EXPECT_EQ(error_of([&] { se3_transform_points(g, p, p, n); }), "(no exception)");
  // A cloud right after its input does not overlap it.
  EXPECT_EQ(error_of([&] { se3_transform_points(g, p, p + 3 * n, n); }), "(no exception)");
}
TEST(HostileArguments, CloudOutputABytePastItsInputIsAPartialOverlap) {
  check_cloud_overlap<float>();
  check_cloud_overlap<double>();
}

template <class T>
void check_views() {
  guarded_page in, out;
  T* a = in.first<T>();
  T* b = out.first<T>();
  // A view of SIZE_MAX / 2 elements: its byte extent wraps, which made the overlap check see
  // nothing in common between planes a few scalars apart.
  for (const std::size_t n : {huge / 2, huge / sizeof(T) + 1, huge / sizeof(T) / 2 + 1}) {
    SCOPED_TRACE("n " + std::to_string(n));
    const_vec3_view<T> phi({a, a + 1, a + 2}, n);
    rot3_view<T> R({b, b + 1, b + 2, b + 3, b + 4, b + 5, b + 6, b + 7, b + 8}, n);
    expect_too_large([&] { so3_exp(phi, R); }, "so3_exp", "plane 0 of 'phi' (" + std::to_string(n) + " elements)");
    vec3_view<T> out3({b, b + 1, b + 2}, n);
    expect_too_large([&] { vec3_from_interleaved(a, n, out3); }, "vec3_from_interleaved", "'xyz'");
  }
  // A view whose extent does not wrap but ends past any user mapping (2^57 bytes and beyond).
  const std::size_t beyond = (std::size_t(1) << 57) / sizeof(T);
  const_vec3_view<T> far({a, a, a}, beyond);
  rot3_view<T> R({b, b + 1, b + 2, b + 3, b + 4, b + 5, b + 6, b + 7, b + 8}, beyond);
  expect_too_large([&] { so3_exp(far, R); }, "so3_exp", "plane 0 of 'phi'");
  EXPECT_TRUE(in.untouched());
  EXPECT_TRUE(out.untouched());
}
TEST(HostileArguments, ViewsWhoseExtentWrapsAreErrors) {
  check_views<float>();
  check_views<double>();
}

template <class T>
void check_layouts() {
  guarded_page in, out;
  T* a = in.first<T>();
  T* b = out.first<T>();
  const std::size_t n = 3;
  vec3_view<T> p({b, b + n, b + 2 * n}, n);
  quat_view<T> q({b, b + n, b + 2 * n, b + 3 * n}, n);
  expect_too_large([&] { vec3_from_interleaved(a, n, p, huge); }, "vec3_from_interleaved", "'xyz'");
  expect_too_large([&] { vec3_to_interleaved(const_vec3_view<T>(p), a, huge - 2); }, "vec3_to_interleaved", "'xyz'");
  expect_too_large([&] { quat_from_xyzw(a, n, q, std::size_t(1) << 62); }, "quat_from_xyzw", "'xyzw'");
  expect_too_large([&] { quat_to_xyzw(const_quat_view<T>(q), a, huge); }, "quat_to_xyzw", "'xyzw'");
  // Fixed-stride layouts take their count from the view. A count whose 16 or 12 scalars per pose
  // leave the address space while the view's own planes fit in it:
  std::array<T*, 12> planes{};
  for (std::size_t k = 0; k < 12; ++k) planes[k] = b + k;
  const std::size_t n_far = (std::size_t(1) << 54) / sizeof(T);
  expect_too_large([&] { pose_to_matrix4(const_pose_view<T>(pose_view<T>(planes, n_far)), a); }, "pose_to_matrix4",
                   "'m' (" + std::to_string(n_far) + " structs of 16 scalars)");
  expect_too_large([&] { pose_from_kitti(a, pose_view<T>(planes, n_far)); }, "pose_from_kitti",
                   "'rows' (" + std::to_string(n_far) + " structs of 12 scalars)");
  // and one whose extent wraps: the view itself is named first.
  expect_too_large([&] { pose_to_matrix4(const_pose_view<T>(pose_view<T>(planes, huge / 16 + 2)), a); },
                   "pose_to_matrix4", "plane 0 of 'g'");
  EXPECT_TRUE(in.untouched());
  EXPECT_TRUE(out.untouched());
}
TEST(HostileArguments, LayoutStridesThatLeaveTheAddressSpaceAreErrors) {
  check_layouts<float>();
  check_layouts<double>();
}

TEST(HostileArguments, BatchesTooLargeToAllocateAreErrors) {
  const std::string m = error_of([] { vec3_batch<float> b(huge / 2); });
  EXPECT_NE(m.find("rigidbatch::soa_batch: 'n' is"), std::string::npos) << m;
  EXPECT_NE(error_of([] { rot3_batch<double> b(huge / 9 / 8 + 1); }).find("'n'"), std::string::npos);
  EXPECT_NE(error_of([] { vec3_batch<double> b(huge); }).find("'n'"), std::string::npos);
}

}  // namespace
}  // namespace rigidbatch
