# Warnings for project code only; third-party headers come in through imported targets, which CMake
# marks as system include directories, so their warnings stay out of the way.
add_library(rigidbatch_warnings INTERFACE)
target_compile_options(rigidbatch_warnings INTERFACE -Wall -Wextra -Wshadow)
if(RIGIDBATCH_WERROR)
  target_compile_options(rigidbatch_warnings INTERFACE -Werror)
endif()
