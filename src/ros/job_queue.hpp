#pragma once
// The node's policy for long requests: every Plan and Shortcut goal, from any client, waits in
// one first-in-first-out queue and runs alone on one worker thread. A new goal never preempts a
// running one; cancelling a running goal sets its stop flag, cancelling a waiting one removes it.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace armada_ros {

struct Job {
  std::string id;  // the actionlib goal id
  // Runs on the worker thread; must poll `stop` and end soon after it is set.
  std::function<void(const std::atomic<bool>& stop)> run;
  // Answers a goal that is cancelled (or dropped at shutdown) before it ran.
  std::function<void()> cancel_waiting;
  std::atomic<bool> stop{false};
};

class JobQueue {
 public:
  explicit JobQueue(std::size_t max_waiting);
  ~JobQueue();  // stops the running job, answers the waiting ones, joins the worker
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  // False (and the job untouched) when max_waiting jobs are already waiting.
  bool push(std::shared_ptr<Job> job);
  // True when the job was found, waiting (removed and answered) or running (told to stop).
  bool cancel(const std::string& id);

 private:
  void work();

  const std::size_t max_waiting_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<Job>> waiting_;
  std::shared_ptr<Job> running_;
  bool closing_ = false;
  std::thread worker_;
};

}  // namespace armada_ros
