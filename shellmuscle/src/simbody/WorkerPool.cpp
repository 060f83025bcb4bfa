#include "simbody/WorkerPool.h"

namespace shellmuscle {

WorkerPool::WorkerPool(int numThreads) {
    for (int i = 1; i < numThreads; ++i)
        m_workers.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
    }
    m_start.notify_all();
    for (std::thread& t : m_workers)
        t.join();
}

void WorkerPool::drain() {
    for (;;) {
        int i;
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            if (m_next >= m_count)
                return;
            i = m_next++;
        }
        try {
            (*m_fn)(i);
        } catch (...) {
            m_errors[i] = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(m_mutex);
        if (++m_finished == m_count)
            m_done.notify_all();
    }
}

void WorkerPool::work() {
    long long seen = 0;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_start.wait(lock, [&] { return m_stop || m_batch != seen; });
            if (m_stop)
                return;
            seen = m_batch;
        }
        drain();
    }
}

void WorkerPool::run(int n, const std::function<void(int)>& fn) {
    if (n <= 0)
        return;
    if (m_workers.empty() || n == 1) {
        for (int i = 0; i < n; ++i)
            fn(i);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_fn = &fn;
        m_count = n;
        m_next = 0;
        m_finished = 0;
        m_errors.assign(n, nullptr);
        ++m_batch;
    }
    m_start.notify_all();
    drain();
    std::unique_lock<std::mutex> lock(m_mutex);
    m_done.wait(lock, [&] { return m_finished == m_count; });
    m_fn = nullptr;
    for (const std::exception_ptr& error : m_errors)
        if (error)
            std::rethrow_exception(error);
}

}  // namespace shellmuscle
