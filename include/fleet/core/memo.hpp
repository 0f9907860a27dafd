#pragma once

// A deterministic, content-addressed memo shared by threads: the first caller of a key
// computes the value, every other caller of the same key (at once or later) gets the same
// result. For answers that are a pure function of their key (agents that received the same
// messages asking the same question).

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace fleet {

/// A thread-safe memo of pure computations by key.
template <class T>
class SharedMemo {
 public:
  /// The value for `key`, computed by `compute` the first time (exceptions propagate to
  /// every caller of that key).
  std::shared_ptr<const T> get(const std::string& key, const std::function<T()>& compute) {
    std::shared_future<std::shared_ptr<const T>> future;
    std::promise<std::shared_ptr<const T>> promise;
    bool mine = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = entries_.find(key);
      if (it == entries_.end()) {
        future = promise.get_future().share();
        entries_.emplace(key, future);
        mine = true;
      } else {
        future = it->second;
      }
    }
    if (mine) {
      try {
        promise.set_value(std::make_shared<const T>(compute()));
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    }
    return future.get();
  }
  /// Forgets every entry.
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_future<std::shared_ptr<const T>>> entries_;
};

}  // namespace fleet
