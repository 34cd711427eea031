# An outside project that links the installed pdem::kernel, as a simulator
# would: find_package(pdem), one two-grain collision, checked.
cmake_minimum_required(VERSION 3.20)
project(pdem_consumer LANGUAGES CXX)
find_package(pdem REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pdem::kernel)
