#pragma once
// rigidbatch._rigidbatch.trajectory: the trajectory layer (rigidbatch::trajectory) for the Python
// module rigidbatch.trajectory: reading and writing files as arrays, and APE/RPE.
#include <pybind11/pybind11.h>

namespace rigidbatch_python {
void bind_trajectory(pybind11::module_& m);
}
