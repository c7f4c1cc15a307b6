#include "dlm/model/src/helper_threads.h"

namespace s2t::dlm::model {

HelperThreads::~HelperThreads() {
  for (const std::unique_ptr<Helper>& h : helpers_) {
    {
      const std::lock_guard<std::mutex> lock(h->mutex);
      h->stop = true;
    }
    h->wake.notify_one();
    h->thread.join();
  }
}

void HelperThreads::serve(Helper& helper) {
  std::unique_lock<std::mutex> lock(helper.mutex);
  for (;;) {
    helper.wake.wait(lock, [&] { return helper.stop || helper.job; });
    if (!helper.job) return;  // stopped with nothing left to do
    const std::function<void()>* job = helper.job;
    lock.unlock();
    std::exception_ptr error;
    try {
      (*job)();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    helper.error = error;
    helper.job = nullptr;
    helper.wake.notify_all();
  }
}

void HelperThreads::run(const std::vector<std::function<void()>>& jobs) {
  if (jobs.empty()) return;
  while (helpers_.size() + 1 < jobs.size()) {
    helpers_.push_back(std::make_unique<Helper>());
    Helper& h = *helpers_.back();
    h.thread = std::thread([&h] { serve(h); });
  }
  for (std::size_t j = 1; j < jobs.size(); ++j) {
    Helper& h = *helpers_[j - 1];
    {
      const std::lock_guard<std::mutex> lock(h.mutex);
      h.job = &jobs[j];
      h.error = nullptr;
    }
    h.wake.notify_one();
  }
  std::exception_ptr first;
  try {
    jobs.front()();
  } catch (...) {
    first = std::current_exception();
  }
  for (std::size_t j = 1; j < jobs.size(); ++j) {
    Helper& h = *helpers_[j - 1];
    std::unique_lock<std::mutex> lock(h.mutex);
    h.wake.wait(lock, [&] { return h.job == nullptr; });
    if (!first && h.error) first = h.error;
  }
  if (first) std::rethrow_exception(first);
}

HelperThreads& HelperThreads::forThisThread() {
  thread_local HelperThreads helpers;
  return helpers;
}

}  // namespace s2t::dlm::model
