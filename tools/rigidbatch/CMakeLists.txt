# The command-line tool `rigidbatch`: links the installed-style targets like any user would.
add_executable(rigidbatch_cli
  main.cpp
  cloud.cpp
  common.cpp
  convert.cpp
  demo.cpp
  info.cpp
  metrics.cpp
  resample.cpp
  velocity.cpp)
set_target_properties(rigidbatch_cli PROPERTIES OUTPUT_NAME rigidbatch)
target_link_libraries(rigidbatch_cli PRIVATE rigidbatch::trajectory rigidbatch::rigidbatch CLI11::CLI11
                      rigidbatch_warnings)
install(TARGETS rigidbatch_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
