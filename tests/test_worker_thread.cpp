#include "dynobs/pipeline/worker_thread.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace dynobs {
namespace {

TEST(WorkerThread, RunsEveryTaskInOrderOnOneThreadThatIsNotTheCaller) {
    WorkerThread worker;
    std::vector<int> order;
    std::vector<std::future<std::thread::id>> ids;
    for (int i = 0; i < 50; ++i)
        ids.push_back(worker.Run([&order, i] {
            order.push_back(i);  // one thread: no lock needed
            return std::this_thread::get_id();
        }));
    std::set<std::thread::id> threads;
    for (auto& id : ids) threads.insert(id.get());
    EXPECT_EQ(threads.size(), 1u);
    EXPECT_NE(*threads.begin(), std::this_thread::get_id());
    for (int i = 0; i < 50; ++i) EXPECT_EQ(order[static_cast<size_t>(i)], i);
}

TEST(WorkerThread, AnExceptionOfATaskReachesItsFutureAndTheWorkerGoesOn) {
    WorkerThread worker;
    std::future<int> failing = worker.Run([]() -> int { throw std::runtime_error("frame 3"); });
    EXPECT_THROW(failing.get(), std::runtime_error);
    EXPECT_EQ(worker.Run([] { return 7; }).get(), 7);
}

TEST(WorkerThread, DestructionRunsTheQueuedTasksFirst) {
    std::atomic<int> done{0};
    {
        WorkerThread worker;
        for (int i = 0; i < 20; ++i)
            worker.Run([&done] {
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
                ++done;
            });
    }
    EXPECT_EQ(done.load(), 20);
}

}  // namespace
}  // namespace dynobs
