// SPDX-License-Identifier: MIT
#pragma once
// Errors the kernel reports. The library never calls exit() or abort(): every
// refusal and every detected instability is a pdem::Error the host can catch.

#include <stdexcept>
#include <string>

namespace pdem {

enum class ErrorKind {
  invalid_argument,  // a value outside its allowed range, refused before it is used
  unstable,          // a guard fired during a step: non-finite state, deep overlap, grain outside the box
  out_of_memory,     // an allocation failed (the arrays, the cells or the neighbour list); the System is unchanged
                     // if it happened in add_particle, reserve or contacts' result, and cannot be used again
                     // if in a neighbour-list build (in a step, or the first query after the grains changed)
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const noexcept { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace pdem
