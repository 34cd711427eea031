// SPDX-License-Identifier: MIT
#pragma once
// A contiguous array of doubles (or ints) aligned to 64 bytes and padded to a
// whole number of SIMD blocks, the storage unit of the structure-of-arrays
// particle data. Padding entries are value-initialised, so a vector loop that
// runs over the padded length reads finite numbers.

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <utility>

namespace pdem {

inline constexpr std::size_t simd_alignment_bytes = 64;
inline constexpr std::size_t simd_block = 8;  // doubles per AVX-512 register

inline constexpr std::size_t padded_length(std::size_t n) { return (n + simd_block - 1) / simd_block * simd_block; }

template <class T>
class AlignedArray {
 public:
  AlignedArray() = default;
  explicit AlignedArray(std::size_t n) { resize(n); }
  AlignedArray(const AlignedArray& other) { copy_from(other); }
  AlignedArray& operator=(const AlignedArray& other) {
    if (this != &other) copy_from(other);
    return *this;
  }
  AlignedArray(AlignedArray&& other) noexcept { swap(other); }
  AlignedArray& operator=(AlignedArray&& other) noexcept {
    swap(other);
    return *this;
  }
  ~AlignedArray() { std::free(data_); }

  // Resizes to hold n entries (capacity padded, grown geometrically so that
  // adding grains one by one stays linear); keeps the first min(n, size)
  // values, zero-fills the rest including the padding.
  void resize(std::size_t n) {
    refuse_beyond_memory(n);
    const std::size_t capacity = n == 0 ? 0 : std::max(padded_length(n), n > capacity_ ? 2 * capacity_ : capacity_);
    if (capacity != capacity_) {
      reallocate(capacity, n < size_ ? n : size_);
    } else if (n < size_) {
      // Entries past the size are kept zero, so growing needs no fill.
      std::fill(data_ + n, data_ + size_, T{});
    }
    size_ = n;
  }

  // Room for n entries without reallocation (for a caller that knows the final size).
  void reserve(std::size_t n) {
    refuse_beyond_memory(n);
    if (padded_length(n) > capacity_) reallocate(padded_length(n), size_);
  }

  void fill(T value) {
    for (std::size_t i = 0; i < size_; ++i) data_[i] = value;
  }

  std::size_t size() const noexcept { return size_; }
  std::size_t padded_size() const noexcept { return capacity_; }
  T* data() noexcept { return data_; }
  const T* data() const noexcept { return data_; }
  T& operator[](std::size_t i) noexcept { return data_[i]; }
  const T& operator[](std::size_t i) const noexcept { return data_[i]; }

  void swap(AlignedArray& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(capacity_, other.capacity_);
  }

 private:
  // More entries than bytes could address (padded_length would wrap around).
  static void refuse_beyond_memory(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T) / 2) throw std::bad_alloc();
  }

  // New zero-filled storage of `capacity` entries holding the first `keep` entries.
  void reallocate(std::size_t capacity, std::size_t keep) {
    T* fresh = nullptr;
    if (capacity > 0) {
      // A size that does not fit size_t would wrap around to a small block.
      if (capacity > (std::numeric_limits<std::size_t>::max() - simd_alignment_bytes) / sizeof(T))
        throw std::bad_alloc();
      // aligned_alloc wants a size that is a multiple of the alignment.
      const std::size_t bytes =
          (capacity * sizeof(T) + simd_alignment_bytes - 1) / simd_alignment_bytes * simd_alignment_bytes;
      fresh = static_cast<T*>(std::aligned_alloc(simd_alignment_bytes, bytes));
      if (fresh == nullptr) throw std::bad_alloc();
      std::memset(static_cast<void*>(fresh), 0, capacity * sizeof(T));
      if (keep > 0) std::memcpy(static_cast<void*>(fresh), data_, keep * sizeof(T));
    }
    std::free(data_);
    data_ = fresh;
    capacity_ = capacity;
  }

  void copy_from(const AlignedArray& other) {
    resize(0);
    resize(other.size_);
    // The entries past the size are zero on both sides; the other's capacity may exceed this one's.
    if (other.size_ > 0) std::memcpy(static_cast<void*>(data_), other.data_, other.size_ * sizeof(T));
  }

  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace pdem
