// The operation list and run_strided, both generated from the families' ops.def rows.
#include "rigidbatch/operations.hpp"

#include <string>

#include "api/checked_call.hpp"
#include "rigidbatch/error.hpp"

namespace rigidbatch {
namespace {

#define RB_STR_(x) #x
#define RB_STR(x) RB_STR_(x)
#define RB_ARG_INFO(role, kind, name) argument_info{#name, #kind, detail::kind_planes_##kind, argument_role::role},
#define RB_INFO(entry, function, ...)                                                                 \
  operation_info{#entry, function, RB_STR(RB_FAMILY), {RB_ROW_EACH(RB_ARG_INFO, __VA_ARGS__)},         \
                 RB_ROW_INPUTS(__VA_ARGS__), RB_ROW_OUTPUTS(__VA_ARGS__), RB_ROW_UNIFORM_COUNT(__VA_ARGS__)},

const std::vector<operation_info> all_operations = {
#define RB_OP(entry, function, op, ...) RB_INFO(entry, #function, __VA_ARGS__)
#define RB_ENTRY(entry, op, ...) RB_INFO(entry, "", __VA_ARGS__)
#include "all_ops.inc"
#undef RB_ENTRY
#undef RB_OP
};

// The table entry of each operation, in the same order.
template <class T>
using entry_member = detail::op_entry<T> detail::kernel_table<T>::*;
template <class T>
const entry_member<T> entry_members[] = {
#define RB_OP(entry, function, op, ...) &detail::kernel_table<T>::entry,
#define RB_ENTRY(entry, op, ...) &detail::kernel_table<T>::entry,
#include "all_ops.inc"
#undef RB_ENTRY
#undef RB_OP
};

std::size_t index_of(std::string_view entry, const char* who) {
  for (std::size_t i = 0; i < all_operations.size(); ++i)
    if (entry == all_operations[i].entry) return i;
  throw error(std::string("rigidbatch::") + who + ": unknown operation '" + std::string(entry) + "'");
}

template <class T>
void run(std::string_view entry, std::size_t n, const T* const* in, const std::size_t* in_stride, const T* uniform,
         T* const* out, const std::size_t* out_stride) {
  const std::size_t index = index_of(entry, "run_strided");
  const operation_info& op = all_operations[index];
  const std::string function = "run_strided(" + std::string(op.entry) + ")";
  if (op.inputs && !in) throw error("rigidbatch::" + function + ": 'in' is null");
  if (op.outputs && !out) throw error("rigidbatch::" + function + ": 'out' is null");
  detail::input_arg<T> inputs[detail::max_row_arguments];
  detail::output_arg<T> outputs[detail::max_row_arguments];
  std::size_t n_in = 0, n_out = 0, in_plane = 0, out_plane = 0;
  for (const argument_info& a : op.arguments) {
    const bool is_input = a.role == argument_role::in || a.role == argument_role::in_array;
    if (!is_input && a.role != argument_role::out) continue;
    const std::size_t first = is_input ? in_plane : out_plane;
    const std::size_t* strides = is_input ? in_stride : out_stride;
    for (std::size_t k = 0; strides && k < a.planes; ++k)
      if (strides[first + k] == 0)
        throw error("rigidbatch::" + function + ": the stride of plane " + std::to_string(k) + " of '" + a.name +
                    "' is 0; strides are in scalars and at least 1");
    if (is_input) {
      inputs[n_in++] = {a.name, in + first, strides ? strides + first : nullptr, a.planes, n};
      in_plane += a.planes;
    } else {
      outputs[n_out++] = {a.name, out + first, strides ? strides + first : nullptr, a.planes, n};
      out_plane += a.planes;
    }
  }
  if (op.uniforms && !uniform) throw error("rigidbatch::" + function + ": 'uniform' is null");
  detail::checked_call<T>(function.c_str(), entry_members<T>[index], {inputs, n_in}, {outputs, n_out},
                          op.uniforms ? uniform : nullptr);
}

}  // namespace

const std::vector<operation_info>& operations() { return all_operations; }

const operation_info& find_operation(std::string_view entry) {
  return all_operations[index_of(entry, "find_operation")];
}

void run_strided(std::string_view entry, std::size_t n, const float* const* in, const std::size_t* in_stride,
                 const float* uniform, float* const* out, const std::size_t* out_stride) {
  run(entry, n, in, in_stride, uniform, out, out_stride);
}
void run_strided(std::string_view entry, std::size_t n, const double* const* in, const std::size_t* in_stride,
                 const double* uniform, double* const* out, const std::size_t* out_stride) {
  run(entry, n, in, in_stride, uniform, out, out_stride);
}

}  // namespace rigidbatch
