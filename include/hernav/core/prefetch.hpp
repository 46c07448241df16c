// Makes items 0, 1, ... of a list on threads of their own, a few ahead of the caller, and hands
// them back in order: collect loads the next rooms while it draws one, gen-scenes makes the next
// rooms while it writes one. A job's exception comes out of next(), in that item's turn; jobs
// still running when the Prefetch goes are waited for.
#pragma once
#include <algorithm>
#include <cstddef>
#include <deque>
#include <functional>
#include <future>
#include <utility>

namespace hernav {

template <class T>
class Prefetch {
 public:
  // make(i) for i < count, at most `ahead` of them (at least one) running or done before next()
  // takes them. make must be safe to call on several threads at once.
  Prefetch(std::size_t count, std::size_t ahead, std::function<T(std::size_t)> make)
      : count_(count), make_(std::move(make)) {
    while (started_ < count_ && started_ < std::max<std::size_t>(ahead, 1)) start_next();
  }

  // Item i of the list, the i-th call; the caller asks for at most `count` items. After an item
  // that threw, the next call gives the item after it.
  T next() {
    std::future<T> item = std::move(pending_.front());
    pending_.pop_front();
    try {
      T value = item.get();
      start_next();
      return value;
    } catch (...) {
      start_next();
      throw;
    }
  }

 private:
  void start_next() {
    if (started_ == count_) return;
    pending_.push_back(std::async(std::launch::async, make_, started_));
    ++started_;
  }
  std::size_t count_;
  std::function<T(std::size_t)> make_;
  std::size_t started_ = 0;
  std::deque<std::future<T>> pending_;  // declared last: goes first, waiting for its jobs
};

}  // namespace hernav
