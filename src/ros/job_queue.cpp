#include "job_queue.hpp"

#include <ros/console.h>

#include <exception>

namespace armada_ros {

JobQueue::JobQueue(std::size_t max_waiting)
    : max_waiting_(max_waiting), worker_([this] { work(); }) {}

JobQueue::~JobQueue() {
  std::deque<std::shared_ptr<Job>> dropped;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    if (running_) running_->stop = true;
    dropped.swap(waiting_);
  }
  wake_.notify_all();
  worker_.join();
  for (auto& job : dropped) job->cancel_waiting();
}

bool JobQueue::push(std::shared_ptr<Job> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_ || waiting_.size() >= max_waiting_) return false;
    waiting_.push_back(std::move(job));
  }
  wake_.notify_one();
  return true;
}

bool JobQueue::cancel(const std::string& id) {
  std::shared_ptr<Job> removed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_ && running_->id == id) {
      running_->stop = true;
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

void JobQueue::work() {
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      running_.reset();
      wake_.wait(lock, [this] { return closing_ || !waiting_.empty(); });
      if (closing_) return;
      running_ = waiting_.front();
      waiting_.pop_front();
    }
    // A job answers its own goal; anything escaping it is a bug, logged, never fatal.
    try {
      running_->run(running_->stop);
    } catch (const std::exception& e) {
      ROS_ERROR_STREAM("armada_planner: goal " << running_->id << " failed: " << e.what());
    } catch (...) {
      ROS_ERROR_STREAM("armada_planner: goal " << running_->id << " failed");
    }
  }
}

}  // namespace armada_ros
