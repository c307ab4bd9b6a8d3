#pragma once
// rigidbatch.Chain: the C++ chain object, checked once at construction; its kernel constants are
// the uniform argument of the chain_fk_<n> / chain_*_jacobian_<n> operations.
#include <pybind11/pybind11.h>

namespace rigidbatch_python {
void bind_chain(pybind11::module_& m);
}
