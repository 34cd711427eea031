# SPDX-License-Identifier: MIT
# Outside projects that link the installed package, as a simulator would:
# find_package(pdem) for pdem::kernel (a two-grain collision, its state in
# Eigen arrays) and pdem::damper (the paper's damper from an installed scene).
cmake_minimum_required(VERSION 3.20)
project(pdem_examples LANGUAGES CXX)
find_package(pdem 0.1 REQUIRED COMPONENTS kernel damper)
find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pdem::kernel Eigen3::Eigen)
add_executable(damper_consumer damper.cpp)
target_link_libraries(damper_consumer PRIVATE pdem::damper)
