// runInterruptible: C++ work off the GIL on a worker thread, the calling thread watching for
// Ctrl-C.
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "common.hpp"

namespace tensegrone::python {
namespace {

/// One worker thread kept for the calls of the process: a thread started and ended for each plan
/// costs about 0.15 ms of CPU more than the plan itself (its malloc arena and stack are set up and
/// torn down each time; docs/benchmarks.md, Python).
class Worker {
 public:
  Worker() : thread_([this] { loop(); }) { thread_.detach(); }
  void post(const std::function<void()>* job) {
    std::lock_guard<std::mutex> lock(m_);
    job_ = job;
    cv_.notify_all();
  }
  /// True once the posted job has ended (false after `timeout`).
  bool waitDone(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(m_);
    return cv_.wait_for(lock, timeout, [&] { return job_ == nullptr; });
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
      cv_.wait(lock, [&] { return job_ != nullptr; });
      const std::function<void()>* job = job_;
      lock.unlock();
      (*job)();  // never throws: runInterruptible's job catches everything
      lock.lock();
      job_ = nullptr;
      cv_.notify_all();
    }
  }
  std::mutex m_;
  std::condition_variable cv_;
  const std::function<void()>* job_ = nullptr;
  std::thread thread_;
};

// Guarded by the GIL. The worker is never destroyed (its thread may outlive the interpreter's
// teardown); after fork() the child, which has no copy of the thread, makes its own.
Worker* g_worker = nullptr;
pid_t g_worker_pid = 0;
bool g_worker_busy = false;

/// Runs a job on the shared worker, or on a thread of its own while another Python thread uses
/// the worker; done() waits (without the GIL) up to a timeout.
class Run {
 public:
  explicit Run(const std::function<void()>& job) : job_(job) {
    if (!g_worker_busy) {
      if (!g_worker || g_worker_pid != getpid()) {
        g_worker = new Worker();
        g_worker_pid = getpid();
      }
      g_worker_busy = shared_ = true;
      g_worker->post(&job_);
    } else {
      own_ = std::thread([this] {
        job_();
        std::lock_guard<std::mutex> lock(m_);
        done_ = true;
        cv_.notify_all();
      });
    }
  }
  ~Run() {
    if (own_.joinable()) own_.join();
    if (shared_) g_worker_busy = false;
  }
  bool done(std::chrono::milliseconds timeout) {
    py::gil_scoped_release nogil;
    if (shared_) return g_worker->waitDone(timeout);
    std::unique_lock<std::mutex> lock(m_);
    return cv_.wait_for(lock, timeout, [&] { return done_; });
  }

 private:
  const std::function<void()>& job_;
  bool shared_ = false;
  std::thread own_;
  std::mutex m_;
  std::condition_variable cv_;
  bool done_ = false;
};

}  // namespace

void runInterruptible(const std::function<void(const std::atomic<bool>& stop)>& work) {
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  // The job never touches a Python object, so it runs without the GIL.
  const std::function<void()> job = [&] {
    try {
      work(stop);
    } catch (...) {
      error = std::current_exception();
    }
  };
  bool interrupted = false;
  {
    Run run(job);
    while (!run.done(std::chrono::milliseconds(20))) {
      // Signals are handled in the main thread only; elsewhere this returns 0.
      if (!interrupted && PyErr_CheckSignals() != 0) {
        interrupted = true;
        stop = true;  // the Termination's stop flag: the planner returns soon
      }
    }
  }
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals set
  if (error) std::rethrow_exception(error);
}

}  // namespace tensegrone::python
