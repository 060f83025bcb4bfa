#pragma once
// A fixed set of worker threads for per-muscle work: run(n, fn) calls fn(i) for i = 0 .. n - 1
// on the workers and the calling thread and returns when all calls are done. Which thread runs
// which i varies, so fn(i) must touch only the data of item i.

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace shellmuscle {

class WorkerPool {
public:
    /// numThreads >= 1 threads in all (numThreads - 1 workers besides the caller).
    explicit WorkerPool(int numThreads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int getNumThreads() const { return static_cast<int>(m_workers.size()) + 1; }
    /// Calls fn(i) for every i in [0, n); rethrows the exception of the lowest i that threw.
    void run(int n, const std::function<void(int)>& fn);

private:
    void work();
    // takes items of the current batch until none is left
    void drain();

    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_start, m_done;
    bool m_stop = false;
    long long m_batch = 0;
    const std::function<void(int)>* m_fn = nullptr;
    int m_count = 0, m_next = 0, m_finished = 0;
    std::vector<std::exception_ptr> m_errors;
};

}  // namespace shellmuscle
