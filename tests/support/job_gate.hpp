/// @brief JobGate: holds a background job (a worker thread) at a test hook until the test opens
/// it, or until the job's stop token is requested (its owner is being destroyed).
#pragma once

#include <condition_variable>
#include <mutex>
#include <stop_token>
#include <thread>

namespace wifixr::test {

struct JobGate {
  std::mutex m;
  std::condition_variable_any cv;
  bool open = true;
  int entered = 0;          ///< jobs that reached the gate
  bool saw_stop = false;    ///< a job left the gate because stop was requested
  bool ran_inline = false;  ///< a job reached the gate on the thread that made the gate
  std::thread::id test_thread = std::this_thread::get_id();

  /// The hook's body. On the test's own thread it never blocks (a job that runs inline would
  /// otherwise deadlock the test); it records ran_inline instead, which the test asserts on.
  void pass(std::stop_token stop = {}) {
    std::unique_lock lock(m);
    ++entered;
    cv.notify_all();
    if (std::this_thread::get_id() == test_thread) {
      ran_inline = true;
      return;
    }
    cv.wait(lock, stop, [&] { return open; });
    if (!open && stop.stop_requested()) saw_stop = true;
  }
  void set_open(bool o) {
    std::lock_guard lock(m);
    open = o;
    cv.notify_all();
  }
  void wait_entered(int n) {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return entered >= n; });
  }
  int entered_now() {
    std::lock_guard lock(m);
    return entered;
  }
};

}  // namespace wifixr::test
