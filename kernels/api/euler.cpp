// Public Euler-angle entry points: check, then call the active ISA's kernel.
#include "rigidbatch/euler.hpp"

#include "api/entry_points.hpp"

namespace rigidbatch {

RB_SOA_1_1(euler_xyz_to_rot3, vec3, angles, rot3, R)
RB_SOA_1_1(rot3_to_euler_xyz, rot3, R, vec3, angles)
RB_SOA_1_1(euler_xyz_to_quat, vec3, angles, quat, q)
RB_SOA_1_1(quat_to_euler_xyz, quat, q, vec3, angles)
RB_SOA_1_1(euler_zyx_to_rot3, vec3, angles, rot3, R)
RB_SOA_1_1(rot3_to_euler_zyx, rot3, R, vec3, angles)
RB_SOA_1_1(euler_zyx_to_quat, vec3, angles, quat, q)
RB_SOA_1_1(quat_to_euler_zyx, quat, q, vec3, angles)

}  // namespace rigidbatch
