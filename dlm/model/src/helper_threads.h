#pragma once
// Helper threads that stay (private to dlm/model): with SampleOptions::threads = T, the fast DDIM
// loop splits a part's K samples, or sampleParts() a sequence's parts, over the calling thread and
// T - 1 helpers. A thread made for each part cost
// about a millisecond of waiting per sample() call (its start, and OpenBLAS's per-thread buffer
// touched for the first time); these are made once per calling thread and kept until it ends.
//
// Thread safety: each calling thread has its own (forThisThread()); nothing is shared between two
// callers. Determinism: the jobs' results do not depend on which thread ran them.

#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace s2t::dlm::model {

class HelperThreads {
 public:
  HelperThreads() = default;
  HelperThreads(const HelperThreads&) = delete;
  HelperThreads& operator=(const HelperThreads&) = delete;
  ~HelperThreads();  ///< stops and joins the helpers

  /// Runs jobs[0] on the calling thread and each other job on a helper of its own (made when
  /// first needed), and returns when all are done; the first job's exception, else a helper's,
  /// is rethrown then.
  void run(const std::vector<std::function<void()>>& jobs);

  /// The calling thread's helpers.
  static HelperThreads& forThisThread();

 private:
  struct Helper {
    std::thread thread;
    std::mutex mutex;
    std::condition_variable wake;
    const std::function<void()>* job = nullptr;  ///< set by run(), cleared by the helper when done
    std::exception_ptr error;
    bool stop = false;
  };
  static void serve(Helper& helper);

  std::vector<std::unique_ptr<Helper>> helpers_;
};

}  // namespace s2t::dlm::model
