#pragma once
// StaticVector<T, N>: a vector with inline storage for at most N elements. Never allocates.
// Every operation that can exceed the capacity or read outside the size returns a Status (or a
// null pointer) instead of invoking undefined behaviour; nothing is modified on failure.
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

#include "fw/core/status.hpp"

namespace cocarry::core {

template <typename T, std::size_t N>
class StaticVector {
  static_assert(N > 0, "StaticVector needs a capacity of at least one element");

 public:
  using value_type = T;
  using size_type = std::size_t;
  using iterator = T*;
  using const_iterator = const T*;

  StaticVector() = default;
  StaticVector(const StaticVector& other) { copy_from(other); }
  StaticVector& operator=(const StaticVector& other) {
    if (this != &other) {
      clear();
      copy_from(other);
    }
    return *this;
  }
  ~StaticVector() { clear(); }

  static constexpr std::size_t capacity() { return N; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == N; }

  /// kCapacityExceeded when full (the vector is unchanged).
  [[nodiscard]] Status push_back(const T& value) { return emplace_back(value); }
  [[nodiscard]] Status push_back(T&& value) { return emplace_back(std::move(value)); }
  template <typename... Args>
  [[nodiscard]] Status emplace_back(Args&&... args) {
    if (size_ == N) return Status::kCapacityExceeded;
    ::new (static_cast<void*>(slot(size_))) T(std::forward<Args>(args)...);
    ++size_;
    return Status::kOk;
  }
  /// kOutOfRange when empty.
  [[nodiscard]] Status pop_back() {
    if (size_ == 0) return Status::kOutOfRange;
    --size_;
    slot(size_)->~T();
    return Status::kOk;
  }
  /// Removes element i, keeping the order of the others. kOutOfRange when i >= size().
  [[nodiscard]] Status erase(std::size_t i) {
    if (i >= size_) return Status::kOutOfRange;
    for (std::size_t k = i; k + 1 < size_; ++k) *slot(k) = std::move(*slot(k + 1));
    return pop_back();
  }
  /// Grows with value-initialised elements or shrinks. kCapacityExceeded when n > N (unchanged).
  [[nodiscard]] Status resize(std::size_t n) {
    if (n > N) return Status::kCapacityExceeded;
    while (size_ > n) (void)pop_back();
    while (size_ < n) (void)emplace_back();
    return Status::kOk;
  }
  void clear() {
    while (size_ > 0) (void)pop_back();
  }

  /// Checked access: nullptr when i >= size().
  T* get(std::size_t i) { return i < size_ ? slot(i) : nullptr; }
  const T* get(std::size_t i) const { return i < size_ ? slot(i) : nullptr; }
  /// Unchecked access: precondition i < size() (use get() when that is not already known).
  T& operator[](std::size_t i) { return *slot(i); }
  const T& operator[](std::size_t i) const { return *slot(i); }

  T* data() { return slot(0); }
  const T* data() const { return slot(0); }
  iterator begin() { return slot(0); }
  iterator end() { return slot(0) + size_; }
  const_iterator begin() const { return slot(0); }
  const_iterator end() const { return slot(0) + size_; }

 private:
  T* slot(std::size_t i) { return std::launder(reinterpret_cast<T*>(storage_)) + i; }
  const T* slot(std::size_t i) const { return std::launder(reinterpret_cast<const T*>(storage_)) + i; }
  void copy_from(const StaticVector& other) {
    for (const T& v : other) (void)emplace_back(v);
  }

  alignas(T) unsigned char storage_[sizeof(T) * N];
  std::size_t size_ = 0;
};

}  // namespace cocarry::core
