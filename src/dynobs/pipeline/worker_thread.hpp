#pragma once
/// One thread that runs the tasks given to it, in order, for the life of the object. The
/// pipelined runner's stereo stage and the people detector each keep one for a whole run rather
/// than a thread per frame: OpenCV keeps thread-local buffers (cv::parallel_for_, dnn) for every
/// thread that ever called it, so a thread per frame grew the memory by about 0.5 kB a frame
/// (heaptrack, docs/RELIABILITY.md "Long runs").
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

namespace dynobs {

class WorkerThread {
public:
    WorkerThread();
    /// Runs the tasks still queued, then joins the thread.
    ~WorkerThread();
    WorkerThread(const WorkerThread&) = delete;
    WorkerThread& operator=(const WorkerThread&) = delete;

    /// Queues `task`; its result (or exception) arrives through the future. Unlike
    /// std::async's, the future does not wait when destroyed: what the task refers to must
    /// outlive it or the WorkerThread.
    template <typename Task>
    auto Run(Task task) -> std::future<decltype(task())> {
        using Result = decltype(task());
        auto job = std::make_shared<std::packaged_task<Result()>>(std::move(task));
        std::future<Result> result = job->get_future();
        Post([job] { (*job)(); });
        return result;
    }

private:
    void Post(std::function<void()> job);
    void Loop();

    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::function<void()>> jobs_;
    bool stopping_{false};
    std::thread thread_;  ///< last: started once the queue exists
};

}  // namespace dynobs
