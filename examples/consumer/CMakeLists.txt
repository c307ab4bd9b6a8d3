# A project of a library user's: finds the installed rigidbatch and links rigidbatch::rigidbatch.
cmake_minimum_required(VERSION 3.25)
project(rigidbatch_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rigidbatch 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rigidbatch::rigidbatch)

enable_testing()
add_test(NAME consumer COMMAND consumer)
