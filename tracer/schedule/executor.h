#pragma once
// Loops whose parts may run at once, behind one interface (as madmann91/bvh's
// executor.h): an algorithm says which parts are independent, an Executor
// decides where they run, and the algorithm never starts a thread itself.
// SequentialExecutor runs every part on the calling thread, in order;
// ParallelExecutor on N threads, the caller's included.
//
// Both cut a loop into the same chunks, a function of the range and the
// grain only (never of the thread count), so code whose chunks write
// disjoint data gives the same result on either, and reduce() gives the
// sequential value bit for bit. Used by the tree builds (octree, binned SAH,
// the leaf arrays) and the benches' ray loops. The renderer's schedulers are
// not built on it: they are the report's stages (one thread per row, the
// locked queue, the tiles), the very thing the ladder measures.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

namespace tracer {

namespace executor_detail {

// A chunk body by reference, not owned: what the virtual run_chunks() takes,
// so a loop allocates nothing (std::function may) and costs one indirect call
// per chunk.
class ChunkRef {
 public:
  template <class F>
  explicit ChunkRef(const F& f)
      : object_(&f), call_([](const void* o, size_t c) { (*static_cast<const F*>(o))(c); }) {}
  void operator()(size_t chunk) const { call_(object_, chunk); }

 private:
  const void* object_;
  void (*call_)(const void*, size_t);
};

// What a loop's chunks threw. Once chunk k has thrown, chunks above k are
// skipped and the lowest-index exception is kept; every chunk below it still
// ran, so it is the exception the sequential loop throws, whatever the
// threads did.
class ChunkErrors {
 public:
  // A stale read only runs a chunk that could have been skipped.
  bool skip(size_t chunk) const { return chunk > first_.load(std::memory_order_relaxed); }
  void keep(size_t chunk, std::exception_ptr error) {
    const std::lock_guard lock(mutex_);
    if (chunk >= first_.load(std::memory_order_relaxed)) return;
    first_.store(chunk, std::memory_order_relaxed);
    error_ = std::move(error);
  }
  // After the loop: its join orders every keep() before this.
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::atomic<size_t> first_{SIZE_MAX};
  std::mutex mutex_;
  std::exception_ptr error_;
};

}  // namespace executor_detail

class Executor {
 public:
  virtual ~Executor() = default;
  // Threads that may run chunks at once, the caller's included.
  virtual int threads() const = 0;

  // body(first, last) on consecutive ranges of `grain` indices (the last may
  // be shorter) covering [begin, end). A range is one chunk: one thread runs
  // it whole. If a body throws, see ChunkErrors: the lowest chunk's exception
  // is rethrown once the running chunks are done.
  template <class Body>
  void for_each_range(size_t begin, size_t end, size_t grain, const Body& body) const {
    if (end <= begin) return;
    grain = std::max<size_t>(grain, 1);
    executor_detail::ChunkErrors errors;
    const auto chunk = [&](size_t c) {
      if (errors.skip(c)) return;
      const size_t first = begin + c * grain;
      try {
        body(first, first + std::min(grain, end - first));
      } catch (...) {
        errors.keep(c, std::current_exception());
      }
    };
    run_chunks(chunk_count(begin, end, grain), executor_detail::ChunkRef(chunk));
    errors.rethrow();
  }

  // body(i) for every i in [begin, end), each a chunk of its own: for a few
  // big items (a node's children, chunks of rays).
  template <class Body>
  void for_each(size_t begin, size_t end, const Body& body) const {
    for_each_range(begin, end, 1, [&](size_t first, size_t) { body(first); });
  }

  // combine(... combine(combine(init, body(r0)), body(r1)) ..., body(rn)) over
  // the ranges r0 .. rn that for_each_range() makes: the chunks' values are
  // combined in chunk order on the calling thread, so the result is the
  // sequential one even where combine is not associative (float sums).
  template <class T, class Body, class Combine>
  T reduce(size_t begin, size_t end, size_t grain, T init, const Body& body,
           const Combine& combine) const {
    if (end <= begin) return init;
    grain = std::max<size_t>(grain, 1);
    std::vector<std::optional<T>> values(chunk_count(begin, end, grain));
    for_each_range(begin, end, grain, [&](size_t first, size_t last) {
      values[(first - begin) / grain].emplace(body(first, last));
    });
    for (std::optional<T>& value : values) init = combine(std::move(init), std::move(*value));
    return init;
  }

  // a() and b(), at once when a thread is free; returns when both are done.
  // Fork-join for recursions such as a tree build's two subtrees.
  template <class A, class B>
  void invoke_both(const A& a, const B& b) const {
    for_each(0, 2, [&](size_t i) {
      if (i == 0)
        a();
      else
        b();
    });
  }

 protected:
  // Calls chunk(c) once for each c in [0, chunks) and returns when all are
  // done; chunk never throws. Virtual at chunk granularity: one build can
  // switch executors level by level (the octree's top levels parallel, the
  // rest sequential) and the builders need not be templates, for one
  // indirect call per chunk.
  virtual void run_chunks(size_t chunks, executor_detail::ChunkRef chunk) const = 0;

 private:
  static size_t chunk_count(size_t begin, size_t end, size_t grain) {
    return (end - begin - 1) / grain + 1;
  }
};

// Every chunk on the calling thread, in index order: a plain loop.
class SequentialExecutor final : public Executor {
 public:
  int threads() const override { return 1; }

 protected:
  void run_chunks(size_t chunks, executor_detail::ChunkRef chunk) const override {
    for (size_t c = 0; c < chunks; ++c) chunk(c);
  }
};

// N threads: N - 1 workers started once and kept (starting a thread costs
// tens of microseconds, what binning 16K triangles takes), and the calling
// thread, which claims chunks too. A loop's chunks are claimed from an atomic
// counter, so a slow chunk holds no one up. A thread that waits for a loop
// (its own chunks done, others still running) runs other loops' chunks
// meanwhile: loops nested in chunks (a recursive build) never deadlock, and
// never use more than N threads.
class ParallelExecutor final : public Executor {
 public:
  // A worker the system refuses to start is left out: fewer threads, never
  // an error (a build must not fail for want of a thread). threads >= 1.
  explicit ParallelExecutor(int threads);
  ~ParallelExecutor() override;
  ParallelExecutor(const ParallelExecutor&) = delete;
  ParallelExecutor& operator=(const ParallelExecutor&) = delete;

  int threads() const override;

 protected:
  void run_chunks(size_t chunks, executor_detail::ChunkRef chunk) const override;

 private:
  class Pool;
  std::unique_ptr<Pool> pool_;
};

// One ParallelExecutor of hardware_threads() threads for the whole process,
// started on first use (pbrt-v4's one long-lived pool): what parallel builds
// run on, so a build never starts threads.
const ParallelExecutor& shared_parallel_executor();

}  // namespace tracer
