#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace fleet {

/// A fixed-size array shared by its copies until one of them writes (copy on write): a graph
/// copied from a shared prior costs nothing until its robot learns something.
template <class T>
class SharedArray {
 public:
  /// An empty array.
  SharedArray() = default;
  /// An array of `count` copies of `value`.
  SharedArray(std::size_t count, const T& value)
      : owner_(std::make_shared<std::vector<T>>(count, value)),
        data_(owner_->data()),
        size_(count) {}

  /// Number of elements.
  std::size_t size() const { return size_; }
  /// True when it holds nothing.
  bool empty() const { return size_ == 0; }
  /// Element i (read).
  const T& operator[](std::size_t i) const { return data_[i]; }
  /// Element i for writing: first makes the storage its own if a copy shares it.
  T& mutableAt(std::size_t i) {
    detach();
    return owner_->data()[i];
  }
  /// True when another copy shares the storage.
  bool shared() const { return owner_.use_count() > 1; }

 private:
  void detach() {
    if (owner_.use_count() > 1) {
      owner_ = std::make_shared<std::vector<T>>(*owner_);
      data_ = owner_->data();
    }
  }

  std::shared_ptr<std::vector<T>> owner_;
  const T* data_ = nullptr;  // owner_->data(), read on the hot path without the indirection
  std::size_t size_ = 0;
};

}  // namespace fleet
