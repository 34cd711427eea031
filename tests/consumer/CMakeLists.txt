# An outside project that links the installed pdem::kernel, as a simulator
# would: find_package(pdem), one two-grain collision, checked, with its
# state in Eigen arrays.
cmake_minimum_required(VERSION 3.20)
project(pdem_consumer LANGUAGES CXX)
find_package(pdem 0.1 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pdem::kernel Eigen3::Eigen)
