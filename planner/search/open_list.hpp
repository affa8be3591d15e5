#pragma once
// The OPEN list of a best-first search (thesis appendix A.1's BFP*, section 4.2's RPP*): the
// node with the smallest key first, and among equal keys the one inserted first, so the search
// is deterministic whatever the keys' ties.

#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

namespace planner {

class OpenList {
 public:
  void push(double key, std::int32_t node) { heap_.push({key, seq_++, node}); }
  bool empty() const { return heap_.empty(); }
  /// Takes the best node out.
  std::int32_t pop() {
    const std::int32_t node = heap_.top().node;
    heap_.pop();
    return node;
  }
  std::size_t size() const { return heap_.size(); }

 private:
  struct Entry {
    double key;
    std::uint64_t seq;
    std::int32_t node;
    bool operator>(const Entry& o) const { return key != o.key ? key > o.key : seq > o.seq; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
  std::uint64_t seq_ = 0;
};

}  // namespace planner
