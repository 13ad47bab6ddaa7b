#pragma once
/// The rollout workers shared by RAE-Plan and UPOM (private to the planning module).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace raekit::planning {

/// A fixed pool of workers running one batch of jobs at a time; run() blocks until the batch is
/// done. Jobs are claimed in index order, but what a job computes must not depend on who runs it.
class WorkerPool {
 public:
  using Job = std::function<void(std::size_t job, std::size_t worker)>;

  explicit WorkerPool(std::size_t threads) {
    for (std::size_t w = 1; w < threads; ++w) workers_.emplace_back([this, w] { loop(w); });
  }
  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    for (auto& t : workers_) t.join();
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Runs jobs 0..n-1 on the workers and the calling thread (worker 0).
  void run(std::size_t n, const Job& job) {
    if (workers_.empty()) {
      for (std::size_t i = 0; i < n; ++i) job(i, 0);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(m_);
      job_ = &job;
      n_ = n;
      next_.store(0);
      active_ = workers_.size();
      ++generation_;
    }
    cv_.notify_all();
    work(0);
    std::unique_lock<std::mutex> lock(m_);
    done_cv_.wait(lock, [this] { return active_ == 0; });
    job_ = nullptr;
  }

 private:
  void work(std::size_t worker) {
    for (;;) {
      const std::size_t i = next_.fetch_add(1);
      if (i >= n_) return;
      (*job_)(i, worker);
    }
  }
  void loop(std::size_t worker) {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
      }
      work(worker);
      {
        std::lock_guard<std::mutex> lock(m_);
        --active_;
      }
      done_cv_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable cv_;
  std::condition_variable done_cv_;
  const Job* job_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<std::size_t> next_{0};
  std::size_t active_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
};

}  // namespace raekit::planning
