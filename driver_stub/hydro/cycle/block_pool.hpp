// A small fixed pool of worker threads that runs the chunks (blocks of at most NBLK cells) of one
// hook call in parallel. The caller works too; run() returns when every chunk is done. Chunks
// are handed out by an atomic counter, so the assignment of chunks to threads varies, but each
// chunk is computed from its own cells only: results do not depend on the thread count.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ver::hydro {

class BlockPool {
 public:
  /// threads >= 1 threads in all (the caller and threads - 1 workers).
  explicit BlockPool(int threads);
  ~BlockPool();
  BlockPool(const BlockPool&) = delete;
  BlockPool& operator=(const BlockPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Runs job(i) for every i in [0, n) on the pool's threads and the caller. job must not
  /// throw. One caller at a time (the host's cycle is single-threaded around it).
  void run(int n, const std::function<void(int)>& job);

 private:
  void drain();
  void work();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;
  unsigned long generation_ = 0;
  bool stop_ = false;
};

}  // namespace ver::hydro
