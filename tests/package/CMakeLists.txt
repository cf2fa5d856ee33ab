# A user project that consumes the installed package, as docs/install.md shows.
cmake_minimum_required(VERSION 3.18)
project(des_consumer LANGUAGES CXX)
find_package(des REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE des::des)
