#include "job_queue.hpp"

#include <ros/console.h>

#include <algorithm>
#include <exception>

namespace armada_ros {

std::string client_of_goal(const std::string& goal_id) {
  const std::size_t stamp = goal_id.rfind('-');
  if (stamp == std::string::npos || stamp == 0) return goal_id;
  const std::size_t count = goal_id.rfind('-', stamp - 1);
  if (count == std::string::npos || count + 1 == stamp) return goal_id;
  const bool digits = std::all_of(goal_id.begin() + count + 1, goal_id.begin() + stamp,
                                  [](char c) { return c >= '0' && c <= '9'; });
  return digits ? goal_id.substr(0, count) : goal_id;
}

JobQueue::JobQueue(std::size_t max_waiting, std::size_t workers)
    : max_waiting_(max_waiting), running_(std::max<std::size_t>(workers, 1)) {
  for (std::size_t w = 0; w < running_.size(); ++w) threads_.emplace_back([this, w] { work(w); });
}

JobQueue::~JobQueue() {
  std::deque<std::shared_ptr<Job>> dropped;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    for (auto& job : running_)
      if (job) job->stop = true;
    dropped.swap(waiting_);
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
  for (auto& job : dropped) job->cancel_waiting();
}

bool JobQueue::push(std::shared_ptr<Job> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_ || waiting_.size() >= max_waiting_) return false;
    waiting_.push_back(std::move(job));
  }
  wake_.notify_all();
  return true;
}

bool JobQueue::cancel(const std::string& id) {
  std::shared_ptr<Job> removed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& job : running_)
      if (job && job->id == id) {
        job->stop = true;
        return true;
      }
    for (auto it = waiting_.begin(); it != waiting_.end(); ++it)
      if ((*it)->id == id) {
        removed = *it;
        waiting_.erase(it);
        break;
      }
  }
  if (!removed) return false;
  removed->cancel_waiting();
  return true;
}

std::deque<std::shared_ptr<Job>>::iterator JobQueue::next_runnable() {
  return std::find_if(waiting_.begin(), waiting_.end(), [this](const std::shared_ptr<Job>& j) {
    return std::none_of(running_.begin(), running_.end(),
                        [&](const std::shared_ptr<Job>& r) { return r && r->client == j->client; });
  });
}

void JobQueue::work(std::size_t worker) {
  for (;;) {
    std::shared_ptr<Job> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return closing_ || next_runnable() != waiting_.end(); });
      if (closing_) return;
      const auto it = next_runnable();
      job = running_[worker] = *it;
      waiting_.erase(it);
    }
    // A job answers its own goal; anything escaping it is a bug, logged, never fatal.
    try {
      job->run(job->stop, worker);
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM("armada_planner: goal " << job->id << " failed: " << e.what());
    } catch (...) {
      ROS_ERROR_STREAM("armada_planner: goal " << job->id << " failed");
    }
    // The client's next goal may now run, on any idle worker.
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_[worker].reset();
    }
    wake_.notify_all();
  }
}

}  // namespace armada_ros
