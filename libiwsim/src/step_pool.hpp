// SPDX-License-Identifier: MIT
// The step's fixed pool of threads (iws_world_def.threads): started with the world, joined when
// it is destroyed. run() splits [0, n) into one contiguous range per thread (the caller's thread
// takes the first) and returns when all are done. Nothing allocates in run(), nothing reads a
// clock, and which thread takes which range never changes a result: every job the step gives it
// touches only its own robots' slots and its thread's scratch.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace iws {

class StepPool {
 public:
  using Job = void (*)(void* ctx, size_t begin, size_t end, int thread);

  explicit StepPool(int threads);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  int threads() const { return threads_; }
  void run(size_t n, Job job, void* ctx);

 private:
  void worker(int t);
  static void range(size_t n, int t, int threads, size_t* b, size_t* e) {
    *b = n * (size_t)t / (size_t)threads;
    *e = n * (size_t)(t + 1) / (size_t)threads;
  }

  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable start_, done_;
  unsigned long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  Job job_ = nullptr;
  void* ctx_ = nullptr;
  size_t n_ = 0;
};

}  // namespace iws
