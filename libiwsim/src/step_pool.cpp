// SPDX-License-Identifier: MIT
#include "step_pool.hpp"

namespace iws {

StepPool::StepPool(int threads) : threads_(threads < 1 ? 1 : threads) {
  workers_.reserve((size_t)threads_ - 1);
  for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { worker(t); });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void StepPool::run(size_t n, Job job, void* ctx) {
  if (threads_ == 1) {
    job(ctx, 0, n, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    job_ = job;
    ctx_ = ctx;
    n_ = n;
    pending_ = threads_ - 1;
    ++generation_;
  }
  start_.notify_all();
  size_t b, e;
  range(n, 0, threads_, &b, &e);
  job(ctx, b, e, 0);
  std::unique_lock<std::mutex> lock(mu_);
  done_.wait(lock, [this] { return pending_ == 0; });
}

void StepPool::worker(int t) {
  unsigned long seen = 0;
  for (;;) {
    Job job;
    void* ctx;
    size_t n;
    {
      std::unique_lock<std::mutex> lock(mu_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_, ctx = ctx_, n = n_;
    }
    size_t b, e;
    range(n, t, threads_, &b, &e);
    job(ctx, b, e, t);
    bool last;
    {
      std::lock_guard<std::mutex> lock(mu_);
      last = --pending_ == 0;
    }
    if (last) done_.notify_one();
  }
}

}  // namespace iws
