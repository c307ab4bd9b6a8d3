#pragma once
// Reading the rows of kernels/<family>/ops.def, the one description of every operation.
//
//   RB_OP(entry, function, operation, argument...)
//     a kernel-table entry `entry` that runs `operation` (a struct of kernels/<family>/ops.hpp),
//     and the public function `function` generated from it for float and double
//     (kernels/api/generated_entry_points.hpp); its declaration, written and documented in
//     include/rigidbatch/<family>.hpp, must match the row or the library does not compile.
//   RB_ENTRY(entry, operation, argument...)
//     the same entry without a generated function: layouts and array-of-structs clouds write
//     theirs by hand and call the entry through detail::checked_call.
//
// Each argument is (role, kind, name), in the public function's parameter order; kind is one of
// include/rigidbatch/kinds.def, role one of
//   in        a read-only view of the kind:       const_<kind>_view<T> name
//   out       a view the function writes:         <kind>_view<T> name
//   uniform   one value for the whole batch:      const T (&name)[components], or T name for a scalar
//   in_array  one scalar per element, as a plain pointer to as many scalars as the first
//             argument has elements:              const T* name
// Input planes reach the kernel in the order of the in / in_array arguments, outputs in the order
// of the out arguments. Every row is checked against its operation where the operation is
// compiled (static_assert on plane counts, kernels/isa/family_isa.cpp.in), and the views of every
// call against the entry's shape (detail::checked_call).
//
// Macros and constants only (no functions): per-ISA objects include it too.
#include <cstddef>

namespace rigidbatch::detail {
#define RB_KIND(name, planes) constexpr std::size_t kind_planes_##name = planes;
#include "rigidbatch/kinds.def"
#undef RB_KIND
}  // namespace rigidbatch::detail

#define RB_ROW_CAT_(a, b) a##b
#define RB_ROW_CAT(a, b) RB_ROW_CAT_(a, b)

// Arguments a row may have: up to 12.
namespace rigidbatch::detail {
constexpr std::size_t max_row_arguments = 12;
}  // namespace rigidbatch::detail
#define RB_ROW_COUNT(...) RB_ROW_COUNT_(__VA_ARGS__, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0)
#define RB_ROW_COUNT_(a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, n, ...) n

// M(role, kind, name) for every argument, one after another.
#define RB_ROW_EACH(M, ...) RB_ROW_CAT(RB_ROW_EACH_, RB_ROW_COUNT(__VA_ARGS__))(M, __VA_ARGS__)
#define RB_ROW_EACH_1(M, a) M a
#define RB_ROW_EACH_2(M, a, ...) M a RB_ROW_EACH_1(M, __VA_ARGS__)
#define RB_ROW_EACH_3(M, a, ...) M a RB_ROW_EACH_2(M, __VA_ARGS__)
#define RB_ROW_EACH_4(M, a, ...) M a RB_ROW_EACH_3(M, __VA_ARGS__)
#define RB_ROW_EACH_5(M, a, ...) M a RB_ROW_EACH_4(M, __VA_ARGS__)
#define RB_ROW_EACH_6(M, a, ...) M a RB_ROW_EACH_5(M, __VA_ARGS__)
#define RB_ROW_EACH_7(M, a, ...) M a RB_ROW_EACH_6(M, __VA_ARGS__)
#define RB_ROW_EACH_8(M, a, ...) M a RB_ROW_EACH_7(M, __VA_ARGS__)
#define RB_ROW_EACH_9(M, a, ...) M a RB_ROW_EACH_8(M, __VA_ARGS__)
#define RB_ROW_EACH_10(M, a, ...) M a RB_ROW_EACH_9(M, __VA_ARGS__)
#define RB_ROW_EACH_11(M, a, ...) M a RB_ROW_EACH_10(M, __VA_ARGS__)
#define RB_ROW_EACH_12(M, a, ...) M a RB_ROW_EACH_11(M, __VA_ARGS__)

// The same, separated by commas (a parameter list).
#define RB_ROW_LIST(M, ...) RB_ROW_CAT(RB_ROW_LIST_, RB_ROW_COUNT(__VA_ARGS__))(M, __VA_ARGS__)
#define RB_ROW_LIST_1(M, a) M a
#define RB_ROW_LIST_2(M, a, ...) M a, RB_ROW_LIST_1(M, __VA_ARGS__)
#define RB_ROW_LIST_3(M, a, ...) M a, RB_ROW_LIST_2(M, __VA_ARGS__)
#define RB_ROW_LIST_4(M, a, ...) M a, RB_ROW_LIST_3(M, __VA_ARGS__)
#define RB_ROW_LIST_5(M, a, ...) M a, RB_ROW_LIST_4(M, __VA_ARGS__)
#define RB_ROW_LIST_6(M, a, ...) M a, RB_ROW_LIST_5(M, __VA_ARGS__)
#define RB_ROW_LIST_7(M, a, ...) M a, RB_ROW_LIST_6(M, __VA_ARGS__)
#define RB_ROW_LIST_8(M, a, ...) M a, RB_ROW_LIST_7(M, __VA_ARGS__)
#define RB_ROW_LIST_9(M, a, ...) M a, RB_ROW_LIST_8(M, __VA_ARGS__)
#define RB_ROW_LIST_10(M, a, ...) M a, RB_ROW_LIST_9(M, __VA_ARGS__)
#define RB_ROW_LIST_11(M, a, ...) M a, RB_ROW_LIST_10(M, __VA_ARGS__)
#define RB_ROW_LIST_12(M, a, ...) M a, RB_ROW_LIST_11(M, __VA_ARGS__)

// The name of the first argument.
#define RB_ROW_FIRST_NAME(first, ...) RB_ROW_NAME_OF first
#define RB_ROW_NAME_OF(role, kind, name) name

// Planes of each side: `+ planes` for every argument of that side, after a leading 0.
#define RB_ROW_PLANES(kind) ::rigidbatch::detail::kind_planes_##kind
#define RB_ROW_IN_PLANES(role, kind, name) RB_ROW_CAT(RB_ROW_IN_PLANES_, role)(kind)
#define RB_ROW_IN_PLANES_in(kind) +RB_ROW_PLANES(kind)
#define RB_ROW_IN_PLANES_in_array(kind) +1
#define RB_ROW_IN_PLANES_out(kind)
#define RB_ROW_IN_PLANES_uniform(kind)
#define RB_ROW_OUT_PLANES(role, kind, name) RB_ROW_CAT(RB_ROW_OUT_PLANES_, role)(kind)
#define RB_ROW_OUT_PLANES_out(kind) +RB_ROW_PLANES(kind)
#define RB_ROW_OUT_PLANES_in(kind)
#define RB_ROW_OUT_PLANES_in_array(kind)
#define RB_ROW_OUT_PLANES_uniform(kind)
#define RB_ROW_UNIFORMS(role, kind, name) RB_ROW_CAT(RB_ROW_UNIFORMS_, role)(kind)
#define RB_ROW_UNIFORMS_uniform(kind) +RB_ROW_PLANES(kind)
#define RB_ROW_UNIFORMS_in(kind)
#define RB_ROW_UNIFORMS_in_array(kind)
#define RB_ROW_UNIFORMS_out(kind)

#define RB_ROW_INPUTS(...) (0 RB_ROW_EACH(RB_ROW_IN_PLANES, __VA_ARGS__))
#define RB_ROW_OUTPUTS(...) (0 RB_ROW_EACH(RB_ROW_OUT_PLANES, __VA_ARGS__))
#define RB_ROW_UNIFORM_COUNT(...) (0 RB_ROW_EACH(RB_ROW_UNIFORMS, __VA_ARGS__))
