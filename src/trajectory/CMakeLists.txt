# rigidbatch::trajectory: pose-stream I/O (TUM, KITTI, EuRoC, .npy), point-cloud files transformed
# by one pose (.xyz, .npy, PLY) and trajectory metrics, a
# layer above the kernels that uses only their public API. Eigen (for Eigen::umeyama) is used
# inside and not propagated; OpenMP (parallel parsing) is linked, as for the kernels.
add_library(rigidbatch_trajectory STATIC
  atomic_file.cpp
  block_source.cpp
  cloud_io.cpp
  cloud_ply.cpp
  cloud_records.cpp
  cloud_xyz.cpp
  metrics.cpp
  npy.cpp
  reader.cpp
  text_parse.cpp
  trajectory.cpp
  writer.cpp)
add_library(rigidbatch::trajectory ALIAS rigidbatch_trajectory)
set_target_properties(rigidbatch_trajectory PROPERTIES EXPORT_NAME trajectory OUTPUT_NAME rigidbatch_trajectory)
target_link_libraries(rigidbatch_trajectory PUBLIC rigidbatch
                      PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen> OpenMP::OpenMP_CXX $<BUILD_INTERFACE:rigidbatch_warnings>)
target_compile_features(rigidbatch_trajectory PUBLIC cxx_std_17)
