#pragma once
// The node's policy for long requests: every Plan, Shortcut, BuildTpg and PlanTask goal waits in
// one first-in-first-out queue and runs on one of `workers` threads. A client's goals run one at
// a time in the order they arrived; goals of different clients run side by side, so one long
// request does not block everyone else. A new goal never preempts a running one; cancelling a
// running goal sets its stop flag, cancelling a waiting one removes it.
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace armada_ros {

struct Job {
  std::string id;      // the actionlib goal id
  std::string client;  // whose goals run in order (client_of_goal)
  // Runs on worker thread `worker` (0 .. workers-1, one job at a time each); must poll `stop`
  // and end soon after it is set.
  std::function<void(const std::atomic<bool>& stop, std::size_t worker)> run;
  // Answers a goal that is cancelled (or dropped at shutdown) before it ran.
  std::function<void()> cancel_waiting;
  std::atomic<bool> stop{false};
};

// The client of an actionlib goal id: actionlib's clients name their goals
// "CALLER-COUNT-SECS.NSECS", so the part before the count; an id of another form is its own
// client.
std::string client_of_goal(const std::string& goal_id);

class JobQueue {
 public:
  JobQueue(std::size_t max_waiting, std::size_t workers);
  ~JobQueue();  // stops the running jobs, answers the waiting ones, joins the workers
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  // False (and the job untouched) when max_waiting jobs are already waiting.
  bool push(std::shared_ptr<Job> job);
  // True when the job was found, waiting (removed and answered) or running (told to stop).
  bool cancel(const std::string& id);
  std::size_t workers() const { return threads_.size(); }

 private:
  void work(std::size_t worker);
  // The first waiting job whose client has none running; waiting_.end() if none. Locked.
  std::deque<std::shared_ptr<Job>>::iterator next_runnable();

  const std::size_t max_waiting_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<Job>> waiting_;
  std::vector<std::shared_ptr<Job>> running_;  // per worker; null when idle
  bool closing_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace armada_ros
