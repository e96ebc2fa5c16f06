/// @brief BackgroundWorker: one thread that runs posted jobs in order, for work a frame must not
/// wait for (user PTF compiles, pipeline builds).
///
/// post(key, job) queues `job`; a job still queued under the same key is replaced (only the
/// newest version of a file or pipeline is worth building). Jobs report their results themselves
/// (typically into a mutex-protected list the owner drains once per frame). The destructor drops
/// the queued jobs, waits for the running one and joins the thread, so whatever the jobs
/// reference must outlive the worker: declare it after those members. A long job can take the
/// worker's stop token (the second post()): the destructor requests stop before it waits, so the
/// job may cut itself short and drop its result.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>
#include <utility>

namespace wifixr {

class BackgroundWorker {
 public:
  BackgroundWorker() : thread_([this](std::stop_token stop) { run(stop); }) {}
  ~BackgroundWorker() {
    thread_.request_stop();
    thread_.join();
  }
  BackgroundWorker(const BackgroundWorker&) = delete;
  BackgroundWorker& operator=(const BackgroundWorker&) = delete;

  /// Queues `job` (run on the worker thread); replaces a queued job posted under `key`.
  void post(std::string key, std::function<void()> job) {
    post(std::move(key), [job = std::move(job)](std::stop_token) { job(); });
  }
  /// The same for a job that watches the worker's stop token (requested by the destructor).
  void post(std::string key, std::function<void(std::stop_token)> job) {
    {
      std::lock_guard lock(mutex_);
      std::erase_if(queue_, [&](const Item& i) { return i.key == key; });
      queue_.push_back({std::move(key), std::move(job)});
    }
    work_cv_.notify_one();
  }
  /// Blocks until the queue is empty and no job runs.
  void wait_idle() {
    std::unique_lock lock(mutex_);
    idle_cv_.wait(lock, [&] { return queue_.empty() && !running_; });
  }
  /// Whether a job is queued or running.
  [[nodiscard]] bool busy() const {
    std::lock_guard lock(mutex_);
    return !queue_.empty() || running_;
  }

 private:
  struct Item {
    std::string key;
    std::function<void(std::stop_token)> job;
  };
  void run(std::stop_token stop) {
    std::unique_lock lock(mutex_);
    while (work_cv_.wait(lock, stop, [&] { return !queue_.empty(); }) && !stop.stop_requested()) {
      Item item = std::move(queue_.front());
      queue_.pop_front();
      running_ = true;
      lock.unlock();
      item.job(stop);
      lock.lock();
      running_ = false;
      idle_cv_.notify_all();
    }
    queue_.clear();
    running_ = false;
    idle_cv_.notify_all();
  }

  mutable std::mutex mutex_;
  std::condition_variable_any work_cv_;
  std::condition_variable idle_cv_;
  std::deque<Item> queue_;
  bool running_ = false;
  std::jthread thread_;  ///< last: started after, and joined before, the members above
};

}  // namespace wifixr
